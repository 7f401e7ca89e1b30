// End-to-end test of the uncertainty panel of the built page (dist/, issue 15): the
// sensitivities against `groundvib sensitivity`, the percentile band against `groundvib psd
// --vary`, a range with LO = HI, a refused range named in plain words, and the simulated
// traffic (the share inside the χ² band after 16 realisations; Cancel stops it).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import { commit, openPage, distinctColours, settle, cli, runJson as run } from "./helpers.mjs";

let session, page;

before(async () => {
  session = await openPage();
  page = session.page;
  await commit(page, "#v-number", "25");
  await page.selectOption("#quantity", "velocity");
  await settle(page);
  await page.click("#uncertain > summary");
});

after(async () => {
  await session?.close();
});

test("sensitivities: sorted, S_y0's is 0.5, and they equal groundvib sensitivity", async () => {
  await page.waitForFunction(() => /ready/.test(document.getElementById("sens-status").textContent) && document.getElementById("sens-status").dataset.quantity === "velocity", null, { timeout: 30000 });
  const rows = await page.$$eval("#sens-table tbody tr", (trs) => trs.map((tr) => ({ key: tr.dataset.key, text: tr.querySelector("td.num").textContent, value: tr.querySelector("td.num").dataset.value })));
  assert.ok(rows.length >= 10, `${rows.length} rows`);
  const s = rows.find((r) => r.key === "s_y0");
  assert.equal(s.text, "0.5", "S_y0's elasticity is shown as 0.5");
  assert.ok(Math.abs(Number(s.value) - 0.5) < 1e-9, s.value);
  const mags = rows.filter((r) => r.value !== "").map((r) => Math.abs(Number(r.value)));
  for (let i = 1; i < mags.length; i++) assert.ok(mags[i] <= mags[i - 1], "sorted by magnitude");
  const caption = await page.textContent("#sens-table caption");
  assert.match(caption, /velocity RMS over 0\.5–100 Hz/);
  const bin = await cli();
  if (!bin) {
    console.log("groundvib CLI not built: the comparison with `groundvib sensitivity` is skipped");
    return;
  }
  const out = run(bin, ["sensitivity", "--set", "v=25", "--quantity", "velocity", "--fmin", "0.5", "--fmax", "100"]);
  for (const r of rows) {
    const want = out.elasticities[r.key];
    if (want === null) {
      assert.equal(r.value, "", r.key);
      continue;
    }
    assert.ok(Math.abs(Number(r.value) - want) < 1e-9 * Math.max(1, Math.abs(want)), `${r.key}: page ${r.value}, CLI ${want}`);
  }
  assert.deepEqual(rows.map((r) => r.key), Object.keys(out.elasticities), "the same order");
});

/** Wait until the band is computed (or refused). */
async function waitBand() {
  await page.waitForFunction(() => ["done", "error"].includes(document.getElementById("band-status").dataset.state), null, { timeout: 30000 });
  return page.evaluate(() => ({ state: document.getElementById("band-status").dataset.state, band: window.groundvibUncertain.band() }));
}

test("ranges: the band's p50 equals groundvib psd --vary; LO = HI gives the curve; a bad range is refused in words", async () => {
  await page.click("#vary-add");
  await commit(page, "#vary-samples", "32");
  await commit(page, "#vary-seed", "7");
  await commit(page, ".vary-row .vary-lo", "0.03");
  await commit(page, ".vary-row .vary-hi", "0.08");
  assert.equal(await page.inputValue(".vary-row select"), "damping");
  await page.waitForFunction(() => /32 samples ready \(seed 7\)/.test(document.getElementById("band-status").textContent), null, { timeout: 30000 });
  const { band } = await waitBand();
  assert.equal(band.samples, 32);
  // the band is shaded behind the curve on the main plot (tests/e2e/band.test.mjs for more)
  await page.waitForFunction(() => [...document.querySelectorAll("#plot-legend li")].some((li) => li.textContent === "p10–p90 band (32 samples)"), null, { timeout: 30000 });
  for (let i = 0; i < band.p50.length; i++) assert.ok(band.p10[i] <= band.p50[i] && band.p50[i] <= band.p90[i]);
  const bin = await cli();
  if (bin) {
    const out = run(bin, ["psd", "--set", "v=25", "--quantity", "velocity", "--vary", "damping=0.03..0.08", "--samples", "32", "--seed", "7", "--fmin", "0.5", "--fmax", "100", "--points", "120", "--format", "json"]);
    for (const i of [10, 60, 100]) {
      assert.ok(Math.abs(band.frequency_hz[i] / out.frequency_hz[i] - 1) < 1e-12, "the same frequency");
      const rel = Math.abs(band.p50[i] / out.p50[i] - 1);
      assert.ok(rel < 1e-9, `p50 at ${out.frequency_hz[i]} Hz: page ${band.p50[i]}, CLI ${out.p50[i]}`);
    }
  } else console.log("groundvib CLI not built: the comparison with `groundvib psd --vary` is skipped");

  // LO = HI = the drawn value (the paper's damping, 0.00146 s): the band is the curve
  await commit(page, ".vary-row .vary-lo", "0.00146");
  await commit(page, ".vary-row .vary-hi", "0.00146");
  await page.waitForFunction(() => {
    const b = window.groundvibUncertain.band();
    return b && b.p10[0] === b.p90[0] && document.getElementById("band-status").dataset.state === "done";
  }, null, { timeout: 30000 });
  const fixed = await page.evaluate(() => window.groundvibUncertain.band());
  for (let i = 0; i < fixed.curve.length; i++) {
    for (const k of ["p10", "p50", "p90"]) assert.ok(Math.abs(fixed[k][i] / fixed.curve[i] - 1) < 1e-12, `${k} at ${fixed.frequency_hz[i]} Hz`);
  }

  // LO > HI: refused, naming the parameter, the values and the rule
  await commit(page, ".vary-row .vary-lo", "0.09");
  await page.waitForFunction(() => document.getElementById("band-status").dataset.state === "error", null, { timeout: 30000 });
  const text = await page.textContent("#band-error");
  assert.match(text, /Soil damping D/);
  assert.match(text, /0\.09\.\.0\.00146/);
  assert.match(text, /LO <= HI/);
  // outside the allowed range
  await commit(page, ".vary-row .vary-lo", "-1");
  await page.waitForFunction(() => /outside its allowed range/.test(document.getElementById("band-error").textContent), null, { timeout: 30000 });
  assert.match(await page.textContent("#band-error"), /damping = -1 is outside its allowed range/i);
  await commit(page, ".vary-row .vary-lo", "0.03");
  await page.click(".vary-row .vary-remove");
});

