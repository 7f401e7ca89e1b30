// groundvib JS API and element: the link's keys (web/link/codec.js, docs/guide-page.md "The
// state in the link") read as the plot's settings, for mount()'s view.set() and the
// <groundvib-plot> element's attributes: the same names and values as a link's fragment,
//   v=25, a=40, ... (any parameter key of specs()), quantity=, spectrum=, scale=linear|db,
//   mode=road|rail, track=, cars=, car_m=, bogie_m=, axle_m=, tph=, wheelset= (the railway),
//   mix=<preset>:<flow>:<axles>,...   criteria=<id>,...
// read by the link's own reader, each judged by the binding; the first bad one throws an
// Error whose `key` is that name.
import { decodeState, RAIL_URL, SWITCH_DEFAULTS } from "../link/codec.js";
import { mixProblem } from "../link/mix.js";

/** An Error with `key` (the name of the bad key or option). */
export function keyError(message, key) {
  const e = new Error(message);
  e.key = key;
  return e;
}

/** The link's other names that the plot reads (the parameters' keys are the binding's). */
export const LINK_KEYS = [...Object.keys(SWITCH_DEFAULTS), "mode", ...Object.values(RAIL_URL), "mix", "criteria"];

/**
 * What the link reader needs of the core bindings `wasm`: the limits with the vehicle
 * presets a mix's stream may name and the criteria's ids (as the explorer's page has them).
 */
export function linkContext(wasm) {
  const presets = wasm.presets();
  const limits = {
    ...wasm.limits(),
    ...wasm.traffic_limits(),
    mix_presets: presets.presets.filter((p) => p.kind === "vehicle").map((p) => p.key),
    criteria: wasm.criteria().map((c) => c.id),
  };
  return { wasm, limits, keys: wasm.specs().map((s) => s.key), defaults: wasm.defaults(), railDefaults: presets.railway_defaults };
}

/** The link text of `entries` ([[name, value]]). */
const linkText = (entries) => entries.map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(String(v))}`).join("&");

/** The name a reader's note is about (“name=value”: ...), or `fallback`. */
function noteKey(note, fallback) {
  const m = /^“([^=”]+)=/.exec(note);
  return m ? m[1] : fallback;
}

/**
 * Read `keys` (an object of link names and values, strings or numbers) with the context `ctx`
 * (linkContext). Returns {params, quantity?, spectrum?, scale?, mode?, railway (fields),
 * mix? (null or the streams), criteria?}: only what `keys` names. Throws an Error with `key`
 * at the first name the plot does not read or value the binding refuses.
 */
export function readKeys(keys, ctx) {
  const { wasm, limits } = ctx;
  const entries = Object.entries(keys).filter(([, v]) => v !== undefined && v !== null);
  const read = (list) => decodeState(linkText(list), ctx.keys, wasm.validate, (r, p) => wasm.validate_railway(p, r), limits);
  for (const [name, value] of entries) {
    if (!ctx.keys.includes(name) && !LINK_KEYS.includes(name)) {
      throw keyError(`\`${name}\` is not a key of the plot; the keys are the link's: ${[...ctx.keys, ...LINK_KEYS].join(", ")}`, name);
    }
    if (name === "mix" && String(value) === "") continue; // no mix
    const one = read([[name, value]]);
    if (one.bad.length) throw keyError(one.bad[0], name);
  }
  const out = read(entries.filter(([n, v]) => !(n === "mix" && String(v) === "")));
  if (out.bad.length) throw keyError(out.bad[0], noteKey(out.bad[0], "params"));
  if (entries.some(([n, v]) => n === "mix" && String(v) === "")) out.mix = null;
  return out;
}

/** Throw an Error with key "mix" when the binding refuses `mix` at the parameters `params`. */
export function checkMix(mix, params, wasm) {
  const why = mixProblem(mix, params, wasm.validate_mix, (e) => e.message);
  if (why) throw keyError(`the vehicle mix: ${why}`, "mix");
}
