// A compute worker of the page's pool (web/pool.js): the core wasm module, instantiated from
// the page's compiled WebAssembly.Module (no second fetch or compile), computing blocks of
// curves with compute_curve (no canvas). Calls: init({module}); compute({pieces: [{params,
// options, from, to}]}) -> {blocks: [{psd: Float64Array, evaluations: Uint32Array, converged,
// from, to}], ms (the computing time)} (the arrays' buffers are transferred, not copied).
import init, { compute_curve } from "./groundvib-wasm.js";
import { serve, withTransfer } from "./worker-serve.js";

let started = null;

serve(Promise.resolve(), {
  init({ module }) {
    started = init({ module_or_path: module });
    return started.then(() => true);
  },
  async compute({ pieces }) {
    if (!started) throw new Error("compute worker: init first");
    await started;
    const t0 = performance.now();
    const blocks = pieces.map((p) => compute_curve(p.params, p.options, p.from, p.to));
    const t1 = performance.now();
    return withTransfer(
      // when the computing started and ended, on the shared clock (for the pool's timing)
      { blocks, ms: t1 - t0, start: performance.timeOrigin + t0, end: performance.timeOrigin + t1 },
      blocks.flatMap((b) => [b.psd.buffer, b.evaluations.buffer]),
    );
  },
});
