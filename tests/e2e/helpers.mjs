// Shared set-up of the end-to-end tests: serve dist/ on 127.0.0.1, drive the Debian Chromium
// with playwright-core, and collect console errors, failed requests and requests off the
// page's origin.
import { copyFile, mkdir, stat } from "node:fs/promises";
import { execFileSync } from "node:child_process";
import { chromium } from "playwright-core";
import { serve } from "./server.mjs";

export const ROOT = new URL("../../", import.meta.url).pathname;
export const OUT = `${ROOT}target/e2e`;

/**
 * The two sizes the suite runs at: a desktop window and a phone (390 × 844 CSS px at device
 * pixel ratio 3, touch, mobile viewport). GROUNDVIB_E2E_VIEWPORT=phone runs the suite at the
 * phone's size; the default is the desktop.
 */
export const SIZES = {
  desktop: { width: 1280, height: 800, deviceScaleFactor: 2, isMobile: false, hasTouch: false },
  phone: { width: 390, height: 844, deviceScaleFactor: 3, isMobile: true, hasTouch: true },
};
export const VIEWPORT = process.env.GROUNDVIB_E2E_VIEWPORT === "phone" ? "phone" : "desktop";

/** Where a performance figure goes: target/e2e/<name>.json (desktop), <name>-phone.json (phone). */
export function figurePath(name) {
  return `${OUT}/${name}${VIEWPORT === "phone" ? "-phone" : ""}.json`;
}

/**
 * Run `fn()` with every panel rendered. An open panel off screen skips its rendering
 * (`content-visibility: auto`, web/style.css) and keeps the layout it last had on screen; a
 * full-page screenshot or a check of the whole page's layout needs each laid out and painted
 * as a reader scrolling to it sees it.
 */
export async function withEveryPanelRendered(page, fn) {
  const set = (value) =>
    page.evaluate((v) => {
      for (const el of document.querySelectorAll(".teach > details, #measured")) el.style.contentVisibility = v;
    }, value);
  await set("visible");
  try {
    return await fn();
  } finally {
    await set("");
  }
}

/**
 * A full-page screenshot as target/e2e/<name>-<desktop|phone>.png (at the desktop size also
 * as <name>.png, the name the docs use), every panel rendered.
 */
export async function screenshot(page, name, size = VIEWPORT) {
  const path = `${OUT}/${name}-${size}.png`;
  // from the top: a sticky plot (narrow screens) is then drawn in its place, not over the page
  const y = await page.evaluate(() => scrollY);
  await page.evaluate(() => scrollTo(0, 0));
  await withEveryPanelRendered(page, () => page.screenshot({ path, fullPage: true }));
  await page.evaluate((top) => scrollTo(0, top), y);
  if (size === "desktop") await copyFile(path, `${OUT}/${name}.png`);
  return path;
}

/** The pause in typing after which a number box commits its entry (web/controls/commit.js), ms. */
export const COMMIT_DELAY = 400;

/** Type `text` into the number box `selector` and commit it with Enter (as a person would). */
export async function commit(page, selector, text) {
  await page.fill(selector, text);
  await page.press(selector, "Enter");
}

/** Collects Content-Security-Policy violations in the page (before any script runs). */
function watchCsp() {
  window.__cspViolations = [];
  document.addEventListener("securitypolicyviolation", (e) => {
    window.__cspViolations.push(`${e.violatedDirective}: ${e.blockedURI || "inline"} (${e.sourceFile}:${e.lineNumber})`);
  });
}

/** Wait until the explorer has drawn its first curve and wired its panels (web/panels/panels.js). */
export async function waitReady(page) {
  await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("Redrawn"));
  await page.evaluate(() => (window.groundvibPage && window.groundvibPage.panels ? window.groundvibPage.panels() : null));
}

