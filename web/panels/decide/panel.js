// groundvib explorer: from the spectrum to a decision (issue 14). DOM wiring only; the
// physics is the engine's, through the groundvib-wasm-assess wasm module, which runs in module
// workers (web/panels/decide/worker.js) started when a panel is first used, so that neither its
// download nor its computing holds the page's first plot or thread:
//   * the "Time statistics" panel: the spectral moments, Rice's rates, Davenport's expected
//     maximum of the plotted quantity over the plotted band for a duration, the probability of
//     exceeding a level (plot, drawn in the worker), and for velocity the estimated PPV
//     beside DIN 4150-3;
//   * a criterion solved for the largest speed, the smallest distance or the largest flow, in
//     a worker of its own (a solve takes up to a second: the statistics do not wait for it);
//     "Apply" sets the parameter through the page model;
//   * the content of the one-page summary (report()).
// The panel is computed only while open, once the sliders pause (the moments are integrated
// by adaptive quadrature, as `groundvib stats`); an answer overtaken by a newer state is
// dropped.
import { fmt, marginWords, prettyUnit, sig3 } from "../../core/format.js";
import { numberBox } from "../../controls/commit.js";
import { inRange, rangeWords } from "../../core/words.js";
import { fit } from "../../core/limits.js";
import { startWorker } from "../../rpc/worker-rpc.js";
import { blit } from "../bitmap.js";
import { STALE, newestWins } from "../../rpc/latest.js";
import { bindingStreams } from "../../link/mix.js";
import { setupArea } from "./area.js";

/** The pause after the last change before the statistics are computed again, ms. */
const PAUSE_MS = 150;
/** The duration's default, s (as `groundvib stats --duration`). */
export const DEFAULT_DURATION_S = 60;
const WORKER_URL = new URL("./worker.js", import.meta.url);

/** A <dt>/<dd> pair. */
function pair(term, value, key) {
  const dt = document.createElement("dt");
  dt.innerHTML = term; // fixed page text (symbols with <sub>), never data
  const dd = document.createElement("dd");
  dd.textContent = value;
  if (key) dd.dataset.key = key;
  return [dt, dd];
}

/** The time statistics `r` (the engine's answer) in the panel's elements `el`. */
function showStats(el, r, duration) {
  // one unit in the panel: the exceedance plot's (mm/s, µm/s², …; velocity always mm/s,
  // the PPV's), for the table's levels and moments alike
  const u = prettyUnit(r.plot_unit);
  const k = r.plot_scale;
  const level = (x) => fmt(x * k);
  const m = r.moments;
  const rows = [
    ["Quantity and band", `${r.quantity}, ${fmt(r.band_hz[0])}–${fmt(r.band_hz[1])} Hz`, "band"],
    ["m<sub>0</sub> = σ²", `${fmt(m.m0 * k * k)} (${u})²`, "m0"],
    ["m<sub>1</sub>", `${fmt(m.m1 * k * k)} (${u})²·rad/s`, "m1"],
    ["m<sub>2</sub>", `${fmt(m.m2 * k * k)} (${u})²·(rad/s)²`, "m2"],
    ["m<sub>4</sub>", `${fmt(m.m4 * k * k)} (${u})²·(rad/s)⁴`, "m4"],
    ["RMS σ = √m<sub>0</sub>", `${level(r.rms)} ${u}`, "rms"],
    ["Zero up-crossing rate ν<sub>0</sub>", `${fmt(r.zero_upcrossing_rate_hz)} Hz`, "nu0"],
    ["Rate of maxima", `${fmt(r.maxima_rate_hz)} Hz`, "maxima"],
    ["Irregularity factor α<sub>2</sub>", fmt(r.irregularity_factor), "irregularity"],
    ["Vanmarcke bandwidth q", fmt(r.bandwidth_vanmarcke), "vanmarcke"],
    ["Zero up-crossings in T, ν<sub>0</sub>T", fmt(r.crossings), "crossings"],
    [`Expected maximum E[max] in ${fmt(r.duration_s)} s`, `${level(r.expected_max)} ${u} (standard deviation ${level(r.expected_max_sd)} ${u})`, "expected-max"],
    ["Peak factor E[max]/σ", fmt(r.peak_factor), "peak-factor"],
    [`Expected largest magnitude E[max|x|]`, `${level(r.expected_abs_max)} ${u} (standard deviation ${level(r.expected_abs_max_sd)} ${u})`, "expected-abs-max"],
  ];
  el.values.replaceChildren(...rows.flatMap(([t, v, k]) => pair(t, v, k)));
  el.values.dataset.expectedMax = String(r.expected_max);
  el.values.dataset.expectedAbsMax = String(r.expected_abs_max);
  el.values.dataset.rms = String(r.rms);
  el.values.dataset.duration = String(r.duration_s);
  el.values.dataset.quantity = r.quantity;
  if (!r.reliable) {
    el.status.textContent = `Only ${fmt(r.crossings)} zero up-crossings are expected in ${fmt(r.duration_s)} s: Davenport's expected maximum is an asymptotic form, reliable from about 10.`;
  }
  showPpv(el, r.ppv, duration);
}

