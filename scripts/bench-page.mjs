#!/usr/bin/env node
// Side-by-side page benchmark (issue 13): the built page (dist/) against a reference build
// (default /work/bench/dist-fd35d23, the page before the workers), served from two roots and
// driven in one headless Chromium, in alternating rounds so that both see the same machine.
//
//   node scripts/bench-page.mjs [--reference DIR] [--new DIR] [--steps 40] [--rounds 4]
//                               [--loads 6] [--skip-file] [--first-only] [--out target/e2e/bench-page.json]
//
// --first-only: the first loads alone (no stepping, no file), e.g. `--loads 20 --first-only`.
//
// Every figure is measured the same way on both pages, from outside the page's own code:
//  * redraw: from the `input` event of a keyboard step of the speed slider (its timeStamp)
//    to the end of the first drawing of the main plot after it (the end of the call that
//    draws it: Explorer.update on the reference, Explorer.show on the new page; both wrapped
//    in the page; where the plot worker draws the main plot, the end of its drawing as the
//    page's `redraw` measure carries it over), median over the steps; on the plain page and with every panel open (chain,
//    bands, distance, random record with its overlay, one pin);
//  * the longest main-thread task (PerformanceObserver "longtask") and the longest keyboard
//    event (Event Timing: input delay + handling + the next paint) while stepping with every
//    panel open;
//  * the longest main-thread task while a ~14 MB, 400 000-row record file is read and
//    analysed (the "Analyse" button), and the time from choosing the file to the analysis;
//  * the first plot after navigation: the time the status line first says "Redrawn" (a
//    MutationObserver), in a fresh browser context each time (no cache), and every wasm file
//    the page fetched before it (resource timing), with its raw and gzip -9 size on disk.
// Writes target/e2e/bench-page.json and prints a table.
import { chromium } from "playwright-core";
import { mkdir, mkdtemp, readFile, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { gzipSync } from "node:zlib";
import { serve } from "../tests/e2e/server.mjs";
import { writeRecords } from "../tests/e2e/records.mjs";

const ROOT = new URL("../", import.meta.url).pathname;
const args = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : dflt;
};
const flag = (name) => args.includes(`--${name}`);
const BUILDS = { reference: opt("reference", "/work/bench/dist-fd35d23"), new: opt("new", `${ROOT}dist`) };
const STEPS = Number(opt("steps", 40));
const ROUNDS = Number(opt("rounds", 4));
const LOADS = Number(opt("loads", 6));
const FIRST_ONLY = flag("first-only");
const OUT = opt("out", `${ROOT}target/e2e/bench-page.json`);
const VIEW = { viewport: { width: 1280, height: 800 }, deviceScaleFactor: 2 };

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.floor(s.length / 2)] : NaN;
};
const max = (xs) => (xs.length ? Math.max(...xs) : 0);
const round = (x, d = 1) => Number(x.toFixed(d));

/** Installed before any page script: inputs, drawings, long tasks, event timings, first plot. */
function instrument() {
  window.__bench = { inputs: [], draws: [], longtasks: [], events: [], first: null };
  const b = window.__bench;
  document.addEventListener("input", (e) => b.inputs.push(e.timeStamp), true);
  new PerformanceObserver((l) => {
    for (const e of l.getEntries()) b.longtasks.push([e.startTime, e.duration]);
  }).observe({ type: "longtask", buffered: true });
  try {
    new PerformanceObserver((l) => {
      for (const e of l.getEntries()) b.events.push([e.startTime, e.duration, e.name]);
    }).observe({ type: "event", durationThreshold: 16, buffered: true });
  } catch {
    // no Event Timing
  }
  // The page's own `redraw` measures end where the drawing of the main plot ended, also when
  // the plot worker drew it (its clock carried over to the page's): a drawing's end too.
  new PerformanceObserver((l) => {
    for (const e of l.getEntries()) if (e.name === "redraw") b.draws.push(e.startTime + e.duration);
  }).observe({ type: "measure", buffered: true });
  new MutationObserver((_, obs) => {
    const s = document.getElementById("status");
    if (s && s.textContent.startsWith("Redrawn") && b.first === null) {
      b.first = performance.now();
      obs.disconnect();
    }
  }).observe(document, { subtree: true, childList: true, characterData: true });
}

/** Wrap the drawing calls of the explorer (either build) to note when each ends. */
function wrapDraws() {
  const proto = Object.getPrototypeOf(window.groundvibExplorer);
  for (const name of ["update", "show"]) {
    const f = proto[name];
    if (typeof f !== "function" || f.__bench) continue;
    const g = function (...a) {
      const r = f.apply(this, a);
      window.__bench.draws.push(performance.now());
      return r;
    };
    g.__bench = true;
    proto[name] = g;
  }
}

async function quiet(page) {
  // two frames, then the new page's own idle (the reference draws in its frame)
  await page.evaluate(async () => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    if (window.groundvibPage) await window.groundvibPage.idle();
  });
}

