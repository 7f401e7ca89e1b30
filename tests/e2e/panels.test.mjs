// End-to-end test of the teaching and what-if panels of the built page (dist/) in headless
// Chromium: the chain's stage plots and the wavenumber integrand, one-third-octave bands with
// criteria, pinned curves, the random record and its downloads, the ISO 8608 road preset.
// Writes target/e2e/panels.json (redraw timings with every panel open) and panels.png.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile, writeFile } from "node:fs/promises";
import { commit, figurePath, openPage, canvasHash, distinctColours, screenshot, settle as settlePage, dragSlider, medianOf, stepSlider } from "./helpers.mjs";

const STAGES = ["road", "vehicle", "mass", "load", "halfspace"];

let session, page;

before(async () => {
  session = await openPage();
  page = session.page;
});

after(async () => {
  await session?.close();
});

const settle = () => settlePage(page);

async function open(id) {
  await page.click(`#${id} > summary`);
  await settle();
  await settle();
}

async function moveSlider(key, steps = 10) {
  await page.focus(`#${key}`);
  for (let i = 0; i < steps; i++) await page.keyboard.press("ArrowRight");
  await settle();
}

function legendText() {
  return page.$$eval("#plot-legend li", (lis) => lis.map((li) => li.textContent));
}

test("closed panels draw nothing", async () => {
  for (const id of [...STAGES.map((s) => `chain-${s}`), "integrand", "bands-velocity", "distance-plot"]) {
    assert.ok((await distinctColours(page, id)) <= 1, `${id} is blank while its panel is closed`);
  }
});

test("the chain: five stage plots and the integrand draw, follow the sliders and the picked frequency", async () => {
  await open("chain");
  const hashes = {};
  for (const s of STAGES) {
    const id = `chain-${s}`;
    assert.ok((await distinctColours(page, id)) > 10, `${id} is drawn`);
    const label = await page.getAttribute(`#${id}`, "aria-label");
    assert.match(label, /against frequency/, `${id}: ${label}`);
    hashes[s] = await canvasHash(page, id);
  }
  assert.match(await page.getAttribute("#chain-vehicle", "aria-label"), /coupled modes at 1\.594 Hz and 8\.559 Hz/);
  // f = v/λ on the road stage: at the default 30 m/s, 100 m at 0.3 Hz is off the band, 10 m at 3 Hz, 1 m at 30 Hz
  const v = await page.evaluate(() => window.groundvibExplorer.params().v);
  const road = await page.getAttribute("#chain-road", "aria-label");
  const marks = [...road.matchAll(/λ = ([0-9.]+) m at ([0-9.]+) Hz/g)].map((m) => [Number(m[1]), Number(m[2])]);
  assert.ok(marks.length >= 2, road);
  for (const [l, f] of marks) assert.ok(Math.abs(f / (v / l) - 1) < 1e-3, `λ = ${l} m at ${f} Hz, v = ${v} m/s`);
  assert.ok((await distinctColours(page, "integrand")) > 10);
  assert.match(await page.getAttribute("#integrand", "aria-label"), /f = 8 Hz/);
  assert.match(await page.textContent("#doppler"), /Ω\/\(1 ± v\/v_R\)/);
  // speed changes the road, mass, load stages (β = ω/v) and the integrand
  const integ = await canvasHash(page, "integrand");
  await moveSlider("v");
  for (const s of ["road", "mass", "load"]) {
    assert.notEqual(await canvasHash(page, `chain-${s}`), hashes[s], `${s} follows v`);
  }
  assert.notEqual(await canvasHash(page, "integrand"), integ, "the integrand follows v");
  // damping changes the half-space stage
  const hs = await canvasHash(page, "chain-halfspace");
  await moveSlider("damping");
  assert.notEqual(await canvasHash(page, "chain-halfspace"), hs, "half-space follows D");
  // the picked frequency: number box
  const before = await canvasHash(page, "integrand");
  await commit(page, "#pick-hz", "20");
  await settle();
  assert.notEqual(await canvasHash(page, "integrand"), before);
  assert.match(await page.getAttribute("#integrand", "aria-label"), /f = 20 Hz/);
  // a bad value is reported and keeps the plot
  const kept = await canvasHash(page, "integrand");
  await commit(page, "#pick-hz", "abc");
  await settle();
  assert.equal(await page.isVisible("#pick-error"), true);
  assert.equal(await canvasHash(page, "integrand"), kept);
  // and a click on the main plot picks a frequency
  await page.locator("#psd-overlay").scrollIntoViewIfNeeded();
  const box = await page.locator("#psd-overlay").boundingBox();
  await page.mouse.click(box.x + box.width * 0.55, box.y + box.height * 0.5);
  await settle();
  const picked = Number(await page.inputValue("#pick-hz"));
  assert.ok(picked > 0.5 && picked < 100, `picked ${picked} Hz`);
  assert.equal(await page.isVisible("#pick-error"), false);
  assert.match(await page.getAttribute("#integrand", "aria-label"), new RegExp(`f = ${String(picked).replace(".", "\\.")} Hz`));
});

