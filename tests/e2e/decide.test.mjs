// End-to-end test of the decision panels of the built page (dist/, issue 14): the time
// statistics against `groundvib stats` for the same state, the duration box's rule, the PPV
// beside DIN 4150-3; criteria solved in a worker and applied to the slider; traffic as
// counted; the one-page summary.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { stat } from "node:fs/promises";
import { execFileSync } from "node:child_process";
import { ROOT, commit, openPage, distinctColours, settle } from "./helpers.mjs";

let session, page;

before(async () => {
  session = await openPage();
  page = session.page;
});

after(async () => {
  await session?.close();
});

/** The CLI binary, if it has been built (release first). */
async function cli() {
  const targets = [`${ROOT}target`, process.env.CARGO_TARGET_DIR].filter(Boolean);
  for (const bin of targets.flatMap((t) => [`${t}/release/groundvib`, `${t}/debug/groundvib`])) {
    if (await stat(bin).catch(() => null)) return bin;
  }
  return null;
}

const run = (bin, args) => JSON.parse(execFileSync(bin, args, { stdio: ["ignore", "pipe", "pipe"] }).toString());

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
  const shown = await page.evaluate(() => {
    const r = window.groundvibExplorer.time_stats(120, document.getElementById("ts-plot"));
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
  const key = await page.evaluate(() => {
    try {
      window.groundvibExplorer.time_stats(NaN, document.getElementById("ts-plot"));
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
