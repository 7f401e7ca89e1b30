// End-to-end test of the explorer's layout on phones and small screens (issue 12), at fixed
// sizes whatever GROUNDVIB_E2E_VIEWPORT says: at 390 × 844 (dpr 3, touch) and 320 px nothing
// overflows sideways and the plot fits the width; with any of the six main sliders in view at
// least 60 % of the main plot's height is on screen at every width from 320 px; touch targets
// are at least 44 px high on a phone; at 1280 × 800 the crosshair readout and the link's note
// are on the first screen. Screenshots: target/e2e/layout-phone*.png, layout-desktop.png.
import { test, after } from "node:test";
import assert from "node:assert/strict";
import { OUT, ROOT, openPage, settle, withEveryPanelRendered } from "./helpers.mjs";

const SLIDERS = ["v", "u0", "xi1", "xi2", "damping", "a"];
const PANELS = ["all-params", "chain", "bands", "distance", "synth", "plot-table-box"];
const sessions = [];

after(async () => {
  for (const s of sessions) await s.close();
});

async function open(options) {
  const s = await openPage(options);
  sessions.push(s);
  return s;
}

async function settleTwice(page) {
  await settle(page);
  await settle(page);
}

/** Open every panel (and load a records file, for the measured-data tables and plots). */
async function openEverything(page) {
  await page.setInputFiles("#measured-file", `${ROOT}tests/data/records/site_synthetic.csv`);
  await page.waitForFunction(() => document.getElementById("measured").dataset.state === "analysed", null, { timeout: 60_000 });
  await page.evaluate((ids) => {
    for (const id of ids) document.getElementById(id).open = true;
  }, PANELS);
  await page.click("#synth-generate");
  await settleTwice(page);
}

/** The page's width against the window's, and the elements that stick out on the right. */
function overflow(page) {
  return withEveryPanelRendered(page, () => page.evaluate(() => {
    const out = [];
    for (const el of document.querySelectorAll("body *")) {
      const r = el.getBoundingClientRect();
      if (r.width === 0 || r.right <= innerWidth + 0.5) continue;
      // inside a box that scrolls sideways on purpose (the wide tables): not the page's overflow
      let p = el.parentElement;
      let scrolls = false;
      for (; p && p !== document.body; p = p.parentElement) {
        if (getComputedStyle(p).overflowX !== "visible" && p.getBoundingClientRect().right <= innerWidth + 0.5) scrolls = true;
      }
      if (!scrolls) out.push(`${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ""}${el.className ? `.${String(el.className).replace(/ /g, ".")}` : ""} to ${Math.round(r.right)} px`);
    }
    return { scrollWidth: document.documentElement.scrollWidth, innerWidth, clientWidth: document.documentElement.clientWidth, out: out.slice(0, 10) };
  }));
}

function assertNoOverflow(o, what) {
  assert.ok(o.scrollWidth <= o.innerWidth, `${what}: the page is ${o.scrollWidth} px wide in a ${o.innerWidth} px window; sticking out: ${o.out.join(", ")}`);
  assert.deepEqual(o.out, [], what);
}

