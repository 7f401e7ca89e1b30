// End-to-end test of the decision panels of the built page (dist/, issue 14): the time
// statistics against `groundvib stats` for the same state, the duration box's rule, the PPV
// beside DIN 4150-3; criteria solved in a worker and applied to the slider; traffic as
// counted; the one-page summary.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile, writeFile } from "node:fs/promises";
import { ROOT, commit, openPage, distinctColours, settle, cli, runJson as run } from "./helpers.mjs";

let session, page;

before(async () => {
  session = await openPage();
  page = session.page;
});

after(async () => {
  await session?.close();
});

/** Wait until the time statistics show the expected maximum for `duration` s. */
async function waitStats(duration, quantity = "velocity") {
  await page.waitForFunction(
    ([d, q]) => {
      const v = document.querySelector("#ts-values").dataset;
      return v.duration === String(d) && v.quantity === q;
    },
    [duration, quantity],
    { timeout: 20000 },
  );
}

test("time statistics: the page's values equal groundvib stats for the same state", async () => {
  await commit(page, "#v-number", "25");
  await page.selectOption("#quantity", "velocity");
  await settle(page);
  await page.click("#timestats > summary");
  await commit(page, "#ts-duration", "120");
  await waitStats(120);
  const shown = await page.evaluate(async () => {
    // the engine's statistics of the state as drawn, asked of the panel's worker again
    const r = await window.groundvibPage.timeStats(120);
    return { r, expectedMax: Number(document.querySelector("#ts-values").dataset.expectedMax) };
  });
  assert.equal(shown.r.expected_max, shown.expectedMax, "the panel shows what the binding computed");
  assert.ok((await distinctColours(page, "ts-plot")) > 5, "the exceedance plot is drawn");
  assert.match(await page.getAttribute("#ts-plot", "aria-label"), /Probability that the velocity exceeds a level/);
  const values = await page.textContent("#ts-values");
  for (const word of ["m/s", "Hz", "Peak factor", "Vanmarcke", "Irregularity"]) assert.ok(values.includes(word), `${word} in ${values}`);
  const bin = await cli();
  if (!bin) {
    console.log("groundvib CLI not built: the comparison with `groundvib stats` is skipped");
    return;
  }
  const out = run(bin, ["stats", "--set", "v=25", "--quantity", "velocity", "--duration", "120", "--fmin", "0.5", "--fmax", "100"]);
  for (const k of ["rms", "zero_upcrossing_rate_hz", "maxima_rate_hz", "irregularity_factor", "bandwidth_vanmarcke", "expected_max", "expected_max_sd", "peak_factor"]) {
    const rel = Math.abs(shown.r[k] / out[k] - 1);
    assert.ok(rel < 1e-6, `${k}: page ${shown.r[k]}, CLI ${out[k]} (relative ${rel})`);
  }
});

test("time statistics: the PPV beside DIN 4150-3 at the dominant frequency", async () => {
  const p = await page.evaluate(() => {
    const el = document.getElementById("ts-ppv-text");
    return { hidden: document.getElementById("ts-ppv").hidden, ppv: Number(el.dataset.ppv), f: Number(el.dataset.dominantHz), text: el.textContent };
  });
  assert.equal(p.hidden, false);
  const abs = await page.evaluate(() => Number(document.querySelector("#ts-values").dataset.expectedAbsMax));
  assert.ok(Math.abs(p.ppv / (abs * 1e3) - 1) < 1e-12, "PPV = E[max|v|] in mm/s");
  assert.match(p.text, /dominant frequency/);
  const caption = await page.textContent("#ts-din caption");
  assert.match(caption, /as commonly reproduced from DIN 4150-3 Table 1; check against the standard/);
  // the dwellings' guide value at the dominant frequency, by the table's interpolation
  const f = p.f;
  const want = f <= 10 ? 5 : f <= 50 ? 5 + (10 * (f - 10)) / 40 : f <= 100 ? 15 + (5 * (f - 50)) / 50 : 20;
  const rows = await page.$$eval("#ts-din tbody tr", (trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent)));
  assert.equal(rows.length, 3);
  assert.match(rows[1][0], /Line 2: dwellings/);
  assert.ok(Math.abs(parseFloat(rows[1][1]) / want - 1) < 1e-3, `${rows[1][1]} vs ${want} mm/s at ${f} Hz`);
  // acceleration: no PPV, a hint instead
  await page.selectOption("#quantity", "acceleration");
  await page.waitForFunction(() => document.getElementById("ts-ppv").hidden && !document.getElementById("ts-ppv-hint").hidden, null, { timeout: 20000 });
  assert.match(await page.textContent("#ts-values"), /m\/s²/);
});

