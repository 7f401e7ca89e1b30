// groundvib explorer: the teaching and what-if panels (DOM wiring only; the physics and the
// plots are in the wasm modules). The panels' plots are computed and drawn in their own
// worker (web/panels/teach/worker.js, the groundvib-wasm-teach module, started when a panel is first
// opened), which hands back ImageBitmaps: after each drawing of the main plot the open
// panels are asked for (only the newest state: a request made while one runs replaces the
// one held back), and each is shown when it comes. Closed panels compute nothing. The
// picked frequency, the pins and the receivers are the page model's.
import { captioned, download, pngOf } from "../../share/export.js";
import { plotCaption } from "../../share/view.js";
import { startWorker } from "../../rpc/worker-rpc.js";
import { blit } from "../bitmap.js";
import { encodeWav } from "../../share/wav.js";
import { boxText, fmt, marginWords, messageOf, prettyUnit } from "../../core/format.js";
import { RESET } from "../../core/model.js";
import { numberBox } from "../../controls/commit.js";
import { checkPick } from "../../link/codec.js";
import { inRange, rangeWords } from "../../core/words.js";

/**
 * CSS box sizes of the panel canvases, kept by a ResizeObserver so that a redraw never reads
 * layout: a read after the previous panel's DOM writes would force a layout of the whole page
 * (seen in a Chromium CPU profile as several milliseconds per redraw).
 */
const boxes = new WeakMap();
let onResize = () => {};
const observer = new ResizeObserver((entries) => {
  for (const e of entries) {
    const b = e.borderBoxSize && e.borderBoxSize[0];
    boxes.set(e.target, b ? [b.inlineSize, b.blockSize] : [e.contentRect.width, e.contentRect.height]);
  }
  onResize();
});

/** The pixel size [w, h] of a canvas's CSS box at device resolution; null when it has no box. */
function sizeOf(canvas) {
  let box = boxes.get(canvas);
  if (!box) {
    // First use: measure once, then let the observer keep the size.
    const r = canvas.getBoundingClientRect();
    box = [r.width, r.height];
    boxes.set(canvas, box);
    observer.observe(canvas);
  }
  const dpr = window.devicePixelRatio || 1;
  if (box[0] < 2 || box[1] < 2) return null;
  return [Math.round(box[0] * dpr), Math.round(box[1] * dpr)];
}

/**
 * Run `fn(args)` (async) at most once at a time: a request while one runs is held back, and
 * a newer request replaces the held one. `settled()` is called when nothing is left. Returns
 * {request(args), busy()}.
 */
function newestOnly(fn, settled = () => {}) {
  let running = false;
  let held = null;
  async function run() {
    if (running || !held) return;
    const args = held.args;
    held = null;
    running = true;
    try {
      await fn(args);
    } catch (e) {
      console.error(e);
    } finally {
      running = false;
      if (held) run();
      else settled();
    }
  }
  return {
    request(args) {
      held = { args };
      run();
    },
    busy: () => running || held !== null,
  };
}

function show(el, message) {
  el.textContent = message || "";
  el.hidden = !message;
}

/** The chain panel: the picked frequency (its box, a click on the main plot) and the drawings of the stages and the integrand. */
function setupChain(t) {
  const $ = (id) => document.getElementById(id);
  const { ctx, model, explorer, limits } = t;
  // ---- the chain ------------------------------------------------------------------------
  const chain = $("chain");
  const pick = $("pick-hz");
  const pickError = $("pick-error");
  const integrandCanvas = $("integrand");
  const doppler = $("doppler");
  const stageCanvases = limits.chain_stages.map((id) => $(`chain-${id}`));
  pick.value = boxText(model.get().pick);
  const picked = () => model.get().pick;
  // The box accepts what the link accepts (state.js checkPick, one rule for both directions).
  const pickBox = numberBox(pick, {
    error: pickError,
    rule: { test: (x) => checkPick(x, limits) === null, text: checkPick(NaN, limits) },
    unit: "Hz",
    current: picked,
    apply: (x) => model.set({ pick: x }, { source: pick }),
  });
  // A click on the main plot picks its frequency (the number box is the keyboard way).
  $("psd-overlay").addEventListener("click", (e) => {
    const c = e.currentTarget;
    const rect = c.getBoundingClientRect();
    const p = explorer.probe((e.clientX - rect.left) * (c.width / rect.width));
    if (p) model.set({ pick: Number(p.frequency_hz.toPrecision(4)) });
  });

  /** What the chain panel asks its worker for (null when its canvases have no box). */
  function chainRequest() {
    const sizes = stageCanvases.map(sizeOf);
    const integrand = sizeOf(integrandCanvas);
    if (sizes.some((x) => !x) || !integrand) return null;
    return { sizes, integrand, picked: picked() };
  }

  /** Show the chain's drawings; returns the DOM updates to apply once every canvas is shown. */
  function showChain(r) {
    if (!r.chain) return () => {};
    if (r.chain.bitmaps) r.chain.bitmaps.forEach((bm, i) => blit(stageCanvases[i], bm));
    if (r.integrand && r.integrand.bitmap) blit(integrandCanvas, r.integrand.bitmap);
    return () => {
      if (r.chain.info) r.chain.info.stages.forEach((st, i) => stageCanvases[i].setAttribute("aria-label", st.aria));
      const ig = r.integrand;
      if (ig && ig.info) {
        integrandCanvas.setAttribute("aria-label", ig.info.aria);
        if (doppler.textContent !== ig.info.sentence) doppler.textContent = ig.info.sentence;
      }
      if (ig && ig.error) pickBox.refused(ctx.words.plain({ message: ig.error }));
    };
  }
  return { chain, pick, pickBox, request: chainRequest, show: showChain };
}