test("bands: bars, table consistent with the overall RMS, dB values, criteria overlay and text", async () => {
  await open("bands");
  assert.ok((await distinctColours(page, "bands-acceleration")) > 5);
  const rows = await page.$$eval("#band-table tbody tr", (trs) =>
    trs.map((tr) => {
      const cell = (k) => Number(tr.querySelector(`td[data-key="${k}"]`).textContent);
      // the velocity in µm/s, as criteria quote it
      return { f: Number(tr.querySelector("th").textContent), a: cell("acceleration_rms"), v: cell("velocity_rms") * 1e-6, db: cell("level_db"), vdb: cell("vdb") };
    }),
  );
  assert.ok(rows.length >= 15, `${rows.length} bands`);
  // the bands whose centres lie in the plotted 0.5–100 Hz, as the summary's and `groundvib bands`
  assert.equal(rows[0].f, 0.5);
  assert.equal(rows[rows.length - 1].f, 100);
  for (const r of rows) {
    assert.ok(Math.abs(r.db - 20 * Math.log10(r.v / 1e-9)) < 0.06, `${r.f} Hz: ${r.db} dB re 1 nm/s`);
    assert.ok(Math.abs(r.vdb - 20 * Math.log10(r.v / 2.54e-8)) < 0.06, `${r.f} Hz: ${r.vdb} VdB`);
  }
  // the band mean squares add up to the RMS over the bands' union (shown)
  const sum = Math.sqrt(rows.reduce((s, r) => s + r.a * r.a, 0));
  const total = Number(await page.getAttribute("#bands-total", "data-acceleration-rms"));
  assert.ok(Math.abs(sum / total - 1) < 2e-3, `sum of bands ${sum} vs total ${total}`);
  const shownTotal = Number((await page.textContent("#bands-total")).match(/acceleration RMS ([0-9.e+-]+) m\/s²/)[1]);
  assert.ok(Math.abs(shownTotal / total - 1) < 1e-3);
  // criteria: nothing is ticked but what the link says; two ticked give two text lines and
  // go into the link
  assert.deepEqual(await page.$$eval("#criteria-list input:checked", (b) => b.map((x) => x.value)), []);
  assert.equal(await page.$$eval("#criteria-result li", (lis) => lis.length), 0);
  await page.check("#criterion-iso-perception");
  await page.check("#criterion-fta-cat1");
  await settle();
  await page.waitForFunction(() => document.querySelectorAll("#criteria-result li").length === 2, null, { timeout: 20000 });
  assert.match(await page.evaluate(() => location.hash), /criteria=iso-perception,fta-cat1/);
  const lines = await page.$$eval("#criteria-result li", (lis) => lis.map((li) => li.textContent));
  assert.equal(lines.length, 2, lines.join(" | "));
  assert.match(lines.join(" "), /overall level [0-9.]+ VdB is [0-9.]+ dB (above|below)/);
  assert.match(await page.textContent("#criteria-list"), /FTA Transit Noise and Vibration Impact Assessment Manual/);
  const vel = await canvasHash(page, "bands-velocity");
  await page.check("#criterion-vc-a");
  await settle();
  assert.notEqual(await canvasHash(page, "bands-velocity"), vel, "a criterion curve is drawn");
  assert.match(await page.getAttribute("#bands-velocity", "aria-label"), /VC-A/);
  // the exports: the velocity chart under a title line and the conditions, the table with
  // the verdicts
  const [png] = await Promise.all([page.waitForEvent("download"), page.click("#bands-png")]);
  assert.equal(png.suggestedFilename(), "groundvib-bands.png");
  const bytes = await readFile(await png.path());
  assert.equal(bytes.subarray(12, 16).toString("ascii"), "IHDR");
  const box = await page.evaluate(() => {
    const c = document.getElementById("bands-velocity");
    return { w: c.width, h: c.height, scale: c.width / c.getBoundingClientRect().width };
  });
  assert.equal(bytes.readUInt32BE(16), box.w);
  assert.equal(bytes.readUInt32BE(20), box.h + Math.round(40 * box.scale), "the chart under its caption band");
  const [csv] = await Promise.all([page.waitForEvent("download"), page.click("#bands-csv")]);
  assert.equal(csv.suggestedFilename(), "groundvib-bands.csv");
  const text = (await readFile(await csv.path())).toString("utf8").trim().split("\n");
  assert.match(text[1], /^# distance a = [\d.]+ m; speed v = /);
  const header = text.indexOf("center_hz,lo_hz,hi_hz,acceleration_rms_m_s2,velocity_rms_m_s,level_db_re_1nm_s,vdb_re_1uin_s");
  assert.ok(header > 0);
  const csvRows = text.filter((l, i) => i > header && !l.startsWith("#"));
  assert.equal(csvRows.length, rows.length, "one row per band of the table");
  assert.ok(Math.abs(Number(csvRows[5].split(",")[4]) / rows[5].v - 1) < 1e-3, "the table's velocity");
  assert.equal(text.filter((l) => l.startsWith("# criterion")).length, 3, "the three ticked criteria's verdicts");
  assert.match(text.find((l) => l.startsWith("# criterion vc-a")), /dB (above|below) the limit/);
  const acc = await canvasHash(page, "bands-acceleration");
  await moveSlider("a");
  assert.notEqual(await canvasHash(page, "bands-acceleration"), acc, "bars follow the distance");
});

test("criteria under headings by group; the verdict says the model's level is a long-term average, the criteria are for events", async () => {
  const groups = await page.$$eval("#criteria-list h3", (hs) =>
    hs.map((h) => ({ name: h.textContent, ids: [...document.querySelectorAll(`ul[aria-labelledby="${h.id}"] input`)].map((i) => i.id) })),
  );
  assert.ok(groups.length >= 2, JSON.stringify(groups));
  const criteria = await page.evaluate(async () => (await (await import("./core/wasm.js")).loadWasm()).criteria());
  const grouped = criteria.some((c) => c.group);
  for (const c of criteria) {
    const g = groups.find((x) => x.ids.includes(`criterion-${c.id}`));
    assert.ok(g, `${c.id} under a heading`);
    if (grouped) assert.equal(g.name, c.group, c.id);
    else assert.match(g.name, c.shape === "overall" ? /^Overall levels/ : /^Band curves/, c.id);
  }
  assert.equal(groups.reduce((n, g) => n + g.ids.length, 0), criteria.length, "each criterion once");
  const caveat = await page.textContent("#criteria-caveat");
  assert.match(caveat, /long-term-average RMS/);
  assert.match(caveat, /FTA and ISO state for events/);
  // no developer text on the page ("a later version")
  assert.doesNotMatch(caveat, /later version/);
  assert.match(caveat, /does not clear an event/);
  assert.equal(await page.isVisible("#criteria-caveat"), true, "beside the verdict");
});

test("pins: up to six in the legend with what differs, kept across a quantity switch, cleared", async () => {
  await commit(page, "#v-number", "30");
  await commit(page, "#damping-number", "0.00146");
  await settle();
  await page.click("#pin");
  await settle();
  await commit(page, "#v-number", "20");
  await settle();
  let legend = await legendText();
  assert.equal(legend.length, 2, legend.join(" | "));
  assert.match(legend[1], /pin 1: v = 30 m\/s/);
  await page.click("#pin");
  await commit(page, "#damping-number", "0.003");
  await settle();
  legend = await legendText();
  assert.match(legend[1], /pin 1: v = 30 m\/s, D = 0\.00146 s/);
  assert.match(legend[2], /pin 2: D = 0\.00146 s/);
  // the pins beside the chain's stages and the distance curve
  const chainWasOpen = await page.evaluate(() => document.getElementById("chain").open);
  await page.evaluate(() => (document.getElementById("chain").open = true));
  await page.waitForFunction(() => /; 2 pinned curves beside it/.test(document.getElementById("chain-road").getAttribute("aria-label") || ""));
  await page.evaluate((c) => (document.getElementById("chain").open = c), chainWasOpen);
  await settle();
  // dragging still redraws with pins
  const h = await canvasHash(page);
  await moveSlider("a", 5);
  assert.notEqual(await canvasHash(page), h);
  // a quantity switch recomputes the pins in the new unit
  const h2 = await canvasHash(page);
  await page.selectOption("#quantity", "velocity");
  await settle();
  assert.notEqual(await canvasHash(page), h2);
  assert.equal((await legendText()).filter((t) => t.startsWith("pin")).length, 2);
  await page.selectOption("#quantity", "acceleration");
  for (let i = 0; i < 4; i++) await page.click("#pin");
  await settle();
  assert.equal(await page.isDisabled("#pin"), true, "six pins at most");
  assert.equal((await legendText()).filter((t) => t.startsWith("pin")).length, 6);
  await page.click("#clear-pins");
  await settle();
  assert.equal(await page.isVisible("#plot-legend"), false);
  assert.equal(await page.isDisabled("#clear-pins"), true);
});

test("random record: plot, Welch overlay, CSV and WAV downloads parse back", async () => {
  await open("synth");
  await page.fill("#synth-seed", "7");
  await page.fill("#synth-duration", "20");
  await page.fill("#synth-rate", "256");
  const main = await canvasHash(page);
  await page.click("#synth-generate");
  await settle();
  assert.ok((await distinctColours(page, "synth-record")) > 5);
  assert.match(await page.getAttribute("#synth-record", "aria-label"), /seed 7/);
  assert.match(await page.textContent("#synth-status"), /5120 samples at 256 Hz/);
  assert.notEqual(await canvasHash(page), main, "the Welch PSD is on the main plot");
  assert.match((await legendText()).join(" | "), /random record \(seed 7\): Welch PSD/);
  const [csv] = await Promise.all([page.waitForEvent("download"), page.click("#synth-csv")]);
  const text = await readFile(await csv.path(), "utf8");
  const lines = text.trim().split("\n");
  assert.equal(lines[0], "time_s,acceleration [m/s^2]");
  assert.equal(lines.length - 1, 20 * 256);
  const xs = lines.slice(1).map((l) => Number(l.split(",")[1]));
  assert.ok(xs.every(Number.isFinite));
  assert.equal(Number(lines[2].split(",")[0]), 1 / 256);
  const rms = Math.sqrt(xs.reduce((s, x) => s + x * x, 0) / xs.length);
  const shownRms = Number((await page.textContent("#synth-status")).match(/RMS ([0-9.e+-]+) /)[1]);
  assert.ok(Math.abs(rms / shownRms - 1) < 1e-3, `CSV RMS ${rms} vs shown ${shownRms}`);
  const [wav] = await Promise.all([page.waitForEvent("download"), page.click("#synth-wav")]);
  const bytes = await readFile(await wav.path());
  assert.equal(bytes.subarray(0, 4).toString("latin1"), "RIFF");
  assert.equal(bytes.subarray(8, 12).toString("latin1"), "WAVE");
  assert.match(await page.textContent("#synth-wav-note"), /w × [0-9.]+e-?[0-9]+ m\/s²/);
  // the Welch estimate in words, and its 95 % χ² band on the main plot
  assert.match(await page.textContent("#synth-status"), /1024-sample segments \(resolution 0\.25 Hz\), 9 averages at half overlap/);
  assert.match((await legendText()).join(" | "), /Welch estimate's 95 % χ² band, upper edge \(ν = [0-9.]+\)/);
  // a shorter segment: 39 averages of 256 samples, 1 Hz bins; ν by Percival & Walden's eq. 292b
  // with the Hann window's half-overlap correlation (1/6)²
  await page.fill("#synth-segment", "256");
  await page.press("#synth-segment", "Enter");
  await page.click("#synth-generate");
  await settle();
  const status = await page.textContent("#synth-status");
  assert.match(status, /256-sample segments \(resolution 1 Hz\), 39 averages/, status);
  const nu = Number(status.match(/ν = ([0-9.]+) degrees of freedom/)[1]);
  const want = 78 / (1 + 2 * (1 - 1 / 39) / 36);
  assert.ok(Math.abs(nu / want - 1) < 1e-3, `ν ${nu} against ${want}`);
  // χ²(ν)/ν quantiles for ν ≈ 74: about 0.70 and 1.35
  const [lo, hi] = status.match(/within ([0-9.]+) to ([0-9.]+) times the curve/).slice(1).map(Number);
  assert.ok(lo > 0.66 && lo < 0.74 && hi > 1.3 && hi < 1.4, `${lo} ${hi}`);
  // a segment the box refuses
  await page.fill("#synth-segment", "4");
  await page.press("#synth-segment", "Enter");
  assert.match(await page.textContent("#synth-segment-error"), /Welch segment/);
  await page.fill("#synth-segment", "1024");
  await page.press("#synth-segment", "Enter");
  // hiding the overlay (by keyboard: on a phone the sticky plot may cover a pointer's target)
  await page.focus("#synth-overlay");
  await page.keyboard.press("Space");
  assert.equal(await page.isChecked("#synth-overlay"), false);
  await settle();
  assert.doesNotMatch((await legendText()).join(" | "), /random record|χ² band/);
});

test("band RMS against distance: drawn when opened, decays, marks u0 and follows the sliders after a pause", async () => {
  assert.ok((await distinctColours(page, "distance-plot")) <= 1, "blank while closed");
  await page.click("#distance > summary");
  await page.waitForFunction(() => /against distance/.test(document.getElementById("distance-text").textContent));
  assert.ok((await distinctColours(page, "distance-plot")) > 10, "drawn");
  const label = await page.getAttribute("#distance-plot", "aria-label");
  const m = label.match(/: ([0-9.e+-]+) \S+ at ([0-9.]+) m, ([0-9.e+-]+) \S+ at ([0-9.]+) m; geometric spreading alone \(an undamped road 1000 m long\), from ([0-9.e+-]+) \S+ at ([0-9.]+) m, would give ([0-9.e+-]+) \S+ at ([0-9.]+) m; the model holds for a at least u0 = 50 m/);
  assert.ok(m, label);
  assert.ok(Number(m[1]) > 3 * Number(m[3]), `decays from ${m[1]} at ${m[2]} m to ${m[3]} at ${m[4]} m`);
  // the spreading-only reference through the curve at 5 m: √(asinh(L/2a)/asinh(L/2a0)), L = 1 km,
  // below the damped curve's fall (material damping adds to the spreading)
  assert.equal(Number(m[6]), 5, "the reference starts from the curve's first point, 5 m");
  const want = Number(m[5]) * Math.sqrt(Math.asinh(1000 / (2 * Number(m[8]))) / Math.asinh(1000 / (2 * Number(m[6]))));
  assert.ok(Math.abs(Number(m[7]) / want - 1) < 2e-3, `spreading alone ${m[7]} against ${want}`);
  assert.ok(Number(m[7]) > Number(m[3]), "the damped road falls faster than spreading alone");
  // a pin's curve beside it
  await page.click("#pin");
  await page.waitForFunction(() => /; 1 pinned curve beside it/.test(document.getElementById("distance-plot").getAttribute("aria-label") || ""));
  await page.click("#clear-pins");
  await settle();
  // a slider change redraws the distance plot once the sliders pause
  const h = await canvasHash(page, "distance-plot");
  const before = await page.evaluate(() => performance.getEntriesByName("distance").length);
  await moveSlider("v", 5);
  await page.waitForFunction((n) => performance.getEntriesByName("distance").length > n, before);
  await settle();
  // A distance draw scheduled before the slider moved (by the panel's opening) may be the one
  // counted above: wait for the one after the pause too.
  for (let i = 0; i < 20 && (await canvasHash(page, "distance-plot")) === h; i++) await page.waitForTimeout(100);
  assert.notEqual(await canvasHash(page, "distance-plot"), h, "redrawn for the new speed");
  const times = await page.evaluate(() => performance.getEntriesByName("distance").map((e) => e.duration));
  await writeFile(figurePath("distance"), JSON.stringify({ note: "distance plot: 14 distances x 48 frequencies, drawn after the sliders pause", times }, null, 1));
  console.log(`distance plot: ${times.map((t) => t.toFixed(1)).join(", ")} ms`);
  await page.click("#distance > summary");
});

test("more receivers: the model at extra distances joins the plot and the legend", async () => {
  const h = await canvasHash(page);
  await page.fill("#receivers", "50, 118");
  await page.press("#receivers", "Enter");
  await settle();
  const legend = await legendText();
  assert.ok(legend.some((l) => l.includes("receiver at 50 m")), legend.join(" | "));
  assert.ok(legend.some((l) => l.includes("receiver at 118 m")), legend.join(" | "));
  assert.notEqual(await canvasHash(page), h, "the receivers are drawn");
  // bad entries name themselves and keep the previous receivers
  for (const [text, re] of [["50, x", /not a distance/], ["-5", /A receiver's distance must be between 10⁻⁶ and 10⁹ m/], ["1, 2, 3, 4, 5", /at most 4/]]) {
    await page.fill("#receivers", text);
    await page.press("#receivers", "Enter");
    await page.waitForFunction(() => !document.getElementById("receivers-error").hidden);
    assert.match(await page.textContent("#receivers-error"), re, text);
    assert.equal(await page.getAttribute("#receivers", "aria-invalid"), "true");
  }
  await settle();
  assert.ok((await legendText()).some((l) => l.includes("receiver at 118 m")), "previous receivers kept");
  await page.fill("#receivers", "");
  await page.press("#receivers", "Enter");
  await settle();
  assert.equal(await page.isVisible("#receivers-error"), false);
  assert.ok(!(await legendText()).some((l) => l.includes("receiver")), "receivers removed");
});

test("ISO 8608 road class preset sets s_y0, n and gamma0", async () => {
  const h = await canvasHash(page);
  await page.selectOption("#road-class", "C");
  await settle();
  const sy0 = Number(await page.getAttribute("#s_y0", "data-value")); // exact (the box shows 4 digits)
  assert.equal(Number(await page.inputValue("#s_y0")), Number(sy0.toPrecision(4)), "the box shows 4 significant digits");
  assert.ok(Math.abs(sy0 / (16 * 5.0265e-7) - 1) < 1e-4, `s_y0 = ${sy0}`);
  assert.equal(await page.inputValue("#n"), "2");
  assert.equal(await page.inputValue("#gamma0"), "1");
  assert.match(await page.textContent("#road-source"), /ISO 8608:1995 class mean/);
  assert.notEqual(await canvasHash(page), h);
  await page.selectOption("#road-class", "paper");
  await settle();
  assert.equal(Number(await page.inputValue("#s_y0")), 0.318e-6);
  assert.equal(Number(await page.getAttribute("#s_y0", "data-value")), 0.318e-6);
});

test("redraw with every panel open, screenshot, no console errors, no request off the origin", async () => {
  for (const id of ["chain", "bands", "synth"]) {
    assert.equal(await page.evaluate((id) => document.getElementById(id).open, id), true, `${id} open`);
  }
  await page.click("#pin");
  await page.check("#synth-overlay");
  const times = await stepSlider(page, "v", 30);
  assert.ok(times.length >= 15, `${times.length} redraws measured`);
  const median = medianOf(times);
  // The same while the v slider is dragged by the mouse (half the main curve's frequencies).
  const drag = await dragSlider(page, "v");
  assert.equal(drag.during, 256);
  assert.equal(drag.after, 512);
  const dragMedian = medianOf(drag.times);
  await writeFile(
    figurePath("panels"),
    JSON.stringify(
      {
        note: "redraw (compute + draw) with the chain, bands and record panels open, one pin and the record overlay",
        median_ms: median,
        samples: times.length,
        times,
        drag_median_ms: dragMedian,
        drag_times: drag.times,
      },
      null,
      1,
    ),
  );
  console.log(`redraw with all panels open: median ${median.toFixed(2)} ms over ${times.length} redraws; dragging ${dragMedian.toFixed(2)} ms`);
  await screenshot(page, "panels");
  if (session.consoleWarnings.length) console.log(`console warnings (not failures): ${session.consoleWarnings.join(" | ")}`);
  assert.deepEqual(session.consoleErrors, []);
  assert.deepEqual(session.offOrigin, []);
  assert.deepEqual(session.failed, []);
});
