// groundvib explorer: "Simulate traffic" (issue 15). Realisations of the random traffic
// process itself (engine model::simulation, as `groundvib simulate`: Poisson axles with
// random masses on a ring road, the road's roughness, the ground's response at the receiver)
// run in the module worker web/panels/uncertain/worker.js, in batches with a progress mark and a
// Cancel button (which drops the call: the rpc client ends the busy worker). The settings (road length, top frequency, number of
// realisations) are number boxes (web/controls/commit.js) checked by web/link/sim.js, in the page
// model's `sim` field (so the link and the JSON export follow them). The worker also adds the
// periodograms up and, after 1, 4, 16, 64, … realisations and the last, draws the snapshot
// (the axles on the road and the record at the receiver) and the averaged periodogram over
// the analytical curve with the 95 % χ² band on OffscreenCanvases and says the share of the
// resolved frequencies inside it; the page only shows the bitmaps (no drawing on its thread:
// it once made tasks of 61–151 ms).
import { failure, uncertainWorker } from "./client.js";
import { blit } from "../bitmap.js";
import { STALE } from "../../rpc/latest.js";
import { numberBox } from "../../controls/commit.js";
import { boxText, fmt } from "../../core/format.js";
import { SIM_FIELDS, checkSim, simDefaults, simRangeWords } from "../../link/sim.js";

/** Realisations per message of the worker (the progress mark's step). */
const BATCH = 1;
/** The boxes of the settings, by key. */
const BOX_IDS = { length_m: "sim-length", f_max_hz: "sim-fmax", realisations: "sim-count" };

/** The realisations after which the average is drawn: 1, 4, 16, … below `total`, and `total`. */
export function milestones(total) {
  const out = [];
  for (let n = 1; n < total; n *= 4) out.push(n);
  out.push(total);
  return out;
}

/** Wire the simulation. `ctx`: {model, words, limits}. */
/**
 * Why the simulated spectrum starts above the main plot's band, in words: below `from_hz` the
 * ground's damping is too weak for a ring of `length_m` (a wave goes round the ring before it
 * dies out, αL < 2π). The model's attenuation grows as ω² (α = Dω²/2v_R), so the ring that
 * resolves a frequency f is length_m · (from_hz/f)² long.
 */
function belowWords({ from_hz, length_m }, mainFrom = 0.5) {
  if (from_hz == null) return " No frequency is resolved on this ring: lengthen the road.";
  if (!(from_hz > mainFrom * 1.01)) return "";
  const need = length_m * (from_hz / mainFrom) ** 2;
  return (
    ` The spectrum starts at ${fmt(from_hz)} Hz, not at the main plot's ${fmt(mainFrom)} Hz: below that the ground's damping is too weak for a ring road of ${boxText(length_m)} m ` +
    `(a wave would go round the ring before it dies out), so the body-bounce peaks below it are not shown. A ring of about ${boxText(Number(need.toPrecision(3)))} m would reach ${fmt(mainFrom)} Hz, at about ${fmt(need / length_m)} times the work.`
  );
}