/** The bands and criteria panel: the criteria to tick, the bars and the table of the bands. */
function setupBands(t) {
  const $ = (id) => document.getElementById(id);
  const { wasm, model } = t;
  // ---- bands and criteria ---------------------------------------------------------------
  const bands = $("bands");
  const bandAcc = $("bands-acceleration");
  const bandVel = $("bands-velocity");
  const critHost = $("criteria-list");
  const critChecks = [];
  // Under headings by group: the binding's `group` where it gives one, else by shape.
  const groupOf = (c) => c.group || (c.shape === "overall" ? "Overall levels (compared in text)" : "Band curves (drawn on the velocity bars)");
  const groups = new Map();
  for (const c of wasm.criteria()) {
    const g = groupOf(c);
    if (!groups.has(g)) groups.set(g, []);
    groups.get(g).push(c);
  }
  [...groups.entries()].forEach(([name, list], gi) => {
    const heading = document.createElement("h3");
    heading.id = `criteria-group-${gi}`;
    heading.textContent = name;
    const ul = document.createElement("ul");
    ul.setAttribute("aria-labelledby", heading.id);
    for (const c of list) {
      const li = document.createElement("li");
      li.className = "check";
      const box = document.createElement("input");
      box.type = "checkbox";
      box.id = `criterion-${c.id}`;
      box.value = c.id;
      if (c.id === "iso-perception" || c.id === "fta-cat1") box.checked = true;
      const label = document.createElement("label");
      label.htmlFor = box.id;
      // the heading says the kind when the groups are by shape; a binding's group may not
      const kind = c.shape === "overall" ? "overall level" : "band curve";
      const source = document.createElement("span");
      source.className = "source";
      source.textContent = c.group ? ` (${kind}; ${c.source})` : ` (${c.source})`;
      label.append(c.label, source);
      li.append(box, " ", label);
      ul.appendChild(li);
      box.checked = model.get().criteria.includes(c.id);
      // the ticked criteria live in the page model (the link's `criteria=`, the JSON view), in
      // the binding's order, as the link reads them back
      box.addEventListener("change", () => {
        const ticked = new Set(critChecks.filter((b) => b.checked).map((b) => b.value));
        model.set({ criteria: wasm.criteria().map((x) => x.id).filter((id) => ticked.has(id)) }, { source: critHost });
      });
      critChecks.push(box);
    }
    critHost.append(heading, ul);
  });
  const bandBody = document.querySelector("#band-table tbody");
  const bandTotal = $("bands-total");
  const critResult = $("criteria-result");

  /** What the bands panel asks its worker for (null when its canvases have no box). */
  function bandsRequest() {
    const sizes = [sizeOf(bandAcc), sizeOf(bandVel)];
    if (!sizes[0] || !sizes[1]) return null;
    return { sizes, criteria: critChecks.filter((b) => b.checked).map((b) => b.value) };
  }

  /** Show the bands' drawings; returns the DOM updates to apply once every canvas is shown. */
  function showBands(r) {
    if (!r.bands || !r.bands.bitmaps) return () => {};
    blit(bandAcc, r.bands.bitmaps[0]);
    blit(bandVel, r.bands.bitmaps[1]);
    return () => applyBands(r.bands.info);
  }

  let lastBands = null; // the last numbers shown (for the exports)
  function applyBands(b) {
    lastBands = b;
    bandAcc.setAttribute("aria-label", b.aria_acceleration);
    bandVel.setAttribute("aria-label", b.aria_velocity);
    const rows = b.rows.map((r) => {
      const tr = document.createElement("tr");
      const th = document.createElement("th");
      th.scope = "row";
      th.textContent = fmt(r.nominal_hz);
      tr.appendChild(th);
      for (const [key, text] of [
        ["acceleration_rms", fmt(r.acceleration_rms)],
        ["velocity_rms", fmt(r.velocity_rms * 1e6)],
        ["level_db", r.level_db.toFixed(1)],
        ["vdb", r.vdb.toFixed(1)],
      ]) {
        const td = document.createElement("td");
        td.dataset.key = key;
        td.textContent = text;
        tr.appendChild(td);
      }
      return tr;
    });
    bandBody.replaceChildren(...rows);
    bandTotal.dataset.accelerationRms = b.covered_acceleration_rms;
    bandTotal.textContent =
      `Over the bands (${fmt(b.covered_hz[0])}–${fmt(b.covered_hz[1])} Hz): acceleration RMS ` +
      `${fmt(b.covered_acceleration_rms)} m/s², velocity RMS ${fmt(b.covered_velocity_rms * 1e6)} µm/s. ` +
      `Overall velocity over ${fmt(b.band_hz[0])}–${fmt(b.band_hz[1])} Hz: ${fmt(b.overall_velocity_rms * 1e6)} µm/s = ` +
      `${b.overall_db.toFixed(1)} dB re 1 nm/s = ${b.overall_vdb.toFixed(1)} VdB re 1 µin/s.`;
    const items = b.criteria.map((c) => {
      const li = document.createElement("li");
      const above = c.margin_db > 0;
      const by = marginWords(c.margin_db);
      if (c.shape === "overall") {
        li.textContent = `${c.label}: the overall level ${b.overall_vdb.toFixed(1)} VdB is ${by}.`;
      } else if (Number.isFinite(c.margin_db)) {
        li.textContent = `${c.label} (plotted ${c.dash}): the worst band, ${fmt(c.at_hz)} Hz, is ${by}.`;
      } else {
        li.textContent = `${c.label}: no band of the plot lies in its frequency range.`;
      }
      li.className = above ? "exceeds" : "";
      return li;
    });
    critResult.replaceChildren(...items);
  }
  setupBandExports(model, bandVel, () => lastBands);
  /** The checkboxes as the model says (a link, an import, a lesson step). */
  const showTicked = (ids) => {
    for (const b of critChecks) b.checked = ids.includes(b.value);
  };
  return { bands, request: bandsRequest, show: showBands, critResult, critHost, showTicked };
}

