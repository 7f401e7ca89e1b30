// groundvib JS API: put the live ground-PSD plot, with a few sliders, on any page that loads
// this module (served next to the wasm module, e.g. from the explorer's dist/, or bundled from
// the npm package: docs/guide-embed.md). The curves are computed in the page's pool of workers
// (web/core/pool.js, the explorer's own) and drawn by a plot worker of each view's (web/plot/),
// so that moving a slider leaves the host page's thread free.
//
//   import { mount, version } from "./api.js";
//   const view = await mount(document.getElementById("here"), {
//     params: { v: 25, a: 40 },          // any canonical keys of specs(); the rest: defaults
//     controls: ["v", "a"],              // sliders to show (keys of SLIDERS), default none
//     quantity: "velocity",              // "acceleration" | "velocity" | "displacement"
//     spectrum: "one-sided-hz",          // or "two-sided-rad"
//     db: false,                         // PSD axis in dB
//     railway: null,                     // or {track: "fra4", cars: 8, car_m: 25, bogie_m: 19,
//                                        //  axle_m: 2.56, trains_per_hour: 10, wheelset_ratio:
//                                        //  0.2266} (missing fields: these defaults): railway mode
//     mix: null,                         // a vehicle mix as the link writes it, "car:1200:2,
//                                        //  truck:150:5", or [{preset, flow_per_hour, axles}]
//     criteria: [],                      // the criteria's ids, as the link's criteria=
//     keys: { v: "25", mix: "car:1200:2" },  // the link's keys (web/api/keys.js), over the above
//     base: undefined,                   // the URL of the explorer's files (wasm, workers);
//                                        //  by default where this module is; set it when the
//                                        //  module is bundled into another script
//     onChange: ({ params, railway, mix, curve }) => {},
//   });
//   version;                             // "0.1.0": the crates' version (also view.version)
//   view.getParams();                    // the complete parameter object last drawn
//   view.setParams({ a: 60 });           // validated; throws an Error with `key` when bad
//   view.set({ v: 30, mix: "car:1200:2", criteria: "..." });  // any of the link's keys
//                                        //  (web/api/keys.js): an Error with `key` when bad
//   view.getRailway();                   // the complete railway object, or null on the road
//   view.setRailway({ tph... } | null);  // railway mode (validated with the parameters: an
//                                        // Error with key "railway.<field>"), null: road
//   view.getMix(); view.getCriteria();   // the mix's streams (or null), the criteria's ids
//   view.getSummary();                   // {mode, rms, peaks, track_label, line_spacing_hz, ...}
//   view.getCurve();                     // {frequency_hz: [...], psd: [...], unit}
//   view.idle();                         // a promise: every change asked for is drawn
//   view.pixels();                       // a promise of what the plot shows: {width, height,
//                                        //  data (RGBA)}, for a screenshot or a test
//   const off = view.on("change", fn);   // after each redraw caused by a change
//   view.destroy();                      // remove the plot and the listeners
//
// `mount` resolves once the first curve is drawn. While it loads, `element` says so; if the
// explorer's files cannot be loaded (e.g. a server of another origin without the CORS header)
// the element says why, in words, and the promise rejects with that Error. The module styles
// its own elements through the CSSOM (allowed by a style-src 'self' Content-Security-Policy);
// no stylesheet is needed.
import { coreModule, loadWasm } from "../core/wasm.js";
import { createPool, poolSize } from "../core/pool.js";
import { plotWorkerPossible, startPlotter } from "../plot/plotter.js";
import { startWorker } from "../rpc/worker-rpc.js";
import { messageOf } from "../core/format.js";
import { SLIDERS, sliderRow } from "../controls/slider.js";
import { pixelRatio } from "../core/limits.js";
import { planOf, plainCurve, sceneOf } from "../core/scene.js";
import { mixParts } from "../link/mix.js";
import { checkMix, keyError, linkContext, readKeys } from "./keys.js";
import { VERSION } from "./version.js";

export { SLIDERS };
/** The version of groundvib this module is (the crates' workspace version). */
export const version = VERSION;

let mounts = 0;
/** The started core module and worker pool, per site (base URL). */
const engines = new Map();

/** The Error, in words, of files that could not be loaded from `base`. */
function loadError(base, e) {
  const where = `${base.origin}${base.pathname}`;
  const cross = typeof location !== "undefined" && base.origin !== location.origin;
  const why = cross
    ? `its server must let this page load them (the header Access-Control-Allow-Origin), and this page's Content-Security-Policy must allow ${base.origin} in script-src and connect-src`
    : "check that the explorer's files are served there";
  return keyError(`The plot could not load its files from ${where} (${messageOf(e)}): ${why}.`, "load");
}

