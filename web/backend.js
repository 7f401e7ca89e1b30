// groundvib explorer: the compute backend behind the redraw scheduler, and the binding's
// checks of a model patch.
//
// The scheduler sees one small interface:
//   backend.compute({ state, points, dpr }) -> Promise<result>  (rejects with the binding's
//                                               Error, `key` naming the bad entry)
//   backend.draw(result, { dpr }) -> summary    puts a computed result on the main plot
//   backend.layers(result, summary)            then the layers (the open teaching panels)
// compute() asks the explorer what the drawing needs (Explorer.plan: the curve, the pins not
// computed yet, the measured stations' and the receivers' lines; the state is validated
// there, on the page's thread, so a bad value is refused at once) and has it computed by the
// pool of workers (web/pool.js), or on the page's thread until the pool has started (the
// first curve) or where there are no workers. draw() hands the merged curves to
// Explorer.show, which draws the main plot without computing, then calls the layers (the
// open teaching panels, which draw in their own worker).
//
// With the plot worker (web/plotter.js) started and the pool ready, the pool's blocks go to
// the plot worker, which merges and paints them on its canvas above the page's: the result
// carries `drawnAt` (when it was on the plot, on the page's clock) and Explorer.show on the
// page only lays the plot out (the crosshair, the legend and the panels read it). A result
// the page drew itself is also sent to the plot worker, so that both explorers see the same
// drawings in the same order.
import { poolSize } from "./pool.js";
import { bindingStreams } from "./mix-link.js";

/**
 * The backend of the wasm `explorer` (bound to the main plot's canvas). `wasm`: the core
 * bindings (for compute_curve on the page's thread); `pool`: a started pool or null;
 * `plotter`: the plot worker (web/plotter.js) that paints the main plot on a canvas above the
 * page's once it has drawn a curve, or null (the page paints it); `size()`: the plot's [width,
 * height] in device pixels after sizing it (sent to the plot worker); `onPainter(who)`: the
 * plot is painted by "worker" or, again (the plot worker stopped), by "page" from now on. Pins and
 * receivers are handed over when the state's lists change. Returns {compute, draw, layers,
 * addLayer(fn), setPool(pool), pool()}: `addLayer(fn)` adds `fn({state, options, summary, plot})`,
 * called by layers() after each drawing (`plot`: the drawing as a worker is handed it).
 */
