// The page's side of a Web Worker that answers calls, the one protocol of every worker of the
// page (their side is web/rpc/worker-serve.js): `call(method, args, transfer)` posts
// {id, method, args} and resolves with the worker's {id, result} (or rejects with its
// {id, error}: an Error with the binding's `key`, `line` and `column`); {id, progress}
// messages go to the call's `onProgress` (or the client's). A stopped worker (terminate(), or
// one that failed) rejects its calls, and its late messages are dropped here, so that nothing
// runs on for a worker given up. The newest-wins calls by channel are web/rpc/latest.js.

/** Whether `e` is the rejection of a call whose worker was stopped (terminate()): not a failure to show. */
export const isCancelled = (e) => Boolean(e && e.key === "cancelled");

/** An Error from a worker's plain {message, key, line, column}. */
export function errorOf(e) {
  const err = new Error(e && e.message ? e.message : String(e));
  for (const k of ["key", "line", "column"]) if (e && e[k] !== undefined) err[k] = e[k];
  return err;
}

/**
 * The script to start a worker from for `url`: itself on this page's origin; for a script of
 * another origin (the JS API and the element loaded from the explorer's server by a host
 * page), a module of this page's own (a blob: URL) that imports it, since a worker's script
 * must be of the page's origin while its imports may come from another (served with
 * Access-Control-Allow-Origin; the host's CSP then needs worker-src blob: and that origin (a module worker's imports are checked as its script), docs/guide-embed.md).
 */
function workerScript(url) {
  const u = new URL(url, location.href);
  if (u.origin === location.origin) return u;
  return URL.createObjectURL(new Blob([`import ${JSON.stringify(u.href)};\n`], { type: "text/javascript" }));
}

/**
 * Start the module worker at `url` (relative to this file). Returns {call, post, stopped(),
 * busy(), idle(), terminate(), onProgress}: `busy()` is the number of calls not
 * answered yet, `idle()` a promise that resolves when there are none.
 */
export function startWorker(url) {
  const worker = new Worker(workerScript(url), { type: "module" });
  let next = 0;
  const pending = new Map(); // id -> {resolve, reject, onProgress}
  let waiters = [];
  let dead = null;
  worker.onmessage = ({ data }) => answer(data);
  worker.onerror = (e) => {
    e.preventDefault();
    fail(Object.assign(new Error(`worker failed: ${e.message || "could not start"}`), { key: "worker" }));
  };
  function answer(data) {
    if (dead) return; // a stopped worker's late messages are dropped
    const p = pending.get(data.id);
    if (data.progress !== undefined) {
      const to = (p && p.onProgress) || client.onProgress;
      if (to) to(data.progress);
      return;
    }
    if (!p) return;
    pending.delete(data.id);
    if ("error" in data) p.reject(errorOf(data.error));
    else p.resolve(data.result);
    settle();
  }
  function fail(err) {
    dead = err;
    for (const p of pending.values()) p.reject(err);
    pending.clear();
    settle();
  }
  function settle() {
    if (pending.size) return;
    const w = waiters;
    waiters = [];
    for (const r of w) r();
  }

  const client = {
    onProgress: null,
    /** Call `method`; `options.onProgress` hears this call's progress. */
    call(method, args = {}, transfer = [], { onProgress = null } = {}) {
      if (dead) return Promise.reject(dead);
      const id = ++next;
      return new Promise((resolve, reject) => {
        pending.set(id, { resolve, reject, onProgress });
        worker.postMessage({ id, method, args }, transfer);
      });
    },
    /** Post `message` outside the calls (the worker reads it before its queue of calls). */
    post(message) {
      if (!dead) worker.postMessage(message);
    },
    /** Whether the worker has stopped (terminated, or failed): every call now rejects. */
    stopped: () => dead !== null,
    busy: () => pending.size,
    idle() {
      if (pending.size === 0) return Promise.resolve();
      return new Promise((r) => waiters.push(r));
    },
    /** Stop the worker now (a running call is abandoned: its promise rejects). */
    terminate(reason = "stopped") {
      worker.terminate();
      fail(Object.assign(new Error(reason), { key: "cancelled" }));
    },
  };
  return client;
}
