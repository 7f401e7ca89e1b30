// groundvib explorer: "Simulate traffic" (issue 15). Realisations of the random traffic
// process itself (engine model::simulation, as `groundvib simulate`: Poisson axles with
// random masses on a ring road, the road's roughness, the ground's response at the receiver)
// run in the module worker web/uncertain-worker.js, in batches with a progress mark and a
// Cancel button (which ends the worker). The page draws a snapshot (the axles on the road and
// the record at the receiver) and the averaged periodogram after 1, 4, 16 and 64
// realisations over the analytical curve with the 95 % χ² band, and says the share of the
// resolved frequencies inside it.
import { fit } from "./limits.js";
import { latestWorker } from "./uncertain.js";
import { assessLoaded } from "./wasm.js";

/** Realisations after which the average is drawn. */
const MILESTONES = [1, 4, 16, 64];
/** Realisations per message of the worker (the progress mark's step). */
const BATCH = 1;
/** The ring's length, m, and the highest frequency, Hz (groundvib simulate --length --fmax). */
const LENGTH_M = 1024;
const F_MAX_HZ = 30;

/** Wire the simulation. `ctx`: {model, words}. */
export function setupSimulate(wasm, ctx) {
  const { model, words } = ctx;
  const $ = (id) => document.getElementById(id);
  const run = $("sim-run");
  const cancel = $("sim-cancel");
  const status = $("sim-status");
  const share = $("sim-share");
  const canvases = [$("sim-road"), $("sim-record"), $("sim-spectrum")];
  const worker = latestWorker((m) => {
    status.textContent = `The simulation did not start: ${m}`;
    finish();
  });
  let acc = null; // {sum, count, first (the first batch: frequencies, theory, snapshot)}

  function finish() {
    run.disabled = false;
    cancel.disabled = true;
    run.removeAttribute("aria-busy");
  }

  run.addEventListener("click", () => {
    const s = model.shown ? model.shown.state : model.get();
    if (s.mode === "rail") {
      status.textContent = "The simulation is of road traffic: switch to road mode.";
      return;
    }
    acc = null;
    share.textContent = "";
    delete share.dataset.share;
    status.dataset.done = "0";
    const total = MILESTONES[MILESTONES.length - 1];
    status.textContent = `Simulating: 0 of ${total} realisations…`;
    run.disabled = true;
    cancel.disabled = false;
    run.setAttribute("aria-busy", "true");
    const request = { seed: 1, length_m: LENGTH_M, f_max_hz: F_MAX_HZ, quantity: s.quantity, spectrum: s.spectrum };
    worker.ask({ kind: "simulate", params: { ...s.params }, request, total, batch: BATCH }, (msg) => {
      if (msg.error) {
        status.textContent = `Not simulated: ${words.plain(msg.error)}`;
        finish();
        return;
      }
      if (msg.done) {
        status.textContent = `Done: ${acc.count} realisations.`;
        finish();
        return;
      }
      add(msg.progress);
      status.dataset.done = String(acc.count);
      status.textContent = `Simulating: ${acc.count} of ${total} realisations…`;
      if (MILESTONES.includes(acc.count)) draw();
    });
  });

  cancel.addEventListener("click", () => {
    worker.stop();
    const n = acc ? acc.count : 0;
    status.textContent = `Cancelled after ${n} realisation${n === 1 ? "" : "s"}.`;
    status.dataset.cancelled = String(n);
    finish();
    run.focus();
  });

  function add(b) {
    if (!acc) {
      acc = { sum: b.sum.slice(), count: b.count, first: b };
      return;
    }
    for (let i = 0; i < acc.sum.length; i++) acc.sum[i] += b.sum[i];
    acc.count += b.count;
  }

  function draw() {
    const b = acc.first;
    const n = acc.count;
    const average = acc.sum.map((x) => x / n);
    const [lo, hi] = assessLoaded().periodogram_chi2_band(n, 0.95);
    let inside = 0;
    let resolved = 0;
    for (let i = 0; i < average.length; i++) {
      if (!b.resolved[i]) continue;
      resolved += 1;
      const r = average[i] / b.theory[i];
      if (r >= lo && r <= hi) inside += 1;
    }
    const pct = resolved ? (100 * inside) / resolved : 0;
    share.dataset.share = String(pct / 100);
    share.dataset.realisations = String(n);
    share.textContent = `After ${n} realisation${n === 1 ? "" : "s"}: ${pct.toFixed(1)} % of the ${resolved} resolved frequencies are inside the 95 % χ² band (${lo.toFixed(3)} to ${hi.toFixed(3)} times the analytical curve).`;
    if (!canvases.every(fit)) return;
    const data = {
      frequency_hz: b.frequency_hz,
      resolved: b.resolved,
      theory: b.theory,
      average,
      realisations: n,
      unit: b.unit,
      quantity: b.quantity,
      length_m: b.length_m,
      period_s: b.period_s,
      axles: b.snapshot ? b.snapshot.axles : [],
      record: b.snapshot ? b.snapshot.record : [],
    };
    // One canvas per task (the page's thread is never held long); the snapshot once.
    const which = n === 1 ? [0, 1, 2] : [2];
    for (const i of which) {
      setTimeout(() => {
        try {
          const only = canvases.map((c, j) => (j === i ? c : null));
          const arias = assessLoaded().draw_simulation(only[0], only[1], only[2], data, window.devicePixelRatio || 1);
          canvases[i].setAttribute("aria-label", arias[i]);
        } catch (e) {
          status.textContent = `Not drawn: ${words.plain(e)}`;
        }
      }, 0);
    }
  }
}
