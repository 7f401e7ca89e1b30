// groundvib explorer: the worker that solves a criterion (issue 14) off the page's thread.
// A module worker from the page's own origin (CSP script-src 'self'), listed as a Trunk
// copy-file in web/index.html; it starts its own instance of the wasm module and answers
// each message {id, params, railway, request} with {id, result} or {id, error: {message,
// key}}. The page (web/decide.js) drops answers that a newer request has overtaken.
import init, { solve_criterion } from "./groundvib-wasm.js";

const ready = init({ module_or_path: new URL("./groundvib-wasm_bg.wasm", import.meta.url) });

self.addEventListener("message", async (e) => {
  const { id, params, railway, request } = e.data;
  try {
    await ready;
    const t0 = performance.now();
    const result = solve_criterion(params, railway, request);
    self.postMessage({ id, result, ms: performance.now() - t0 });
  } catch (err) {
    self.postMessage({ id, error: { message: err && err.message ? err.message : String(err), key: err && err.key ? err.key : "" } });
  }
});
