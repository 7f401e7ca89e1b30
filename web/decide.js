// groundvib explorer: from the spectrum to a decision (issue 14). DOM wiring only; the
// physics is the engine's, through the wasm module:
//   * the "Time statistics" panel: the spectral moments, Rice's rates, Davenport's expected
//     maximum of the plotted quantity over the plotted band for a duration, the probability of
//     exceeding a level (plot), and for velocity the estimated PPV beside DIN 4150-3;
//   * a criterion solved for the largest speed, the smallest distance or the largest flow, in
//     a dedicated module worker (web/decide-worker.js) so that the page never waits on it;
//     "Apply" sets the parameter through the page model;
// The panel is computed only while open, once the sliders pause (the moments are integrated
// by adaptive quadrature, as `groundvib stats`).
import { fmt, prettyUnit } from "./format.js";
import { numberBox } from "./commit.js";
import { inRange, rangeWords } from "./words.js";
import { fit } from "./limits.js";

/** The pause after the last change before the statistics are computed again, ms. */
const PAUSE_MS = 150;
/** The duration's default, s (as `groundvib stats --duration`). */
export const DEFAULT_DURATION_S = 60;


/** A <dt>/<dd> pair. */
function pair(term, value, key) {
  const dt = document.createElement("dt");
  dt.innerHTML = term; // fixed page text (symbols with <sub>), never data
  const dd = document.createElement("dd");
  dd.textContent = value;
  if (key) dd.dataset.key = key;
  return [dt, dd];
}

/**
 * Wire the decision panels. `ctx`: {explorer, model, words, axles() (axles per vehicle of
 * the counted traffic; default 2)}. Returns {draw(), stats()}:
 * draw() is a layer of the main redraw (it schedules the open panel); stats() the last time
 * statistics (or null), for the summary.
 */
