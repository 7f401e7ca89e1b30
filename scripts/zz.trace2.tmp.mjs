#!/usr/bin/env node
// A Chromium trace (devtools.timeline) of 20 keyboard steps of the speed slider on a built
// page, written to /tmp/trace.json (open it in chrome://tracing or Perfetto): the page's
// thread, the compute workers and the frame of each input (layout, paint, commit) on one time
// line, to see when the workers' answer is taken (issue 13). Not a test.
//
//   node scripts/trace-redraw.mjs DIST_DIR [panels]     (panels: open every panel first)
import { chromium } from "playwright-core";
import { serve } from "../tests/e2e/server.mjs";
import { writeFileSync } from "node:fs";
const root = process.argv[2];
const server = await serve(root);
const url = `${server.url}index.html`;
const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ["--no-sandbox"] });
const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 2 });
const page = await context.newPage();
await page.goto(url);
await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("Redrawn"));
await page.waitForTimeout(1500);
if (process.argv[3] === "panels") {
  for (const id of ["chain", "bands", "distance", "synth"]) await page.evaluate((id) => (document.getElementById(id).open = true), id);
  await page.waitForTimeout(2000);
}
await page.focus("#v");
await browser.startTracing(page, { categories: ["devtools.timeline", "toplevel", "blink.user_timing", "disabled-by-default-devtools.timeline", "blink", "v8", "cc", "renderer.scheduler", "input"] });
for (let i = 0; i < 20; i++) {
  await page.keyboard.press(i % 2 ? "ArrowLeft" : "ArrowRight");
  await page.waitForTimeout(120);
}
const buf = await browser.stopTracing();
writeFileSync("/tmp/trace.json", buf);
await browser.close();
server.close();
