// groundvib explorer: the page's glue. The physics and the drawing live in the wasm modules
// (crates/wasm, started by web/core/wasm.js: no inline script, see the Content-Security-Policy;
// the panels below the plot are wired by web/panels/panels.js once the first plot is drawn, and
// their wasm modules load when first used, in their own workers). The state is the page model (web/core/model.js); the redraw scheduler (web/core/redraw.js)
// computes through the backend (web/core/backend.js) in a pool of workers (web/core/pool.js), whose
// blocks the plot worker draws on the main plot (web/plot/plotter.js; on this thread where a
// canvas cannot be handed to a worker); each view module follows the model.
import { coreModule, loadWasm } from "./core/wasm.js";
import { createPool, poolSize } from "./core/pool.js";
import { plotWorkerPossible, startPlotter } from "./plot/plotter.js";
import { startWorker } from "./rpc/worker-rpc.js";
import { pixelRatio } from "./core/limits.js";
import { messageOf } from "./core/format.js";
import { createModel } from "./core/model.js";
import { bindingChecks, explorerBackend, plotView } from "./core/backend.js";
import { createRedraw } from "./core/redraw.js";
import { sceneOf } from "./core/scene.js";
import { decodeState, SWITCH_DEFAULTS } from "./link/codec.js";
import { SLIDERS } from "./controls/slider.js";
import { createWords } from "./core/words.js";
import { setupControls } from "./controls/controls.js";
import { setupPlot } from "./plot/crosshair.js";
import { setupReadouts } from "./plot/readouts.js";
import { setupLink } from "./link/sync.js";
import { plotCaption, setupShare } from "./share/view.js";
import { plotCanvas } from "./share/export.js";
import { setupRailway } from "./controls/railway.js";
import { setupTraffic } from "./controls/traffic.js";
import { mixRefusal, setupMix } from "./controls/mix.js";
import { mixProblem } from "./link/mix.js";
import { setupDemo } from "./link/demo-page.js";
import { lessonEntry } from "./player/entry.js";
import { setupEmbedFrame } from "./share/embed-frame.js";
import { setupEmbedCode } from "./share/embed-code.js";

/** Source of the changes read from a link. */
const LINK = "link";

loadWasm().then(start, (e) => {
  document.getElementById("status").textContent = `The model did not start: ${messageOf(e)}`;
});

