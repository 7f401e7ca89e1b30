// End-to-end test of issue 28, parts 2, 3 and 5: the <groundvib-plot> element and the JS API
// (mount) on a host page of another origin (a second server: another port), with the headers
// and the Content-Security-Policy that docs/guide-embed.md documents, followed as written:
// the explorer's server sends Access-Control-Allow-Origin; the host's CSP allows the
// explorer's origin in script-src and connect-src, and blob: and it in worker-src. The element draws
// and follows its attributes, a bad attribute is said in it; mount draws, setParams redraws, a
// bad key throws an Error with `key`; the curves are computed in workers, so that no long task
// (over 50 ms) runs on the host's thread while its sliders move (PerformanceObserver
// "longtask"). Without the CORS header, the element and mount say why in words. No console
// error, no CSP violation, no request off the two origins.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdir, writeFile } from "node:fs/promises";
import { OUT, ROOT, figurePath, openPage } from "./helpers.mjs";
import { serve } from "./server.mjs";
import { headersOf, snippet } from "./guide-snippets.mjs";

let session, host, explorer, hostDir;

/** The explorer's headers: the guide's _headers file. */
let CORS;

/** The host page's CSP: the guide's, for the explorer at `url`. */
const hostCsp = (url) => snippet("host-csp", url);

before(async () => {
  CORS = headersOf(await snippet("_headers"));
  assert.equal(CORS["access-control-allow-origin"], "*");
  session = await openPage({ headers: CORS, path: "example.html", ready: false });
  explorer = new URL(session.url).origin;
  hostDir = `${OUT}/embed-api-host`;
  await mkdir(hostDir, { recursive: true });
  host = await serve(hostDir);
  session.allowOrigin(new URL(host.url).origin);
});

after(async () => {
  await host?.close();
  await session?.close();
});

/** Write the host page `name`.html (its `body`, its CSP for the explorer at `at`) and its scripts. */
async function hostPage(name, body, { at = session.url, scripts = {} } = {}) {
  for (const [file, text] of Object.entries(scripts)) await writeFile(`${hostDir}/${file}`, text);
  await writeFile(
    `${hostDir}/${name}.html`,
    `<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="${await hostCsp(at)}">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>A tram line: the ground vibration</title><link rel="icon" href="data:,">
</head><body><main><h1>The new tram line</h1>
${body}
</main></body></html>`,
  );
  return `${host.url}${name}.html`;
}

/**
 * A fingerprint of what a plot shows, in `p`: `find` (a function body) returns the view or the
 * element, whose pixels() reads its plot worker's canvas.
 */
function pixels(p, find) {
  return p.evaluate(async (f) => {
    const { width, data: d } = await new Function(f)().pixels();
    let h = 0;
    let ink = 0;
    for (let i = 0; i < d.length; i += 4) {
      h = (h * 31 + d[i] * 3 + d[i + 1] * 5 + d[i + 2] * 7) >>> 0;
      if (d[i + 3] && (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200)) ink++;
    }
    return { hash: h, ink, width };
  }, find);
}

/** Watch long tasks in `p` from now on (PerformanceObserver "longtask"). */
const watchLongTasks = (p) =>
  p.evaluate(() => {
    window.__long = [];
    new PerformanceObserver((l) => window.__long.push(...l.getEntries().map((e) => Math.round(e.duration)))).observe({ type: "longtask" });
  });

/** Step the range `selector` (in `frame`: a page or the element's shadow host) `n` times from the keyboard, each drawn. */
async function stepRange(p, locator, n, idle) {
  await locator.focus();
  for (let i = 0; i < n; i++) {
    await p.keyboard.press(i % 2 ? "ArrowLeft" : "ArrowRight");
    await p.evaluate(idle);
  }
}