/**
 * The bands' exports: the velocity chart with its criteria (`bandVel`, as PNG under a title
 * line and the conditions) and the table with the verdicts (CSV) of the numbers `last()`.
 */
function setupBandExports(model, bandVel, last) {
  const $ = (id) => document.getElementById(id);
  const status = $("bands-export-status");
  $("bands-png").addEventListener("click", async () => {
    const b = last();
    if (!b || !model.shown) return;
    try {
      const scale = bandVel.width / Math.max(1, bandVel.getBoundingClientRect().width);
      const title = `groundvib: one-third-octave band RMS velocity${b.criteria.length ? `, against ${b.criteria.map((c) => c.label).join(", ")}` : ""}`;
      download(await pngOf(captioned(bandVel, { title, conditions: plotCaption(model).conditions }, scale)), "groundvib-bands.png");
      status.textContent = "PNG of the velocity bands made, with a title line and the conditions.";
    } catch (e) {
      status.textContent = `No PNG: ${messageOf(e)}`;
    }
  });
  $("bands-csv").addEventListener("click", () => {
    const b = last();
    if (!b || !model.shown) return;
    download(new Blob([bandsCsv(b, plotCaption(model))], { type: "text/csv" }), "groundvib-bands.csv");
    status.textContent = `CSV of ${b.rows.length} bands made, with the verdicts.`;
  });
}

/**
 * The bands panel's numbers as CSV: `#` lines with the title and the conditions, the header,
 * one row per band (nominal centre, edges, RMS acceleration and velocity, L_v, VdB), then one
 * `#` line per criterion with its margin in words.
 */
