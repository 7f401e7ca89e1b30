// groundvib explorer: the area under the PSD (issue 27, a lecture's view), in the time
// statistics panel: the plotted curve as a one-sided PSD per Hz on linear axes with a band
// shaded, whose area is the band's mean square m0 = ∫ G df (groundvib-wasm-assess
// `Assess.draw_area`, drawn in the decision panels' worker, web/panels/decide/worker.js).
import { fmt, prettyUnit } from "../../core/format.js";
import { numberBox } from "../../controls/commit.js";
import { inRange, rangeWords } from "../../core/words.js";
import { fit } from "../../core/limits.js";
import { blit } from "../bitmap.js";
import { STALE } from "../../rpc/latest.js";

/** The band shaded at first, Hz: the body-bounce region of the paper's vehicle. */
export const AREA_DEFAULT_HZ = [1, 3];

/**
 * Wire the area view. `stats()`: the panel's newest-wins worker; `drawn()`: the main plot's
 * state as drawn; `words`: the page's words. Returns {draw()} (draw the band for the state
 * as drawn) and band() (the band in use, Hz).
 */
export function setupArea({ stats, drawn, words }) {
  const $ = (id) => document.getElementById(id);
  const canvas = $("ts-area");
  const result = $("ts-area-result");
  const band = [...AREA_DEFAULT_HZ];
  const rule = { min: 0, minInclusive: false };
  ["ts-area-lo", "ts-area-hi"].forEach((id, i) => {
    const input = $(id);
    input.value = String(band[i]);
    numberBox(input, {
      error: $(`${id}-error`),
      rule: { test: (x) => inRange(x, rule), text: `The band's ${i ? "upper" : "lower"} edge must be ${rangeWords(rule, "Hz")}` },
      unit: "Hz",
      current: () => band[i],
      apply: (x) => {
        band[i] = x;
        draw();
      },
      describe: words.plain,
    });
  });

  async function draw() {
    const state = drawn();
    if (!state || !fit(canvas)) return;
    let r;
    try {
      r = await stats().latest("area", "area", { state, band: [...band], size: [canvas.width, canvas.height] });
    } catch (e) {
      result.textContent = `Not drawn: ${words.plain(e)}`;
      return;
    }
    if (r === STALE) return;
    blit(canvas, r.bitmap);
    const a = r.out;
    canvas.setAttribute("aria-label", a.aria);
    const u = prettyUnit(a.unit);
    result.textContent = `The shaded area from ${fmt(a.band_hz[0])} to ${fmt(a.band_hz[1])} Hz: m₀ = ${fmt(a.m0)} (${u})², so the band's RMS is √m₀ = ${fmt(a.rms)} ${u}; that is ${fmt(100 * a.share)} % of the mean square over the plotted band.`;
    result.dataset.m0 = String(a.m0);
    result.dataset.rms = String(a.rms);
  }

  return { draw, band: () => [...band] };
}
