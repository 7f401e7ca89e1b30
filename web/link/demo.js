// The entries of a whole demonstration in the link (issue 27; docs/guide-page.md, "The state in
// the link"): open=ID,…  receivers=M,…  duration=T  rseed=S  rdur=T  presets=NAME,…  and, read
// for the lesson player (web/player/), reveal=0|1, lesson=ID, step=N, lesson-url=URL. The rules and
// limits are those of the engine's reader (crates/engine/src/link.rs), which reads what the page
// writes.
import { parseNumber } from "./numbers.js";

/** The panels a link may open: the <details id=…> of web/index.html (link::PANELS). */
export const PANELS = ["plot-table-box", "all-params", "chain", "bands", "timestats", "uncertain", "distance", "synth"];
/** The defaults (not written): the time statistics' duration, the record's seed and duration. */
export const DEMO_DEFAULTS = { duration: 60, rseed: 1, rdur: 60 };
const DURATION_MAX_S = 1e9;
const RECORD_DURATION_MAX_S = 8192;
const SEED_MAX = 2 ** 53;
/** The road names of presets= (the road class select's values are "paper" and "A" … "H"). */
export const ROAD_LETTERS = ["A", "B", "C", "D", "E", "F", "G", "H"];
export const DEMO_NAMES = ["open", "receivers", "duration", "rseed", "rdur", "presets", "reveal", "lesson", "step", "lesson-url"];
/** The lesson player's place in a link (web/player/): not part of a step's state. */
export const PLACE_NAMES = ["lesson", "step", "lesson-url"];

