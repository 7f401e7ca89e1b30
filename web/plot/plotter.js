// groundvib explorer: the page's side of the plot worker (web/plot/worker.js), which paints
// the main plot on a canvas above the page's own (#psd-paint, handed over with
// transferControlToOffscreen), so that a computed curve reaches the screen without waiting
// for the page's thread (issue 13). The worker keeps no state of the page's: each drawing
// sends it the whole scene (web/core/scene.js) and it answers with the layout it drew.
//
// The page paints the first plots itself (the worker starts after the first plot, so as not
// to slow it down), and sends each drawing it made to the worker too (show); once the worker
// has drawn one, its canvas covers the page's and the page paints no more.

/**
 * Whether this browser can paint `canvas` in a worker (transferControlToOffscreen and module
 * workers); not when the page's link asks for the page's thread (?plot=page, for comparing).
 */
export function plotWorkerPossible(canvas) {
  if (new URLSearchParams(location.search).get("plot") === "page") return false;
  return Boolean(canvas) && typeof Worker === "function" && typeof OffscreenCanvas === "function" && typeof canvas.transferControlToOffscreen === "function";
}

/**
 * Hand `canvas` to a plot worker, started with `startWorker` (web/rpc/worker-rpc.js) once `when`
 * resolves, on the compiled core module (`module`: a promise of it). Every call waits until
 * the worker has started and is sent in the order it was made. Returns {ready (a promise),
 * isReady(), stop(), connect(ports), draw(args), cancel(job), show(args), pixels(), idle()}:
 * the worker's calls (see web/plot/worker.js), each a promise. `url`: the plot worker's script
 * (by default the one beside this module; the JS API passes the one of the site it loads from).
 */
export function startPlotter(canvas, { module, when = Promise.resolve(), startWorker, url = new URL("./worker.js", import.meta.url) }) {
  let client = null;
  const ready = Promise.all([module, when]).then(async ([m]) => {
    // handed over only now: the hand-over costs the page's thread some 20 ms, which the first
    // plot does not wait for
    const offscreen = canvas.transferControlToOffscreen();
    const w = startWorker(url);
    await w.call("init", { module: m, canvas: offscreen }, [offscreen]);
    client = w;
    return w;
  });
  ready.catch((e) => console.warn(`groundvib: the plot worker did not start (${e.message}); the page paints the plot`));
  const then = (fn) => ready.then(fn);
  return {
    ready,
    /** Whether the worker has started and not stopped since. */
    isReady: () => Boolean(client) && !client.stopped(),
    /** Stop the worker (the page paints the plot again: web/core/backend.js). */
    stop: () => ready.then((w) => w.terminate("the plot worker was stopped")),
    connect: (ports) => then((w) => w.call("connect", { ports }, ports)),
    draw: (args) => then((w) => w.call("draw", args)),
    cancel: (job) => then((w) => w.post({ cancel: job })),
    show: (args) => then((w) => w.call("show", args)),
    pixels: () => then((w) => w.call("pixels")),
    /** Resolves when every call made so far is answered (at once if the worker failed). */
    idle: () => then((w) => w.idle()).catch(() => {}),
  };
}
