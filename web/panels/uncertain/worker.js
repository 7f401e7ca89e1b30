// groundvib explorer: the worker of the uncertainty panels (issue 15), off the page's thread.
// A module worker from the page's own origin (CSP script-src 'self'); it starts its own
// instance of the groundvib-wasm-assess wasm module (crates/wasm-assess), fetched when the
// panel is first used. It speaks the page's one protocol (web/rpc/worker-serve.js); calls:
//   sensitivities({params, railway, request}), band({params, railway, request}) → the engine's
//     answer (an Error {message, key} when it refuses);
//   simulate({params, request: {seed, length_m, f_max_hz, quantity, spectrum}, total, batch,
//     draw: {milestones, sizes: [[w, h] | null] × 3, dpr}}) → one progress {count} per batch
//     of `batch` realisations until `total` (the periodograms are added up here), with
//     `drawn: {bitmaps: [ImageBitmap | null] × 3, arias, share: {n, inside, resolved, lo, hi, from_hz, length_m}}`
//     when the count reaches a milestone (the snapshot at the first, the average at each: drawn
//     on OffscreenCanvases, transferred), then the answer {done: true, ms}.
// The page (web/panels/uncertain/panel.js, simulate.js) calls it with the rpc client's
// `latest`: an answer a newer request has overtaken is dropped there, and a worker busy with
// stale work (or a cancelled simulation) is ended and started again.
import init, { sensitivities, uncertainty_band, simulate_batch, draw_simulation, periodogram_chi2_band } from "../../groundvib-wasm-assess.js";
import { serve } from "../../rpc/worker-serve.js";

const ready = init({ module_or_path: new URL("../../groundvib-wasm-assess_bg.wasm", import.meta.url) });
const errorOf = (err) => ({ message: err && err.message ? err.message : String(err), key: err && err.key ? err.key : "" });

/**
 * Draw the average of `n` realisations (`sum`, the periodograms added up; `first`, the first
 * batch: frequencies, theory, snapshot) on new OffscreenCanvases of `sizes` (all three at the
 * first milestone, then only the spectrum); returns {drawn, transfer}.
 */
function drawMilestone(first, sum, n, { sizes, dpr }, snapshot) {
  const average = Array.from(sum, (x) => x / n);
  const [lo, hi] = periodogram_chi2_band(n, 0.95);
  let inside = 0;
  let resolved = 0;
  for (let i = 0; i < average.length; i++) {
    if (!first.resolved[i]) continue;
    resolved += 1;
    const r = average[i] / first.theory[i];
    if (r >= lo && r <= hi) inside += 1;
  }
  // the lowest resolved frequency: below it a wave goes round the ring before it dies out (αL < 2π)
  const firstResolved = first.resolved.indexOf(true);
  const from_hz = firstResolved < 0 ? null : first.frequency_hz[firstResolved];
  const share = { n, inside, resolved, lo, hi, from_hz, length_m: first.length_m };
  const canvases = sizes.map((s, i) => (s && (snapshot || i === 2) ? new OffscreenCanvas(s[0], s[1]) : null));
  const data = {
    frequency_hz: first.frequency_hz,
    resolved: first.resolved,
    theory: first.theory,
    average,
    realisations: n,
    unit: first.unit,
    quantity: first.quantity,
    length_m: first.length_m,
    period_s: first.period_s,
    axles: first.snapshot ? first.snapshot.axles : [],
    record: first.snapshot ? first.snapshot.record : [],
  };
  try {
    const arias = draw_simulation(canvases[0], canvases[1], canvases[2], data, dpr);
    const bitmaps = canvases.map((c) => (c ? c.transferToImageBitmap() : null));
    return { drawn: { bitmaps, arias, share }, transfer: bitmaps.filter(Boolean) };
  } catch (err) {
    return { drawn: { error: errorOf(err), share, bitmaps: [null, null, null], arias: [] }, transfer: [] };
  }
}

serve(ready, {
  sensitivities: ({ params, railway, request }) => sensitivities(params, railway, request),
  band: ({ params, railway, request }) => uncertainty_band(params, railway, request),
  simulate({ params, request, total, batch, draw }, progress) {
    const t0 = performance.now();
    let first = null;
    let sum = null;
    let count = 0;
    for (let from = 0; from < total; from += batch) {
      const r = simulate_batch(params, null, { ...request, first: from, count: Math.min(batch, total - from) });
      if (!first) {
        first = r;
        sum = Float64Array.from(r.sum);
      } else for (let i = 0; i < sum.length; i++) sum[i] += r.sum[i];
      count += r.count;
      const msg = { count };
      let transfer = [];
      if (draw && draw.milestones.includes(count)) {
        const m = drawMilestone(first, sum, count, draw, count === draw.milestones[0]);
        msg.drawn = m.drawn;
        transfer = m.transfer;
      }
      progress(msg, transfer);
    }
    return { done: true, ms: performance.now() - t0 };
  },
});