/** The entries of a fragment (`#a=1&b=2` or without `#`), each with its decoded name: [{entry, name}]. */
export function fragmentEntries(hash) {
  return hash
    .replace(/^#/, "")
    .split("&")
    .filter((e) => e)
    .map((entry) => ({ entry, name: decodeURIComponent(entry.split("=")[0]) }));
}

/** The kind of a name of presets=: "road" for road-paper and road-a … road-h, else the preset's kind. */
export function presetKind(name, presetKinds) {
  if (name === "road-paper") return "road";
  if (name.startsWith("road-") && ROAD_LETTERS.includes(name.slice(5).toUpperCase()) && name.slice(5).length === 1) return "road";
  const kind = presetKinds[name];
  if (kind === undefined) return undefined;
  return kind === "rail_vehicle" ? "vehicle" : kind;
}

/** A lesson's id as the engine allows it (link::is_lesson_id): 1 to 64 of a-z, 0-9 and -. */
export const LESSON_ID = /^[a-z0-9-]{1,64}$/;
/** The longest lesson-url= (link::MAX_LESSON_NAME) and the largest step= (link::MAX_STEP). */
const LESSON_URL_MAX = 512;
const STEP_MAX = 1000;

/**
 * The fragment's entries of `demo` ({open, receivers, duration, rseed, rdur, presets, reveal,
 * lesson, lessonUrl, step}) that differ from the defaults.
 */
export function demoParts(demo) {
  if (!demo) return [];
  const parts = [];
  const open = PANELS.filter((id) => (demo.open || []).includes(id));
  if (open.length) parts.push(`open=${open.join(",")}`);
  if (demo.receivers && demo.receivers.length) parts.push(`receivers=${demo.receivers.map(String).join(",")}`);
  for (const name of ["duration", "rseed", "rdur"]) {
    if (demo[name] !== undefined && demo[name] !== null && demo[name] !== DEMO_DEFAULTS[name]) parts.push(`${name}=${String(demo[name])}`);
  }
  if (demo.presets && demo.presets.length) parts.push(`presets=${demo.presets.join(",")}`);
  if (demo.reveal === false) parts.push("reveal=0");
  if (demo.lesson) parts.push(`lesson=${demo.lesson}`);
  else if (demo.lessonUrl) parts.push(`lesson-url=${encodeURIComponent(demo.lessonUrl)}`);
  if ((demo.lesson || demo.lessonUrl) && demo.step) parts.push(`step=${demo.step}`);
  return parts;
}

/**
 * Read one entry of a demonstration into `out.demo` (its fields as in demoParts); a bad one is
 * named in `out.bad`. `limits`: {max_receivers, preset_kinds}; `validate` the binding's
 * validator of parameters (a receiver's distance is in the range of a), `describe(error)` its
 * refusal in words.
 */
export function readDemo(out, name, value, label, limits, validate, describe) {
  const checkDistance = (x) => {
    try {
      validate({ a: x });
      return null;
    } catch (e) {
      return `a receiver's distance: ${describe(e)}`;
    }
  };
  const demo = (out.demo = out.demo || {});
  const list = () => value.split(",").filter((x) => x !== "");
  if (name === "open") {
    const ids = list();
    const unknown = ids.find((id) => !PANELS.includes(id));
    if (unknown !== undefined) out.bad.push(`${label}: “${unknown}” is not a panel; the panels are ${PANELS.join(", ")}`);
    else if (new Set(ids).size !== ids.length) out.bad.push(`${label}: a panel is named twice`);
    else demo.open = ids;
  } else if (name === "receivers") {
    const xs = list().map(parseNumber);
    const why = xs.length > limits.max_receivers ? `at most ${limits.max_receivers} receivers` : xs.map((x) => (Number.isFinite(x) ? checkDistance(x) : "not a number")).find((w) => w);
    if (why) out.bad.push(`${label}: ${why}`);
    else demo.receivers = xs;
  } else if (name === "duration" || name === "rdur") {
    const x = parseNumber(value);
    const max = name === "duration" ? DURATION_MAX_S : RECORD_DURATION_MAX_S;
    const what = name === "duration" ? "the time statistics' duration" : "the record's duration";
    if (Number.isFinite(x) && x > 0 && x <= max) demo[name] = x;
    else out.bad.push(`${label}: ${what} must be more than 0 and at most ${max} s`);
  } else if (name === "rseed") {
    const x = parseNumber(value);
    if (Number.isInteger(x) && x >= 0 && x <= SEED_MAX) demo.rseed = x;
    else out.bad.push(`${label}: the record's seed must be a whole number from 0 to 2^53`);
  } else if (name === "presets") {
    const names = list();
    const kinds = names.map((n) => presetKind(n, limits.preset_kinds));
    const unknown = names.find((n, i) => kinds[i] === undefined);
    if (unknown !== undefined) out.bad.push(`${label}: “${unknown}” is not a preset`);
    else if (new Set(kinds).size !== kinds.length) out.bad.push(`${label}: at most one preset of each kind (vehicle, soil, road)`);
    else demo.presets = names;
  } else if (name === "reveal") {
    if (value !== "0" && value !== "1") out.bad.push(`${label}: reveal is 0 or 1`);
    else demo.reveal = value === "1";
  } else readPlace(out, demo, name, value, label);
}

/** lesson=, lesson-url= and step=: the lesson player's place (web/player/), as the engine reads them. */
function readPlace(out, demo, name, value, label) {
  if (name === "lesson") {
    if (LESSON_ID.test(value)) demo.lesson = value;
    else out.bad.push(`${label}: a lesson id is 1 to 64 of a-z, 0-9 and -`);
  } else if (name === "lesson-url") {
    if (value.length > 0 && [...value].length <= LESSON_URL_MAX && !/[\u0000-\u001f\u007f-\u009f]/.test(value)) demo.lessonUrl = value;
    else out.bad.push(`${label}: a lesson's URL is 1 to ${LESSON_URL_MAX} characters without control characters`);
  } else if (name === "step") {
    const x = parseNumber(value);
    if (Number.isInteger(x) && x >= 1 && x <= STEP_MAX) demo.step = x;
    else out.bad.push(`${label}: the step is a whole number from 1 to ${STEP_MAX}`);
  }
}