function start(wasm) {
  const specs = wasm.specs();
  const keys = specs.map((s) => s.key);
  const DEFAULTS = wasm.defaults();
  const PRESETS = wasm.presets(); // vehicle and soil presets, track classes, railway fields
  const RAIL_DEFAULTS = PRESETS.railway_defaults;
  const limits = pageLimits(wasm, PRESETS);
  const words = createWords({ specs, sliders: SLIDERS, railFields: PRESETS.railway_fields });
  const checkState = stateChecker(wasm, words);
  const { model, readLink, restored, restorePins } = createPageModel(wasm, { keys, DEFAULTS, RAIL_DEFAULTS, limits, words });

  const canvas = document.getElementById("psd-plot");
  // The plot worker (web/plot/plotter.js) paints the main plot on the canvas above it once it has
  // started (after the first plot) and drawn a curve; until then, or where a browser cannot
  // hand a canvas to a worker, the page paints it.
  let startPlotWorker = () => {};
  const paint = document.getElementById("psd-paint");
  let plotter = null;
  if (plotWorkerPossible(paint)) {
    try {
      plotter = startPlotter(paint, { module: coreModule(), when: new Promise((r) => (startPlotWorker = r)), startWorker });
    } catch (e) {
      console.warn(`groundvib: the page paints the plot (${messageOf(e)})`);
    }
  }
  const overlay = document.getElementById("psd-overlay");
  let plot = null;
  const backend = explorerBackend({
    wasm,
    canvas,
    plotter,
    size: () => (plot.size(), [canvas.width, canvas.height]),
    // the plot worker's canvas covers the page's while it paints; it is hidden if it stops
    onPainter: (who) => (paint.hidden = who !== "worker"),
  });
  // The main plot as last drawn (its layout): the crosshair, the exports and the panels read it.
  const explorer = plotView(wasm, backend);
  window.groundvibExplorer = explorer; // a handle for the console and the end-to-end tests
  plot = setupPlot({ model, canvas, overlay, explorer, limits, onResize: () => redraw.request() });
  // The engine's default axis; half of its frequencies while a slider is dragged.
  const points = limits.axis.points;
  const redraw = createRedraw({
    model,
    backend,
    prepare: plot.size,
    ratio: () => pixelRatio(limits),
    points: () => (controls.dragging() ? points / 2 : points),
    railDefaults: RAIL_DEFAULTS,
  });

  // Embed mode: ?embed=1&controls=v,a shows the plot and the listed sliders only.
  const query = new URLSearchParams(location.search);
  const embed = query.get("embed") === "1";
  const embedControls = embed ? new Set((query.get("controls") || "").split(",").map((k) => k.trim())) : null;
  const controls = setupControls({ model, specs, words, checkState, embedControls, redraw });
  const railway = setupRailway(PRESETS, { model, redraw, embed, words, checkState });
  setupReadouts({ model, canvas, curve: () => explorer.curve(), redraw });
  // A link pasted into this tab (only its fragment differs): read as on load, the same note.
  const demo = setupDemo({ model, railway, demo: restored.demo, onChange: () => link.write() });
  // the lessons (web/player/): their place and reveal=0 are the demonstration's too
  const lessonCtx = { model, applyLink, writeLink: () => link.write(), idle: () => window.groundvibPage.idle(), plotImage: () => plotImage() };
  const lessons = lessonEntry(lessonCtx);
  const link = setupLink({ model, keys, defaults: DEFAULTS, railDefaults: RAIL_DEFAULTS, limits, demo: () => ({ ...demo.state(), ...lessons.place() }), onPasted: applyLink });
  demo.apply(restored.demo, model.get().params);
  const share = setupShare({
    wasm,
    model,
    explorer,
    canvas,
    link,
    specs,
    words,
    limits,
    defaults: DEFAULTS,
    railDefaults: RAIL_DEFAULTS,
    railFields: PRESETS.railway_fields,
    bad: restored.bad,
  });
  const traffic = setupTraffic({ model, words, limits });
  const mixView = setupMix({ wasm, model, presets: PRESETS.presets });
  embedMode(embed, link);

  /** Apply a fragment pasted into this tab or a lesson's step (a function declaration: setupLink gets it above). */
  function applyLink(hash) {
    const read = applyFragment({ model, readLink, restorePins, share, demo, DEFAULTS, RAIL_DEFAULTS, limits }, hash);
    lessons.fromLink(read.demo);
    return read;
  }
  const plotImage = () => plotPicture(plot, explorer, canvas);
  redraw.request();

  // The compute workers start once the first curve is drawn (computed on this thread: the
  // workers would not be ready sooner, and starting them would slow it down); every later
  // curve is computed in them.
  const workers = typeof Worker === "function" ? poolSize() : 0;
  const live = { pool: null, panels: null }; // the compute pool and the panels, once started
  const firstPlot = redraw.idle();
  firstPlot.then(() => {
    startPlotWorker();
    if (workers === 0) return;
    try {
      live.pool = createPool(coreModule(), workers, { plotter });
      backend.setPool(live.pool);
    } catch (e) {
      console.warn(`groundvib: no compute workers (${messageOf(e)}); computing on the page's thread`);
    }
  });
  // The panels below the plot are put in the page, fetched and wired once the first plot is
  // drawn (web/panels/panels.js): the first plot waits for none of their markup and modules.
  const panelsReady = firstPlot
    .then(() => {
      placePanels(embed);
      mixView.oneStreamNotes(); // the panels' own lines about a mix
      return import("./panels/panels.js");
    })
    .then((m) => {
      live.panels = m.setupPanels(wasm, {
        explorer,
        model,
        redraw,
        backend,
        words,
        specs,
        limits,
        defaults: DEFAULTS,
        plotImage,
        traffic,
        href: () => (link.write(), location.href),
        onDemo: () => link.write(), // a setting the link holds changed
      });
      demo.attach(live.panels); // what the link said of the panels
      return live.panels;
    });
  panelsReady.catch((e) => console.warn(`groundvib: the panels did not start (${messageOf(e)})`));
  lessonCtx.panels = panelsReady;
  firstPlot.then(() => lessons.fromLink(restored.demo));
  // A handle for the end-to-end tests and the bench (scripts/bench-page.mjs).
  window.groundvibPage = pageHandle({ wasm, model, limits, redraw, plotter, backend, canvas, link, live, panelsReady });
}

/**
 * Embed mode (`embed`): only the plot and the listed sliders, the frame's height posted to the
 * host page (web/share/embed-frame.js); otherwise the page's "Copy embed code" (`link`: the
 * link writer).
 */
function embedMode(embed, link) {
  if (!embed) {
    setupEmbedCode({ link, sliders: SLIDERS });
    return;
  }
  document.body.classList.add("embed");
  for (const el of document.querySelectorAll("header, footer, main > section, .workbench > section:not(.plot):not(.controls)")) el.hidden = true;
  for (const el of document.querySelectorAll(".plot > *:not(.canvas-wrap), .controls > *:not(#sliders)")) el.hidden = true;
  setupEmbedFrame(); // nothing when the page is not framed
}