test("time statistics: a bad duration is named in plain words and changes nothing", async () => {
  const before = await page.evaluate(() => document.querySelector("#ts-values").dataset.expectedMax);
  await commit(page, "#ts-duration", "-3");
  assert.equal(await page.getAttribute("#ts-duration", "aria-invalid"), "true");
  assert.match(await page.textContent("#ts-duration-error"), /The duration must be more than 0 s/);
  await commit(page, "#ts-duration", "0.001");
  await page.waitForFunction(() => !document.getElementById("ts-duration-error").hidden, null, { timeout: 10000 });
  assert.match(await page.textContent("#ts-duration-error"), /zero up-crossings/);
  assert.equal(await page.evaluate(() => document.querySelector("#ts-values").dataset.expectedMax), before, "the values stay");
  const key = await page.evaluate(async () => {
    try {
      await window.groundvibPage.timeStats(NaN);
      return null;
    } catch (e) {
      return e.key;
    }
  });
  assert.equal(key, "duration_s");
  await commit(page, "#ts-duration", "60");
  await waitStats(60, "acceleration");
  assert.equal(await page.getAttribute("#ts-duration", "aria-invalid"), null);
  // the open panel fits the width (phone size too)
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
  assert.ok(overflow <= 0, `the page is ${overflow} px wider than the screen`);
  assert.deepEqual(session.consoleErrors, []);
  assert.deepEqual(session.offOrigin, []);
  assert.deepEqual(await session.cspViolations(), []);
});

/** Solve in the worker; resolves to the result's dataset once an answer is shown. */
async function solveFor(criterion, variable) {
  await page.selectOption("#solve-criterion", criterion);
  await page.selectOption("#solve-for", variable);
  await page.click("#solve-run");
  await page.waitForFunction(() => document.getElementById("solve-result").dataset.status, null, { timeout: 60000 });
  return page.evaluate(() => ({ ...document.getElementById("solve-result").dataset, text: document.getElementById("solve-result").textContent }));
}

