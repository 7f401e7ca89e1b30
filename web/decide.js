// groundvib explorer: from the spectrum to a decision (issue 14). DOM wiring only; the
// physics is the engine's, through the wasm module:
//   * the "Time statistics" panel: the spectral moments, Rice's rates, Davenport's expected
//     maximum of the plotted quantity over the plotted band for a duration, the probability of
//     exceeding a level (plot), and for velocity the estimated PPV beside DIN 4150-3;
// The panel is computed only while open, once the sliders pause (the moments are integrated
// by adaptive quadrature, as `groundvib stats`).
import { fmt, prettyUnit } from "./format.js";
import { numberBox } from "./commit.js";
import { inRange, rangeWords } from "./words.js";

/** The pause after the last change before the statistics are computed again, ms. */
const PAUSE_MS = 150;
/** The duration's default, s (as `groundvib stats --duration`). */
export const DEFAULT_DURATION_S = 60;

/** Size a canvas to its CSS box at device resolution; false when it has no box. */
function fit(canvas) {
  const r = canvas.getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  if (r.width < 2 || r.height < 2) return false;
  const w = Math.round(r.width * dpr);
  const h = Math.round(r.height * dpr);
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  return true;
}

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
 * Wire the decision panels. `ctx`: {explorer, model, words}. Returns {draw(), stats()}:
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
