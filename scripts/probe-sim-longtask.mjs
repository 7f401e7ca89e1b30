// Probe: the longest main-thread task (PerformanceObserver "longtask", > 50 ms) while the
// uncertainty panel's "Simulate traffic" runs its default realisations on the built page.
//   PATH=$PWD/node_modules/.bin:$PATH node scripts/probe-sim-longtask.mjs [dist-dir] [throttle]
// `throttle`: a CPU slow-down factor for the page (Chromium's DevTools emulation, e.g. 4 for a
// slow phone), default 1. The wait polls every 500 ms (not every animation frame, which would
// add the probe's own work to the page's thread). Prints one JSON line: {root, throttle,
// longTasks (ms), longest (ms), realisations}.
import { openPage, settle, ROOT } from "../tests/e2e/helpers.mjs";

const root = process.argv[2] || `${ROOT}dist`;
const throttle = Number(process.argv[3] || 1);
const s = await openPage({ root });
const page = s.page;
if (throttle > 1) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Emulation.setCPUThrottlingRate", { rate: throttle });
}
await page.click("#uncertain > summary");
await settle(page);
await page.evaluate(() => {
  window.__long = [];
  new PerformanceObserver((l) => window.__long.push(...l.getEntries().map((e) => e.duration))).observe({ type: "longtask" });
});
await page.click("#sim-run");
await page.waitForFunction(() => /^Done/.test(document.getElementById("sim-status").textContent), null, { timeout: 600000, polling: 500 });
// the last drawing (a task after the last message)
await page.waitForTimeout(1500);
const long = await page.evaluate(() => window.__long);
const realisations = await page.getAttribute("#sim-share", "data-realisations");
console.log(JSON.stringify({ root, throttle, longTasks: long.map((d) => Math.round(d)), longest: Math.round(Math.max(0, ...long)), realisations }));
await s.close();
