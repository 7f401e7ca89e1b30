// End-to-end test of the "Measured data" panel of the built page (dist/) in headless Chromium:
// records and spectra read from disk and handed to the file input, the site analysis, the
// overlay on the main plot, the fit and "Use in model", a bad file, a large file read
// without blocking the page, and no long task of the page's code from choosing a 14.5 MB file
// to its drawn analysis. Writes target/e2e/measured.json (load time and the longest gap
// between animation frames while reading), measured-longtask.json (the long tasks of that
// window) and target/e2e/measured.png.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdtemp, rm, writeFile, stat } from "node:fs/promises";
import { createWriteStream } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { ROOT, commit, figurePath, openPage, canvasHash, distinctColours, screenshot, settle, curvePoints, dragSlider, medianOf, stepSlider } from "./helpers.mjs";
import { writeRecords } from "./records.mjs";

const RECORDS = `${ROOT}tests/data/records/site_synthetic.csv`;
const SPECTRA = `${ROOT}tests/data/records/site_spectra.csv`;

let session, page, tmp;

before(async () => {
  tmp = await mkdtemp(join(tmpdir(), "groundvib-e2e-"));
  session = await openPage();
  page = session.page;
});

after(async () => {
  await session?.close();
  if (tmp) await rm(tmp, { recursive: true, force: true });
});

const rel = (x, truth) => Math.abs(x / truth - 1);

/** Wait until the panel reaches `state` (data-state of #measured). */
async function waitState(state, timeout = 60_000) {
  await page.waitForFunction((s) => document.getElementById("measured").dataset.state === s, state, { timeout });
}

/** Load a file into the panel and wait for the analysis (or the error). */
async function upload(path, state = "analysed", timeout = 60_000) {
  await page.setInputFiles("#measured-file", path);
  await waitState(state, timeout);
  await settle(page);
  await settle(page);
}

/** The shown value of column `key` in every row of the pairs table. */
function pairValues(key) {
  return page.$$eval(`#measured-pairs tbody td[data-key="${key}"]`, (tds) => tds.map((td) => Number(td.textContent)));
}

function legendText() {
  return page.$$eval("#plot-legend li", (lis) => lis.map((li) => li.textContent));
}