test("solve: the smallest distance for VC-E, in a worker; Apply sets the slider and the worst band's margin is then 0 dB", async () => {
  await commit(page, "#v-number", "30");
  await commit(page, "#u0-number", "5");
  await page.selectOption("#quantity", "velocity");
  await settle(page);
  await page.click("#timestats > summary"); // closed: its own computation is not the solver's
  await page.click("#bands > summary");
  await page.check("#criterion-vc-e");
  await settle(page);
  await page.waitForTimeout(300);
  // long tasks on the page's thread while the worker solves
  await page.evaluate(() => {
    window.__long = [];
    new PerformanceObserver((l) => window.__long.push(...l.getEntries().map((e) => [e.startTime, e.duration]))).observe({ type: "longtask" });
  });
  await page.selectOption("#solve-criterion", "vc-e");
  await page.selectOption("#solve-for", "distance");
  await page.click("#solve-run");
  assert.equal(await page.textContent("#solve-status"), "Solving…");
  assert.equal(await page.getAttribute("#solve-status", "aria-live"), "polite");
  await page.waitForFunction(() => document.getElementById("solve-result").dataset.status, null, { timeout: 60000 });
  // the page's own drawings (performance.measure spans: redraw, panels) are not the solver's
  const long = await page.evaluate(() => {
    const spans = performance.getEntriesByType("measure").map((m) => [m.startTime, m.startTime + m.duration]);
    return window.__long.filter(([t, d]) => !spans.some(([a, b]) => t < b + 5 && t + d > a - 5)).map(([, d]) => d);
  });
  assert.ok(long.every((d) => d <= 50), `the page's thread was blocked outside its drawings: ${long.join(", ")} ms`);
  const r = await page.evaluate(() => ({ ...document.getElementById("solve-result").dataset, text: document.getElementById("solve-result").textContent }));
  assert.equal(r.status, "solved", r.text);
  assert.match(r.text, /smallest distance that meets it is [\d.]+ m/);
  assert.match(r.text, /monotone/);
  const a = Number(r.value);
  const bin = await cli();
  if (bin) {
    const out = run(bin, ["solve", "--criterion", "vc-e", "--for", "a", "--set", "u0=5", "--set", "v=30", "--fmin", "0.5", "--fmax", "100"]);
    assert.ok(Math.abs(a / out.value - 1) < 1e-3, `page ${a} m, CLI ${out.value} m`);
  }
  await page.click("#solve-apply");
  await settle(page);
  await settle(page);
  assert.equal(await page.evaluate(() => window.groundvibExplorer.params().a), a, "the model's a is the solved value");
  assert.equal(await page.inputValue("#a-number"), String(Number(a.toPrecision(4))));
  const li = await page.$$eval("#criteria-result li", (lis) => lis.map((l) => l.textContent).find((t) => t.startsWith("VC-E")));
  const shown = Number(li.match(/is ([\d.]+) dB/)[1]);
  assert.ok(shown <= 0.05, `the margin shown: ${li}`);
  const margin = await page.evaluate(async () => {
    // The engine's own report of the state as drawn (the bands panel draws in a worker).
    const r = await window.groundvibPage.report(["vc-e"], 60);
    return r.criteria[0].margin_db;
  });
  assert.ok(Math.abs(margin) <= 0.05, `worst-band margin after Apply: ${margin} dB`);
});