/**
 * Open the built page; resolves to {page, consoleErrors, consoleWarnings, offOrigin, failed,
 * cspViolations(), open(path), allowOrigin(origin), url, context, close()} once the first curve is drawn.
 * Options: `size` ("desktop" or "phone", default VIEWPORT), `width`/`height` (CSS px, instead
 * of the size's), `root` (default dist/), `prefix` (serve under a sub-path), `path` (appended to the
 * served URL: "?embed=1", "#v=25", "example.html"), `ready` (wait for the explorer's first
 * curve; false for pages other than the explorer), `bypassCSP` (for injecting test scripts),
 * `headers` (extra response headers, tests/e2e/server.mjs). `open(path, {ready})` opens
 * another page in the same browser, with the same bookkeeping (an absolute URL: a page of
 * another origin, e.g. a host page served by a second server).
 */
export async function openPage({ size = VIEWPORT, width, height, root = `${ROOT}dist`, prefix = "/", path = "", ready = true, bypassCSP = false, headers = {} } = {}) {
  const s = SIZES[size];
  await mkdir(OUT, { recursive: true });
  const server = await serve(root, { prefix, headers });
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: [
      "--no-sandbox",
      "--disable-gpu",
      "--disable-quic",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
    ],
  });
  const context = await browser.newContext({
    viewport: { width: width || s.width, height: height || s.height },
    deviceScaleFactor: s.deviceScaleFactor,
    isMobile: s.isMobile,
    hasTouch: s.hasTouch,
    acceptDownloads: true,
    bypassCSP,
  });
  const origin = new URL(server.url).origin;
  const origins = [origin]; // the origins a request may go to (allowOrigin adds one)
  const consoleErrors = [];
  const consoleWarnings = [];
  const offOrigin = [];
  const failed = [];
  async function open(p = "", { ready: wait = true } = {}) {
    const page = await context.newPage();
    await page.addInitScript(watchCsp);
    page.on("console", (m) => {
      if (m.type() === "error") consoleErrors.push(m.text());
      else if (m.type() === "warning") consoleWarnings.push(m.text());
    });
    page.on("pageerror", (e) => consoleErrors.push(`pageerror: ${e.message}`));
    page.on("request", (r) => {
      const u = r.url();
      if (!origins.some((o) => u.startsWith(`${o}/`)) && !u.startsWith("data:") && !u.startsWith("blob:")) offOrigin.push(u);
    });
    page.on("requestfailed", (r) => failed.push(r.url()));
    page.on("response", (r) => {
      if (r.status() >= 400) failed.push(`${r.status()} ${r.url()}`);
    });
    await page.goto(/^https?:/.test(p) ? p : server.url + p); // an absolute URL: another origin's page
    if (wait) await waitReady(page);
    return page;
  }
  const page = await open(path, { ready });
  return {
    page,
    open,
    url: server.url,
    context,
    consoleErrors,
    consoleWarnings,
    offOrigin,
    failed,
    /** Count requests to `o` (an origin: "http://127.0.0.1:1234") as on the page's origins. */
    allowOrigin: (o) => origins.push(o),
    /** The CSP violations reported so far in `p` (default: the first page). */
    cspViolations: (p = page) => p.evaluate(() => window.__cspViolations),
    close: async () => {
      await browser.close();
      await server.close();
    },
  };
}

/**
 * In the page, a figure of a canvas's pixels: `what` "hash" (a cheap fingerprint) or
 * "colours" (the number of distinct colours, sampled; 0 for a canvas of no size). The main
 * plot ("psd-plot") is read from whoever paints it (window.groundvibPage.plotPixels(): the
 * plot worker holds its canvas).
 */
function pixelFigure(page, id, what) {
  return page.evaluate(
    async ({ id, what }) => {
      let d;
      if (id === "psd-plot" && window.groundvibPage) d = (await window.groundvibPage.plotPixels()).data;
      else {
        const c = document.getElementById(id);
        if (what === "colours" && (!c.width || !c.height)) return 0;
        d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      }
      if (what === "hash") {
        let h = 0; // FNV-like rolling hash
        for (let i = 0; i < d.length; i += 4) h = (h * 31 + d[i] * 3 + d[i + 1] * 5 + d[i + 2] * 7) >>> 0;
        return h;
      }
      const s = new Set();
      for (let i = 0; i < d.length; i += 16) s.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
      return s.size;
    },
    { id, what },
  );
}

