// End-to-end test of the built explorer (dist/) in headless Chromium, driven by playwright-core.
// Run by scripts/test.sh after `trunk build --release`; writes target/e2e/explorer.png (also
// explorer-desktop.png, or explorer-phone.png at the phone size) and target/e2e/redraw.json
// (redraw timings from performance.measure; redraw-phone.json at the phone size).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { writeFile } from "node:fs/promises";
import { commit, figurePath, openPage, canvasHash, distinctColours, screenshot, settle as settlePage, stepSlider, medianOf } from "./helpers.mjs";

const SLIDERS = ["v", "u0", "xi1", "xi2", "damping", "a"];

let session, page, consoleErrors, consoleWarnings, offOrigin, failed;

before(async () => {
  session = await openPage();
  ({ page, consoleErrors, consoleWarnings, offOrigin, failed } = session);
});

after(async () => {
  await session?.close();
});

/** A cheap fingerprint of the plot's pixels. */
function plotHash() {
  return canvasHash(page, "psd-plot");
}

async function readouts() {
  return page.evaluate(() => ["rms", "peaks", "modes"].map((id) => document.getElementById(id).textContent).join(" | "));
}

function settle() {
  return settlePage(page);
}

test("the page draws the default curve with readouts", async () => {
  const rms = await page.textContent("#rms");
  assert.match(rms, /m\/s²/);
  const modes = await page.textContent("#modes");
  assert.match(modes, /1\.594 Hz and 8\.559 Hz/);
  const peaks = await page.textContent("#peaks");
  assert.match(peaks, /Hz/);
  // The paper's 18 m receiver is closer than one axle spacing: flagged.
  assert.equal(await page.isVisible("#validity"), true);
  // the plot is not blank: many distinct colours
  const distinct = await distinctColours(page, "psd-plot");
  assert.ok(distinct > 20, `only ${distinct} colours on the canvas`);
});

test("each of the six sliders redraws the plot and the readouts", async () => {
  for (const key of SLIDERS) {
    const before = { hash: await plotHash(), text: await readouts(), value: await page.inputValue(`#${key}-number`) };
    await page.focus(`#${key}`);
    for (let i = 0; i < 25; i++) await page.keyboard.press("ArrowRight");
    await settle();
    const afterValue = await page.inputValue(`#${key}-number`);
    assert.notEqual(afterValue, before.value, `${key}: number box follows the slider`);
    assert.notEqual(await plotHash(), before.hash, `${key}: plot pixels change`);
    assert.notEqual(await readouts(), before.text, `${key}: readouts change`);
  }
});

test("the validity note follows a and u0", async () => {
  await commit(page, "#a-number", "200");
  await settle();
  await commit(page, "#u0-number", "50");
  await settle();
  assert.equal(await page.isVisible("#validity"), false);
  await commit(page, "#a-number", "10");
  await settle();
  assert.equal(await page.isVisible("#validity"), true);
});

test("bad values show a message at the box and keep the last curve", async () => {
  await page.click("#all-params summary"); // the other parameters sit in a disclosure
  await settle();
  const hash = await plotHash();
  for (const [box, text, pattern] of [
    ["#v-number", "abc", /not a number/],
    ["#damping-number", "-1", /damping/],
    ["#xi1-number", "0", /Suspension damping ξ₁ must be between 0\.01 and 0\.5/],
    ["#rho", "1e12", /Soil density ρ must be between 10⁻¹² and 10⁹ kg\/m³/],
  ]) {
    await commit(page, box, text);
    await settle();
    const id = box.replace("-number", "").replace("#", "");
    const msg = await page.textContent(`#${id}-error`);
    assert.match(msg, pattern, `${box} = ${text}`);
    assert.equal(await page.isVisible(`#${id}-error`), true);
    assert.equal(await page.getAttribute(box, "aria-invalid"), "true");
    assert.equal(await plotHash(), hash, `${box} = ${text}: last good curve kept`);
  }
  // a good value clears the message and redraws
  await commit(page, "#damping-number", "0.002");
  await settle();
  assert.equal(await page.isVisible("#damping-error"), false);
  assert.notEqual(await plotHash(), hash);
});

test("switches change the units and the plot", async () => {
  const hash = await plotHash();
  await page.selectOption("#quantity", "velocity");
  await settle();
  assert.match(await page.textContent("#rms"), / m\/s /);
  await page.selectOption("#scale", "db");
  await settle();
  await page.selectOption("#spectrum", "two-sided-rad");
  await settle();
  assert.notEqual(await plotHash(), hash);
});

test("the plot is drawn at device resolution and follows the window size", async () => {
  // the size of the canvas as drawn (the plot worker's, when it draws the plot)
  const size = () =>
    page.evaluate(async () => {
      const c = document.getElementById("psd-plot");
      const p = await window.groundvibPage.plotPixels();
      return { w: p.width, h: p.height, cw: c.getBoundingClientRect().width, dpr: devicePixelRatio };
    });
  const a = await size();
  assert.equal(a.w, Math.round(a.cw * a.dpr), "canvas pixels = CSS pixels × devicePixelRatio");
  const hash = await plotHash();
  const viewport = page.viewportSize();
  await page.setViewportSize({ width: Math.round(viewport.width * 0.7), height: viewport.height });
  await settle();
  await settle();
  const b = await size();
  assert.ok(b.w < a.w, `canvas shrank with the window (${a.w} -> ${b.w})`);
  assert.notEqual(await plotHash(), hash);
  await page.setViewportSize(viewport);
  await settle();
  await settle();
});

test("crosshair reads frequency and PSD", async () => {
  await page.locator("#psd-overlay").scrollIntoViewIfNeeded();
  const box = await page.locator("#psd-overlay").boundingBox();
  await page.mouse.move(box.x + box.width * 0.4, box.y + box.height * 0.5);
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5, { steps: 4 });
  const text = await page.textContent("#crosshair");
  assert.match(text, /f = [0-9.]+ Hz, PSD = /);
});

test("redraw timings, screenshot, no console errors, no request off the origin", async () => {
  // Time 40 slider-driven redraws at the default 512 frequencies.
  await page.selectOption("#quantity", "acceleration");
  await page.selectOption("#scale", "linear");
  await page.selectOption("#spectrum", "one-sided-hz");
  const times = await stepSlider(page, "v", 40);
  assert.ok(times.length >= 20, `${times.length} redraws measured`);
  const median = medianOf(times);
  await writeFile(figurePath("redraw"), JSON.stringify({ median_ms: median, samples: times.length, times }, null, 1));
  console.log(`redraw median ${median.toFixed(2)} ms over ${times.length} redraws`);
  await commit(page, "#xi1-number", "0.086");
  await commit(page, "#rho", "1982");
  await commit(page, "#a-number", "18");
  await commit(page, "#u0-number", "50");
  await commit(page, "#v-number", "30");
  await settle();
  await screenshot(page, "explorer");
  if (consoleWarnings.length) console.log(`console warnings (not failures): ${consoleWarnings.join(" | ")}`);
  assert.deepEqual(consoleErrors, []);
  assert.deepEqual(offOrigin, []);
  assert.deepEqual(failed, []);
});
