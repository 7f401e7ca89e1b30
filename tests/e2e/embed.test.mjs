// End-to-end test of the embedding of issue 28, part 1: the explorer in a frame on a host page
// of another origin (a second server: another port), with the code that "Copy embed code"
// writes, pasted as is. The frame sizes itself (embed.js: the height embed mode posts) at
// widths from 320 to 1600 px: the plot is 16:9 of the frame's width, every slider is whole,
// nothing is left empty or scrolls; without embed.js the documented aspect ratio and minimum
// height still give a usable frame. No console error, no request off the two origins.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdir, writeFile } from "node:fs/promises";
import { OUT, VIEWPORT, openPage, settle, waitReady } from "./helpers.mjs";
import { serve } from "./server.mjs";
import { headersOf, snippet } from "./guide-snippets.mjs";

let session, host, hostDir;

before(async () => {
  // the explorer's server sends the headers of the guide's _headers file
  session = await openPage({ headers: headersOf(await snippet("_headers")) });
  await session.page.context().grantPermissions(["clipboard-read", "clipboard-write"], { origin: new URL(session.url).origin });
  hostDir = `${OUT}/embed-host`;
  await mkdir(hostDir, { recursive: true });
  host = await serve(hostDir);
  session.allowOrigin(new URL(host.url).origin);
});

after(async () => {
  await host?.close();
  await session?.close();
});

/** A host page of the second origin holding `snippet` in a column `width` CSS px wide. */
async function hostPage(name, snippet, { script = true } = {}) {
  const body = script ? snippet : snippet.replace(/<script[^>]*><\/script>/, "");
  const html = `<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>A tram line: the ground vibration</title><link rel="icon" href="data:,">
</head><body style="margin:0"><main style="margin:0 auto; max-width:1600px">
<h1 style="margin:0; font-size:1rem">The new tram line</h1>
${body}
<p id="after">After the frame.</p>
</main></body></html>`;
  await writeFile(`${hostDir}/${name}.html`, html);
  return `${host.url}${name}.html`;
}

/** The embed code the explorer's "Copy embed code" writes, for its state now. */
async function copiedCode(p) {
  await p.click("#copy-embed");
  await p.waitForFunction(() => /copied|selected/.test(document.getElementById("embed-status").textContent));
  return p.inputValue("#embed-code");
}

/** Inside the frame: its size, the plot box's, the sliders' boxes and whether it scrolls. */
function frameLayout(frame) {
  return frame.evaluate(() => {
    const root = document.documentElement;
    const wrap = document.getElementById("canvas-wrap").getBoundingClientRect();
    const rows = [...document.querySelectorAll("#sliders > .control")].filter((r) => !r.hidden);
    return {
      width: root.clientWidth,
      height: root.clientHeight,
      scrollHeight: root.scrollHeight,
      scrollWidth: root.scrollWidth,
      plot: [wrap.width, wrap.height],
      rows: rows.map((r) => {
        const b = r.getBoundingClientRect();
        return { key: r.dataset.key, top: b.top, bottom: b.bottom, left: b.left, right: b.right };
      }),
    };
  });
}

test("Copy embed code writes the iframe and the resize script for this state, and previews it", async () => {
  const p = await session.open("#v=25&a=40");
  const code = await copiedCode(p);
  const origin = new URL(session.url).origin;
  assert.match(code, new RegExp(`<iframe src="${origin}/(index\\.html)?\\?embed=1&amp;controls=v,a#v=25&amp;a=40"`));
  assert.match(code, / title="groundvib: [^"]+"/);
  assert.match(code, /style="width:100%; aspect-ratio: 16 \/ 10; min-height: \d+px; border: 0"/);
  assert.match(code, new RegExp(`<script src="${origin}/embed\\.js" defer></script>`));
  assert.equal(await p.evaluate(() => navigator.clipboard.readText()), code, "the code is on the clipboard");
  // ticking a slider puts it in the code
  await p.check("#embed-with-u0");
  assert.match(await p.inputValue("#embed-code"), /controls=v,u0,a/);
  // the preview is the frame the code gives, sized by the height it posts
  const preview = p.locator("#embed-preview");
  await preview.scrollIntoViewIfNeeded();
  await p.waitForFunction(() => {
    const f = document.getElementById("embed-preview");
    return !f.hidden && f.contentDocument && f.contentDocument.body.classList.contains("embed") && f.style.height !== "";
  });
  const inner = p.frameLocator("#embed-preview");
  for (const key of ["v", "u0", "a"]) assert.equal(await inner.locator(`#${key}`).isVisible(), true, `${key} in the preview`);
  assert.equal(await inner.locator("#xi1").isVisible(), false);
  assert.deepEqual(await session.cspViolations(p), []);
  await p.close();
});

test("the guide's iframe snippet is what Copy embed code writes", async () => {
  const p = await session.open("index.html#v=25&a=40");
  assert.equal(await copiedCode(p), await snippet("iframe", session.url));
  await p.close();
});

const WIDTHS = VIEWPORT === "phone" ? [320, 390, 1280] : [390, 900, 1280, 1600];

