// groundvib explorer: the pool of compute workers (web/core/compute-worker.js), each with its own
// instance of the core wasm module. A job is a list of curves (the explorer's plan: the
// curve, pins, stations' and receivers' lines); each curve's frequency grid is cut into
// contiguous blocks, one run of blocks per worker, balanced by the integrand evaluations each
// frequency took last time (a frequency near a vehicle mode costs several times one far
// from it); the blocks are merged back in grid order.
//
// The pool computes one job at a time (the redraw scheduler, web/core/redraw.js, holds newer
// requests back and sends only the newest): a worker never has more than one job queued.
import { startWorker } from "../rpc/worker-rpc.js";
import { emptyResults, mergeInto } from "./merge.js";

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
 * Start `size` workers on the compiled core `module`. With a `plotter` (web/plot/plotter.js: the
 * plot worker drawing the main plot), each worker also gets a MessagePort to it, and a job
 * run with `{draw}` sends its blocks there: the plot worker merges and draws them without the
 * page's thread in between, and the job's promise resolves with what it drew. Returns
 * {size, ready (a promise), run(plan, cost, draw?) -> Promise<[{part, id, psd, evaluations,
 * converged}] per plan item> (with `draw` = {scene, size, cached}: the plot worker draws the
 * scene from the blocks and the `cached` curves of other items, and the promise is of {results
 * (every curve drawn), layout, start, end}, `start`/`end` the drawing's, on the shared clock),
 * timing(), terminate()}. `url`: the compute worker's script (by default the one beside this
 * module; the JS API passes the one of the site it loads from).
 */
export function createPool(module, size, { plotter = null, url = new URL("./compute-worker.js", import.meta.url) } = {}) {
  const workers = Array.from({ length: size }, () => startWorker(url));
  const channels = plotter ? workers.map(() => new MessageChannel()) : [];
  const ready = Promise.all(
    workers.map((w, k) => (plotter ? w.call("init", { module, port: channels[k].port1 }, [channels[k].port1]) : w.call("init", { module }))),
  ).then(() => true);
  // The ports to the plot worker (a pool computes on without it, if it does not start; the
  // backend asks it to draw only once it has started: plotter.isReady()).
  if (plotter) plotter.connect(channels.map((c) => c.port2)).catch(() => {});

  let timing = null;
  let jobs = 0;
  async function run(plan, cost, draw = null) {
    const t0 = performance.now();
    const runs = split(plan, workers.length, cost);
    const job = ++jobs;
    // the plot worker first: it waits for the blocks this job sends it
    const drawn = draw ? plotter.draw({ job, scene: draw.scene, plan, runs, cached: draw.cached || [], size: draw.size }) : null;
    if (drawn) drawn.catch(() => {}); // awaited below, unless a worker failed first
    let replies;
    try {
      replies = await Promise.all(
        runs.map((pieces, k) =>
          pieces.length === 0
            ? { blocks: [], ms: 0 }
            : workers[k].call("compute", {
                job,
                toPlot: Boolean(draw),
                pieces: pieces.map((p) => ({ params: plan[p.index].params, options: plan[p.index].options, from: p.from, to: p.to })),
              }),
        ),
      );
    } catch (e) {
      if (drawn) plotter.cancel(job); // its blocks will not all come
      throw e;
    }
    const t1 = performance.now();
    let out;
    if (drawn) out = await drawn;
    else {
      out = emptyResults(plan);
      runs.forEach((pieces, k) => mergeInto(out, pieces, replies[k].blocks));
    }
    // On the page's clock: each worker's start and end of computing, relative to the posting.
    const at = (x) => x - performance.timeOrigin - t0;
    timing = {
      posted_at: t0,
      total_ms: t1 - t0,
      worker_ms: replies.map((r) => r.ms),
      worker_start_ms: replies.map((r) => (r.start ? at(r.start) : 0)),
      worker_end_ms: replies.map((r) => (r.end ? at(r.end) : 0)),
      merge_ms: drawn ? 0 : performance.now() - t1,
      draw_start_ms: drawn ? at(out.start) : null,
      drawn_ms: drawn ? at(out.end) : null,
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
     * merge_ms (on the page), draw_start_ms and drawn_ms (the plot worker's start and end of
     * drawing after posting, or null when the page drew)}.
     */
    timing: () => timing,
    terminate: () => workers.forEach((w) => w.terminate()),
  };
}