async function openBuild(browser, url) {
  const context = await browser.newContext(VIEW);
  const page = await context.newPage();
  await page.addInitScript(instrument);
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("Redrawn"));
  await page.evaluate(wrapDraws);
  await page.waitForTimeout(300);
  await quiet(page);
  return { context, page };
}

/** `n` keyboard steps of the speed slider; per step the input-to-drawn latency, ms. */
async function step(page, n) {
  await page.focus("#v");
  const from = await page.evaluate(() => {
    const b = window.__bench;
    return { inputs: b.inputs.length, draws: b.draws.length, t: performance.now() };
  });
  for (let i = 0; i < n; i++) {
    await page.keyboard.press(i % 2 ? "ArrowLeft" : "ArrowRight");
    await quiet(page);
  }
  await page.waitForTimeout(50);
  return page.evaluate((from) => {
    const b = window.__bench;
    const inputs = b.inputs.slice(from.inputs);
    const draws = b.draws.slice(from.draws);
    const latency = inputs.map((t) => {
      // the earliest drawing that ended after the input (the measures come in late)
      const after = draws.filter((x) => x >= t);
      return after.length ? Math.min(...after) - t : NaN;
    });
    const until = performance.now();
    return {
      latency: latency.filter(Number.isFinite),
      longtasks: b.longtasks.filter(([s]) => s >= from.t && s <= until).map(([, d]) => d),
      keyEvents: b.events.filter(([s, , name]) => s >= from.t && s <= until && /^key/.test(name)).map(([, d]) => d),
    };
  }, from);
}

async function openPanels(page) {
  for (const id of ["chain", "bands", "distance", "synth"]) {
    await page.evaluate((id) => (document.getElementById(id).open = true), id);
    await quiet(page);
  }
  await page.waitForTimeout(300);
  await page.click("#synth-generate");
  await page.waitForFunction(() => /samples at/.test(document.getElementById("synth-status").textContent), null, { timeout: 60_000 });
  await page.click("#pin");
  await quiet(page);
  if (!(await page.isChecked("#synth-overlay"))) await page.check("#synth-overlay");
  await page.waitForTimeout(500);
  await quiet(page);
}


async function readAndAnalyse(page, path) {
  const t = await page.evaluate(() => performance.now());
  const t0 = Date.now();
  await page.setInputFiles("#measured-file", path);
  await page.waitForFunction(() => /press “Analyse”/.test(document.getElementById("measured-summary").textContent), null, { timeout: 180_000 });
  await page.click("#measured-analyse");
  await page.waitForFunction(() => document.getElementById("measured").dataset.state === "analysed", null, { timeout: 300_000 });
  const wall = Date.now() - t0;
  await page.waitForTimeout(200);
  return page.evaluate(
    ({ t, wall }) => {
      const b = window.__bench;
      const tasks = b.longtasks.filter(([s]) => s >= t).map(([, d]) => d);
      const d = document.getElementById("measured").dataset;
      return { longest_task_ms: tasks.length ? Math.max(...tasks) : 0, long_tasks: tasks.length, read_and_analysis_ms: wall, load_ms: Number(d.loadMs), analysis_ms: Number(d.analysisMs) };
    },
    { t, wall },
  );
}

async function firstLoad(browser, url, root) {
  const context = await browser.newContext(VIEW);
  const page = await context.newPage();
  await page.addInitScript(instrument);
  await page.goto(url);
  await page.waitForFunction(() => window.__bench.first !== null, null, { timeout: 60_000 });
  const r = await page.evaluate(() => ({
    first: window.__bench.first,
    nav: performance.getEntriesByType("navigation")[0].responseEnd,
    resources: performance
      .getEntriesByType("resource")
      .filter((e) => e.startTime < window.__bench.first)
      .map((e) => ({ name: new URL(e.name).pathname.split("/").pop(), start: e.startTime, end: e.responseEnd })),
  }));
  await context.close();
  const wasm = [];
  for (const x of r.resources.filter((e) => e.name.endsWith(".wasm"))) {
    const bytes = await readFile(join(root, x.name));
    wasm.push({ file: x.name, raw_bytes: bytes.length, gzip9_bytes: gzipSync(bytes, { level: 9 }).length });
  }
  return { first_plot_ms: r.first, wasm, js_files: r.resources.filter((e) => e.name.endsWith(".js")).length };
}