test("the element from one script tag: draws in its shadow DOM, follows its attributes, fires change", async () => {
  const url = await hostPage("element", await snippet("element", session.url));
  const p = await session.open(url, { ready: false });
  await p.waitForFunction(() => customElements.get("groundvib-plot") && document.getElementById("tram-plot").view);
  const canvas = "return document.getElementById('tram-plot')";
  const first = await pixels(p, canvas);
  assert.ok(first.ink > 500, `the plot is drawn (${first.ink} inked pixels)`);
  const r = await p.evaluate(() => {
    const el = document.getElementById("tram-plot");
    return {
      version: el.version,
      params: el.getParams(),
      light: document.querySelectorAll("canvas, input").length, // nothing in the host's own DOM
      sliders: [...el.shadowRoot.querySelectorAll("input[type=range]")].map((e) => e.dataset.key),
      unit: el.getCurve().unit,
    };
  });
  assert.match(r.version, /^\d+\.\d+\.\d+$/);
  assert.equal(r.params.v, 25);
  assert.equal(r.params.a, 40);
  assert.equal(r.light, 0);
  assert.deepEqual(r.sliders, ["v", "a"]);
  assert.match(r.unit, /\(m\/s\)\^2\/Hz/, "quantity=velocity");
  // an attribute changes: the plot follows, a change event says so
  const event = await p.evaluate(async () => {
    const el = document.getElementById("tram-plot");
    const got = new Promise((ok) => el.addEventListener("change", (e) => ok(e.detail.params.a), { once: true }));
    el.setAttribute("a", "100");
    return got;
  });
  assert.equal(event, 100);
  await p.evaluate(() => document.getElementById("tram-plot").idle());
  assert.notEqual((await pixels(p, canvas)).hash, first.hash, "the plot is redrawn");
  // the link's mix and railway keys, as attributes
  const mixed = await p.evaluate(async () => {
    const el = document.getElementById("tram-plot");
    el.setAttribute("mix", "car:1200:2,truck:150:5");
    await new Promise((ok) => el.addEventListener("change", ok, { once: true }));
    const mix = el.getMix();
    el.setAttribute("mode", "rail");
    el.setAttribute("tph", "12");
    await new Promise((ok) => el.addEventListener("change", ok, { once: true }));
    return { mix, railway: el.getRailway(), mode: el.getSummary().mode };
  });
  assert.deepEqual(mixed.mix.map((s) => s.preset), ["car", "truck"]);
  assert.equal(mixed.railway.trains_per_hour, 12);
  assert.equal(mixed.mode, "rail");
  assert.deepEqual(await session.cspViolations(p), []);
  assert.deepEqual(session.consoleErrors, []);
  assert.deepEqual(session.consoleWarnings.filter((w) => w.startsWith("groundvib:")), [], "no warning of the plot's: the workers started");
  assert.deepEqual(session.offOrigin, []);
  assert.deepEqual(session.failed, []);
  await p.close();
});

test("a bad attribute is said in the element, in words; a bad change keeps the last plot and says why", async () => {
  const url = await hostPage(
    "element-bad",
    `<script src="${session.url}groundvib.js" type="module"></script>
<groundvib-plot id="bad" v="fast"></groundvib-plot>
<groundvib-plot id="unknown" speed="3"></groundvib-plot>
<groundvib-plot id="slider" controls="v,speed"></groundvib-plot>
<groundvib-plot id="good" a="40"></groundvib-plot>`,
  );
  const p = await session.open(url, { ready: false });
  const ids = ["bad", "unknown", "slider", "good"];
  await p.waitForFunction((list) => list.every((id) => document.getElementById(id).ready), ids);
  await p.evaluate((list) => Promise.all(list.map((id) => document.getElementById(id).ready)), ids);
  const say = (id) => p.evaluate((i) => document.getElementById(i).shadowRoot.querySelector("[role=alert]").textContent, id);
  assert.match(await say("bad"), /“v=fast”: not a number/);
  assert.match(await say("unknown"), /`speed` is not a key of the plot/);
  assert.match(await say("slider"), /“controls” lists “speed”, which is not a slider/);
  assert.equal(await say("good"), "");
  await p.evaluate(() => document.getElementById("good").setAttribute("a", "-3"));
  await p.waitForFunction(() => document.getElementById("good").shadowRoot.querySelector("[role=alert]").textContent !== "");
  assert.match(await say("good"), /“a=-3”/);
  assert.equal(await p.evaluate(() => document.getElementById("good").getParams().a), 40, "the last good plot stays");
  assert.deepEqual(await session.cspViolations(p), []);
  assert.deepEqual(session.consoleErrors, []);
  await p.close();
});

/** The host's own script: the guide's mount snippet, for the explorer at `at`. */
const mountJs = (at) => snippet("mount", at);

