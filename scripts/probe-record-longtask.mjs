// Probe (issue 24): every main-thread long task (PerformanceObserver "longtask", > 50 ms) and
// every long animation frame ("long-animation-frame", with its scripts) on the built page from
// choosing a ~14 MB, 400 000-row record file in the measured-data panel (the file of
// scripts/bench-page.mjs) to the drawn analysis ("Analyse" pressed as soon as it is offered).
//   PATH=$PWD/node_modules/.bin:$PATH node scripts/probe-record-longtask.mjs [dist-dir] [runs] [--trace]
// --trace: also every worker message the page handles, [start, ms to read its data, ms of
// its handler, what], to name the answer behind a long task.
// Each run opens the page afresh. The waits poll every 500 ms (not every animation frame,
// which would add the probe's own work to the page's thread). Prints one JSON line per run:
// {root, run, longTasks: [[start, ms]], frames: [{start, ms, blocking, render, style,
// scripts: [{ms, invoker, source}]}], longest}, times relative to the choice of the file;
// a frame's `render` is its rendering (animation-frame callbacks, style, layout, paint) and
// `style` the part from its style and layout on, ms.
import { mkdtemp, rm } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { openPage, settle, ROOT } from "../tests/e2e/helpers.mjs";
import { writeRecords } from "../tests/e2e/records.mjs";

const root = process.argv[2] || `${ROOT}dist`;
const runs = Number(process.argv[3] || 1);
const trace = process.argv.includes("--trace");

/**
 * With --trace: every worker message handled on the page's thread, as [start, ms, what]
 * (what: the progress, or the call's id and the top-level keys of its result), to tell which
 * answer a long task is.
 */
function traceWorkerMessages() {
  window.__messages = [];
  const desc = Object.getOwnPropertyDescriptor(Worker.prototype, "onmessage");
  Object.defineProperty(Worker.prototype, "onmessage", {
    get() {
      return desc.get.call(this);
    },
    set(fn) {
      desc.set.call(this, (e) => {
        const t = performance.now();
        const d = e.data; // the structured clone is read here
        const tRead = performance.now();
        fn(e);
        const what = d && d.progress ? `progress ${d.progress.bytes}` : `id ${d && d.id} ${d && d.result && typeof d.result === "object" ? Object.keys(d.result).slice(0, 6).join(",") : typeof (d && d.result)}`;
        window.__messages.push([t, Math.round(tRead - t), Math.round(performance.now() - tRead), what]);
      });
    },
  });
}


const tmp = await mkdtemp(join(tmpdir(), "groundvib-probe-"));
const path = join(tmp, "records-400k.csv");
const bytes = await writeRecords(path);
try {
  for (let run = 1; run <= runs; run++) {
    const s = await openPage({ root });
    const page = s.page;
    if (trace) {
      await page.addInitScript(traceWorkerMessages);
      await page.reload();
      await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("Redrawn"));
    }
    await settle(page);
    await page.waitForTimeout(500);
    const t0 = await page.evaluate(() => {
      const w = { long: [], frames: [] };
      window.__probe = w;
      new PerformanceObserver((l) => w.long.push(...l.getEntries().map((e) => [e.startTime, e.duration]))).observe({ type: "longtask" });
      new PerformanceObserver((l) => {
        for (const e of l.getEntries()) {
          w.frames.push({
            start: e.startTime,
            ms: e.duration,
            blocking: e.blockingDuration,
            style: e.styleAndLayoutStart ? e.startTime + e.duration - e.styleAndLayoutStart : 0,
            render: e.renderStart ? e.startTime + e.duration - e.renderStart : 0,
            scripts: e.scripts.map((x) => ({ ms: Math.round(x.duration), invoker: x.invoker, source: `${(x.sourceURL || "").split("/").pop()}:${x.sourceCharPosition}`, fn: x.sourceFunctionName })),
          });
        }
      }).observe({ type: "long-animation-frame" });
      return performance.now();
    });
    await page.setInputFiles("#measured-file", path);
    await page.waitForFunction(() => /press “Analyse”/.test(document.getElementById("measured-summary").textContent), null, { timeout: 300_000, polling: 500 });
    await page.click("#measured-analyse");
    await page.waitForFunction(() => document.getElementById("measured").dataset.state === "analysed", null, { timeout: 300_000, polling: 500 });
    await page.waitForTimeout(1500); // the overlay's redraw, the last entries
    const w = await page.evaluate(() => window.__probe);
    const rel = (t) => Math.round(t - t0);
    const longTasks = w.long.filter(([t]) => t >= t0).map(([t, d]) => [rel(t), Math.round(d)]);
    const frames = w.frames.filter((f) => f.start >= t0).map((f) => ({ ...f, start: rel(f.start), ms: Math.round(f.ms), blocking: Math.round(f.blocking), style: Math.round(f.style), render: Math.round(f.render) }));
    const out = { root, run, bytes, longest: Math.max(0, ...longTasks.map(([, d]) => d)), longTasks, frames };
    if (trace) out.messages = (await page.evaluate(() => window.__messages)).filter(([t]) => t >= t0).map(([t, read, run, what]) => [rel(t), read, run, what]);
    console.log(JSON.stringify(out));
    await s.close();
  }
} finally {
  await rm(tmp, { recursive: true, force: true });
}