function showPpv(el, p, duration) {
  const velocity = !!p;
  el.ppvBox.hidden = !velocity;
  document.getElementById("ts-ppv-hint").hidden = velocity;
  if (!velocity) return;
  el.ppvText.dataset.ppv = String(p.ppv_mm_s);
  el.ppvText.dataset.dominantHz = String(p.dominant_hz);
  el.ppvText.textContent =
    `Estimated peak particle velocity PPV ≈ E[max|v|] = ${sig3(p.ppv_mm_s)} mm/s (standard deviation ${sig3(p.ppv_sd_mm_s)} mm/s) ` +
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
  el.ppvBody.replaceChildren(...rows);
}

const SOLVE_WHAT = { speed: "largest speed", distance: "smallest distance", flow: "largest flow" };

/** What an answer held fixed, in words ("each stream's flow (1300 vehicles/h in all) and the distance a"). */
function heldWords(r, request) {
  const flow = r.flow_per_hour !== undefined && r.flow_per_hour !== null ? ` of ${fmt(r.flow_per_hour)} vehicles/h` : "";
  const words = {
    flow_per_hour: `the flow${flow}`,
    "streams[].flow_per_hour": `each stream's flow (${fmt(r.flow_per_hour)} vehicles/h in all)`,
    "streams[].share": "each stream's share of the flow",
    "railway.trains_per_hour": "the trains per hour",
    axles: `${request.axles} axles per vehicle`,
    a: "the distance a",
    v: "the speed v",
    u0: "the axle spacing u₀",
  };
  const list = r.held.map((k) => words[k] || k);
  return list.length > 1 ? `${list.slice(0, -1).join(", ")} and ${list[list.length - 1]}` : list.join("");
}

/** The values an answer sets, in words: "v = 12.3 m/s and u₀ = 20.5 m". */
function setsWords(sets) {
  return Object.entries(sets)
    .map(([k, x]) => (k === "flow_factor" ? `every stream's flow × ${fmt(x)}` : `${k === "u0" ? "u₀" : k} = ${fmt(x)} ${k === "v" ? "m/s" : "m"}`))
    .join(" and ");
}

/** A solved answer `r` in words: the value, what it held, the margin there and the monotony over `range`. */
function answerText(r, request, state, crit, range, unit) {
  let text = `${crit}: the ${SOLVE_WHAT[r.variable]} that meets it is ${fmt(r.value)} ${unit}`;
  if (r.variable === "speed") text += ` (${fmt(r.value * 3.6)} km/h)`;
  if (r.variable === "flow" && request.mix) text += ` in all (every stream's flow times ${fmt(r.sets.flow_factor)}, their shares kept)`;
  else if (r.variable === "flow") text += ` (mean axle spacing u₀ = ${fmt(r.sets.u0)} m with ${request.axles} axles per vehicle at v = ${fmt(state.params.v)} m/s)`;
  text += `, with ${heldWords(r, request)} held`;
  text += `; the margin there is ${marginWords(r.margin_db)}${r.worst_band_hz ? ` in the ${fmt(r.worst_band_hz)} Hz band` : ""}.`;
  text += r.monotone
    ? ` The margin is monotone over ${range}.`
    : ` The margin is not monotone over ${range}: the crossing nearest the safe side is given, and other values further on may meet it again.`;
  return text;
}