test("mount from another origin: draws, setParams redraws, a bad key throws with key, no long task while the sliders move", async () => {
  const url = await hostPage("mount", `<div id="here"></div><script type="module" src="host-mount.js"></script>`, {
    scripts: { "host-mount.js": await mountJs(session.url) },
  });
  const p = await session.open(url, { ready: false });
  await p.waitForFunction(() => window.groundvibView);
  const canvas = "return window.groundvibView";
  const first = await pixels(p, canvas);
  assert.ok(first.ink > 500);
  const handed = await p.evaluate(() => {
    try {
      document.querySelector(".gv-mount canvas").getContext("2d");
      return false;
    } catch {
      return true; // the canvas was handed to the plot worker (transferControlToOffscreen)
    }
  });
  assert.ok(handed, "the plot worker paints the plot, not the host's thread");
  const r = await p.evaluate(async () => {
    const view = window.groundvibView;
    view.setParams({ a: 100 });
    await view.idle();
    const out = { a: view.getParams().a, version: view.version };
    for (const [what, fn] of [
      ["speed", () => view.setParams({ speed: 3 })],
      ["negative", () => view.setParams({ a: -1 })],
      ["mix", () => view.set({ mix: "bicycle:10:2" })],
      ["criteria", () => view.set({ criteria: "nothing-such" })],
    ]) {
      try {
        fn();
        out[what] = "no error";
      } catch (e) {
        out[what] = { key: e.key, isError: e instanceof Error, message: e.message };
      }
    }
    view.set({ mix: "car:1200:2,truck:150:5", criteria: view.getCriteria().join(",") });
    await view.idle();
    out.mixAfter = view.getMix();
    return out;
  });
  assert.equal(r.a, 100);
  assert.notEqual((await pixels(p, canvas)).hash, first.hash, "setParams redraws");
  assert.equal(r.speed.key, "speed");
  assert.ok(r.speed.isError);
  assert.equal(r.negative.key, "a");
  assert.equal(r.mix.key, "mix");
  assert.match(r.mix.message, /PRESET:FLOW:AXLES/);
  assert.equal(r.criteria.key, "criteria");
  assert.match(r.criteria.message, /not a criterion/);
  assert.deepEqual(r.mixAfter.map((m) => [m.preset, m.flow_per_hour, m.axles]), [["car", 1200, 2], ["truck", 150, 5]], "the link's mix= through set()");
  // the sliders move: no long task on the host's thread (the curves are computed in workers)
  await watchLongTasks(p);
  const idle = () => window.groundvibView.idle();
  await stepRange(p, p.locator(".gv-mount input[data-key=v]"), 30, idle);
  await stepRange(p, p.locator(".gv-mount input[data-key=a]"), 30, idle);
  const long = await p.evaluate(() => window.__long);
  const draws = await p.evaluate(() => performance.getEntriesByName("groundvib:draw").map((m) => m.duration).sort((a, b) => a - b));
  const q = (f) => Math.round(draws[Math.floor(f * (draws.length - 1))] * 10) / 10;
  const figure = { steps: 60, long_tasks_ms: long, draw_ms: { median: q(0.5), p90: q(0.9), max: q(1), samples: draws.length } };
  await writeFile(figurePath("embed-longtask"), JSON.stringify({ ...figure, note: "mount() on a host page of another origin, each slider step drawn; draw_ms: the page's thread's drawing (groundvib:draw)" }, null, 1));
  assert.deepEqual(long.filter((d) => d > 50), [], `long tasks on the host's thread: ${long}`);
  assert.deepEqual(await session.cspViolations(p), []);
  assert.deepEqual(session.consoleErrors, []);
  assert.deepEqual(session.offOrigin, []);
  assert.deepEqual(session.failed, []);
  await p.close();
});

test("without the CORS header, the element and mount say why in the host's page", async () => {
  // the explorer's files served without the header; for mount, with it on the scripts only
  const bare = await serve(`${ROOT}dist`);
  const scriptsOnly = await serve(`${ROOT}dist`, { headers: (path) => (path.endsWith(".js") ? CORS : {}) });
  try {
    const page = await session.context.newPage(); // its console's CORS errors are expected
    await page.goto(await hostPage("no-cors", await snippet("element", bare.url), { at: bare.url }));
    await page.waitForFunction(() => document.getElementById("tram-plot").shadowRoot?.textContent);
    const said = await page.evaluate(() => document.getElementById("tram-plot").shadowRoot.textContent);
    assert.match(said, /could not load its script/);
    assert.match(said, /Access-Control-Allow-Origin/);
    await page.goto(
      await hostPage("no-cors-mount", `<div id="here"></div><script type="module" src="host-mount-bare.js"></script>`, {
        at: scriptsOnly.url,
        scripts: { "host-mount-bare.js": await mountJs(scriptsOnly.url) },
      }),
    );
    await page.waitForFunction(() => document.querySelector("#here [role=alert]"));
    const inElement = await page.textContent("#here");
    assert.match(inElement, /could not load its files from .*Access-Control-Allow-Origin/);
    await page.close();
  } finally {
    await bare.close();
    await scriptsOnly.close();
  }
});