export function bandsCsv(b, caption) {
  const out = [`# ${caption.title}`, `# ${caption.conditions}`, "center_hz,lo_hz,hi_hz,acceleration_rms_m_s2,velocity_rms_m_s,level_db_re_1nm_s,vdb_re_1uin_s"];
  for (const r of b.rows) out.push([r.nominal_hz, r.lower_hz, r.upper_hz, r.acceleration_rms, r.velocity_rms, r.level_db, r.vdb].map(String).join(","));
  for (const c of b.criteria) {
    const where = c.shape === "overall" ? "overall level" : `worst band ${c.at_hz} Hz`;
    out.push(`# criterion ${c.id} (${c.label}): ${Number.isFinite(c.margin_db) ? `margin ${c.margin_db} dB, ${marginWords(c.margin_db)}` : "no band in its range"} (${where})`);
  }
  return `${out.join("\n")}\n`;
}

/** The pins and the more receivers (page model fields `pins` and `receivers`). */
function setupPins(t) {
  const $ = (id) => document.getElementById(id);
  const { wasm, ctx, model, limits } = t;
  // ---- pins -----------------------------------------------------------------------------
  const pinButton = $("pin");
  const clearPins = $("clear-pins");
  const pinStatus = $("pin-status");
  function pinState() {
    const n = model.get().pins.length;
    clearPins.disabled = n === 0;
    pinButton.disabled = n >= limits.max_pins;
    pinStatus.textContent = n ? `${n} of ${limits.max_pins} curves pinned.` : "";
  }
  // A pin is the state last drawn: its parameters and, in railway mode, the railway.
  pinButton.addEventListener("click", () => {
    const shown = model.shown && model.shown.state;
    if (!shown) {
      pinStatus.textContent = "no curve to pin yet";
      return;
    }
    const pin = { params: shown.params, railway: shown.mode === "rail" ? shown.railway : null };
    try {
      model.set({ pins: [...model.get().pins, pin] }, { source: pinButton });
    } catch (e) {
      pinStatus.textContent = e.message;
    }
  });
  // ---- more receivers -------------------------------------------------------------------
  const receiversBox = $("receivers");
  const receiversError = $("receivers-error");
  // A list of distances; each in the range of a (the binding's), at most limits().max_receivers.
  const aSpec = wasm.specs().find((sp) => sp.key === "a");
  const reach = { min: aSpec.min, max: aSpec.max, minInclusive: aSpec.min_inclusive !== false, maxInclusive: aSpec.max_inclusive !== false };
  const reachText = `A receiver's distance must be ${rangeWords(reach, "m")}`;
  const receivers = numberBox(receiversBox, {
    error: receiversError,
    list: true,
    noun: "a distance in metres",
    unit: "m",
    current: () => model.get().receivers,
    check: (list) => {
      if (list.length > limits.max_receivers) return `${list.length} receivers given; at most ${limits.max_receivers}`;
      const bad = list.find((d) => !inRange(d, reach));
      return bad === undefined ? null : `${reachText}: ${boxText(bad)} m is not`;
    },
    apply: (list) => model.set({ receivers: list }, { source: receiversBox }),
    describe: ctx.words.plain,
  });

  clearPins.addEventListener("click", () => {
    model.set({ pins: [] }, { source: clearPins });
    pinButton.focus();
  });
  return { pinState, receivers, receiversBox };
}

/** The Welch estimate in words: its segments, resolution, degrees of freedom, band and leakage. */
function welchWords(info) {
  const [lo, hi] = info.welch_band;
  const leak =
    info.leaves_below_hz == null
      ? ""
      : ` Up to ${fmt(info.leaves_below_hz)} Hz the estimate's lowest bins leave that band: with segments of ${fmt(info.welch_segment / info.sample_rate_hz)} s, a bin there is only ${fmt(info.resolution_hz)} Hz wide and the window's side lobes leak in the larger content below it (leakage), so the estimate there is not the model's. Longer segments move this lower.`;
  return (
    `Welch PSD: Hann, ${info.welch_segment}-sample segments (resolution ${fmt(info.resolution_hz)} Hz), ${info.welch_averages} averages at half overlap, ` +
    `ν = ${fmt(info.welch_dof)} degrees of freedom: 95 % of its bins should lie within ${fmt(lo)} to ${fmt(hi)} times the curve (the dotted band). ` +
    `Shorter segments give more averages and a narrower band, but coarser bins.${leak}`
  );
}