/** Wire "a criterion solved for": the engine's solve of the largest speed, the smallest distance or the largest flow that meets a criterion, in a worker of its own. */
function setupSolve(wasm, ctx, words) {
  const $ = (id) => document.getElementById(id);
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
  // the solver's criterion: the model's choice, else the first ticked criterion (else the
  // list's first); a choice made here is kept in the model (the link's `solve=`)
  const showSolveCriterion = () => {
    const s = ctx.model.get();
    solveCrit.value = s.solveCriterion || s.criteria[0] || solveCrit.options[0].value;
  };
  showSolveCriterion();
  solveCrit.addEventListener("change", () => ctx.model.set({ solveCriterion: solveCrit.value }, { source: solveCrit }));
  let solver = null; // a worker of its own: a solve does not hold the statistics
  let answer = null; // {result, state} of the answer shown
  const WHAT = SOLVE_WHAT;
  const NAME = { speed: "speed v", distance: "distance a", flow: "flow" };
  const unitOf = (u) => (u === "1/h" ? "vehicles/h" : u);
  const axles = () => (ctx.axles ? ctx.axles() : 2);

  /** The state as drawn (what the bands panel shows): the solve starts from it. */
  const drawnState = () => (ctx.model.shown ? ctx.model.shown.state : ctx.model.get());

  solveRun.addEventListener("click", () => {
    const state = drawnState();
    const summary = ctx.model.shown && ctx.model.shown.summary;
    const band = summary ? summary.band_hz : [0.5, 100];
    const request = { criterion: solveCrit.value, variable: solveFor.value, axles: axles(), band: [band[0], band[1]] };
    if (state.mode === "road" && state.mix && state.mix.length > 0) request.mix = bindingStreams(state.mix);
    answer = null;
    solveApply.hidden = true;
    solveResult.textContent = "";
    delete solveResult.dataset.status;
    solveStatus.textContent = "Solving…";
    solveRun.setAttribute("aria-busy", "true");
    solver ||= newestWins(() => startWorker(WORKER_URL));
    // the newest request wins: an overtaken answer resolves to STALE (dropped)
    solver
      .latest("solve", "solve", { params: { ...state.params }, railway: state.mode === "rail" ? { ...state.railway } : null, request })
      .then(
        (result) => result !== STALE && onAnswer({ state, request, result }),
        (error) => onAnswer({ state, request, error }),
      );
  });

  function onAnswer(msg) {
    const { state, request } = msg;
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
    for (const [k, x] of Object.entries(r.sets)) solveResult.dataset[k === "flow_factor" ? "flowFactor" : `set${k.toUpperCase()}`] = String(x);
    solveResult.textContent = answerText(r, request, state, crit, range, unitOf(r.unit));
    solveApply.hidden = false;
    solveApply.textContent = `Apply: set ${setsWords(r.sets)}`;
  }

  solveApply.addEventListener("click", () => {
    if (!answer) return;
    const r = answer.result;
    const { flow_factor: factor, ...params } = r.sets;
    const patch = { params };
    if (factor !== undefined) patch.mix = answer.state.mix.map((s) => ({ ...s, flow_per_hour: s.flow_per_hour * factor }));
    ctx.model.set(patch, { source: solveApply });
    solveStatus.textContent = `Applied: ${setsWords(r.sets)}.`;
  });
  // A change of what the answer depends on makes it stale.
  ctx.model.onChange(({ changed, source }) => {
    if ((changed.has("criteria") || changed.has("solveCriterion")) && source !== solveCrit) showSolveCriterion();
    if (source === solveApply) return;
    if (["params", "mode", "railway", "mix"].some((k) => changed.has(k)) && answer) {
      answer = null;
      solveApply.hidden = true;
      solveResult.textContent = "";
      solveStatus.textContent = "The parameters changed: solve again for a new answer.";
    }
  });
}

/**
 * Wire the decision panels. `ctx`: {model, words, axles() (axles per vehicle of
 * the counted traffic; default 2), onDemo() (the duration changed: the link is written)}.
 * Returns {draw(), stats(), duration(), setDuration(x), report(ids,
 * duration), timeStats(duration)}: draw() is a layer of the main redraw (it keeps the state as
 * drawn and schedules the open panel); stats() the last time statistics shown (or null);
 * report() and timeStats() promise the engine's answers for the state as drawn.
 */