/** The core module and a pool of compute workers for the site at `base`, started once. */
function engine(base) {
  if (!engines.has(base.href)) {
    const started = (async () => {
      let wasm;
      try {
        wasm = await loadWasm(new URL("groundvib-wasm_bg.wasm", base));
      } catch (e) {
        throw loadError(base, e);
      }
      let pool = null;
      if (typeof Worker === "function") {
        try {
          pool = createPool(coreModule(), poolSize(), { url: new URL("core/compute-worker.js", base) });
          await pool.ready;
        } catch (e) {
          console.warn(`groundvib: no compute workers (${messageOf(e)}); the plot is computed on the page's thread`);
          if (pool) pool.terminate();
          pool = null;
        }
      }
      return { ...linkContext(wasm), pool, base };
    })();
    engines.set(base.href, started);
    started.catch(() => engines.delete(base.href)); // a later mount tries again
  }
  return engines.get(base.href);
}

/** A list of criteria's ids (or the link's text of them) as the link's criteria= entry. */
const criteriaText = (c) => (Array.isArray(c) ? c.join(",") : c);
/** A mix as the link's mix= entry: its text, or the text of a list of streams. */
const mixText = (m) => (Array.isArray(m) ? (mixParts(m)[0] || "mix=").slice(4) : m);

/** The view's state at the start, from the options (each validated). */
function initialState(options, ctx) {
  const { wasm } = ctx;
  const read = readKeys(
    {
      quantity: options.quantity,
      spectrum: options.spectrum,
      scale: options.db === undefined ? undefined : options.db ? "db" : "linear",
      mix: options.mix === undefined || options.mix === null ? undefined : mixText(options.mix),
      criteria: options.criteria === undefined ? undefined : criteriaText(options.criteria),
    },
    ctx,
  );
  const params = wasm.validate(options.params || {});
  const state = {
    params,
    quantity: read.quantity || "acceleration",
    spectrum: read.spectrum || "one-sided-hz",
    db: read.scale === "db",
    railway: options.railway ? wasm.validate_railway(params, options.railway) : null,
    mix: read.mix || null,
    criteria: read.criteria || [],
  };
  if (state.mix) checkMix(state.mix, params, wasm);
  // the link's keys (the element's attributes) over the options
  return options.keys ? stateWithKeys(state, options.keys, ctx) : state;
}

/**
 * The state after the link's `keys` (web/api/keys.js) over `state` (or over the defaults,
 * with `fresh`); throws an Error with `key` when one is bad.
 */
export function stateWithKeys(state, keys, ctx, fresh = false) {
  const { wasm } = ctx;
  const read = readKeys(keys, ctx);
  const base = fresh ? { params: {}, quantity: "acceleration", spectrum: "one-sided-hz", db: false, railway: null, mix: null, criteria: [] } : state;
  const params = wasm.validate({ ...base.params, ...read.params });
  const railFields = Object.keys(read.railway).length > 0;
  let railway = base.railway;
  if (read.mode === "road") railway = null;
  else if (read.mode === "rail" || railFields) railway = { ...(railway || ctx.railDefaults), ...read.railway };
  if (railway) railway = wasm.validate_railway(params, railway);
  const mix = "mix" in read ? read.mix : base.mix;
  if (mix) checkMix(mix, params, wasm);
  return {
    params,
    quantity: read.quantity || base.quantity,
    spectrum: read.spectrum || base.spectrum,
    db: read.scale ? read.scale === "db" : base.db,
    railway,
    mix,
    criteria: read.criteria || base.criteria,
  };
}

/** The plot's box and canvas ({wrap, canvas}), styled through the CSSOM, in `root`. */
function plotBox(root) {
  const wrap = document.createElement("div");
  wrap.style.position = "relative";
  wrap.style.width = "100%";
  wrap.style.aspectRatio = "16 / 10";
  wrap.style.minHeight = "200px";
  const canvas = document.createElement("canvas");
  canvas.setAttribute("role", "img");
  canvas.setAttribute("aria-label", "Ground power spectral density against frequency");
  canvas.style.position = "absolute";
  canvas.style.inset = "0";
  canvas.style.width = "100%";
  canvas.style.height = "100%";
  wrap.appendChild(canvas);
  root.appendChild(wrap);
  return { wrap, canvas };
}

/** The slider rows of `controls` in `root`; `onInput(key, x)`. Returns Map key -> row. */
function sliderRows(root, controls, ctx, id, onInput) {
  const specs = new Map(ctx.wasm.specs().map((s) => [s.key, s]));
  const sliders = new Map();
  for (const key of controls) {
    const s = sliderRow(SLIDERS.find((x) => x.key === key), specs.get(key), { id: `${id}-${key}`, onInput: (x) => onInput(key, x) });
    s.row.style.margin = "0.4rem 0";
    s.range.dataset.key = key;
    s.range.style.display = "block";
    s.range.style.width = "100%";
    root.appendChild(s.row);
    sliders.set(key, s);
  }
  return sliders;
}

