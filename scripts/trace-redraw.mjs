#!/usr/bin/env node
// A Chromium trace (devtools.timeline) of 20 keyboard steps of the speed slider on a built
// page, written to /tmp/trace.json (open it in chrome://tracing or Perfetto): the page's
// thread, the compute workers and the frame of each input (layout, paint, commit) on one time
// line, to see when the workers' answer is taken (issue 13). Not a test. It prints the page
// thread's frames (cc's BeginMainFrame: style, layout, paint and commit of a frame) and its
// tasks over the steps: count, median, 90th percentile, longest and sum.
//
//   node scripts/trace-redraw.mjs DIST_DIR [panels] [STEPS]   (panels: open every panel first;
//                                                             STEPS: default 20)
import { chromium } from "playwright-core";
import { serve } from "../tests/e2e/server.mjs";
import { writeFileSync } from "node:fs";
const root = process.argv[2];
const steps = Number(process.argv[4] || 20);
const server = await serve(root);
const url = `${server.url}index.html`;
const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ["--no-sandbox"] });
const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 2 });
const page = await context.newPage();
await page.goto(url);
await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("Redrawn"));
await page.waitForTimeout(1500);
if (process.argv[3] === "panels") {
  await page.evaluate(() => window.groundvibPage.panels());
  for (const id of ["chain", "bands", "distance", "synth"]) await page.evaluate((id) => (document.getElementById(id).open = true), id);
  await page.waitForTimeout(2000);
}
await page.focus("#v");
await browser.startTracing(page, { categories: ["devtools.timeline", "toplevel", "blink.user_timing", "cc"] });
for (let i = 0; i < steps; i++) {
  await page.keyboard.press(i % 2 ? "ArrowLeft" : "ArrowRight");
  await page.waitForTimeout(120);
}
const buf = await browser.stopTracing();
writeFileSync("/tmp/trace.json", buf);
await browser.close();
server.close();

const events = JSON.parse(buf).traceEvents;
const main = new Set(events.filter((e) => e.name === "thread_name" && e.args.name === "CrRendererMain").map((e) => `${e.pid}:${e.tid}`));
const onMain = (name) =>
  events
    .filter((e) => e.ph === "X" && e.name === name && main.has(`${e.pid}:${e.tid}`))
    .map((e) => e.dur / 1000)
    .sort((a, b) => a - b);
const figure = (what, xs) => {
  const q = (p) => (xs.length ? xs[Math.min(xs.length - 1, Math.floor(p * xs.length))] : 0).toFixed(1);
  const sum = xs.reduce((s, x) => s + x, 0);
  console.log(`${what}: ${xs.length}, median ${q(0.5)} ms, 90th percentile ${q(0.9)} ms, longest ${q(1)} ms, sum ${sum.toFixed(0)} ms`);
};
console.log(`${root}, ${steps} steps${process.argv[3] === "panels" ? ", every panel open" : ""} (trace in /tmp/trace.json)`);
figure("frames of the page's thread (BeginMainFrame)", onMain("ProxyMain::BeginMainFrame"));
figure("tasks of the page's thread over 1 ms", onMain("ThreadControllerImpl::RunTask").filter((d) => d > 1));