/**
 * The engine's bounds and defaults, with the vehicle presets a mix's stream may name, the
 * criteria's ids and the presets' kinds (for the names of the link's presets=, web/link/demo.js).
 */
function pageLimits(wasm, PRESETS) {
  const vehiclePresets = PRESETS.presets.filter((p) => p.kind === "vehicle").map((p) => p.key);
  const criteriaIds = wasm.criteria().map((c) => c.id);
  const presetKinds = Object.fromEntries(PRESETS.presets.map((p) => [p.key, p.kind]));
  return { ...wasm.limits(), ...wasm.traffic_limits(), mix_presets: vehiclePresets, criteria: criteriaIds, preset_kinds: presetKinds };
}

/**
 * Put the panels' sections in the page (web/index.html keeps them in a template, so that the
 * page's thread neither styles nor lays them out before the first plot); hidden in embed mode,
 * like every section but the plot and the controls.
 */
function placePanels(embed) {
  const markup = document.getElementById("panels-markup");
  if (!markup) return;
  if (embed) for (const el of markup.content.children) el.hidden = true;
  markup.replaceWith(markup.content);
}

/**
 * The page model, made from the link's state (the fragment, read before any control is made)
 * over the defaults. Returns {model, readLink(hash), restored (the link read), restorePins(read)}.
 */
function createPageModel(wasm, { keys, DEFAULTS, RAIL_DEFAULTS, limits, words }) {
  // The state in the URL fragment (web/link/codec.js), read before any control is made.
  const readLink = (hash) => {
    const read = decodeState(hash, keys, wasm.validate, (r, p) => wasm.validate_railway(p, r), limits, words.plain);
    // the mix is judged by the binding with the link's parameters (the speed sets u0)
    const why = mixProblem(read.mix, { ...DEFAULTS, ...read.params }, wasm.validate_mix, mixRefusal);
    if (why) {
      read.bad.push(`the vehicle mix: ${why}; the mix is left out`);
      read.mix = null;
    }
    return read;
  };
  const restored = readLink(location.hash);
  const model = createModel({
    defaults: {
      params: DEFAULTS,
      quantity: SWITCH_DEFAULTS.quantity,
      spectrum: SWITCH_DEFAULTS.spectrum,
      db: SWITCH_DEFAULTS.scale === "db",
      mode: "road",
      railway: RAIL_DEFAULTS,
      pins: [],
      pick: limits.picked_hz.default,
      receivers: [],
      axles: limits.axles_default,
      vary: null,
      sim: null,
      mix: null,
      // the ticked criteria (ids, in the binding's order) and the solver's criterion (null:
      // the first ticked one); nothing is ticked but what the link says
      criteria: [],
      solveCriterion: null,
      // what the panels put on the main plot: the measured stations, the random record, the band
      stations: [],
      record: null,
      band: null,
    },
    initial: {
      params: restored.params,
      quantity: restored.quantity,
      spectrum: restored.spectrum,
      db: restored.scale && restored.scale === "db",
      mode: restored.mode,
      railway: restored.railway,
      pick: restored.pick,
      axles: restored.axles,
      vary: restored.vary,
      sim: restored.sim || null,
      mix: restored.mix,
      receivers: restored.demo && restored.demo.receivers,
      criteria: restored.criteria,
      solveCriterion: restored.solveCriterion,
    },
    validate: bindingChecks(wasm),
  });
  /** Pin the link's pins one by one: a refused one is noted in `read.bad`. */
  function restorePins(read) {
    read.pins.forEach((pin, i) => {
      const r = read.pinRails[i];
      const entry = { params: { ...DEFAULTS, ...pin }, railway: r ? { ...RAIL_DEFAULTS, ...r } : null };
      try {
        model.set({ pins: [...model.get().pins, entry] }, { source: LINK });
      } catch (e) {
        read.bad.push(`a pin: ${words.plain(e)}`);
      }
    });
  }
  restorePins(restored);
  return { model, readLink, restored, restorePins };
}

/** The binding's verdict on a whole state: a function giving null when it can be drawn, else a sentence. */
function stateChecker(wasm, words) {
  return (s) => {
    try {
      wasm.validate(s.params);
      if (s.mode === "rail") wasm.validate_railway(s.params, s.railway);
      return null;
    } catch (e) {
      return words.plain(e);
    }
  };
}

/** The plot as shown, painted again on a new canvas (the page's is not, once the plot worker paints it): a PNG data URL. */
function plotPicture(plot, explorer, canvas) {
  const dpr = plot.size(); // sizes the canvas first
  return plotCanvas(explorer, canvas.width, canvas.height, dpr).toDataURL("image/png");
}

