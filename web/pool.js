// groundvib explorer: the pool of compute workers (web/compute-worker.js), each with its own
// instance of the core wasm module. A job is a list of curves (the explorer's plan: the
// curve, pins, stations' and receivers' lines); each curve's frequency grid is cut into
// contiguous blocks, one run of blocks per worker, balanced by the integrand evaluations each
// frequency took last time (a frequency near a vehicle mode costs several times one far
// from it); the blocks are merged back in grid order.
//
// The pool computes one job at a time (the redraw scheduler, web/redraw.js, holds newer
// requests back and sends only the newest): a worker never has more than one job queued.
import { startWorker } from "./worker-rpc.js";

/** How many workers: the browser's logical processors, at least 1 and at most `most`. */
export function poolSize(most = 4) {
  const n = Math.floor(Number(navigator.hardwareConcurrency) || 1);
  return Math.max(1, Math.min(most, n));
}

/**
 * Cut `plan` ([{options: {points}}]) into `n` contiguous runs of about equal cost:
 * `cost(item, i)` the estimated cost of frequency i of an item. Returns, per run, a list of
 * {index (of the item), from, to}. Exported for the tests.
 */
export function split(plan, n, cost) {
  let total = 0;
  const costs = plan.map((it) => {
    const c = new Float64Array(it.options.points);
    for (let i = 0; i < c.length; i++) {
      c[i] = cost(it, i);
      total += c[i];
    }
    return c;
  });
  const runs = Array.from({ length: n }, () => []);
  let acc = 0;
  let run = 0;
  plan.forEach((it, index) => {
    let from = 0;
    const c = costs[index];
    for (let i = 0; i < c.length; i++) {
      // frequency i belongs to the run whose share of the total its middle falls in
      const mid = acc + c[i] / 2;
      const r = Math.min(n - 1, Math.floor((mid / total) * n));
      if (r !== run) {
        if (i > from) runs[run].push({ index, from, to: i });
        from = i;
        run = r;
      }
      acc += c[i];
    }
    if (c.length > from) runs[run].push({ index, from, to: c.length });
  });
  return runs;
}

/**
 * Start `size` workers on the compiled core `module`. Returns {size, ready (a promise),
 * run(plan, cost) -> Promise<[{psd, evaluations, converged}] per plan item>, terminate()}.
 */
export function createPool(module, size) {
  const url = new URL("./compute-worker.js", import.meta.url);
  const workers = Array.from({ length: size }, () => startWorker(url));
  const ready = Promise.all(workers.map((w) => w.call("init", { module }))).then(() => true);

  let timing = null;
  async function run(plan, cost) {
    const t0 = performance.now();
    const runs = split(plan, workers.length, cost);
    const replies = await Promise.all(
      runs.map((pieces, k) =>
        pieces.length === 0
          ? { blocks: [], ms: 0 }
          : workers[k].call("compute", {
              pieces: pieces.map((p) => ({ params: plan[p.index].params, options: plan[p.index].options, from: p.from, to: p.to })),
            }),
      ),
    );
    const parts = replies.map((r) => r.blocks);
    const t1 = performance.now();
    const out = plan.map((it) => ({
      psd: new Float64Array(it.options.points),
      evaluations: new Uint32Array(it.options.points),
      converged: true,
    }));
    runs.forEach((pieces, k) => {
      pieces.forEach((p, j) => {
        const b = parts[k][j];
        const o = out[p.index];
        o.psd.set(b.psd, p.from);
        o.evaluations.set(b.evaluations, p.from);
        o.converged = o.converged && b.converged;
      });
    });
    // On the page's clock: each worker's start and end of computing, relative to the posting.
    const at = (x) => x - performance.timeOrigin - t0;
    timing = {
      posted_at: t0,
      total_ms: t1 - t0,
      worker_ms: replies.map((r) => r.ms),
      worker_start_ms: replies.map((r) => (r.start ? at(r.start) : 0)),
      worker_end_ms: replies.map((r) => (r.end ? at(r.end) : 0)),
      merge_ms: performance.now() - t1,
    };
    return out;
  }

  return {
    size,
    ready,
    run,
    busy: () => workers.some((w) => w.busy() > 0),
    /**
     * The last job's times, ms: {posted_at (page clock), total_ms (posting to all replies in),
     * worker_ms (computing, per worker), worker_start_ms and worker_end_ms (after posting),
     * merge_ms}.
     */
    timing: () => timing,
    terminate: () => workers.forEach((w) => w.terminate()),
  };
}