test("records: distances from the names, velocity and attenuation of both pairs, overlay, correlation and coherence", async () => {
  const before = await canvasHash(page);
  await upload(RECORDS);
  for (const [i, d] of [[0, "10"], [1, "30"], [2, "70"]]) {
    assert.equal(await page.inputValue(`#measured-distance-${i}`), d, `distance of column ${i} from its name`);
  }
  const pairs = await page.$$eval("#measured-pairs tbody th", (ths) => ths.map((th) => th.textContent));
  assert.deepEqual(pairs, ["a10m → a30m", "a30m → a70m"]);
  const v = await pairValues("velocity_m_s");
  const d = await pairValues("attenuation_per_m");
  assert.equal(v.length, 2);
  for (const x of v) assert.ok(rel(x, 150) < 0.01, `velocity ${x} m/s (truth 150)`);
  for (const x of d) assert.ok(rel(x, 0.02) < 0.05, `attenuation ${x} 1/m (truth 0.02)`);
  // every derived value is shown
  for (const key of ["lag_s", "coherence_mean", "shear_modulus_mpa", "wavelength_m", "loss_factor", "damping_s"]) {
    const xs = await pairValues(key);
    assert.ok(xs.every((x) => Number.isFinite(x) && x > 0), `${key}: ${xs}`);
  }
  assert.match(await page.textContent("#measured-pairs thead"), /v = Δl\/τ/);
  assert.match(await page.textContent("#measured-pairs thead"), /G0 = v²ρFRE/);
  assert.match(await page.textContent("#measured-summary"), /Analysed 3 stations/);
  const rms = await page.$$eval("#measured-channels td.rms", (tds) => tds.map((td) => td.textContent));
  assert.ok(rms.every((t) => /m\/s²/.test(t)), rms.join(" | "));

  // the overlay redraws the main plot and the legend names the stations
  assert.notEqual(await canvasHash(page), before, "the main plot changed");
  const legend = await legendText();
  for (const name of ["a10m", "a30m", "a70m"]) {
    assert.ok(legend.some((l) => l.includes(`${name} measured`)), `${name} in the legend: ${legend}`);
  }
  assert.equal(legend.filter((l) => /^model at \d+ m/.test(l)).length, 3, legend.join(" | "));

  // records, correlation and coherence are drawn
  for (const id of ["measured-records", "measured-correlation", "measured-coherence"]) {
    assert.ok(await page.isVisible(`#${id}`), `${id} visible`);
    const n = await distinctColours(page, id);
    assert.ok(n > 10, `${id}: only ${n} colours`);
  }
  assert.match(await page.getAttribute("#measured-correlation", "aria-label"), /peaks at τ = 0\.13/);

  // switching the overlay off restores the plain plot
  const withOverlay = await canvasHash(page);
  await page.uncheck("#measured-overlay");
  await settle(page);
  assert.notEqual(await canvasHash(page), withOverlay);
  assert.equal(await page.isVisible("#plot-legend"), false);
  await page.check("#measured-overlay");
  await settle(page);
  assert.equal(await canvasHash(page), withOverlay);

  // a changed setting re-runs the analysis; a bad one names itself
  await page.fill("#measured-segment", "4");
  await page.waitForFunction(() => !document.getElementById("measured-settings-error").hidden);
  assert.match(await page.textContent("#measured-settings-error"), /segment/);
  await page.fill("#measured-segment", "2048");
  await waitState("analysed");
  assert.equal(await page.isVisible("#measured-settings-error"), false);
  assert.match(await page.textContent("#measured-constants"), /2048 samples per segment/);
  for (const x of await pairValues("velocity_m_s")) assert.ok(rel(x, 150) < 0.01, `velocity ${x} with 2048 samples`);
  await page.fill("#measured-segment", "1024");
  await waitState("analysed");
  assert.match(await page.textContent("#measured-constants"), /1024 samples per segment/);
  // distances typed by hand: an empty box leaves the station out, a bad one says so
  await page.fill("#measured-distance-1", "");
  await waitState("analysed");
  assert.deepEqual(await page.$$eval("#measured-pairs tbody th", (ths) => ths.map((th) => th.textContent)), ["a10m → a70m"]);
  for (const x of await pairValues("velocity_m_s")) assert.ok(rel(x, 150) < 0.01, `velocity ${x} over 60 m`);
  for (const x of await pairValues("attenuation_per_m")) assert.ok(rel(x, 0.02) < 0.05, `attenuation ${x} over 60 m`);
  await page.fill("#measured-distance-1", "thirty");
  await page.waitForFunction(() => !document.getElementById("measured-distance-1-error").hidden);
  assert.equal(await page.getAttribute("#measured-distance-1", "aria-invalid"), "true");
  assert.match(await page.textContent("#measured-distance-1-error"), /not a distance/);
  await page.fill("#measured-distance-1", "30");
  await waitState("analysed");
  assert.equal((await pairValues("velocity_m_s")).length, 2);
  await screenshot(page, "measured");

  // Redraw cost with three stations overlaid (the model at each station's distance is
  // recomputed on every change): a figure for the README, not a pass/fail bound.
  const times = await stepSlider(page, "v", 20);
  assert.ok(times.length >= 10, `${times.length} redraws measured`);
  const median = medianOf(times);
  // The same while the v slider is dragged by the mouse: half the frequencies per frame, the
  // full curve again on release.
  assert.equal(await curvePoints(page), 512);
  const drag = await dragSlider(page, "v");
  assert.equal(drag.during, 256, "coarse while dragging");
  assert.equal(drag.after, 512, "full curve on release");
  assert.ok(drag.times.length >= 10, `${drag.times.length} redraws while dragging`);
  const dragMedian = medianOf(drag.times);
  await writeFile(
    figurePath("overlay-redraw"),
    JSON.stringify({ stations: 3, median_ms: median, samples: times.length, times, drag_median_ms: dragMedian, drag_times: drag.times }, null, 1),
  );
  console.log(`redraw with 3 stations overlaid: median ${median.toFixed(2)} ms over ${times.length} redraws; dragging ${dragMedian.toFixed(2)} ms`);
});