/** The random record: generated in the worker from the state as drawn, its maxima and up-crossings, its CSV and WAV, its Welch PSD on the main plot. */
function setupRecord(t) {
  const $ = (id) => document.getElementById(id);
  const { ctx, model, redraw, teachWorker, drawnState, action } = t;
  // ---- random record --------------------------------------------------------------------
  const synthCanvas = $("synth-record");
  const synthStatus = $("synth-status");
  const synthError = $("synth-error");
  const synthOverlay = $("synth-overlay");
  const csvButton = $("synth-csv");
  const wavButton = $("synth-wav");
  const peaksCanvas = $("synth-peaks");
  const peaksTable = $("synth-peaks-table");
  let lastSynth = null;
  let record = null; // the last record's Welch PSD, for the main plot (model field `record`)
  // The record's inputs: number boxes whose committed values Generate uses.
  const synth = {};
  const boxes = {};
  let segmentChosen = false; // the Welch segment typed (else 1024, clamped to the record)
  for (const [name, id, value, rule, unit] of [
    ["seed", "synth-seed", 1, { min: 0, max: 2 ** 53, integer: true }, ""],
    ["duration", "synth-duration", 60, { min: 0, minInclusive: false }, "s"],
    ["rate", "synth-rate", 256, { min: 0, minInclusive: false }, "Hz"],
    // 1024 by default, clamped to the record as `groundvib psd`'s Welch default is
    ["segment", "synth-segment", 1024, { min: 8, integer: true }, ""],
  ]) {
    const input = $(id);
    const label = document.querySelector(`label[for="${id}"]`).textContent.replace(/ \(.*\)$/, "");
    const error = $(`${id}-error`);
    synth[name] = value;
    input.value = String(value);
    boxes[name] = numberBox(input, {
      error,
      rule: { test: (x) => inRange(x, rule), text: `${label} must be ${rangeWords(rule, unit)}` },
      unit,
      format: name === "seed" || name === "segment" ? String : boxText,
      current: () => synth[name],
      apply: (x) => {
        synth[name] = x;
        if (name === "segment") segmentChosen = true;
        t.onDemo(); // the link holds the seed and the duration
      },
    });
  }
  $("synth-generate").addEventListener("click", async () => {
    const { seed, duration, rate } = synth;
    const segment = segmentChosen ? synth.segment : 0;
    const state = drawnState();
    if (!state) {
      show(synthError, "no curve yet");
      return;
    }
    const size = sizeOf(synthCanvas) || [synthCanvas.width || 300, synthCanvas.height || 150];
    const peaksSize = sizeOf(peaksCanvas) || [peaksCanvas.width || 300, peaksCanvas.height || 150];
    performance.mark("synth-start");
    let r;
    try {
      r = await action(teachWorker().call("synthesize", { state, seed, duration, rate, segment, size, peaksSize }));
    } catch (e) {
      show(synthError, ctx.words.plain(e));
      return;
    }
    blit(synthCanvas, r.bitmap);
    showPeaks(r.peaks);
    performance.measure("synth", "synth-start");
    show(synthError, null);
    const info = r.info;
    lastSynth = info;
    const w = r.welch;
    record = { frequency_hz: w.frequency_hz, psd: w.psd, quantity: w.quantity, seed: w.seed, band: w.band };
    model.set({ record: { ...record, show: synthOverlay.checked } });
    synthCanvas.setAttribute("aria-label", info.aria);
    const unit = prettyUnit(info.unit);
    synthStatus.textContent =
      `${info.samples} samples at ${fmt(info.sample_rate_hz)} Hz (${fmt(info.duration_s)} s), seed ${info.seed}: RMS ${fmt(info.rms)} ${unit}; ` +
      `the curve gives ${fmt(info.expected_rms)} ${unit}` +
      (info.cut ? ` (up to the Nyquist frequency ${fmt(info.nyquist_hz)} Hz; the curve above it is left out)` : "") +
      `. ${welchWords(info)}`;
    csvButton.disabled = false;
    wavButton.disabled = false;
    $("synth-wav-note").textContent = "";
    redraw();
  });
  /** The record's maxima and up-crossings beside the predictions: the table and the histogram. */
  function showPeaks(p) {
    const body = peaksTable.tBodies[0];
    if (!p || p.error) {
      const row = document.createElement("tr");
      row.append(Object.assign(document.createElement("td"), { colSpan: 3, textContent: `Not counted: ${p ? p.error : "no answer"}` }));
      body.replaceChildren(row);
      return;
    }
    blit(peaksCanvas, p.bitmap);
    const { counted: c, predicted: q, unit: u } = p.info;
    const unit = prettyUnit(u);
    const step = `samples ${fmt(1 / p.info.sample_rate_hz)} s apart`;
    const pm = (x, sd) => (x == null ? "— (the record is too short)" : `${fmt(x)} ± ${fmt(sd)} ${unit} (Davenport)`);
    const rows = [
      ["upcrossing", "Up-crossings of zero per second (Hz)", `${fmt(c.upcrossing_rate_hz)} (${c.upcrossings} in ${fmt(p.info.duration_s)} s)`, c.upcrossing_rate_hz,
        `${fmt(q.upcrossing_rate_hz)} (Rice, ν0 = √(m2/m0)/2π); ${fmt(q.sampled_upcrossing_rate_hz)} in ${step}`, q.upcrossing_rate_hz, q.sampled_upcrossing_rate_hz],
      ["maxima", "Maxima per second (Hz)", `${fmt(c.maxima_rate_hz)} (${c.maxima} in ${fmt(p.info.duration_s)} s)`, c.maxima_rate_hz,
        `${fmt(q.maxima_rate_hz)} (Rice, √(m4/m2)/2π); ${fmt(q.sampled_maxima_rate_hz)} in ${step}`, q.maxima_rate_hz, q.sampled_maxima_rate_hz],
      ["rms", `RMS (${unit})`, fmt(c.rms), c.rms, `${fmt(q.rms)} (√m0)`, q.rms, q.rms],
      ["largest", `Largest value (${unit})`, fmt(c.largest), c.largest, pm(q.expected_max, q.expected_max_sd), q.expected_max, q.expected_max_sd],
      ["largest-abs", `Largest |value| (${unit})`, fmt(c.largest_abs), c.largest_abs, pm(q.expected_abs_max, q.expected_abs_max_sd), q.expected_abs_max, q.expected_abs_max_sd],
    ];
    body.replaceChildren(
      ...rows.map(([key, label, counted, cv, predicted, pv, extra]) => {
        const tr = document.createElement("tr");
        tr.dataset.key = key;
        tr.append(Object.assign(document.createElement("th"), { scope: "row", textContent: label }));
        const a = Object.assign(document.createElement("td"), { className: "num", textContent: counted });
        a.dataset.value = String(cv);
        const b = Object.assign(document.createElement("td"), { className: "num", textContent: predicted });
        b.dataset.value = String(pv);
        b.dataset.extra = String(extra);
        tr.append(a, b);
        return tr;
      }),
    );
    peaksTable.dataset.duration = String(p.info.duration_s);
    peaksTable.dataset.alpha = String(q.irregularity_factor);
    peaksCanvas.setAttribute("aria-label", p.info.aria);
  }
  synthOverlay.addEventListener("change", () => {
    if (record) model.set({ record: { ...record, show: synthOverlay.checked } });
    redraw();
  });
  csvButton.addEventListener("click", async () => {
    const text = await action(teachWorker().call("csv"));
    if (text == null) return;
    download(new Blob([text], { type: "text/csv" }), `groundvib-record-seed${lastSynth.seed}.csv`);
  });
  wavButton.addEventListener("click", async () => {
    let w;
    try {
      const rec = await action(teachWorker().call("samples"));
      if (!rec) return;
      w = encodeWav(rec.samples, rec.sample_rate_hz);
    } catch (e) {
      show(synthError, e.message);
      return;
    }
    const unit = prettyUnit(lastSynth.unit);
    $("synth-wav-note").textContent =
      `WAV (mono, 32-bit float, ${Math.round(lastSynth.sample_rate_hz)} Hz): a sample value w stands for w × ${w.scale.toExponential(4)} ${unit} (peak at 0.5, −6 dBFS).`;
    download(new Blob([w.bytes], { type: "audio/wav" }), `groundvib-record-seed${lastSynth.seed}.wav`);
  });
  return recordHandle(synth, boxes);
}

