// groundvib explorer: the plot worker. The page hands it the main plot's canvas
// (transferControlToOffscreen) and it draws the curves there with an Explorer of the core
// module, so that a computed curve reaches the screen without waiting for the page's thread
// to finish the frame of the input that asked for it (issue 13: that wait was most of a
// redraw). The page keeps an explorer of its own that draws the same curves on a canvas off
// the page (the crosshair, the legend, the PNG export and the panels read it) and repeats
// here every call that changes what is drawn (web/plotter.js), in the same order.
//
// The compute workers (web/compute-worker.js) send their blocks of a job here directly, one
// MessagePort each; `draw` merges them in grid order (web/merge.js) and draws.
//
// Calls: init({module, canvas}); connect({ports}) (one per compute worker, in the pool's
// order); call({method, args, size}) (an Explorer method that changes the drawing; nothing is
// returned); draw({job, params, options, plan, runs, size}) -> {results, start, end} (the
// merged curves, their buffers transferred; when the drawing started and ended, on the
// shared clock); show({params, options, results, size}) -> {start, end} (curves computed
// elsewhere); pixels() -> {width, height, data} (what the canvas shows, for the tests).
// A message {cancel: job}, outside the calls, gives up a job whose blocks will not come (a
// compute worker that failed): its `draw` rejects and the calls behind it go on.
import init, { Explorer } from "./groundvib-wasm.js";
import { serve, withTransfer } from "./worker-serve.js";
import { emptyResults, mergeInto } from "./merge.js";

let explorer = null;
let canvas = null;
/** Blocks arrived per job: job -> {parts: Map(worker index -> reply), wake}. */
const arrived = new Map();
let lastDone = 0; // the newest job drawn or given up (the jobs come in order)

function entry(job) {
  let e = arrived.get(job);
  if (!e) {
    e = { parts: new Map(), wake: null };
    arrived.set(job, e);
  }
  return e;
}

/** The compute workers' blocks (or their error) for `job`, from the workers `from` (indices). */
function blocksOf(job, from) {
  const e = entry(job);
  const complete = () => from.every((k) => e.parts.has(k));
  return new Promise((resolve, reject) => {
    const check = () => {
      const failed = [-1, ...from].map((k) => e.parts.get(k)).find((p) => p && p.error);
      if (failed) reject(Object.assign(new Error(failed.error.message), failed.error));
      else if (complete()) resolve(from.map((k) => e.parts.get(k)));
      else return false;
      arrived.delete(job);
      lastDone = Math.max(lastDone, job);
      return true;
    };
    if (!check()) e.wake = check;
  });
}

/** Size the canvas as the page sized its copy ([width, height] device pixels). */
function resize(size) {
  if (!size) return;
  const [w, h] = size;
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
}

/**
 * Note `part` of `job` from worker `k` (-1: the page gave the job up), and wake its `draw`;
 * nothing for a job whose draw has ended (a block or a cancel that comes after it).
 */
function deliver(job, k, part) {
  if (job <= lastDone) return;
  const e = entry(job);
  e.parts.set(k, part);
  if (e.wake) e.wake();
}

/** Give up waiting for `job`'s blocks. */
const cancel = (job) => deliver(job, -1, { error: { message: "the computation was given up", key: "cancelled" } });

const now = () => performance.timeOrigin + performance.now();

serve(Promise.resolve(), {
  async init({ module, canvas: c }) {
    await init({ module_or_path: module });
    canvas = c;
    explorer = Explorer.offscreen(c);
    return true;
  },
  connect({ ports }) {
    ports.forEach((port, k) => {
      port.onmessage = ({ data }) => deliver(data.job, k, data); // {job, blocks} or {job, error}
    });
    return true;
  },
  call({ method, args, size }) {
    resize(size);
    explorer[method](...args);
    return null;
  },
  async draw({ job, params, options, plan, runs, size }) {
    const from = runs.map((pieces, k) => (pieces.length ? k : -1)).filter((k) => k >= 0);
    const replies = await blocksOf(job, from);
    const results = emptyResults(plan);
    from.forEach((k, j) => mergeInto(results, runs[k], replies[j].blocks));
    const start = now();
    resize(size);
    explorer.show(params, options, results);
    const end = now();
    return withTransfer({ results, start, end }, results.flatMap((r) => [r.psd.buffer, r.evaluations.buffer]));
  },
  show({ params, options, results, size }) {
    const start = now();
    resize(size);
    explorer.show(params, options, results);
    return { start, end: now() };
  },
  pixels() {
    const d = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height);
    return withTransfer({ width: d.width, height: d.height, data: d.data }, [d.data.buffer]);
  },
});

// {cancel: job} is read at once, not queued behind the call that waits for that job.
const calls = self.onmessage;
self.onmessage = (event) => {
  if (event.data && event.data.cancel !== undefined) cancel(event.data.cancel);
  else calls(event);
};