test("spectra: overlay at their distances, fit v_R and D, use in model", async () => {
  // Start the model away from the truth, so that the fit has work to do.
  if (!(await page.isVisible("#v_r"))) await page.click("#all-params summary");
  await commit(page, "#v_r", "240");
  await commit(page, "#damping-number", "0.003");
  await settle(page);
  await upload(SPECTRA);
  assert.equal(await page.inputValue("#measured-distance-0"), "18");
  assert.equal(await page.inputValue("#measured-distance-1"), "118");
  assert.equal(await page.inputValue("#measured-kind"), "auto");
  assert.match(await page.textContent("#measured-summary"), /2 spectra with a distance/);
  const legend = await legendText();
  for (const name of ["a18m", "a118m"]) assert.ok(legend.some((l) => l.includes(name)), legend.join(" | "));
  assert.equal(await page.isVisible("#measured-records"), false, "no record plots for spectra");

  await page.selectOption("#measured-spreading", "line");
  await page.click("#measured-fit");
  await page.waitForSelector('#measured-fit-result dd[data-key="v_r"]', { timeout: 60_000 });
  const shown = await page.$$eval("#measured-fit-result dd", (dds) =>
    Object.fromEntries(dds.map((dd) => [dd.dataset.key, { text: dd.textContent, value: Number(dd.dataset.value) }])),
  );
  const vr = Number(shown.v_r.text.split(" ± ")[0]);
  const damping = Number(shown.damping.text.split(" ± ")[0]);
  assert.ok(rel(vr, 180.38) < 0.01, `v_R ${shown.v_r.text}`);
  assert.ok(rel(damping, 0.00146) < 0.01, `D ${shown.damping.text}`);
  assert.match(shown.v_r.text, / ± .* m\/s$/);
  assert.match(await page.textContent("#measured-fit-result"), /converged/);

  const before = await canvasHash(page);
  assert.equal(await page.isEnabled("#measured-use"), true);
  await page.click("#measured-use");
  await settle(page);
  await settle(page);
  const vrBox = Number(await page.inputValue("#v_r"));
  const dBox = Number(await page.inputValue("#damping-number"));
  assert.ok(rel(vrBox, 180.38) < 0.01, `v_r box ${vrBox}`);
  assert.ok(rel(dBox, 0.00146) < 0.01, `damping box ${dBox}`);
  const slider = Number(await page.inputValue("#damping"));
  assert.ok(Math.abs(slider - Math.log10(dBox)) < 0.02, `damping slider ${slider}`);
  assert.notEqual(await canvasHash(page), before, "the plot redrew with the fitted values");
  assert.match(await page.textContent("#status"), /^Redrawn/);
});

test("a bad file names the line and column, and the page keeps working", async () => {
  const path = join(tmp, "bad.csv");
  const lines = ["# a comment", "time_s,a10m,a30m"];
  for (let i = 0; i < 40; i++) lines.push(`${(i / 100).toFixed(2)},${Math.sin(i)},${Math.cos(i)}`);
  lines[6] = "0.04,0.1,abc"; // file line 7, column 3
  await writeFile(path, lines.join("\n") + "\n");
  await upload(path, "error");
  const message = await page.textContent("#measured-error");
  assert.match(message, /line 7, column 3/);
  assert.match(message, /abc/);
  assert.equal(await page.getAttribute("#measured-error", "role"), "alert");
  assert.equal(await page.isVisible("#measured-error"), true);
  assert.equal(await page.isVisible("#measured-body"), false);
  assert.equal(await page.isVisible("#plot-legend"), false, "the old overlay is gone");

  // the explorer still redraws
  const hash = await canvasHash(page);
  await commit(page, "#v-number", "35");
  await settle(page);
  assert.notEqual(await canvasHash(page), hash);
  // a file that is not uniformly sampled: line and column of the time step
  const path2 = join(tmp, "steps.csv");
  const rows = ["t,a10m,a30m"];
  for (let i = 0; i < 40; i++) rows.push(`${i === 20 ? 0.205 : i / 100},${Math.sin(i)},${Math.cos(i)}`);
  await writeFile(path2, rows.join("\n") + "\n");
  await page.setInputFiles("#measured-file", path2);
  await page.waitForFunction(() => !document.getElementById("measured-error").hidden);
  assert.match(await page.textContent("#measured-error"), /line 22, column 1/);
  // and a good file reads again
  await upload(SPECTRA);
  assert.equal(await page.isVisible("#measured-error"), false);
});