/** The random record's settings for the link: {settings() ({seed, duration}), set({seed?, duration?})}. */
function recordHandle(synth, boxes) {
  return {
    settings: () => ({ seed: synth.seed, duration: synth.duration }),
    set(values) {
      for (const name of ["seed", "duration"]) {
        if (values[name] === undefined) continue;
        synth[name] = values[name];
        boxes[name].show(values[name]);
      }
    },
  };
}

/** The ISO 8608 road class select. */
function setupRoadClass(t) {
  const $ = (id) => document.getElementById(id);
  const { wasm, ctx, model } = t;
  // ---- ISO 8608 road class --------------------------------------------------------------
  const road = $("road-class");
  const roadSource = $("road-source");
  const classes = wasm.road_classes();
  for (const c of classes) {
    const o = document.createElement("option");
    o.value = c.letter;
    // the whole label fits the box (desktop and phone); the class's figures are in the line under it
    o.textContent = `ISO 8608 class ${c.letter}`;
    road.appendChild(o);
  }
  const PAPER_TEXT = roadSource.textContent;
  /** Show the class `letter` (or "paper") in the select and the line under it; returns its class or undefined. */
  function label(letter) {
    const c = classes.find((x) => x.letter === letter);
    road.value = c ? c.letter : "paper";
    roadSource.textContent = c
      ? `Class ${c.letter}: S_y0 = ${fmt(c.s_y0)} m³/rad, n = 2, γ0 = 1 rad/m. ISO 8608:1995 class mean ` +
        `G_d(n0) = ${fmt(c.gd_n0)} m³ at n0 = 0.1 cycle/m, converted by equal mean squares: S_y0 = G_d(n0)(2πn0)²/(4π).`
      : PAPER_TEXT;
    return c;
  }
  road.addEventListener("change", () => {
    const c = label(road.value);
    const d = ctx.defaults;
    const values = c ? { s_y0: c.s_y0, n: 2, gamma0: 1 } : { s_y0: d.s_y0, n: d.n, gamma0: d.gamma0 };
    model.set({ params: values }, { source: road });
  });
  /** Show the road `name` of a link (road-paper, road-a … road-h) when the parameters are its values, else the paper's road. */
  function showLink(name, params) {
    const c = classes.find((x) => `road-${x.letter.toLowerCase()}` === name);
    label(c && sameValue(params.s_y0, c.s_y0) && params.n === 2 && params.gamma0 === 1 ? c.letter : "paper");
  }
  return { road, showLink, name: () => (road.value === "paper" ? "road-paper" : `road-${road.value.toLowerCase()}`) };
}