/** The line that says the plot is loading, or why it could not start, in `element`. */
function statusLine(element) {
  const p = document.createElement("p");
  p.className = "gv-status";
  p.textContent = "Loading the plot…";
  p.setAttribute("role", "status");
  element.appendChild(p);
  return {
    fail(e) {
      p.textContent = messageOf(e);
      p.setAttribute("role", "alert");
    },
    done: () => p.remove(),
  };
}

/** Mount a plot (and sliders) in `element`; resolves to the view object described above. */
export async function mount(element, options = {}) {
  if (!(element instanceof Element)) throw new TypeError("mount: the first argument must be a DOM element");
  const controls = options.controls || [];
  for (const key of controls) {
    if (!SLIDERS.some((s) => s.key === key)) {
      throw keyError(`mount: \`${key}\` is not a slider; choose from ${SLIDERS.map((s) => s.key).join(", ")}`, key);
    }
  }
  const status = statusLine(element);
  let ctx;
  try {
    const base = new URL(options.base || new URL("../", import.meta.url), typeof location !== "undefined" ? location.href : undefined);
    ctx = await engine(base);
  } catch (e) {
    status.fail(e);
    throw e;
  }
  status.done();
  return startView(element, options, controls, ctx);
}

/**
 * Who paints a view's plot on `canvas` (in `wrap`): a plot worker of its own (web/plot/
 * plotter.js: the canvas is handed to it, so the page's thread neither computes nor draws),
 * or the page, where a browser cannot hand a canvas to a worker or the worker does not start
 * (the canvas is then replaced by a new one). Returns {paint(scene, results, size) -> layout,
 * pixels(), stop()}.
 */
function painter(wrap, canvas, ctx) {
  let plotter = null;
  if (plotWorkerPossible(canvas)) {
    try {
      plotter = startPlotter(canvas, { module: coreModule(), startWorker, url: new URL("plot/worker.js", ctx.base) });
    } catch (e) {
      console.warn(`groundvib: the page draws the plot (${messageOf(e)})`);
    }
  }
  function onPage(size) {
    if (plotter) {
      plotter = null; // the worker stopped: a canvas of the page's, in place of the handed one
      const fresh = canvas.cloneNode(false);
      canvas.replaceWith(fresh);
      canvas = fresh;
    }
    canvas.width = size[0];
    canvas.height = size[1];
    return canvas;
  }
  return {
    async paint(scene, results, size) {
      if (plotter) {
        try {
          return (await plotter.show({ scene, results, size })).layout;
        } catch (e) {
          if (plotter.isReady()) throw e; // a drawing's error; else the worker did not start
        }
      }
      return ctx.wasm.draw(onPage(size), scene, results);
    },
    async pixels() {
      if (plotter && plotter.isReady()) return plotter.pixels();
      const d = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height);
      return { width: d.width, height: d.height, data: d.data };
    },
    stop: () => plotter && plotter.stop(),
    canvas: () => canvas,
  };
}

/**
 * The drawing loop of a view: the scene's curves computed in the pool (or on the page's
 * thread without workers) and drawn by its painter. `current()`: {state, n} (the view's state
 * and its change count); `emit(layout, state, n)` after each drawing. One drawing at a time:
 * a change asked for while one is computed is drawn after it.
 */