export function setupDecide(wasm, ctx) {
  const { words } = ctx;
  const $ = (id) => document.getElementById(id);
  let drawn = null; // the main plot's state as drawn: {params, options, frequency_hz, psd}
  let statsWorker = null; // the time statistics and the summary
  const stats = () => (statsWorker ||= newestWins(() => startWorker(WORKER_URL)));
  const area = setupArea({ stats, drawn: () => drawn, words });

  // ---- time statistics ------------------------------------------------------------------
  const panel = $("timestats");
  const durationInput = $("ts-duration");
  const durationError = $("ts-duration-error");
  const canvas = $("ts-plot");
  const status = $("ts-status");
  const el = { values: $("ts-values"), status, ppvBox: $("ts-ppv"), ppvText: $("ts-ppv-text"), ppvBody: document.querySelector("#ts-din tbody") };
  let duration = DEFAULT_DURATION_S;
  const changed = () => (ctx.onDemo ? ctx.onDemo() : undefined); // the link holds the duration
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
      changed();
      // the engine may still refuse it (too short for one expected up-crossing): then the
      // duration before is restored and the reason said at the box
      compute().then((refused) => {
        if (refused && duration === x) {
          duration = before;
          changed();
          box.refused(words.plain(refused));
        }
      });
    },
    describe: words.plain,
  });

  /** The time statistics of the state as drawn over `d` s: {out, bitmap} from the worker (`shown`: for the panel). */
  function askStats(d, size, shown = false) {
    if (!drawn) return Promise.reject(Object.assign(new Error("no curve yet"), { key: "state" }));
    const args = { state: drawn, duration_s: d, size };
    // the panel's own drawing: the newest wins (an overtaken answer resolves to STALE)
    return shown ? stats().latest("time_stats", "time_stats", args) : stats().call("time_stats", args);
  }

  /**
   * Compute and show the open panel; resolves to the engine's refusal of the duration, if
   * any (null otherwise, or when overtaken by a newer request).
   */
  async function compute() {
    clearTimeout(timer);
    timer = 0;
    if (!panel.open || !drawn || !fit(canvas)) return null;
    const d = duration;
    performance.mark("timestats-start");
    let r;
    try {
      r = await askStats(d, [canvas.width, canvas.height], true);
    } catch (e) {
      if (e && e.key === "duration_s") return e;
      status.textContent = `Not computed: ${words.plain(e)}`;
      return null;
    }
    if (r === STALE) return null; // overtaken by a newer request (its bitmap is closed)
    blit(canvas, r.bitmap);
    performance.measure("timestats", "timestats-start");
    last = r.out;
    status.textContent = "";
    canvas.setAttribute("aria-label", r.out.aria);
    showStats(el, r.out, duration);
    area.draw();
    return null;
  }

  setupSolve(wasm, ctx, words);

  function schedule() {
    clearTimeout(timer);
    timer = setTimeout(() => {
      compute().then((refused) => {
        if (refused) box.refused(words.plain(refused));
      });
    }, PAUSE_MS);
  }
  panel.addEventListener("toggle", () => {
    if (panel.open) schedule();
  });

  return {
    /** The main redraw drew a new curve: keep its state; compute the open panel once things pause. */
    draw(layer) {
      // with a vehicle mix (road mode), the statistics and the summary are of its total (the
      // drawing's plot carries the mix)
      drawn = layer.plot;
      if (panel.open) schedule();
    },
    /** The last time statistics shown, or null. */
    stats: () => last,
    /** The duration in use, s. */
    duration: () => duration,
    /** Use the duration `x` s (from a link: in the range of the box), shown in the box. */
    setDuration(x) {
      duration = x;
      box.show(x);
      if (panel.open) schedule();
    },
    /** Promise of the engine's summary of the state as drawn (criteria ids, duration s). */
    report(ids, d = duration) {
      if (!drawn) return Promise.reject(Object.assign(new Error("no curve yet"), { key: "state" }));
      return stats().call("report", { state: drawn, criteria: ids, duration_s: d });
    },
    /** Promise of the time statistics of the state as drawn over `d` s (no drawing kept). */
    async timeStats(d = duration) {
      const r = await askStats(d, [64, 32]);
      r.bitmap.close();
      return r.out;
    },
  };
}