/** Whether two values agree to 1e-9 relative (a preset's values, after a link's text). */
function sameValue(x, y) {
  return Math.abs(x - y) <= 1e-9 * Math.max(Math.abs(y), 1e-300);
}

/** The band RMS against distance: 14 curves of 48 frequencies, drawn in the worker once the sliders pause. */
function setupDistance(t) {
  const $ = (id) => document.getElementById(id);
  const { teachWorker, drawnState, wakeIfIdle } = t;
  // ---- band RMS against distance ----------------------------------------------------------
  // 14 curves of 48 frequencies (in the worker): drawn once the sliders pause, not for every
  // step.
  const DISTANCE_PAUSE_MS = 120;
  const distance = $("distance");
  const distanceCanvas = $("distance-plot");
  const distanceText = $("distance-text");
  let distanceTimer = 0;
  const distanceDraws = newestOnly(async (state) => {
    const size = sizeOf(distanceCanvas);
    if (!distance.open || !size) return;
    performance.mark("distance-start");
    try {
      const r = await teachWorker().call("distance", { state, size });
      blit(distanceCanvas, r.bitmap);
      performance.measure("distance", "distance-start"); // request to the plot shown
      distanceCanvas.setAttribute("aria-label", r.info.aria);
      distanceText.textContent = r.info.aria;
    } catch (e) {
      distanceText.textContent = `Not drawn: ${e && e.message ? e.message : e}`;
    }
  }, () => wakeIfIdle());
  function scheduleDistance() {
    clearTimeout(distanceTimer);
    distanceTimer = setTimeout(() => {
      distanceTimer = 0;
      const state = drawnState();
      if (state && distance.open) distanceDraws.request(state);
      wakeIfIdle();
    }, DISTANCE_PAUSE_MS);
  }
  return { distance, draws: distanceDraws, schedule: scheduleDistance, waiting: () => distanceTimer !== 0 };
}

/**
 * Wire the panels. `ctx`: {explorer, model, redraw (the scheduler: request()), defaults (the
 * parameters' defaults), words (web/core/words.js)}. Returns {draw(drawing), busy(), idle()}:
 * draw({state, options}) asks for the open panels of a drawing of the main plot (a layer of
 * the backend's draw); idle() resolves when no panel is being drawn or waiting to be.
 */