test("solve: the largest flow; a newer request overtakes an older one; a changed state makes the answer stale", async () => {
  // two requests: only the second one's answer is shown
  await page.selectOption("#solve-for", "speed");
  await page.selectOption("#solve-criterion", "iso-perception");
  await page.click("#solve-run");
  const r = await solveFor("vc-e", "flow");
  assert.equal(r.criterion, "vc-e");
  assert.equal(r.status, "solved", r.text);
  assert.match(r.text, /largest flow that meets it is [\d.]+ vehicles\/h \(mean axle spacing u₀ = [\d.]+ m with 2 axles/);
  await page.click("#solve-apply");
  await settle(page);
  await settle(page);
  const u0 = await page.evaluate(() => window.groundvibExplorer.params().u0);
  assert.ok(Math.abs(u0 / Number(r.setU0) - 1) < 1e-12, `u0 ${u0} vs ${r.setU0}`);
  // the answer went with the apply; a new one goes stale when the parameters change
  await solveFor("vc-e", "speed");
  assert.equal(await page.isVisible("#solve-apply"), true);
  await commit(page, "#xi1-number", "0.2");
  await settle(page);
  assert.equal(await page.isVisible("#solve-apply"), false);
  assert.match(await page.textContent("#solve-status"), /solve again/);
  assert.deepEqual(session.consoleErrors, []);
  assert.deepEqual(session.offOrigin, []);
  assert.deepEqual(await session.cspViolations(), []);
});

/** Click `selector` and read the download it makes: {name, bytes}. */
async function download(selector) {
  const [d] = await Promise.all([page.waitForEvent("download"), page.click(selector)]);
  return { name: d.suggestedFilename(), bytes: await readFile(await d.path()) };
}

test("traffic as counted: flow, axles and km/h beside u0 and v, in the link and the JSON export", async () => {
  await page.click("#reset");
  await settle(page);
  await settle(page);
  assert.equal(await page.inputValue("#flow"), "1080", "30 m/s · 3600/(50 m · 2)");
  assert.equal(await page.inputValue("#axles"), "2");
  assert.equal(await page.inputValue("#speed-kmh"), "108");
  await commit(page, "#flow", "2000");
  await settle(page);
  assert.equal(await page.evaluate(() => window.groundvibExplorer.params().u0), 27, "u0 = 30·3600/(2000·2)");
  assert.equal(await page.inputValue("#u0-number"), "27");
  // more axles per vehicle, the same counted flow: u0 follows
  await commit(page, "#axles", "3");
  await settle(page);
  assert.equal(await page.evaluate(() => window.groundvibExplorer.params().u0), 18);
  assert.equal(await page.inputValue("#flow"), "2000");
  await commit(page, "#speed-kmh", "72");
  await settle(page);
  assert.equal(await page.evaluate(() => window.groundvibExplorer.params().v), 20);
  assert.equal(await page.inputValue("#v-number"), "20");
  assert.equal(await page.inputValue("#flow"), "1333", "the flow follows v at the same u0");
  assert.match(await page.textContent("#traffic-note"), /u₀ = v·3600\/\(flow·axles\)/);
  // the u0 slider moves: the flow is derived again
  await commit(page, "#u0-number", "36");
  await settle(page);
  assert.equal(await page.inputValue("#flow"), String(Number(((20 * 3600) / (36 * 3)).toPrecision(4))));
  // the link
  const hash = await page.evaluate(() => location.hash);
  assert.match(hash, /(^#|&)axles=3(&|$)/, hash);
  assert.match(hash, /u0=36/);
  // bad entries, in plain words with the unit
  await commit(page, "#flow", "-5");
  assert.match(await page.textContent("#flow-error"), /The flow must be more than 0 vehicles per hour/);
  await commit(page, "#axles", "2.5");
  assert.match(await page.textContent("#axles-error"), /Axles per vehicle must be a whole number between 1 and 100/);
  await commit(page, "#speed-kmh", "1000");
  assert.match(await page.textContent("#speed-kmh-error"), /The speed must be between 7.2 and 288 km\/h/);
  await page.keyboard.press("Escape");
  await page.evaluate(() => document.activeElement.blur());
  assert.equal(await page.evaluate(() => window.groundvibExplorer.params().u0), 36, "nothing changed");
  // the JSON export: the view's traffic, and the CLI reads the file
  const { bytes } = await download("#export-json");
  const obj = JSON.parse(bytes.toString("utf8"));
  assert.equal(obj.u0, 36);
  assert.equal(obj.v, 20);
  assert.deepEqual(obj.view.traffic, { flow_veh_h: (20 * 3600) / (36 * 3), axles: 3, speed_kmh: 72 });
  const bin = await cli();
  if (bin) {
    const file = `${ROOT}target/e2e/traffic-export.json`;
    await writeFile(file, bytes);
    const out = run(bin, ["stats", "--params", file, "--quantity", "velocity"]);
    const viaFlow = run(bin, ["stats", "--set", "v=20", "--flow", String((20 * 3600) / (36 * 3)), "--axles", "3", "--quantity", "velocity"]);
    assert.ok(Math.abs(out.rms / viaFlow.rms - 1) < 1e-9, "the file's u0 and v are the CLI's --flow/--axles");
  }
  // a link with the axles, opened in another tab
  const other = await session.open(`#axles=4&v=20`);
  assert.equal(await other.inputValue("#axles"), "4");
  assert.equal(await other.inputValue("#flow"), String((20 * 3600) / (50 * 4)));
  await other.close();
  const bad = await session.open(`#axles=0`);
  assert.match(await bad.textContent("#url-note"), /axles per vehicle must be a whole number from 1 to 100/);
  await bad.close();
  assert.deepEqual(session.consoleErrors, []);
});

test("the one-page summary: a self-contained HTML file with the engine's report, the PPV and the plot", async () => {
  await page.click("#reset");
  await settle(page);
  await settle(page);
  await commit(page, "#v-number", "25");
  await settle(page);
  const ticked = await page.$$eval("#criteria-list input:checked", (b) => b.map((x) => x.value));
  const { name, bytes } = await download("#export-summary");
  assert.equal(name, "groundvib-summary.html");
  const html = bytes.toString("utf8");
  assert.match(html, /^<!DOCTYPE html>/);
  assert.ok(!/<script/i.test(html), "no script in the summary");
  assert.ok(!/(src|href)="https?:\/\/(?!127\.0\.0\.1)/.test(html), "no request off the file");
  assert.match(html, /<img alt="The ground PSD as plotted \(acceleration\)" src="data:image\/png;base64,/);
  for (const text of ["Parameters", "One-third-octave bands (velocity)", "Time statistics of the velocity", "Caveats", "groundvib 0.1.0", "DIN 4150-3:1999 Table 1", "check against the standard", "Estimated PPV"]) {
    assert.ok(html.includes(text), `${text} in the summary`);
  }
  assert.match(html, /<td>Vehicle speed<\/td><td>v<\/td><td class="n">25<\/td><td>m\/s<\/td>/);
  const report = await page.evaluate((ids) => window.groundvibPage.report(ids, 60), ticked);
  assert.equal(report.criteria.length, ticked.length);
  for (const c of report.criteria) assert.ok(html.includes(c.label.replace(/&/g, "&amp;")), c.label);
  const bin = await cli();
  if (bin) {
    const out = run(bin, ["report", "--set", "v=25", "--fmin", "0.5", "--fmax", "100", "--duration", "60", "--format", "json", ...ticked.flatMap((c) => ["--criterion", c])]);
    const rel = Math.abs(report.time_statistics.expected_max / out.time_statistics.expected_max - 1);
    assert.ok(rel < 1e-6, `expected max: page ${report.time_statistics.expected_max}, CLI ${out.time_statistics.expected_max}`);
    assert.ok(Math.abs(report.overall.vdb - out.overall.vdb) < 1e-6);
  }
  assert.match(await page.textContent("#share-status"), /Summary made/);
  await writeFile(`${ROOT}target/e2e/summary.html`, bytes);
  // the print stylesheet: the plot and the readouts, no controls
  await page.emulateMedia({ media: "print" });
  const printed = await page.evaluate(() => {
    const shown = (id) => getComputedStyle(document.getElementById(id)).display !== "none";
    return { plot: shown("psd-plot"), readouts: shown("readouts"), sliders: shown("sliders"), summaryButton: shown("export-summary") };
  });
  await page.emulateMedia({ media: "screen" });
  assert.deepEqual(printed, { plot: true, readouts: true, sliders: false, summaryButton: false });
  assert.deepEqual(session.consoleErrors, []);
});

test("the area under the PSD: the shaded band's m0 is its mean square, as the engine's band RMS; a band the other way round is refused in words", async () => {
  const p = await session.open("#quantity=velocity&open=timestats");
  await p.waitForFunction(() => document.getElementById("ts-area-result").dataset.m0);
  const rms = Number(await p.getAttribute("#ts-area-result", "data-rms"));
  const m0 = Number(await p.getAttribute("#ts-area-result", "data-m0"));
  assert.equal(rms, Math.sqrt(m0));
  // the engine's accurate band RMS over 1–3 Hz (the lessons' band_rms): the drawn curve's area within 1 %
  const exact = await p.evaluate(() => window.groundvibPage.lessonAnswer("quantity=velocity", { quantity: "band_rms", args: { band_hz: [1, 3] } }));
  assert.ok(Math.abs(rms / exact.value - 1) < 0.01, `${rms} against ${exact.value}`);
  assert.match(await p.textContent("#ts-area-result"), /^The shaded area from 1 to 3 Hz: m₀ = .* \(mm\/s\)²|^The shaded area from 1 to 3 Hz: m₀ = .* \(m\/s\)²/);
  assert.ok((await distinctColours(p, "ts-area")) > 5, "drawn");
  // a wider band holds more of the mean square
  await commit(p, "#ts-area-hi", "20");
  await p.waitForFunction((m) => Number(document.getElementById("ts-area-result").dataset.m0) > m, m0);
  // the lower edge above the upper: refused, said in words
  await commit(p, "#ts-area-lo", "50");
  await p.waitForFunction(() => /^Not drawn: .*lower edge below its upper one/.test(document.getElementById("ts-area-result").textContent));
  await p.close();
  assert.deepEqual(session.consoleErrors, []);
});