export function explorerBackend(explorer, { wasm, pool = null, plotter = null, size = null, onPainter = () => {} } = {}) {
  let pins = [];
  let receivers = [];
  let mix = null;
  let workers = pool;
  let poolReady = false;
  const layers = [];
  let lastLayer = null; // the arguments of the layers' last call
  let takenOver = false;
  /** The plot worker has drawn: its canvas covers the page's, which is only laid out now. */
  function takeOver() {
    if (takenOver || !plotter.isReady()) return;
    takenOver = true;
    explorer.stop_painting();
    onPainter("worker");
  }
  /** The plot worker has stopped: the page paints the plot again, its canvas uncovered. */
  function giveBack() {
    takenOver = false;
    explorer.start_painting();
    onPainter("page");
  }
  // The integrand evaluations per frequency of the last main curve: each frequency's cost,
  // to balance the workers' blocks (a vehicle mode's neighbourhood costs more).
  let lastEvals = null;

  function watchPool(p) {
    workers = p;
    poolReady = false;
    if (p) p.ready.then(() => (poolReady = workers === p), () => (workers = workers === p ? null : workers));
  }
  watchPool(pool);

  /** Give the explorer the state's pins (only the new ones when the list grew). */
  function handOverPins(next) {
    if (next === pins) return;
    const grew = next.length > pins.length && pins.every((p, i) => next[i] === p);
    if (!grew) explorer.clear_pins();
    try {
      for (const pin of grew ? next.slice(pins.length) : next) {
        explorer.pin_params(pin.params, pin.railway ? { railway: pin.railway } : undefined);
      }
    } catch (e) {
      explorer.clear_pins(); // start again from no pins on the next request
      pins = [];
      throw e;
    }
    pins = next;
  }

  /** The estimated cost of frequency i of a plan item: the last curve's count there. */
  function cost(item, i) {
    if (!lastEvals || lastEvals.length < 2) return 1;
    const n = item.options.points;
    const j = n > 1 ? Math.round((i / (n - 1)) * (lastEvals.length - 1)) : 0;
    return Math.max(1, lastEvals[j]);
  }

  /** Every item of the plan on the page's thread. */
  function inline(plan) {
    return plan.map((it) => wasm.compute_curve(it.params, it.options, 0, it.options.points));
  }

  function optionsOf(state, points, dpr) {
    return {
      quantity: state.quantity,
      spectrum: state.spectrum,
      db: state.db,
      dpr,
      points,
      railway: state.mode === "rail" ? { ...state.railway } : null,
    };
  }

  return {
    async compute({ state, points, dpr }) {
      handOverPins(state.pins);
      if (state.receivers !== receivers) {
        explorer.set_receivers(new Float64Array(state.receivers));
        receivers = state.receivers;
      }
      if (state.mix !== mix) {
        explorer.set_mix(bindingStreams(state.mix));
        mix = state.mix;
      }
      const options = optionsOf(state, points, dpr);
      const plan = explorer.plan(state.params, options); // validates: throws a keyed Error
      const onPool = Boolean(workers && poolReady);
      if (onPool && plotter && plotter.isReady()) {
        // The pool's blocks go to the plot worker, which paints them: the page's thread is
        // not on the way from the input to the pixels.
        try {
          const drawn = await workers.run(plan, cost, { params: state.params, options, size: size() });
          takeOver();
          // when the plot worker had drawn it, on the page's clock
          return { state, options, results: drawn.results, onPool, drawnAt: drawn.end - performance.timeOrigin };
        } catch (e) {
          if (plotter.isReady()) throw e; // a computing error; else the plot worker stopped
        }
      }
      if (takenOver && !plotter.isReady()) giveBack();
      const computed = onPool ? await workers.run(plan, cost) : inline(plan);
      const results = plan.map((it, i) => ({ part: it.part, id: it.id, ...computed[i] }));
      return { state, options, results, onPool };
    },
    draw(result, { dpr } = {}) {
      // drawn by the plot worker: laid out here at its ratio, to match it pixel for pixel
      const same = dpr === undefined || result.drawnAt !== undefined;
      const options = same ? result.options : { ...result.options, dpr };
      const summary = explorer.show(result.state.params, options, result.results);
      if (plotter && result.drawnAt === undefined) {
        // drawn here: the plot worker draws it too (its canvas covers this one once it has)
        plotter.show({ params: result.state.params, options, results: result.results, size: size() }).then(takeOver, () => {});
      }
      const main = result.results.find((r) => r.part === "main");
      if (main && main.evaluations.length > 1) lastEvals = main.evaluations;
      result.drawnOptions = options;
      return summary;
    },
    layers(result, summary) {
      const { state } = result;
      const options = result.drawnOptions || result.options;
      let plot = null;
      lastLayer = {
        state,
        options,
        summary,
        /**
         * The drawing for a worker module that draws or assesses it: {params, options,
         * frequency_hz, psd}, the explorer's curve read once per drawing however many layers
         * ask (read it while the layer runs: the explorer moves on with the next drawing).
         */
        get plot() {
          if (!plot) {
            const c = explorer.curve();
            plot = { params: state.params, options, frequency_hz: new Float64Array(c.frequency_hz), psd: new Float64Array(c.psd) };
          }
          return plot;
        },
      };
      for (const layer of layers) layer(lastLayer);
    },
    /** Add a layer; it is called at once with the drawing already on the plot, if any. */
    addLayer(fn) {
      layers.push(fn);
      if (lastLayer) fn(lastLayer);
    },
    setPool: watchPool,
    /** Whether the plot worker paints the main plot now (it has drawn a curve). */
    workerPaints: () => takenOver,
    /** The pool ({size, ...}) once started and ready, else null. */
    pool: () => (workers && poolReady ? workers : null),
    poolSize,
  };
}

/**
 * The binding's checks of a model patch (the model's `validate`): the pins (each one's
 * parameters and railway, and how many) and the receivers' distances, checked by a spare
 * Explorer that draws nothing, and a vehicle mix (validate_mix) at the parameters. The parameters and the railway's fields are checked when they
 * are computed (the scheduler rolls a refused value back).
 */
export function bindingChecks(wasm) {
  const spare = new wasm.Explorer(document.createElement("canvas"));
  return (patch, state) => {
    if (patch.mix) wasm.validate_mix({ ...state.params, ...patch.params }, bindingStreams(patch.mix));
    if (patch.pins) {
      spare.clear_pins();
      for (const pin of patch.pins) spare.pin_params(pin.params, pin.railway ? { railway: pin.railway } : undefined);
    }
    if (patch.receivers) spare.set_receivers(new Float64Array(patch.receivers));
  };
}