export function setupSimulate(wasm, ctx) {
  const { model, words, limits } = ctx;
  const $ = (id) => document.getElementById(id);
  const run = $("sim-run");
  const cancel = $("sim-cancel");
  const status = $("sim-status");
  const share = $("sim-share");
  const railNote = $("sim-rail");
  const canvases = [$("sim-road"), $("sim-record"), $("sim-spectrum")];
  const hints = canvases.map((c) => $(`${c.id}-hint`));
  let worker = null; // started with the first run
  let count = 0; // realisations received in this run
  // the main plot's lowest frequency, which the simulated spectrum is compared with
  const mainFrom = () => {
    const c = ctx.explorer && ctx.explorer.curve ? ctx.explorer.curve() : null;
    return c && c.frequency_hz && c.frequency_hz.length ? c.frequency_hz[0] : 0.5;
  };
  const show = milestoneShower({ canvases, hints, share, status, words, mainFrom });

  // ---- the settings: committed only when whole and valid -----------------------------------
  const settings = () => ({ ...simDefaults(limits), ...(model.get().sim || {}) });
  const boxes = {};
  for (const f of SIM_FIELDS) {
    const input = $(BOX_IDS[f.key]);
    input.value = boxText(settings()[f.key]);
    boxes[f.key] = numberBox(input, {
      error: $(`${BOX_IDS[f.key]}-error`),
      // the range (with the value) is said by checkSim; an entry that is no number names the field
      rule: { test: () => true, text: `${f.label} must be ${simRangeWords(limits, f.key)}` },
      check: (x) => checkSim(limits, f.key, x),
      unit: f.unit,
      format: f.integer ? String : boxText,
      current: () => settings()[f.key],
      apply: (x) => model.set({ sim: { ...settings(), [f.key]: x } }, { source: boxes }),
      describe: words.plain,
    });
  }
  function label() {
    const n = settings().realisations;
    run.textContent = `Simulate ${n} realisation${n === 1 ? "" : "s"}`;
  }
  function railState(state) {
    const rail = state.mode === "rail";
    railNote.hidden = !rail;
    run.disabled = rail || !cancel.disabled;
  }
  label();
  railState(model.get());
  model.onChange(({ changed, state, source }) => {
    if (changed.has("sim")) {
      if (source !== boxes) for (const f of SIM_FIELDS) boxes[f.key].show(settings()[f.key]);
      label();
    }
    if (changed.has("mode")) railState(state);
  });

  function finish() {
    cancel.disabled = true;
    run.removeAttribute("aria-busy");
    railState(model.get());
  }

  run.addEventListener("click", () => {
    const s = model.shown ? model.shown.state : model.get();
    if (s.mode === "rail") {
      status.textContent = "The simulation is of road traffic only: switch to road mode to simulate.";
      return;
    }
    // A box whose entry was refused: say so and do not run with a value the box does not show.
    const bad = SIM_FIELDS.find((f) => !$(`${BOX_IDS[f.key]}-error`).hidden);
    if (bad) {
      status.textContent = `Not run: the ${bad.label.toLowerCase()} box has a refused entry (${$(`${BOX_IDS[bad.key]}-error`).textContent})`;
      status.dataset.refused = bad.key;
      return;
    }
    delete status.dataset.refused;
    const { length_m, f_max_hz, realisations: total } = settings();
    count = 0;
    share.textContent = "";
    delete share.dataset.share;
    status.dataset.done = "0";
    status.dataset.total = String(total);
    status.textContent = `Simulating: 0 of ${total} realisations…`;
    run.disabled = true;
    cancel.disabled = false;
    run.setAttribute("aria-busy", "true");
    // the boxes' sizes at device resolution (the canvases are sized when their bitmaps come)
    const dpr = window.devicePixelRatio || 1;
    const sizes = canvases.map((c) => {
      const r = c.getBoundingClientRect();
      return r.width < 2 || r.height < 2 ? null : [Math.round(r.width * dpr), Math.round(r.height * dpr)];
    });
    const request = { seed: 1, length_m, f_max_hz, quantity: s.quantity, spectrum: s.spectrum };
    const draw = { milestones: milestones(total), sizes, dpr };
    worker ||= uncertainWorker();
    const onProgress = (p) => {
      count = p.count;
      status.dataset.done = String(count);
      status.textContent = `Simulating: ${count} of ${total} realisations…`;
      if (p.drawn) show(p.drawn);
    };
    worker.latest("simulate", "simulate", { params: { ...s.params }, request, total, batch: BATCH, draw }, { onProgress }).then(
      (r) => {
        if (r === STALE) return; // cancelled
        status.textContent = `Done: ${count} realisations (road ${boxText(length_m)} m, up to ${boxText(f_max_hz)} Hz).`;
        finish();
      },
      (e) => {
        status.textContent = failure(e, "The simulation") || `Not simulated: ${words.plain(e)}`;
        finish();
      },
    );
  });

  cancel.addEventListener("click", () => {
    if (worker) worker.drop("simulate"); // the busy worker is ended
    status.textContent = `Cancelled after ${count} realisation${count === 1 ? "" : "s"}.`;
    status.dataset.cancelled = String(count);
    finish();
    run.focus();
  });
}

/**
 * A milestone drawn in the worker: the bitmaps, their text alternatives, the share. Each
 * bitmap is shown in a task of its own (three at once made a task of 65 ms; at 4× CPU
 * slow-down 260 ms); the share is said after the last, so that it never names a plot not
 * yet shown.
 */
function milestoneShower({ canvases, hints, share, status, words, mainFrom = () => 0.5 }) {
  const blits = [];
  function pump() {
    const job = blits.shift();
    if (job) job();
    if (blits.length) setTimeout(pump, 0);
  }
  function show(d) {
    if (d.error) {
      status.textContent = `Not drawn: ${words.plain(d.error)}`;
      return;
    }
    d.bitmaps.forEach((b, i) => {
      if (!b) return;
      blits.push(() => {
        blit(canvases[i], b);
        canvases[i].setAttribute("aria-label", d.arias[i]);
        hints[i].hidden = true;
      });
    });
    blits.push(() => {
      const { n, inside, resolved, lo, hi } = d.share;
      const pct = resolved ? (100 * inside) / resolved : 0;
      share.dataset.share = String(pct / 100);
      share.dataset.realisations = String(n);
      share.textContent = `After ${n} realisation${n === 1 ? "" : "s"}: ${pct.toFixed(1)} % of the ${resolved} resolved frequencies are inside the 95 % χ² band (${lo.toFixed(3)} to ${hi.toFixed(3)} times the analytical curve).${belowWords(d.share, mainFrom())}`;
    });
    if (blits.length === d.bitmaps.filter(Boolean).length + 1) setTimeout(pump, 0);
  }
  return show;
}