export function setupTeach(wasm, ctx) {
  const { explorer, model } = ctx;
  const limits = wasm.limits(); // the chain's stages, the most pins
  const redraw = () => ctx.redraw.request();
  const $ = (id) => document.getElementById(id);

  // ---- the panels' worker, started when a panel is first opened ---------------------------
  let worker = null;
  const teachWorker = () => {
    if (!worker) worker = startWorker(new URL("./worker.js", import.meta.url));
    return worker;
  };
  let last = null; // the state of the last drawing of the main plot: {params, options, frequency_hz, psd, mix, pins}
  const drawnState = () => last;
  let synthBusy = 0;

  const onDemo = () => (ctx.onDemo ? ctx.onDemo() : undefined);
  const t = { wasm, ctx, model, explorer, limits, redraw, teachWorker, drawnState, action, wakeIfIdle, onDemo, requestPanels: () => requestPanels() };
  const { chain, pick, pickBox, ...chainPanel } = setupChain(t);
  const { bands, critResult, critHost, showTicked, ...bandsPanel } = setupBands(t);
  const { pinState, receivers, receiversBox } = setupPins(t);
  if (model.get().receivers.length) receivers.show(model.get().receivers); // from a link
  const recordSettings = setupRecord(t);
  const roadClass = setupRoadClass(t);
  const distancePanel = setupDistance(t);
  const { distance } = distancePanel;

  /** Track a user action in the worker (for idle()); returns its promise. */
  function action(promise) {
    synthBusy++;
    return promise.finally(() => {
      synthBusy--;
      wakeIfIdle();
    });
  }

  // ---- the chain and the bands: asked for after each drawing ------------------------------
  const panelDraws = newestOnly(async (state) => {
    const chainArgs = chain.open ? chainPanel.request() : null;
    const bandsArgs = bands.open ? bandsPanel.request() : null;
    if (!chainArgs && !bandsArgs) return;
    const r = await teachWorker().call("panels", { state, chain: chainArgs, bands: bandsArgs });
    // Every canvas first, then the DOM: no layout is forced between the drawings.
    const apply = [chainPanel.show(r), bandsPanel.show(r)];
    for (const f of apply) f();
    if (r.bands && r.bands.error) critResult.replaceChildren(Object.assign(document.createElement("li"), { textContent: `Not drawn: ${r.bands.error}` }));
  }, () => wakeIfIdle());
  function requestPanels() {
    const state = drawnState();
    if (state && (chain.open || bands.open)) panelDraws.request(state);
  }

  for (const d of [chain, bands, distance, $("synth")]) {
    d.addEventListener("toggle", () => {
      if (d.open) teachWorker(); // the module loads while the panel opens
    });
  }
  distance.addEventListener("toggle", () => {
    if (distance.open) distancePanel.schedule();
  });
  for (const d of [chain, bands]) d.addEventListener("toggle", requestPanels);
  // A panel canvas that changes size (window resize, a panel opened) is drawn again.
  onResize = requestPanels;
  pinState();

  let idleWaiters = [];
  function busy() {
    return panelDraws.busy() || distancePanel.draws.busy() || distancePanel.waiting() || synthBusy > 0;
  }
  function wakeIfIdle() {
    if (busy()) return;
    const w = idleWaiters;
    idleWaiters = [];
    for (const r of w) r();
  }

  // ---- following the model ---------------------------------------------------------------
  model.onChange(({ changed, state, source }) => {
    if (changed.has("criteria")) {
      if (source !== critHost) showTicked(state.criteria);
      requestPanels();
    }
    if (changed.has("pick")) {
      if (source !== pick) pickBox.show(state.pick);
      if (chain.open) requestPanels();
    }
    if (changed.has("receivers") && source !== receiversBox) receivers.show(state.receivers);
    if (changed.has("pins")) pinState();
    if (source === RESET) roadClass.showLink("road-paper", state.params);
  });

  return {
    /** Ask for the open panels of a drawing of the main plot (a layer of the backend's draw). */
    draw(layer) {
      // the main plot as drawn, with its road pins (the chain's stages and the distance plot draw them too)
      const pins = model.get().pins.filter((p) => !p.railway && !(layer.plot.options && layer.plot.options.railway)).map((p) => p.params);
      last = { ...layer.plot, pins };
      requestPanels();
      if (distance.open) distancePanel.schedule();
    },
    busy,
    /** The random record's settings ({settings(), set(values)}) and the road class ({showLink(name, params), name()}), for the link. */
    record: recordSettings,
    roadClass,
    /** Resolves when no panel is being drawn or waiting (the distance plot's pause included). */
    async idle() {
      while (busy()) await new Promise((r) => idleWaiters.push(r));
    },
  };
}