test("ranges: in the link fragment and the JSON export's view, and read back from a link", async () => {
  await page.click("#vary-add");
  await commit(page, ".vary-row .vary-lo", "0.001");
  await commit(page, ".vary-row .vary-hi", "0.002");
  await page.check(".vary-row .vary-log");
  await page.waitForFunction(() => /vary=damping:0\.001:0\.002:log/.test(location.hash), null, { timeout: 10000 });
  assert.match(await page.evaluate(() => location.hash), /samples=32&seed=7/);
  const [d] = await Promise.all([page.waitForEvent("download"), page.click("#export-json")]);
  const view = JSON.parse((await readFile(await d.path())).toString("utf8")).view;
  assert.deepEqual(view.vary, { rows: [{ key: "damping", lo: 0.001, hi: 0.002, log: true }], samples: 32, seed: 7 });
  const other = await session.open("#v=25&vary=damping:0.001:0.002:log,v:20:30&samples=16&seed=3");
  assert.deepEqual(await other.$$eval(".vary-row select", (s) => s.map((x) => x.value)), ["damping", "v"]);
  assert.equal(await other.inputValue(".vary-row .vary-hi"), "0.002");
  assert.equal(await other.isChecked(".vary-row .vary-log"), true);
  assert.equal(await other.inputValue("#vary-samples"), "16");
  await other.click("#uncertain > summary");
  await other.waitForFunction(() => /16 samples ready \(seed 3\)/.test(document.getElementById("band-status").textContent), null, { timeout: 30000 });
  assert.equal(await other.textContent("#url-note").then((t) => /vary/.test(t || "")), false, "no note about the ranges");
  await page.click(".vary-row .vary-remove");
});

test("simulate traffic: after 16 realisations at least 90 % inside the χ² band; Cancel stops it", async () => {
  await page.evaluate(() => {
    window.__simLong = [];
    new PerformanceObserver((l) => window.__simLong.push(...l.getEntries().map((e) => e.duration))).observe({ type: "longtask" });
  });
  await page.click("#sim-run");
  await page.waitForFunction(() => document.getElementById("sim-share").dataset.realisations === "16", null, { timeout: 120000 });
  const share = Number(await page.getAttribute("#sim-share", "data-share"));
  assert.ok(share >= 0.9, `share inside the χ² band after 16 realisations: ${share}`);
  assert.match(await page.textContent("#sim-share"), /After 16 realisations: [\d.]+ % of the \d+ resolved frequencies are inside the 95 % χ² band/);
  // why it starts above the main plot's 0.5 Hz, and the ring that would reach it: L·(f/0.5)², the
  // model's attenuation growing as ω²
  const said = await page.textContent("#sim-share");
  const why = said.match(/The spectrum starts at ([0-9.]+) Hz, not at the main plot's 0\.5 Hz: .* ring road of ([0-9.]+) m .* A ring of about ([0-9.]+) m would reach 0\.5 Hz/);
  assert.ok(why, said);
  const [from, ring, need] = why.slice(1).map(Number);
  assert.ok(Math.abs(need / (ring * (from / 0.5) ** 2) - 1) < 0.01, `${need} m against ${ring}·(${from}/0.5)²`);
  for (const id of ["sim-road", "sim-record", "sim-spectrum"]) assert.ok((await distinctColours(page, id)) > 3, `${id} drawn`);
  await page.waitForFunction(() => /averaged periodogram of (16|64) realisations/.test(document.getElementById("sim-spectrum").getAttribute("aria-label")), null, { timeout: 20000 });
  const long = await page.evaluate(() => window.__simLong);
  console.log(`long tasks while simulating: ${long.map((d) => Math.round(d)).join(", ") || "none"} ms`);
  await page.click("#sim-cancel");
  const n = Number(await page.getAttribute("#sim-status", "data-cancelled"));
  assert.ok(n >= 16 && n < 64, `cancelled after ${n}`);
  await page.waitForTimeout(1500);
  assert.equal(await page.getAttribute("#sim-status", "data-done"), String(n), "nothing more arrives after Cancel");
  assert.match(await page.textContent("#sim-status"), /Cancelled after \d+ realisations/);
  assert.equal(await page.isDisabled("#sim-run"), false);
  assert.deepEqual(session.consoleErrors, []);
});