/** Apply a fragment: everything the link holds, the rest its defaults. */
function applyFragment({ model, readLink, restorePins, share, demo, DEFAULTS, RAIL_DEFAULTS, limits }, hash) {
  const read = readLink(hash);
  const shown = read.demo || {};
  model.set(
    {
      params: { ...DEFAULTS, ...read.params },
      quantity: read.quantity || SWITCH_DEFAULTS.quantity,
      spectrum: read.spectrum || SWITCH_DEFAULTS.spectrum,
      db: (read.scale || SWITCH_DEFAULTS.scale) === "db",
      mode: read.mode || "road",
      railway: { ...RAIL_DEFAULTS, ...read.railway },
      pick: read.pick === undefined ? limits.picked_hz.default : read.pick,
      axles: read.axles === undefined ? limits.axles_default : read.axles,
      vary: read.vary || null,
      sim: read.sim || null,
      mix: read.mix || null,
      criteria: read.criteria || [],
      solveCriterion: read.solveCriterion || null,
      receivers: shown.receivers || [],
      pins: [],
    },
    { source: LINK },
  );
  restorePins(read);
  demo.apply(shown, model.get().params);
  share.showUrlNote(read.bad);
  share.say(read.bad.length ? "Link applied, except the entries named above." : "Link applied.");
  return read;
}

/** One call of a lesson player's worker of its own (web/player/worker.js), stopped after it. */
async function lessonWorkerCall(method, args) {
  const w = startWorker(new URL("./player/worker.js", import.meta.url));
  try {
    return await w.call(method, args);
  } finally {
    w.terminate();
  }
}

/** The page's handle for the end-to-end tests and the bench (scripts/bench-page.mjs): window.groundvibPage. */
function pageHandle({ wasm, model, limits, redraw, plotter, backend, canvas, link, live, panelsReady }) {
  return {
    /** Resolves when no curve, panel or measured-data call is waiting to be drawn. */
    async idle() {
      const { teach } = await panelsReady;
      for (;;) {
        await redraw.idle();
        await teach.idle();
        if (plotter) await plotter.idle(); // the plot worker has drawn what it was sent
        if (redraw.busy() || teach.busy()) continue;
        link.flush(); // the fragment waits for a pause: idle means it is written
        return;
      }
    },
    /** Resolves when the panels below the plot are wired (after the first plot). */
    panels: () => panelsReady.then(() => true),
    /** {requests, computed, drawn} of the redraw scheduler. */
    stats: () => redraw.stats(),
    /** Who paints the main plot now: "worker" (the plot worker) or "page". */
    plotPainter: () => (backend.workerPaints() ? "worker" : "page"),
    /** Stop the plot worker, as if it had failed (the page paints the plot again). */
    stopPlotWorker: () => (plotter ? plotter.stop() : Promise.resolve()),
    /** The main plot's size in device pixels as drawn: {width, height}. */
    plotSize: () => ({ width: canvas.width, height: canvas.height }),
    /** Promise of the main plot's pixels as on screen: {width, height, data (RGBA)}. */
    async plotPixels() {
      if (backend.workerPaints()) return plotter.pixels();
      const d = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height);
      return { width: d.width, height: d.height, data: d.data };
    },
    /** The pool's size (0 without workers), whether it computes the curves yet, its last job's times. */
    pool: () => ({ size: live.pool ? live.pool.size : 0, ready: Boolean(backend.pool()), timing: live.pool ? live.pool.timing() : null }),
    /** The curve of `state` (default: the last drawn) computed on this thread, as the pool would. */
    computeHere(state = model.shown.state) {
      const plan = wasm.plan(sceneOf(state, { points: limits.axis.points, dpr: 1 }));
      const main = plan.find((it) => it.part === "main");
      return wasm.compute_curve(main.params, main.options, 0, main.options.points);
    },
    /** The measured-data panel's handle (null until the panels are wired). */
    get measured() {
      return live.panels && live.panels.measured;
    },
    /** Promise of the time statistics of the state as drawn over `duration` s (the panel's worker). */
    timeStats: async (duration) => (await panelsReady).decide.timeStats(duration),
    /** Promise of the engine's summary report of the state as drawn (criteria ids, duration s). */
    report: async (ids, duration) => (await panelsReady).decide.report(ids, duration),
    /**
     * Promise of the engine's reading of a link (the CLI's and the lessons', in the lesson
     * player's worker): its demonstration, or rejects naming the entry.
     */
    readLink: (hash) => lessonWorkerCall("link", { fragment: hash }),
    /** Promise of the model's answer {value, unit} to a lesson's number question for a step's state (the player's path). */
    lessonAnswer: (state, question) => lessonWorkerCall("answer", { state, question }),
    /** The page model (the tests read its state and set it as the controls would). */
    model,
    /** The caption of a PNG export of the drawing: {title, conditions}. */
    exportCaption: () => plotCaption(model),
  };
}
