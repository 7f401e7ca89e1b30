// End-to-end test of the compute workers (issue 13): the page starts a pool of workers
// (web/pool.js, sized by navigator.hardwareConcurrency) after its first curve, and every later
// curve is computed there, its frequency grid split across the workers; the merged curve is
// the curve computed in one piece on the page's thread. index.html preloads every module the
// page imports, and lists every worker script for Trunk to copy.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import { openPage, settle } from "./helpers.mjs";

const WEB = new URL("../../web/", import.meta.url);

let session, page;

before(async () => {
  session = await openPage();
  page = session.page;
});

after(async () => {
  await session?.close();
});

test("the curves are computed in the pool, split across the workers, and merge to the one-piece curve", async () => {
  await page.waitForFunction(() => window.groundvibPage.pool().ready, null, { timeout: 30_000 });
  const pool = await page.evaluate(() => ({ size: window.groundvibPage.pool().size, cores: navigator.hardwareConcurrency }));
  assert.ok(pool.size >= 1 && pool.size <= Math.max(1, pool.cores), `pool of ${pool.size} for ${pool.cores} logical processors`);
  await page.focus("#v");
  await page.keyboard.press("ArrowRight");
  await settle(page);
  const r = await page.evaluate(() => {
    const drawn = window.groundvibExplorer.curve();
    const here = window.groundvibPage.computeHere();
    const timing = window.groundvibPage.pool().timing;
    return { drawn: drawn.psd, here: Array.from(here.psd), workers: timing ? timing.worker_ms.length : 0 };
  });
  assert.equal(r.workers, pool.size, "the last curve was computed by every worker of the pool");
  assert.equal(r.drawn.length, r.here.length);
  r.drawn.forEach((x, i) => assert.ok(x === r.here[i] || Math.abs(x - r.here[i]) <= 1e-12 * Math.abs(r.here[i]), `frequency ${i}: ${x} vs ${r.here[i]}`));
});

test("index.html preloads every module app.js imports and lists every worker script", async () => {
  const html = await readFile(new URL("index.html", WEB), "utf8");
  const preloaded = new Set([...html.matchAll(/<link rel="modulepreload" href="([\w.-]+\.js)">/g)].map((m) => m[1]));
  const copied = new Set([...html.matchAll(/<link data-trunk rel="copy-file" href="([\w.-]+)">/g)].map((m) => m[1]));
  const seen = new Set();
  async function visit(file) {
    if (seen.has(file)) return;
    seen.add(file);
    if (file.startsWith("groundvib-")) return; // the wasm modules' glue, made by Trunk
    const src = await readFile(new URL(file, WEB), "utf8");
    for (const m of src.matchAll(/^(?:import|export)[^;]*?from\s+"\.\/([\w.-]+\.js)"/gms)) await visit(m[1]);
  }
  await visit("app.js");
  for (const f of seen) {
    if (f === "app.js" || f.startsWith("groundvib-")) continue;
    assert.ok(preloaded.has(f), `${f} is imported by the page but not preloaded`);
    assert.ok(copied.has(f), `${f} is not copied by Trunk`);
  }
  for (const f of preloaded) assert.ok(seen.has(f), `${f} is preloaded but not imported`);
  for (const w of ["compute-worker.js", "teach-worker.js", "measured-worker.js", "worker-serve.js", "decide-worker.js", "uncertain-worker.js"]) assert.ok(copied.has(w), `${w} is not copied by Trunk`);
});

test("no console errors, no request off the origin", () => {
  assert.deepEqual(session.consoleErrors, []);
  assert.deepEqual(session.offOrigin, []);
  assert.deepEqual(session.failed, []);
});
