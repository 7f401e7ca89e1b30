// groundvib explorer: the worker of the uncertainty panels (issue 15), off the page's thread.
// A module worker from the page's own origin (CSP script-src 'self'), listed as a Trunk
// copy-file in web/index.html; it starts its own instance of the groundvib-assess wasm module
// (crates/wasm-assess), fetched when the panel is first used. Messages:
//   {id, kind: "sensitivities" | "band", params, railway, request} → {id, result} or
//     {id, error: {message, key}};
//   {id, kind: "simulate", params, request: {seed, length_m, f_max_hz, quantity, spectrum},
//     total, batch} → one {id, progress: batch result (simulate_batch)} per batch of
//     `batch` realisations until `total`, then {id, done: true}; an error ends it.
// The page (web/uncertain.js) drops answers that a newer request has overtaken and ends a
// worker busy with stale work (or a cancelled simulation) by terminating it.
import init, { sensitivities, uncertainty_band, simulate_batch } from "./groundvib-assess.js";

const ready = init({ module_or_path: new URL("./groundvib-assess_bg.wasm", import.meta.url) });
const errorOf = (err) => ({ message: err && err.message ? err.message : String(err), key: err && err.key ? err.key : "" });

self.addEventListener("message", async (e) => {
  const { id, kind, params, railway, request } = e.data;
  try {
    await ready;
    const t0 = performance.now();
    if (kind === "sensitivities") {
      self.postMessage({ id, result: sensitivities(params, railway, request), ms: performance.now() - t0 });
    } else if (kind === "band") {
      self.postMessage({ id, result: uncertainty_band(params, railway, request), ms: performance.now() - t0 });
    } else if (kind === "simulate") {
      const { total, batch } = e.data;
      for (let first = 0; first < total; first += batch) {
        const count = Math.min(batch, total - first);
        const r = simulate_batch(params, null, { ...request, first, count });
        // the frequencies, the theory and the snapshot once; then the periodograms' sums
        self.postMessage({ id, progress: first === 0 ? r : { sum: r.sum, count: r.count } });
      }
      self.postMessage({ id, done: true, ms: performance.now() - t0 });
    } else {
      throw new Error(`unknown request ${kind}`);
    }
  } catch (err) {
    self.postMessage({ id, error: errorOf(err) });
  }
});