test("a phone (390 × 844, dpr 3) and a 320 px screen: nothing overflows sideways, the plot fits the width", async () => {
  const s = await open({ size: "phone" });
  const { page } = s;
  assert.equal(await page.evaluate(() => innerWidth), 390);
  assert.equal(await page.evaluate(() => devicePixelRatio), 3);
  assertNoOverflow(await overflow(page), "390 px, as opened");
  const plot = await page.locator("#psd-plot").boundingBox();
  assert.ok(plot.x >= 0 && plot.x + plot.width <= 390, `the plot (${plot.x}–${plot.x + plot.width} px) fits the width`);
  assert.ok(plot.width >= 330, `the plot uses the width (${plot.width} px)`);
  await page.screenshot({ path: `${OUT}/layout-phone.png` });
  await openEverything(page);
  assertNoOverflow(await overflow(page), "390 px, every panel open");
  await withEveryPanelRendered(page, () => page.screenshot({ path: `${OUT}/layout-phone-panels.png`, fullPage: true }));
  // spectra after records, and a fit (its result table)
  await page.setInputFiles("#measured-file", `${ROOT}tests/data/records/site_spectra.csv`);
  await page.waitForFunction(() => document.getElementById("measured").dataset.state === "analysed", null, { timeout: 60_000 });
  await page.click("#measured-fit");
  await page.waitForSelector('#measured-fit-result dd[data-key="v_r"]', { timeout: 60_000 });
  await settleTwice(page);
  assertNoOverflow(await overflow(page), "390 px, spectra and a fit");
  await page.check("#mode-rail");
  await settleTwice(page);
  assertNoOverflow(await overflow(page), "390 px, railway mode");
  await page.setViewportSize({ width: 320, height: 640 });
  await settleTwice(page);
  assertNoOverflow(await overflow(page), "320 px, railway mode, every panel open");
  await page.check("#mode-road");
  await settleTwice(page);
  assertNoOverflow(await overflow(page), "320 px, road mode, every panel open");
  const small = await page.locator("#psd-plot").boundingBox();
  assert.ok(small.x >= 0 && small.x + small.width <= 320, "the plot fits 320 px");
  await page.evaluate(() => scrollTo(0, 0));
  await page.screenshot({ path: `${OUT}/layout-phone-320.png` });
  assert.deepEqual(s.consoleErrors, []);
});

test("touch targets on a phone: inputs, buttons, selects, slider thumbs and disclosures at least 44 px high", async () => {
  const s = await open({ size: "phone" });
  const { page } = s;
  await openEverything(page);
  for (const mode of ["road", "rail"]) {
    await page.check(`#mode-${mode}`);
    await settleTwice(page);
    const small = await page.evaluate(() => {
      const visible = (el) => {
        const r = el.getBoundingClientRect();
        const cs = getComputedStyle(el);
        return r.width > 2 && r.height > 2 && cs.visibility !== "hidden" && Number(cs.opacity) > 0 && el.getClientRects().length > 0;
      };
      const bad = [];
      let checked = 0;
      for (const el of document.querySelectorAll("input, button, select, summary, label.file-button, label.dropzone")) {
        if (!visible(el)) continue;
        checked++;
        const h = el.getBoundingClientRect().height;
        // a checkbox, a radio or a file input is hit through its label as well
        const labels = el.labels ? [...el.labels].filter(visible).map((l) => l.getBoundingClientRect().height) : [];
        const target = ["checkbox", "radio", "file"].includes(el.type) ? Math.max(h, ...labels) : h;
        if (target < 44) bad.push(`${el.tagName.toLowerCase()}#${el.id || "?"}${el.type ? `[${el.type}]` : ""}: ${target.toFixed(1)} px`);
      }
      return { bad, checked };
    });
    assert.ok(small.checked > 60, `${small.checked} targets checked`);
    assert.deepEqual(small.bad, [], `${mode} mode: targets under 44 px`);
  }
});

test("focus rings fit inside the panels that skip rendering off screen (their paint is clipped to their padding box)", async () => {
  const s = await open({});
  const { page } = s;
  await openEverything(page);
  const clipped = await page.evaluate(() => {
    // the focus ring of web/style.css: a 3 px outline 2 px outside the element
    const RING = 5;
    const out = [];
    let checked = 0;
    for (const box of document.querySelectorAll(".teach > details[open], #measured")) {
      if (getComputedStyle(box).contentVisibility !== "auto") out.push(`${box.id}: content-visibility is not auto`);
      const b = box.getBoundingClientRect();
      const pad = { left: b.left + box.clientLeft, top: b.top + box.clientTop, right: b.left + box.clientLeft + box.clientWidth, bottom: b.top + box.clientTop + box.clientHeight };
      for (const el of box.querySelectorAll("button, input, select, textarea, summary, a[href], [tabindex], label.file-button")) {
        const r = el.getBoundingClientRect();
        if (r.width === 0 || r.height === 0 || getComputedStyle(el).visibility === "hidden") continue;
        // inside a box that scrolls or clips on its own: its ring is that box's to show
        let inner = false;
        for (let p = el.parentElement; p && p !== box; p = p.parentElement) if (getComputedStyle(p).overflowX !== "visible") inner = true;
        if (inner) continue;
        checked++;
        if (r.left - RING < pad.left - 0.5 || r.right + RING > pad.right + 0.5 || r.top - RING < pad.top - 0.5 || r.bottom + RING > pad.bottom + 0.5) {
          out.push(`${el.tagName.toLowerCase()}#${el.id || "?"} in ${box.id}: ${Math.round(r.left - pad.left)} / ${Math.round(pad.right - r.right)} / ${Math.round(r.top - pad.top)} / ${Math.round(pad.bottom - r.bottom)} px from the left / right / top / bottom`);
        }
      }
    }
    return { out, checked };
  });
  assert.ok(clipped.checked > 20, `${clipped.checked} focusable elements checked`);
  assert.deepEqual(clipped.out, [], "focus rings clipped by a panel's paint containment");
});

