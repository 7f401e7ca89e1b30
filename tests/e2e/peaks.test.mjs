// End-to-end test of the random record's own maxima and up-crossings (issue 14): the table
// "counted in this record | predicted" and the histogram of the peak heights with the
// predicted density of maxima over it. The numbers are read from the page's table (its cells'
// data-value, the values shown to 4 digits); the bounds are sampling errors:
//   * the counts of up-crossings and of maxima: within 4 standard errors √N of a Poisson count
//     of the expected number N = (rate expected in samples 1/fs apart) × duration;
//   * Rice's continuous up-crossing rate: within 4 standard errors plus the difference the
//     sampling makes (shown in the table);
//   * the RMS: within 5 % (a 300 s record of a band of tens of Hz has thousands of degrees of
//     freedom, a standard error well below 1 %).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { openPage, distinctColours, settle } from "./helpers.mjs";

let session, page;

before(async () => {
  session = await openPage();
  page = session.page;
  await page.click("#synth > summary");
  await settle(page);
});

after(async () => {
  await session?.close();
});

/** The table's rows: {key: {counted, predicted, extra, label, text}}. */
function readTable() {
  return page.$$eval("#synth-peaks-table tbody tr", (trs) =>
    Object.fromEntries(
      trs.map((tr) => {
        const [a, b] = tr.querySelectorAll("td");
        return [tr.dataset.key, { label: tr.querySelector("th").textContent, counted: Number(a.dataset.value), predicted: Number(b.dataset.value), extra: Number(b.dataset.extra), text: b.textContent }];
      }),
    ),
  );
}

/** Counts over a duration: `counted` (a rate) against `expected` (a rate) in standard errors. */
function standardErrors(counted, expected, duration) {
  const n = expected * duration;
  return Math.abs(counted * duration - n) / Math.sqrt(n);
}

for (const [quantity, seed] of [["acceleration", "3"], ["displacement", "11"]]) {
  test(`${quantity}: the record's counted up-crossings and maxima agree with the predictions; the histogram is drawn`, async () => {
    await page.selectOption("#quantity", quantity);
    await settle(page);
    await page.fill("#synth-seed", seed);
    await page.fill("#synth-duration", "300");
    await page.fill("#synth-rate", "256");
    await page.click("#synth-generate");
    await page.waitForFunction((s) => (document.getElementById("synth-record").getAttribute("aria-label") || "").includes(`seed ${s}`), seed, { timeout: 60000 });
    await page.waitForFunction(() => document.querySelectorAll("#synth-peaks-table tbody tr[data-key]").length === 5, null, { timeout: 60000 });
    await settle(page);
    const t = await readTable();
    const duration = Number(await page.getAttribute("#synth-peaks-table", "data-duration"));
    assert.ok(Math.abs(duration - 300) < 0.01, `duration ${duration}`);
    // the counts against what the samples should show
    const up = standardErrors(t.upcrossing.counted, t.upcrossing.extra, duration);
    const max = standardErrors(t.maxima.counted, t.maxima.extra, duration);
    console.log(`${quantity}: up-crossings ${t.upcrossing.counted} Hz (Rice ${t.upcrossing.predicted}, sampled ${t.upcrossing.extra}; ${up.toFixed(2)} SE), maxima ${t.maxima.counted} Hz (Rice ${t.maxima.predicted}, sampled ${t.maxima.extra}; ${max.toFixed(2)} SE)`);
    assert.ok(up < 4, `up-crossings ${up.toFixed(2)} standard errors from the prediction`);
    assert.ok(max < 4, `maxima ${max.toFixed(2)} standard errors from the prediction`);
    // Rice's continuous rate, allowing for the sampling's difference
    const se = Math.sqrt(t.upcrossing.predicted / duration);
    assert.ok(Math.abs(t.upcrossing.counted - t.upcrossing.predicted) < 4 * se + Math.abs(t.upcrossing.extra - t.upcrossing.predicted), "Rice's up-crossing rate");
    assert.ok(t.maxima.counted >= t.upcrossing.counted, "at least as many maxima as up-crossings");
    assert.ok(Math.abs(t.rms.counted / t.rms.predicted - 1) < 0.05, `RMS ${t.rms.counted} vs ${t.rms.predicted}`);
    // Davenport: the largest value within 4 of his standard deviations of his expectation
    assert.ok(Math.abs(t.largest.counted - t.largest.predicted) < 4 * t.largest.extra, `largest ${t.largest.counted} vs ${t.largest.predicted} ± ${t.largest.extra}`);
    assert.ok(t["largest-abs"].counted >= t.largest.counted);
    // the shown text carries the numbers and their words
    assert.match(t.upcrossing.label, /\(Hz\)/);
    assert.match(t.upcrossing.text, /Rice/);
    assert.match(t.largest.text, /Davenport/);
    // the histogram: drawn, described
    assert.ok((await distinctColours(page, "synth-peaks")) > 5, "the histogram canvas is drawn");
    const aria = await page.getAttribute("#synth-peaks", "aria-label");
    assert.match(aria, /Histogram of the heights of the record's \d+ local maxima/);
    assert.equal(await page.getAttribute("#synth-peaks", "role"), "img");
  });
}

test("the table is accessible: column and row headers with scope", async () => {
  assert.equal(await page.$$eval("#synth-peaks-table thead th[scope=col]", (x) => x.length), 3);
  assert.equal(await page.$$eval("#synth-peaks-table tbody th[scope=row]", (x) => x.length), 5);
  assert.match(await page.textContent("#synth-peaks-table caption"), /Counted in this record \| predicted/);
  assert.deepEqual(session.consoleErrors, []);
});