function drawLoop(wrap, canvas, ctx, current, emit) {
  const { wasm, pool, limits } = ctx;
  const paint = painter(wrap, canvas, ctx);
  let box = null;
  let busy = null;
  let again = false;
  let layout = null;
  let stopped = false;
  let lastEvals = null; // the main curve's integrand evaluations: each frequency's cost
  const cost = (item, i) => {
    if (!lastEvals || lastEvals.length < 2) return 1;
    const n = item.options.points;
    return Math.max(1, lastEvals[n > 1 ? Math.round((i / (n - 1)) * (lastEvals.length - 1)) : 0]);
  };
  async function once() {
    const { state: s, n } = current();
    const dpr = pixelRatio(limits);
    const state = { ...s, mode: s.railway ? "rail" : "road", pins: [], receivers: [], stations: [], record: null, band: null };
    const scene = sceneOf(state, { points: limits.axis.points, dpr });
    const plan = wasm.plan(planOf(scene)); // validates (the view checked it already)
    const results = pool
      ? await pool.run(plan, cost)
      : plan.map((it) => ({ part: it.part, id: it.id, ...wasm.compute_curve(it.params, it.options, 0, it.options.points) }));
    if (stopped) return;
    const main = results.find((r) => r.part === "main");
    if (main && main.evaluations.length > 1) lastEvals = main.evaluations;
    if (!box) {
      const r = paint.canvas().getBoundingClientRect();
      box = [r.width, r.height];
    }
    const ratio = window.devicePixelRatio || 1;
    const size = [Math.max(1, Math.round(box[0] * ratio)), Math.max(1, Math.round(box[1] * ratio))];
    const t0 = performance.now();
    const drawn = paint.paint(scene, results, size);
    performance.measure("groundvib:draw", { start: t0 }); // the page's thread's part (docs/performance.md)
    layout = await drawn;
    if (!stopped) emit(layout, s, n);
  }
  async function pump() {
    do {
      again = false;
      try {
        await once();
      } catch (e) {
        console.warn(`groundvib: the plot was not redrawn (${messageOf(e)})`);
      }
    } while (again && !stopped);
    busy = null;
  }
  const request = () => {
    if (stopped) return Promise.resolve();
    if (busy) again = true;
    else busy = pump();
    return busy;
  };
  const resize = new ResizeObserver((entries) => {
    for (const e of entries) {
      const b = e.borderBoxSize && e.borderBoxSize[0];
      box = b ? [b.inlineSize, b.blockSize] : [e.contentRect.width, e.contentRect.height];
    }
    if (layout) request();
  });
  resize.observe(wrap);
  return {
    request,
    idle: async () => {
      while (busy) await busy;
    },
    layout: () => layout,
    pixels: () => paint.pixels(),
    stop() {
      stopped = true;
      resize.disconnect();
      paint.stop();
    },
  };
}

/** The view of a mounted plot (after its engine started). */
async function startView(element, options, controls, ctx) {
  let state = initialState(options, ctx);
  const root = document.createElement("div");
  root.className = "gv-mount";
  const { wrap, canvas } = plotBox(root);
  const sliders = sliderRows(root, controls, ctx, `gv${++mounts}`, (key, x) => {
    try {
      setParams({ [key]: x });
    } catch {
      /* a slider stays in range */
    }
  });
  element.appendChild(root);

  const listeners = new Set();
  if (typeof options.onChange === "function") listeners.add(options.onChange);
  let changes = 0; // how many changes were asked for
  let told = 0; // the change count of the last drawing the listeners heard of
  let destroyed = false;
  const loop = drawLoop(wrap, canvas, ctx, () => ({ state, n: changes }), (layout, drawn, n) => {
    if (n <= told) return;
    told = n;
    const event = { params: { ...drawn.params }, railway: drawn.railway && { ...drawn.railway }, mix: drawn.mix, curve: plainCurve(layout.curve) };
    for (const fn of listeners) fn(event);
  });
  const live = (what) => {
    if (destroyed) throw new Error(`${what}: the view was destroyed`);
  };
  function apply(next) {
    state = next;
    for (const [key, s] of sliders) s.show(state.params[key]);
    changes += 1;
    loop.request();
  }
  function setParams(values) {
    live("setParams");
    const params = ctx.wasm.validate({ ...state.params, ...values }); // throws an Error naming the key
    if (state.railway) ctx.wasm.validate_railway(params, state.railway); // e.g. a speed at which the trains overlap
    if (state.mix) checkMix(state.mix, params, ctx.wasm);
    apply({ ...state, params });
  }
  function setRailway(value) {
    live("setRailway");
    const railway = value ? ctx.wasm.validate_railway(state.params, { ...(state.railway || {}), ...value }) : null;
    apply({ ...state, railway });
  }
  for (const [key, s] of sliders) s.show(state.params[key]);
  await loop.request();

  return {
    element: root,
    version: VERSION,
    getParams: () => ({ ...state.params }),
    setParams,
    set(keys, { fresh = false } = {}) {
      live("set");
      apply(stateWithKeys(state, keys, ctx, fresh));
    },
    getRailway: () => (state.railway ? { ...state.railway } : null),
    setRailway,
    getMix: () => (state.mix ? state.mix.map((s) => ({ ...s })) : null),
    getCriteria: () => [...state.criteria],
    getSummary: () => (loop.layout() ? loop.layout().summary : null),
    getCurve: () => (loop.layout() ? plainCurve(loop.layout().curve) : null),
    idle: () => loop.idle(),
    pixels: () => loop.pixels(),
    on(name, fn) {
      if (name !== "change") throw new Error(`on: unknown event \`${name}\` (only "change")`);
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
    destroy() {
      destroyed = true;
      loop.stop();
      listeners.clear();
      root.remove();
    },
  };
}