async function main() {
  await mkdir(join(ROOT, "target/e2e"), { recursive: true });
  const servers = {};
  for (const [k, root] of Object.entries(BUILDS)) servers[k] = await serve(root);
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
  const result = {
    date: new Date().toISOString(),
    machine: { cpus: (await import("node:os")).cpus().length, load_average: (await import("node:os")).loadavg().map((x) => round(x, 2)) },
    builds: BUILDS,
    method: "scripts/bench-page.mjs (see its header)",
  };
  const per = { reference: {}, new: {} };
  try {
    // ---- first load, alternating --------------------------------------------------------
    const loads = { reference: [], new: [] };
    for (let i = 0; i < LOADS; i++) {
      for (const k of ["reference", "new"]) loads[k].push(await firstLoad(browser, `${servers[k].url}?load=${i}`, BUILDS[k]));
    }
    for (const k of ["reference", "new"]) {
      const w = loads[k][0].wasm;
      per[k].first_plot_ms = round(median(loads[k].map((x) => x.first_plot_ms)));
      per[k].first_plot_all_ms = loads[k].map((x) => round(x.first_plot_ms));
      per[k].wasm_before_first_plot = w;
      per[k].wasm_before_first_plot_raw_bytes = w.reduce((s, x) => s + x.raw_bytes, 0);
      per[k].wasm_before_first_plot_gzip9_bytes = w.reduce((s, x) => s + x.gzip9_bytes, 0);
    }
    // ---- stepping: plain page, then every panel open, alternating rounds ------------------
    if (!FIRST_ONLY) {
      const pages = {};
      for (const k of ["reference", "new"]) pages[k] = await openBuild(browser, servers[k].url);
      const plain = { reference: [], new: [] };
      for (let r = 0; r < ROUNDS; r++) {
        for (const k of ["reference", "new"]) plain[k].push(...(await step(pages[k].page, Math.ceil(STEPS / ROUNDS))).latency);
      }
      for (const k of ["reference", "new"]) await openPanels(pages[k].page);
      const panels = { reference: { latency: [], longtasks: [], keyEvents: [] }, new: { latency: [], longtasks: [], keyEvents: [] } };
      for (let r = 0; r < ROUNDS; r++) {
        for (const k of ["reference", "new"]) {
          const s = await step(pages[k].page, Math.ceil(STEPS / ROUNDS));
          for (const f of ["latency", "longtasks", "keyEvents"]) panels[k][f].push(...s[f]);
        }
      }
      for (const k of ["reference", "new"]) {
        per[k].redraw_plain_median_ms = round(median(plain[k]));
        per[k].redraw_plain_samples = plain[k].length;
        per[k].redraw_plain_all_ms = plain[k].map((x) => round(x));
        per[k].redraw_panels_median_ms = round(median(panels[k].latency));
        per[k].redraw_panels_samples = panels[k].latency.length;
        per[k].redraw_panels_all_ms = panels[k].latency.map((x) => round(x));
        per[k].longest_task_stepping_panels_ms = round(max(panels[k].longtasks));
        per[k].long_tasks_stepping_panels = panels[k].longtasks.length;
        per[k].longest_key_event_stepping_panels_ms = round(max(panels[k].keyEvents));
        await pages[k].context.close();
      }
    }
    // ---- a large records file, read and analysed ------------------------------------------
    if (!flag("skip-file") && !FIRST_ONLY) {
      const tmp = await mkdtemp(join(tmpdir(), "groundvib-bench-"));
      try {
        const path = join(tmp, "records-400k.csv");
        const bytes = await writeRecords(path);
        result.records_file = { rows: 400_000, bytes };
        for (const k of ["reference", "new"]) {
          const { context, page } = await openBuild(browser, servers[k].url);
          per[k].records_file = await readAndAnalyse(page, path);
          await context.close();
        }
      } finally {
        await rm(tmp, { recursive: true, force: true });
      }
    }
  } finally {
    await browser.close();
    for (const s of Object.values(servers)) await s.close();
  }
  result.reference = per.reference;
  result.new = per.new;
  const ratio = (a, b) => round(per.new[a] / per.reference[a], 2);
  result.ratios = FIRST_ONLY
    ? { first_plot: ratio("first_plot_ms") }
    : { redraw_plain: ratio("redraw_plain_median_ms"), redraw_panels: ratio("redraw_panels_median_ms"), first_plot: ratio("first_plot_ms") };
  await writeFile(OUT, JSON.stringify(result, null, 1));
  const row = (name, f) => console.log(`${name.padEnd(58)} ${String(f(per.reference)).padStart(10)} ${String(f(per.new)).padStart(10)}`);
  console.log(`${"".padEnd(58)} ${"reference".padStart(10)} ${"new".padStart(10)}`);
  if (!FIRST_ONLY) {
    row("redraw median, plain page (ms)", (p) => p.redraw_plain_median_ms);
    row("redraw median, every panel open + a pin (ms)", (p) => p.redraw_panels_median_ms);
    row("longest main-thread task stepping, panels open (ms)", (p) => p.longest_task_stepping_panels_ms);
    row("longest keyboard event stepping, panels open (ms)", (p) => p.longest_key_event_stepping_panels_ms);
  }
  if (per.new.records_file) {
    row("longest main-thread task, 400k-row file read+analysed (ms)", (p) => round(p.records_file.longest_task_ms));
    row("  file chosen to analysed (ms)", (p) => p.records_file.read_and_analysis_ms);
  }
  row("wasm before first plot, raw (bytes)", (p) => p.wasm_before_first_plot_raw_bytes);
  row("wasm before first plot, gzip -9 (bytes)", (p) => p.wasm_before_first_plot_gzip9_bytes);
  row("first plot after navigation, median (ms)", (p) => p.first_plot_ms);
  console.log(`ratios new/reference: ${JSON.stringify(result.ratios)}; machine load ${result.machine.load_average.join(" ")}; written to ${OUT}`);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