for (const width of WIDTHS) {
  test(`at ${width} px the frame sizes itself: a 16:9 plot, every slider whole, no empty space, no scrolling`, async () => {
    const explorer = await session.open("#a=40");
    await explorer.evaluate(() => (document.getElementById("embed-box").open = true));
    await explorer.check("#embed-with-u0"); // three sliders
    const code = await copiedCode(explorer);
    await explorer.close();
    const url = await hostPage(`sized-${width}`, code);
    const p = await session.open(url, { ready: false });
    await p.setViewportSize({ width, height: 900 });
    const frame = p.frameLocator("iframe").owner();
    const handle = await (await frame.elementHandle()).contentFrame();
    await handle.waitForFunction(() => document.getElementById("status").textContent.startsWith("Redrawn"));
    // embed.js has set the frame's height from the posted height: the plot box is 16:9
    const want = Math.min(720, Math.max(180, (width * 9) / 16));
    await p.waitForFunction(() => document.querySelector("iframe").style.height !== "");
    await handle.waitForFunction((w) => Math.abs(document.getElementById("canvas-wrap").getBoundingClientRect().height - w) <= 2, want);
    await settle(p);
    await p.screenshot({ path: `${OUT}/embed-frame-${width}.png`, fullPage: true });
    const l = await frameLayout(handle);
    const hostWidth = await p.evaluate(() => [document.documentElement.scrollWidth, document.documentElement.clientWidth]);
    assert.ok(hostWidth[0] <= hostWidth[1], `the host page does not scroll sideways: ${hostWidth}`);
    assert.equal(l.width, width, "the frame is as wide as the host's column");
    assert.ok(l.scrollHeight <= l.height + 1, `nothing scrolls in the frame: ${l.scrollHeight} > ${l.height}`);
    assert.ok(l.scrollWidth <= l.width, "nor sideways");
    assert.ok(Math.abs(l.plot[1] - want) <= 2, `the plot is ${l.plot[1]} px high, ${want} wanted (16:9, 180 to 720)`);
    assert.deepEqual(l.rows.map((r) => r.key), ["v", "u0", "a"]);
    for (const r of l.rows) {
      assert.ok(r.top >= 0 && r.bottom <= l.height && r.left >= 0 && r.right <= l.width, `slider ${r.key} is whole: ${JSON.stringify(r)}`);
    }
    // no empty space: the last slider ends within a few px of the frame's bottom
    const lastRow = Math.max(...l.rows.map((r) => r.bottom));
    assert.ok(l.height - lastRow < 24, `empty space under the sliders: ${l.height - lastRow} px`);
    assert.deepEqual(session.consoleErrors, []);
    assert.deepEqual(session.offOrigin, []);
    assert.deepEqual(session.failed, []);
    await p.close();
  });
}

for (const width of [320, 1600]) {
  test(`without embed.js, at ${width} px the documented style gives a usable frame`, async () => {
    const explorer = await session.open("");
    const code = await copiedCode(explorer);
    await explorer.close();
    const url = await hostPage(`fallback-${width}`, code, { script: false });
    const p = await session.open(url, { ready: false });
    await p.setViewportSize({ width, height: 900 });
    const handle = await (await p.locator("iframe").elementHandle()).contentFrame();
    await waitReady(handle);
    await settle(p);
    const l = await frameLayout(handle);
    const box = await p.locator("iframe").boundingBox();
    assert.equal(Math.round(box.width), width);
    assert.ok(l.scrollWidth <= l.width, "nothing scrolls sideways");
    assert.ok(l.plot[1] >= 140, `a plot of ${l.plot[1]} px`);
    for (const r of l.rows) assert.ok(r.bottom <= l.height && r.right <= l.width, `slider ${r.key} is whole in the frame`);
    assert.ok(l.height - Math.max(...l.rows.map((r) => r.bottom)) < 24, "the plot takes the frame's height");
    assert.deepEqual(session.consoleErrors, []);
    assert.deepEqual(session.offOrigin, []);
    await p.close();
  });
}

test("embed mode answers its parent's ask with its height, as the documented message", async () => {
  const explorer = await session.open("");
  const code = await copiedCode(explorer);
  await explorer.close();
  const url = await hostPage("ask", code, { script: false });
  const p = await session.open(url, { ready: false });
  const handle = await (await p.locator("iframe").elementHandle()).contentFrame();
  await waitReady(handle);
  const got = await p.evaluate(async () => {
    const seen = [];
    addEventListener("message", (e) => seen.push(e.data));
    document.querySelector("iframe").contentWindow.postMessage({ type: "groundvib:ask" }, "*");
    while (!seen.length) await new Promise((r) => requestAnimationFrame(r));
    return seen;
  });
  assert.ok(got.length >= 1);
  assert.equal(got[0].type, "groundvib:resize");
  assert.ok(Number.isInteger(got[0].height) && got[0].height > 200, JSON.stringify(got));
  await p.close();
});

test("embed.js sizes only the frame a message comes from, and ignores one from elsewhere", async () => {
  const explorer = await session.open("");
  const code = await copiedCode(explorer);
  await explorer.close();
  const url = await hostPage("source", `${code}\n${code.replace(/<script[^>]*><\/script>/, "")}`);
  const p = await session.open(url, { ready: false });
  const frames = p.locator("iframe");
  await p.waitForFunction(() => [...document.querySelectorAll("iframe")].every((f) => f.style.height !== ""));
  const sized = await p.evaluate(() => [...document.querySelectorAll("iframe")].map((f) => f.style.height));
  // a message from the host page itself (not one of its frames) is not obeyed
  const after = await p.evaluate(async () => {
    postMessage({ type: "groundvib:resize", height: 55 }, "*");
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return [...document.querySelectorAll("iframe")].map((f) => f.style.height);
  });
  assert.deepEqual(after, sized, "a message from the host's own window resizes nothing");
  assert.equal(await frames.count(), 2);
  assert.ok(sized.every((h) => parseFloat(h) > 200), `both frames sized: ${sized}`);
  await p.close();
});