export function setupDecide(wasm, ctx) {
  const { explorer, words } = ctx;
  const $ = (id) => document.getElementById(id);

  // ---- time statistics ------------------------------------------------------------------
  const panel = $("timestats");
  const durationInput = $("ts-duration");
  const durationError = $("ts-duration-error");
  const values = $("ts-values");
  const canvas = $("ts-plot");
  const status = $("ts-status");
  const ppvBox = $("ts-ppv");
  const ppvText = $("ts-ppv-text");
  const ppvBody = document.querySelector("#ts-din tbody");
  let duration = DEFAULT_DURATION_S;
  let last = null;
  let timer = 0;
  durationInput.value = String(duration);
  const rule = { min: 0, minInclusive: false };
  const box = numberBox(durationInput, {
    error: durationError,
    rule: { test: (x) => inRange(x, rule), text: `The duration must be ${rangeWords(rule, "s")}` },
    unit: "s",
    current: () => duration,
    apply: (x) => {
      const before = duration;
      duration = x;
      const refused = compute();
      if (refused) {
        duration = before; // the engine's reason is said at the box
        throw refused;
      }
    },
    describe: words.plain,
  });

  /** Compute and show the open panel; returns the engine's refusal of the duration, if any. */
  function compute() {
    clearTimeout(timer);
    timer = 0;
    if (!panel.open || !fit(canvas)) return null;
    performance.mark("timestats-start");
    let r;
    try {
      r = explorer.time_stats(duration, canvas);
    } catch (e) {
      if (e && e.key === "duration_s") return e;
      status.textContent = `Not computed: ${words.plain(e)}`;
      return null;
    }
    performance.measure("timestats", "timestats-start");
    last = r;
    status.textContent = "";
    canvas.setAttribute("aria-label", r.aria);
    show(r);
    return null;
  }

  function show(r) {
    const u = prettyUnit(r.unit);
    const m = r.moments;
    const rows = [
      ["Quantity and band", `${r.quantity}, ${fmt(r.band_hz[0])}–${fmt(r.band_hz[1])} Hz`, "band"],
      ["m<sub>0</sub> = σ²", `${fmt(m.m0)} (${u})²`, "m0"],
      ["m<sub>1</sub>", `${fmt(m.m1)} (${u})²·rad/s`, "m1"],
      ["m<sub>2</sub>", `${fmt(m.m2)} (${u})²·(rad/s)²`, "m2"],
      ["m<sub>4</sub>", `${fmt(m.m4)} (${u})²·(rad/s)⁴`, "m4"],
      ["RMS σ = √m<sub>0</sub>", `${fmt(r.rms)} ${u}`, "rms"],
      ["Zero up-crossing rate ν<sub>0</sub>", `${fmt(r.zero_upcrossing_rate_hz)} Hz`, "nu0"],
      ["Rate of maxima", `${fmt(r.maxima_rate_hz)} Hz`, "maxima"],
      ["Irregularity factor α<sub>2</sub>", fmt(r.irregularity_factor), "irregularity"],
      ["Vanmarcke bandwidth q", fmt(r.bandwidth_vanmarcke), "vanmarcke"],
      ["Zero up-crossings in T, ν<sub>0</sub>T", fmt(r.crossings), "crossings"],
      [`Expected maximum E[max] in ${fmt(r.duration_s)} s`, `${fmt(r.expected_max)} ${u} (standard deviation ${fmt(r.expected_max_sd)} ${u})`, "expected-max"],
      ["Peak factor E[max]/σ", fmt(r.peak_factor), "peak-factor"],
      [`Expected largest magnitude E[max|x|]`, `${fmt(r.expected_abs_max)} ${u} (standard deviation ${fmt(r.expected_abs_max_sd)} ${u})`, "expected-abs-max"],
    ];
    values.replaceChildren(...rows.flatMap(([t, v, k]) => pair(t, v, k)));
    values.dataset.expectedMax = String(r.expected_max);
    values.dataset.expectedAbsMax = String(r.expected_abs_max);
    values.dataset.rms = String(r.rms);
    values.dataset.duration = String(r.duration_s);
    values.dataset.quantity = r.quantity;
    if (!r.reliable) {
      status.textContent = `Only ${fmt(r.crossings)} zero up-crossings are expected in ${fmt(r.duration_s)} s: Davenport's expected maximum is an asymptotic form, reliable from about 10.`;
    }
    showPpv(r.ppv);
  }

  function showPpv(p) {
    const velocity = !!p;
    ppvBox.hidden = !velocity;
    $("ts-ppv-hint").hidden = velocity;
    if (!velocity) return;
    ppvText.dataset.ppv = String(p.ppv_mm_s);
    ppvText.dataset.dominantHz = String(p.dominant_hz);
    ppvText.textContent =
      `Estimated peak particle velocity PPV ≈ E[max|v|] = ${fmt(p.ppv_mm_s)} mm/s (standard deviation ${fmt(p.ppv_sd_mm_s)} mm/s) ` +
      `in ${fmt(duration)} s, at the dominant frequency ${fmt(p.dominant_hz)} Hz (${p.dominant_rule}).`;
    const rows = p.lines.map((l) => {
      const tr = document.createElement("tr");
      const th = document.createElement("th");
      th.scope = "row";
      th.textContent = `Line ${l.line}: ${l.structure}`;
      const g = document.createElement("td");
      g.textContent = l.guide_mm_s == null ? "none below 1 Hz" : `${fmt(l.guide_mm_s)} mm/s`;
      const ratio = document.createElement("td");
      ratio.textContent = l.ratio == null ? "–" : `${fmt(l.ratio)} (${l.ratio > 1 ? "above" : "below"} the guide value)`;
      ratio.dataset.ratio = l.ratio == null ? "" : String(l.ratio);
      tr.append(th, g, ratio);
      if (l.ratio > 1) tr.className = "exceeds";
      return tr;
    });
    ppvBody.replaceChildren(...rows);
  }

  // ---- a criterion solved for (in a worker) ----------------------------------------------
  const solveCrit = $("solve-criterion");
  const solveFor = $("solve-for");
  const solveRun = $("solve-run");
  const solveStatus = $("solve-status");
  const solveResult = $("solve-result");
  const solveApply = $("solve-apply");
  for (const c of wasm.criteria()) {
    const o = document.createElement("option");
    o.value = c.id;
    o.textContent = c.label;
    solveCrit.appendChild(o);
  }
  solveCrit.value = "fta-residential-night";
  let worker = null;
  let asked = 0; // the id of the newest request
  let answer = null; // {result, state} of the answer shown
  let pending = null; // {id, state, request} of the newest request
  const WHAT = { speed: "largest speed", distance: "smallest distance", flow: "largest flow" };
  const NAME = { speed: "speed v", distance: "distance a", flow: "flow" };
  const unitOf = (u) => (u === "1/h" ? "vehicles/h" : u);
  const axles = () => (ctx.axles ? ctx.axles() : 2);

  function startWorker() {
    if (worker) return worker;
    worker = new Worker(new URL("./decide-worker.js", import.meta.url), { type: "module" });
    worker.addEventListener("message", (e) => onAnswer(e.data));
    worker.addEventListener("error", (e) => {
      solveStatus.textContent = `The solver did not start: ${e.message || "worker error"}`;
      solveRun.disabled = false;
    });
    return worker;
  }
  /** The state as drawn (what the bands panel shows): the solve starts from it. */
  const drawnState = () => (ctx.model.shown ? ctx.model.shown.state : ctx.model.get());

  solveRun.addEventListener("click", () => {
    const state = drawnState();
    const summary = ctx.model.shown && ctx.model.shown.summary;
    const band = summary ? summary.band_hz : [0.5, 100];
    const request = { criterion: solveCrit.value, variable: solveFor.value, axles: axles(), band: [band[0], band[1]] };
    asked += 1;
    pending = { id: asked, state, request };
    answer = null;
    solveApply.hidden = true;
    solveResult.textContent = "";
    delete solveResult.dataset.status;
    solveStatus.textContent = "Solving…";
    solveRun.setAttribute("aria-busy", "true");
    startWorker().postMessage({ id: asked, params: { ...state.params }, railway: state.mode === "rail" ? { ...state.railway } : null, request });
  });

  function onAnswer(msg) {
    if (!pending || msg.id !== pending.id) return; // overtaken by a newer request
    const { state, request } = pending;
    pending = null;
    solveRun.removeAttribute("aria-busy");
    if (drawnState().params !== state.params && JSON.stringify(drawnState().params) !== JSON.stringify(state.params)) {
      solveStatus.textContent = "The parameters changed while solving: solve again.";
      return;
    }
    if (msg.error) {
      solveStatus.textContent = `Not solved: ${words.plain(msg.error)}`;
      return;
    }
    const r = msg.result;
    solveStatus.textContent = "";
    solveResult.dataset.status = r.status;
    solveResult.dataset.criterion = request.criterion;
    const crit = solveCrit.selectedOptions[0] ? solveCrit.selectedOptions[0].textContent : request.criterion;
    const range = `${fmt(r.bracket[0])}–${fmt(r.bracket[1])} ${unitOf(r.unit)}`;
    if (r.status !== "solved") {
      solveResult.textContent =
        r.status === "met_everywhere"
          ? `${crit}: met over the whole range ${range} of the ${NAME[r.variable]}; no ${WHAT[r.variable]} inside it.`
          : `${crit}: exceeded over the whole range ${range} of the ${NAME[r.variable]}.`;
      return;
    }
    answer = { result: r, state };
    solveResult.dataset.value = String(r.value);
    solveResult.dataset.paramValue = String(r.param_value);
    let text = `${crit}: the ${WHAT[r.variable]} that meets it is ${fmt(r.value)} ${unitOf(r.unit)}`;
    if (r.variable === "speed") text += ` (${fmt(r.value * 3.6)} km/h)`;
    if (r.variable === "flow") text += ` (mean axle spacing u₀ = ${fmt(r.param_value)} m with ${request.axles} axles per vehicle at v = ${fmt(state.params.v)} m/s)`;
    text += `; the margin there is ${r.margin_db.toFixed(2)} dB${r.worst_band_hz ? ` in the ${fmt(r.worst_band_hz)} Hz band` : ""}.`;
    text += r.monotone
      ? ` The margin is monotone over ${range}.`
      : ` The margin is not monotone over ${range}: the crossing nearest the safe side is given, and other values further on may meet it again.`;
    solveResult.textContent = text;
    solveApply.hidden = false;
    solveApply.textContent = `Apply: set ${r.key === "u0" ? "u₀" : r.key} to ${fmt(r.param_value)} ${r.key === "v" ? "m/s" : "m"}`;
  }

  solveApply.addEventListener("click", () => {
    if (!answer) return;
    const r = answer.result;
    ctx.model.set({ params: { [r.key]: r.param_value } }, { source: solveApply });
    solveStatus.textContent = `Applied: ${r.key === "u0" ? "u₀" : r.key} = ${fmt(r.param_value)} ${r.key === "v" ? "m/s" : "m"}.`;
  });
  // A change of what the answer depends on makes it stale.
  ctx.model.onChange(({ changed, source }) => {
    if (source === solveApply) return;
    if (["params", "mode", "railway"].some((k) => changed.has(k)) && answer) {
      answer = null;
      solveApply.hidden = true;
      solveResult.textContent = "";
      solveStatus.textContent = "The parameters changed: solve again for a new answer.";
    }
  });

  function schedule() {
    clearTimeout(timer);
    timer = setTimeout(() => {
      const refused = compute();
      if (refused) box.refused(words.plain(refused));
    }, PAUSE_MS);
  }
  panel.addEventListener("toggle", () => {
    if (panel.open) schedule();
  });

  return {
    /** The main redraw drew a new curve: compute the open panel again once things pause. */
    draw() {
      if (panel.open) schedule();
    },
    /** The last time statistics, or null. */
    stats: () => last,
    /** The duration in use, s. */
    duration: () => duration,
  };
}
