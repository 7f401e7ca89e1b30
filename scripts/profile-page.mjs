#!/usr/bin/env node
// Where the page's thread spends a redraw (issue 13): a CPU profile (CDP Profiler, 100 µs
// sampling) of 30 keyboard steps of the speed slider, 150 ms apart, on a built page; prints
// the self and inclusive time per step of the busiest functions. Not a test, not a benchmark
// (the profiler slows the page): for finding what to measure with scripts/bench-page.mjs.
//
//   node scripts/profile-page.mjs DIST_DIR [panels]     (panels: open every panel first)
import { chromium } from "playwright-core";
import { serve } from "../tests/e2e/server.mjs";
const root = process.argv[2];
const panels = process.argv[3] === "panels";
const server = await serve(root);
const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ["--no-sandbox"] });
const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 2 });
const page = await context.newPage();
await page.goto(`${server.url}index.html`);
await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("Redrawn"));
await page.waitForTimeout(1500);
if (panels) {
  for (const id of ["chain", "bands", "distance", "synth"]) await page.evaluate((id) => (document.getElementById(id).open = true), id);
  await page.waitForTimeout(1500);
}
await page.focus("#v");
const cdp = await context.newCDPSession(page);
await cdp.send("Profiler.enable");
await cdp.send("Profiler.setSamplingInterval", { interval: 100 });
await cdp.send("Profiler.start");
for (let i = 0; i < 30; i++) {
  await page.keyboard.press(i % 2 ? "ArrowLeft" : "ArrowRight");
  await page.waitForTimeout(150);
}
const { profile } = await cdp.send("Profiler.stop");
const byId = new Map(profile.nodes.map((n) => [n.id, n]));
const self = new Map();
const dt = profile.timeDeltas;
profile.samples.forEach((id, i) => {
  const n = byId.get(id);
  const f = n.callFrame;
  const key = `${f.functionName || "(anon)"} ${f.url.split("/").pop()}:${f.lineNumber + 1}`;
  self.set(key, (self.get(key) || 0) + (dt[i] || 0) / 1000);
});
// inclusive time: walk parents
const parent = new Map();
for (const n of profile.nodes) for (const c of n.children || []) parent.set(c, n.id);
const incl = new Map();
profile.samples.forEach((id, i) => {
  const seen = new Set();
  for (let x = id; x !== undefined; x = parent.get(x)) {
    const f = byId.get(x).callFrame;
    const key = `${f.functionName || "(anon)"} ${f.url.split("/").pop()}:${f.lineNumber + 1}`;
    if (seen.has(key)) continue;
    seen.add(key);
    incl.set(key, (incl.get(key) || 0) + (dt[i] || 0) / 1000);
  }
});
const top = (m, n) => [...m.entries()].sort((a, b) => b[1] - a[1]).slice(0, n).map(([k, v]) => `${(v / 30).toFixed(2).padStart(7)} ms/step  ${k}`).join("\n");
console.log("SELF\n" + top(self, 25));
console.log("INCLUSIVE\n" + top(incl, 45));
await browser.close();
await server.close();