/** Write a records file of about `mb` MB: three stations at 500 Hz (deterministic). */
async function writeLargeFile(path, mb) {
  const out = createWriteStream(path);
  const write = (s) => new Promise((ok) => (out.write(s) ? ok() : out.once("drain", ok)));
  await write("# groundvib e2e: large generated record file\ntime_s,a10m,a30m,a70m\n");
  let seed = 12345;
  const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648) - 0.5;
  const fs = 500;
  let bytes = 0;
  let i = 0;
  while (bytes < mb * 1e6) {
    let block = "";
    for (let k = 0; k < 5000; k++, i++) {
      const t = i / fs;
      const s = Math.sin(2 * Math.PI * 8 * t) * 1e-3;
      block += `${t.toFixed(3)},${(s + 2e-4 * rnd()).toExponential(6)},${(0.5 * s + 2e-4 * rnd()).toExponential(6)},${(0.2 * s + 2e-4 * rnd()).toExponential(6)}\n`;
    }
    bytes += block.length;
    await write(block);
  }
  await new Promise((ok) => out.end(ok));
  return { rows: i };
}

test("a large file loads in chunks with the progress advancing and the page responsive", async () => {
  const path = join(tmp, "large.csv");
  const { rows } = await writeLargeFile(path, 40);
  const size = (await stat(path)).size;
  // Watch the animation frames and the progress bar from before the upload.
  await page.evaluate(() => {
    const progress = document.getElementById("measured-progress");
    const w = { gaps: [], progress: [], running: true, last: performance.now() };
    window.__watch = w;
    const tick = () => {
      const now = performance.now();
      w.gaps.push([w.last, now - w.last]); // [start, length]
      w.last = now;
      if (document.getElementById("measured").dataset.state === "loading") w.progress.push(Number(progress.value));
      if (w.running) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  await page.setInputFiles("#measured-file", path);
  await page.waitForFunction(() => document.getElementById("measured").dataset.loadedAt, null, { timeout: 120_000 });
  // records this long are analysed on request: press "Analyse" and time it
  await page.waitForFunction(() => /press “Analyse”/.test(document.getElementById("measured-summary").textContent));
  await settle(page);
  await page.click("#measured-analyse");
  await waitState("analysed", 180_000);
  await settle(page);
  const w = await page.evaluate(() => {
    window.__watch.running = false;
    const s = document.getElementById("measured").dataset;
    return { ...window.__watch, loadedAt: Number(s.loadedAt), loadMs: Number(s.loadMs), analysisMs: Number(s.analysisMs) };
  });
  const loading = w.gaps.filter(([start]) => start < w.loadedAt);
  const longest = Math.max(...loading.map(([, g]) => g));
  const distinct = new Set(w.progress).size;
  const result = {
    file_bytes: size,
    rows,
    load_ms: w.loadMs,
    frames_while_loading: loading.length,
    longest_frame_gap_ms: Number(longest.toFixed(1)),
    progress_values: distinct,
    analysis_ms: w.analysisMs,
    note: "load = read in 1 MiB chunks + parse + checks (until the table is ready); the analysis of records this long runs on request and blocks the page for analysis_ms",
  };
  await writeFile(figurePath("measured"), JSON.stringify(result, null, 1));
  console.log(`large file ${(size / 1e6).toFixed(1)} MB, ${rows} rows: loaded in ${w.loadMs} ms, longest frame gap ${longest.toFixed(1)} ms over ${loading.length} frames; analysis ${w.analysisMs} ms`);
  assert.ok(distinct >= 10, `the progress bar advanced through ${distinct} values`);
  assert.ok(longest < 250, `longest gap between animation frames while loading: ${longest.toFixed(1)} ms`);
  assert.equal(await page.inputValue("#measured-distance-2"), "70");
  assert.equal((await pairValues("velocity_m_s")).length, 2);
  await upload(SPECTRA); // leave memory to the small file again
});


// Issue 24: from choosing a 14.5 MB, 400 000-row record file to its drawn analysis, no task
// of the page's own code over 50 ms on the page's thread. A fresh page (the first number
// formatting, the first worker answers), watched by PerformanceObserver "longtask" and
// "long-animation-frame"; "Analyse" is pressed from inside the page, so that the test
// driver's own work on the page's thread (Playwright's click checks) stays out of the window.
// A long task in which none of the page's scripts ran (the frame's rendering alone, or the
// thread descheduled: on the loaded 2-core test machine such tasks of 54–75 ms came and went
// with no script in them) is printed and written to the figure, not failed: the check is
// the page's own code. Not a bound on how long the read or the analysis takes.
test("a large record file: no long task of the page's code from choosing it to the drawn analysis", async () => {
  const path = join(tmp, "records-400k.csv");
  await writeRecords(path, 400_000);
  const fresh = await openPage();
  try {
    const p = fresh.page;
    await p.waitForTimeout(500); // the first plot's last tasks
    const t0 = await p.evaluate(() => {
      const w = { long: [], scripts: [] };
      window.__longtasks = w;
      new PerformanceObserver((l) => w.long.push(...l.getEntries().map((e) => [e.startTime, e.duration]))).observe({ type: "longtask" });
      new PerformanceObserver((l) => {
        for (const f of l.getEntries()) {
          for (const x of f.scripts) w.scripts.push({ start: x.startTime, ms: x.duration, invoker: x.invoker, source: x.sourceURL, frame: f.duration, render: f.renderStart ? f.startTime + f.duration - f.renderStart : 0 });
        }
      }).observe({ type: "long-animation-frame" });
      return performance.now();
    });
    await p.setInputFiles("#measured-file", path);
    await p.waitForFunction(() => /press “Analyse”/.test(document.getElementById("measured-summary").textContent), null, { timeout: 300_000, polling: 500 });
    await p.evaluate(() => document.getElementById("measured-analyse").click());
    await p.waitForFunction(() => document.getElementById("measured").dataset.state === "analysed", null, { timeout: 300_000, polling: 500 });
    await p.waitForTimeout(1000); // the overlay's redraw, the observers' last entries
    const w = await p.evaluate(() => window.__longtasks);
    const long = w.long.filter(([t]) => t >= t0).map(([start, ms]) => ({
      start: Math.round(start - t0),
      ms: Math.round(ms),
      scripts: w.scripts.filter((x) => x.start >= start && x.start < start + ms).map((x) => ({ ms: Math.round(x.ms), invoker: x.invoker, source: x.source.split("/").pop() })),
    }));
    const pageCode = long.filter((t) => t.ms > 50 && t.scripts.length > 0);
    await writeFile(figurePath("measured-longtask"), JSON.stringify({ rows: 400_000, long_tasks: long, note: "ms after choosing the file; scripts: the page's scripts that ran in the task (long-animation-frame)" }, null, 1));
    console.log(`400 000-row file, choosing to drawn analysis: ${long.length} long task(s) ${JSON.stringify(long)}`);
    assert.deepEqual(pageCode, [], "no main-thread task over 50 ms in which the page's code ran");
    assert.equal(await p.inputValue("#measured-distance-2"), "70");
    assert.equal(await p.$$eval("#measured-pairs tbody tr", (trs) => trs.length), 2, "the analysis is drawn");
    assert.match(await p.textContent("#measured-progress-text"), /400,000 rows/);
    assert.match(await p.textContent("#measured-constants"), /400,000 samples at 500 Hz/);
    assert.deepEqual(fresh.consoleErrors, []);
    assert.deepEqual(fresh.offOrigin, []);
  } finally {
    await fresh.close();
  }
});

test("no console errors, no request off the origin", async () => {
  if (session.consoleWarnings.length) console.log(`console warnings (not failures): ${session.consoleWarnings.join(" | ")}`);
  assert.deepEqual(session.consoleErrors, []);
  assert.deepEqual(session.offOrigin, []);
  assert.deepEqual(session.failed, []);
});