test("with any of the six main sliders in view, at least 60 % of the plot's height is on screen, at every width from 320 px", async () => {
  const s = await open({ size: "desktop" });
  const { page } = s;
  const sizes = [
    [320, 568],
    [360, 640],
    [390, 844],
    [600, 900],
    [800, 800],
    [801, 800],
    [1024, 768],
    [1280, 800],
    [1600, 900],
  ];
  for (const [width, height] of sizes) {
    await page.setViewportSize({ width, height });
    await settleTwice(page);
    for (const key of SLIDERS) {
      for (const from of ["top", "bottom", "focus"]) {
        await page.evaluate((f) => scrollTo(0, f === "bottom" ? document.documentElement.scrollHeight : 0), from);
        if (from === "focus") await page.focus(`#${key}`);
        else await page.locator(`#${key}`).scrollIntoViewIfNeeded();
        const r = await page.evaluate((k) => {
          const p = document.getElementById("psd-plot").getBoundingClientRect();
          const sl = document.getElementById(k).getBoundingClientRect();
          const seen = Math.max(0, Math.min(p.bottom, innerHeight) - Math.max(p.top, 0));
          const hit = document.elementFromPoint(sl.left + sl.width / 2, sl.top + sl.height / 2);
          return { plot: seen / p.height, sliderTop: sl.top, sliderBottom: sl.bottom, onTop: hit && hit.id === k, scrollY };
        }, key);
        const what = `${width} × ${height}, slider ${key} (${from})`;
        assert.ok(r.sliderTop >= 0 && r.sliderBottom <= height, `${what}: the slider is on screen (${r.sliderTop}–${r.sliderBottom})`);
        assert.ok(r.onTop, `${what}: the slider is not covered`);
        assert.ok(r.plot >= 0.6, `${what}: ${(100 * r.plot).toFixed(0)} % of the plot on screen (scrolled ${r.scrollY} px)`);
      }
    }
    if (width === 390) {
      await page.locator("#a").scrollIntoViewIfNeeded();
      await page.screenshot({ path: `${OUT}/layout-phone-slider.png` });
    }
  }
});

test("at 1280 × 800 the crosshair readout and the link's note are on the first screen", async () => {
  const s = await open({ size: "desktop", path: "#v=fast&a=-5&f=2000" });
  const { page } = s;
  assert.deepEqual(page.viewportSize(), { width: 1280, height: 800 });
  assert.equal(await page.evaluate(() => scrollY), 0);
  assert.equal(await page.isVisible("#url-note"), true);
  for (const id of ["crosshair", "url-note"]) {
    const b = await page.locator(`#${id}`).boundingBox();
    assert.ok(b.y >= 0 && b.y + b.height <= 800, `#${id} at ${b.y.toFixed(0)}–${(b.y + b.height).toFixed(0)} px`);
  }
  assert.match(await page.textContent("#url-note"), /3 entries of the link could not be used/);
  await page.screenshot({ path: `${OUT}/layout-desktop.png` });
  // and on a phone the crosshair readout is on the first screen too (it sits in the plot)
  const phone = await open({ size: "phone", path: "#v=fast" });
  const c = await phone.page.locator("#crosshair").boundingBox();
  assert.ok(c.y >= 0 && c.y + c.height <= 844, `phone: #crosshair at ${c.y.toFixed(0)} px`);
});