/** A cheap fingerprint of a canvas's pixels. */
export function canvasHash(page, id = "psd-plot") {
  return pixelFigure(page, id, "hash");
}

/** Number of distinct colours on a canvas (sampled): a blank canvas has one. */
export function distinctColours(page, id) {
  return pixelFigure(page, id, "colours");
}

/**
 * Two animation frames, then until the page has drawn everything asked for: the curve is
 * computed in the page's workers and the panels are drawn in theirs, so a drawing may take
 * longer than a frame (window.groundvibPage.idle(); the JS API's example page: its view's
 * idle(), as its curves are computed in workers too).
 */
export async function settle(page) {
  await page.evaluate(async () => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    if (window.groundvibPage) await window.groundvibPage.idle();
    if (window.groundvibView && window.groundvibView.idle) await window.groundvibView.idle(); // the JS API's example
  });
}

/** Frequencies of the explorer's main curve as last drawn. */
export function curvePoints(page) {
  return page.evaluate(() => window.groundvibExplorer.curve().frequency_hz.length);
}

/**
 * Drag the slider `#id` by the mouse over `steps` frames and release it; returns
 * `{times, during, after}`: the redraw durations while dragging (performance.measure
 * "redraw") and the main curve's frequency count during the drag and after the release. The
 * slider's number box is set back to its value before the drag.
 */
export async function dragSlider(page, id, steps = 20) {
  const before = await page.getAttribute(`#${id}-number`, "data-value"); // the exact value
  await page.locator(`#${id}`).scrollIntoViewIfNeeded();
  const box = await page.locator(`#${id}`).boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width * 0.3, y);
  await page.mouse.down();
  await page.evaluate(() => performance.clearMeasures("redraw"));
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(box.x + box.width * (0.3 + 0.01 * i), y);
    await settle(page);
  }
  const during = await curvePoints(page);
  const times = await page.evaluate(() => performance.getEntriesByName("redraw").map((m) => m.duration));
  await page.mouse.up();
  await settle(page);
  const after = await curvePoints(page);
  await commit(page, `#${id}-number`, before);
  await settle(page);
  return { times, during, after };
}

/** The median of a list of numbers. */
export function medianOf(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

/**
 * Step the slider `#id` `steps` times from the keyboard (right, left, right, …), one redraw
 * each; returns the redraw durations (performance.measure "redraw") of those steps.
 */
export async function stepSlider(page, id, steps) {
  await page.evaluate(() => performance.clearMeasures("redraw"));
  await page.focus(`#${id}`);
  for (let i = 0; i < steps; i++) {
    await page.keyboard.press(i % 2 ? "ArrowLeft" : "ArrowRight");
    await settle(page);
  }
  return page.evaluate(() => performance.getEntriesByName("redraw").map((m) => m.duration));
}

/**
 * The axe-core audit of `page` (opened with `bypassCSP: true`: axe is injected as an inline
 * script): its violations as [{id, impact, help, nodes}], empty when there are none.
 */
export async function axeViolations(page) {
  await page.addScriptTag({ path: `${ROOT}node_modules/axe-core/axe.min.js` });
  return page.evaluate(async () => {
    const r = await window.axe.run(document, { resultTypes: ["violations"] });
    return r.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.slice(0, 5).map((n) => n.target.join(" ")) }));
  });
}

/** The CLI binary, if it has been built (release first), for the tests that compare with it; else null. */
export async function cli() {
  const targets = [`${ROOT}target`, process.env.CARGO_TARGET_DIR].filter(Boolean);
  for (const bin of targets.flatMap((t) => [`${t}/release/groundvib`, `${t}/debug/groundvib`])) {
    if (await stat(bin).catch(() => null)) return bin;
  }
  return null;
}

/** Run the CLI `bin` with `args`; its standard output read as JSON. */
export function runJson(bin, args) {
  return JSON.parse(execFileSync(bin, args, { stdio: ["ignore", "pipe", "pipe"] }).toString());
}
