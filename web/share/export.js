// Share and export: copy link, CSV of the shown curves, PNG of the plot, JSON of the
// parameters (the CLI's `groundvib psd --params FILE.json` format) and its import.
// Downloads are same-origin Blob URLs; nothing leaves the browser.

export const PNG_SCALES = [1, 2, 4];
/** Largest parameter file read (bytes). */
export const MAX_IMPORT_BYTES = 1 << 20;

/** Download `blob` as `name` through a same-origin Blob URL. */
export function download(blob, name) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** One CSV field: quoted when it holds a comma, quote or line break (RFC 4180). */
function field(text) {
  const t = String(text);
  return /[",\r\n]/.test(t) ? `"${t.replace(/"/g, '""')}"` : t;
}

function sameGrid(a, b) {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/**
 * The CSV text of the shown curves. `lines`: [{label, frequency_hz, psd}], the main curve
 * first. Lines on the same frequency grid share a block (`frequency_hz,<label>,...`); each
 * other grid starts a new block after a blank line and a `# block N` comment. The header of
 * `#` lines states the mode, every parameter, in railway mode the railway's fields
 * (`railway`, described by `railFields` of the binding's presets()), the quantity, the
 * convention and the units.
 */
export function curvesCsv({ lines, params, specs, quantity, spectrum, unit, mode = "road", railway = null, railFields = [], trackLabel = "", mix = null }) {
  const out = [
    "# groundvib explorer: ground PSD of traffic-induced vibration (Bencat 1993 model)",
    `# mode: ${mode}${mode === "rail" ? " (railway: trains on a track; u0, sigma_m1, s_y0, gamma0, n not used)" : " (road: Poisson stream of axles)"}`,
    `# quantity: ${quantity}`,
    `# spectrum: ${spectrum} (${spectrum === "one-sided-hz" ? "one-sided, per Hz" : "two-sided, per rad/s"})`,
    `# unit: frequency Hz, PSD ${unit}`,
    "# parameters (key = value unit):",
  ];
  for (const s of specs) out.push(`#   ${s.key} = ${params[s.key]} ${s.unit}`);
  if (mode === "rail" && railway) {
    out.push("# railway (field = value unit):");
    out.push(`#   track = ${railway.track}${trackLabel ? ` (${trackLabel})` : ""}`);
    for (const f of railFields) out.push(`#   ${f.key} = ${railway[f.key]} ${f.unit}`);
  }
  if (mode === "road" && mix && mix.length) {
    out.push(`# vehicle mix of ${mix.length} streams (preset, vehicles/h, axles per vehicle); the first PSD column is their total, then each stream alone:`);
    mix.forEach((s, i) => out.push(`#   stream ${i + 1} = ${s.preset}, ${s.flow_per_hour}, ${s.axles}`));
  }
  out.push("# lines on different frequency grids are written as separate blocks, separated by a blank line");
  const blocks = [];
  for (const l of lines) {
    const b = blocks.find((b) => sameGrid(b.f, l.frequency_hz));
    if (b) b.lines.push(l);
    else blocks.push({ f: l.frequency_hz, lines: [l] });
  }
  blocks.forEach((b, i) => {
    if (i > 0) out.push("", `# block ${i + 1}`);
    out.push(["frequency_hz", ...b.lines.map((l) => l.label)].map(field).join(","));
    for (let j = 0; j < b.f.length; j++) {
      out.push([b.f[j], ...b.lines.map((l) => l.psd[j])].map(String).join(","));
    }
  });
  return `${out.join("\n")}\n`;
}

/**
 * The parameter file: the canonical keys at the top level, numbers only (the CLI's
 * `groundvib psd --params FILE.json` format), and, when `view` is given, what the page shows
 * under the one extra key "view": {mode, railway, quantity, spectrum, scale, picked_hz, pins:
 * [{params, railway}], receivers, traffic: {flow_veh_h, axles, speed_kmh}, vary, mix, criteria,
 * solve_criterion}.
 */
export function paramsJson(params, specs, view = null) {
  const o = {};
  for (const s of specs) o[s.key] = params[s.key];
  if (view) o.view = view;
  return `${JSON.stringify(o, null, 2)}\n`;
}

/** The fields of a file's "view", in the order they are written. */
import { varyFromView } from "../link/vary.js";
import { simFromView } from "../link/sim.js";
import { mixFromView, mixProblem } from "../link/mix.js";

export const VIEW_FIELDS = ["mode", "railway", "quantity", "spectrum", "scale", "picked_hz", "pins", "receivers", "traffic", "vary", "simulation", "mix", "criteria", "solve_criterion"];

const kind = (x) => (x === null ? "null" : Array.isArray(x) ? "an array" : typeof x);

/** A name or value the user gave, for a message: cut to 80 characters with "…" (as the engine's readers do). */
export function cut(s) {
  const t = String(s);
  return t.length > 80 ? `${t.slice(0, 80)}… (${t.length} characters)` : t;
}

/**
 * Read a parameter file's text as the CLI does; returns {params (complete, validated), view
 * (the file's "view" object, unread, or null)}. Throws an Error naming the file and, where
 * there is one, the key (`key` property); `describe(e)` words the binding's refusals.
 */
export function readParamsJson(text, name, validate, describe = (e) => (e && e.message ? e.message : String(e))) {
  let obj;
  try {
    obj = JSON.parse(text);
  } catch (e) {
    throw new Error(`The file “${name}” is not valid JSON: ${e.message}`);
  }
  if (obj === null || typeof obj !== "object" || Array.isArray(obj)) {
    throw new Error(`The file “${name}” must be one flat JSON object of parameter keys, found ${kind(obj)}`);
  }
  const { view = null, ...flat } = obj;
  if (view !== null && (typeof view !== "object" || Array.isArray(view))) {
    throw new Error(`The file “${name}”: its "view" must be an object, found ${kind(view)}`);
  }
  try {
    return { params: validate(flat), view };
  } catch (e) {
    const err = new Error(`The file “${name}” was not used: ${describe(e)}`);
    if (e && e.key) err.key = e.key;
    throw err;
  }
}

/**
 * A file's "view" as a page-model patch. `ctx`: {params (the file's validated parameters),
 * validate, validateRail(params, railway) (the binding's), limits, defaults, railDefaults,
 * checkPick(x) (a sentence or null), describe(e)}. Missing fields take the defaults; an
 * unknown field or a bad value throws an Error saying which.
 */
export function readView(view, ctx) {
  const { params, validate, validateRail, limits, defaults, railDefaults, checkPick, describe } = ctx;
  const unknown = Object.keys(view).filter((k) => !VIEW_FIELDS.includes(k));
  if (unknown.length) throw new Error(`unknown view field “${cut(unknown[0])}” (known: ${VIEW_FIELDS.join(", ")})`);
  const one = (field, choices, fallback) => {
    const x = view[field] === undefined ? fallback : view[field];
    if (!choices.includes(x)) throw new Error(`view.${field} is one of ${choices.join(", ")}, found ${cut(JSON.stringify(x))}`);
    return x;
  };
  const mode = one("mode", ["road", "rail"], "road");
  const quantity = one("quantity", limits.quantities, limits.quantities[0]);
  const spectrum = one("spectrum", limits.conventions, limits.conventions[0]);
  const scale = one("scale", ["linear", "db"], "linear");
  const object = (x, what) => {
    if (x === null || typeof x !== "object" || Array.isArray(x)) throw new Error(`${what} must be an object, found ${kind(x)}`);
    return x;
  };
  const railOf = (r, p, what) => {
    try {
      return { ...railDefaults, ...validateRail(p, { ...railDefaults, ...object(r, what) }) };
    } catch (e) {
      throw new Error(`${what}: ${describe(e)}`);
    }
  };
  const railway = view.railway === undefined ? { ...railDefaults } : railOf(view.railway, mode === "rail" ? params : defaults, "view.railway");
  if (mode === "rail") railOf(railway, params, "view.railway"); // the trains at this speed
  const pick = view.picked_hz === undefined ? limits.picked_hz.default : view.picked_hz;
  const why = typeof pick === "number" ? checkPick(pick) : "the picked frequency must be a number";
  if (why) throw new Error(`view.picked_hz: ${why}`);
  const pinList = view.pins === undefined ? [] : view.pins;
  if (!Array.isArray(pinList)) throw new Error(`view.pins must be a list, found ${kind(pinList)}`);
  if (pinList.length > limits.max_pins) throw new Error(`view.pins: ${pinList.length} pins, at most ${limits.max_pins}`);
  const pins = pinList.map((pin, i) => {
    const what = `view.pins[${i}]`;
    object(pin, what);
    let p;
    try {
      p = validate(object(pin.params === undefined ? {} : pin.params, `${what}.params`));
    } catch (e) {
      throw new Error(`${what}: ${describe(e)}`);
    }
    const r = pin.railway === undefined || pin.railway === null ? null : railOf(pin.railway, p, `${what}.railway`);
    return { params: p, railway: r };
  });
  const receivers = view.receivers === undefined ? [] : view.receivers;
  if (!Array.isArray(receivers) || !receivers.every((d) => typeof d === "number")) {
    throw new Error("view.receivers must be a list of distances in m");
  }
  // The counted traffic: its axles per vehicle are read (the flow and km/h are derived from
  // u0 and v, which the file's parameters give).
  const traffic = view.traffic === undefined ? {} : object(view.traffic, "view.traffic");
  const axles = traffic.axles === undefined ? limits.axles_default : traffic.axles;
  if (limits.axles_max !== undefined && !(Number.isInteger(axles) && axles >= 1 && axles <= limits.axles_max)) {
    throw new Error(`view.traffic.axles: axles per vehicle must be a whole number from 1 to ${limits.axles_max}, found ${cut(JSON.stringify(axles))}`);
  }
  const out = { mode, railway, quantity, spectrum, db: scale === "db", pick, pins, receivers };
  if (axles !== undefined) out.axles = axles;
  // The uncertainty panel's ranges (web/link/vary.js), read in the link's form.
  out.vary = view.vary === undefined ? null : varyFromView(view.vary, new Set(Object.keys(defaults)));
  // The simulation's settings (web/link/sim.js).
  out.sim = view.simulation === undefined || !limits.simulation ? null : simFromView(view.simulation, limits);
  // The vehicle mix (web/link/mix.js): its form here, its values by the binding.
  out.mix = view.mix === undefined || view.mix === null ? null : mixFromView(view.mix, limits.mix_presets || []);
  const mixWhy = ctx.validateMix ? mixProblem(out.mix, params, ctx.validateMix, ctx.mixRefusal || describe) : null;
  if (mixWhy) throw new Error(`view.mix: ${mixWhy}`);
  // The ticked criteria and the solver's (the binding's ids).
  const known = limits.criteria || [];
  const ids = view.criteria === undefined || view.criteria === null ? [] : view.criteria;
  if (!Array.isArray(ids)) throw new Error(`view.criteria must be a list of criterion ids, found ${kind(ids)}`);
  ids.forEach((id, i) => {
    if (!known.includes(id)) throw new Error(`view.criteria[${i}] = ${cut(JSON.stringify(id))}: not a criterion; the criteria are ${known.join(", ")}`);
  });
  out.criteria = known.filter((id) => ids.includes(id));
  const solve = view.solve_criterion === undefined ? null : view.solve_criterion;
  if (solve !== null && !known.includes(solve)) throw new Error(`view.solve_criterion = ${cut(JSON.stringify(solve))}: not a criterion; the criteria are ${known.join(", ")}`);
  out.solveCriterion = solve;
  return out;
}

/** The explorer's plot painted at pixel ratio `scale` on a new canvas of `width` × `height` pixels. */
export function plotCanvas(explorer, width, height, scale) {
  const c = document.createElement("canvas");
  c.width = Math.max(1, Math.round(width));
  c.height = Math.max(1, Math.round(height));
  explorer.draw_on(c, scale);
  return c;
}

/** The height of a PNG export's caption band above the plot, CSS pixels. */
export const CAPTION_CSS_PX = 40;

/**
 * `image` (a canvas) under a caption band of CAPTION_CSS_PX × `scale` pixels: the `title`
 * line (bold) and the `conditions` line, in words; a new canvas.
 */
export function captioned(image, { title, conditions }, scale) {
  const band = Math.round(CAPTION_CSS_PX * scale);
  const c = document.createElement("canvas");
  c.width = image.width;
  c.height = image.height + band;
  const g = c.getContext("2d");
  g.fillStyle = "#ffffff";
  g.fillRect(0, 0, c.width, c.height);
  g.fillStyle = "#111111";
  g.textBaseline = "alphabetic";
  const fit = (text, px, weight) => {
    g.font = `${weight} ${px * scale}px system-ui, sans-serif`;
    let t = text;
    while (t.length > 1 && g.measureText(t).width > c.width - 12 * scale) t = `${t.slice(0, -2)}…`;
    return t;
  };
  g.fillText(fit(title, 14, 600), 6 * scale, 17 * scale);
  g.fillText(fit(conditions, 12, 400), 6 * scale, 34 * scale);
  g.drawImage(image, 0, band);
  return c;
}

/** A canvas as a PNG Blob. */
export function pngOf(canvas) {
  return new Promise((resolve, reject) =>
    canvas.toBlob((b) => (b ? resolve(b) : reject(new Error("the browser made no PNG"))), "image/png"),
  );
}

/**
 * Draw the explorer's plot at `scale` × the CSS size into an offscreen canvas, under a caption
 * band with `caption` ({title, conditions}: what is plotted and for which quantity, distance,
 * traffic and speed); a PNG Blob.
 */
export function plotPng(explorer, cssWidth, cssHeight, scale, caption) {
  const c = plotCanvas(explorer, cssWidth * scale, cssHeight * scale, scale);
  return pngOf(caption ? captioned(c, caption, scale) : c);
}

/** Copy `text`: the Clipboard API, else a selected read-only box (and execCommand). */
export async function copyText(text, box, row) {
  try {
    if (!navigator.clipboard || !window.isSecureContext) throw new Error("no clipboard");
    await navigator.clipboard.writeText(text);
    row.hidden = true;
    return "Link copied.";
  } catch {
    row.hidden = false;
    box.value = text;
    box.focus();
    box.select();
    let ok = false;
    try {
      ok = document.execCommand("copy");
    } catch {
      ok = false;
    }
    return ok ? "Link copied (it is also in the box)." : "The link is selected in the box: press Ctrl+C (⌘C) to copy it.";
  }
}
