// The model page for students (web/model.html): reachable from the explorer, styled by its own
// stylesheet, every equation section present, links back, no request off the origin and no
// console error (its Content-Security-Policy allows only the page's own origin).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { openPage } from "./helpers.mjs";

let session, page;

before(async () => {
  session = await openPage();
  page = session.page;
});

after(async () => {
  await session?.close();
});

test("the explorer links to the model page, which explains the chain with its equations", async () => {
  const link = page.locator('a[href="model.html"]').first();
  assert.equal(await link.count(), 1, "a link to model.html");
  await link.click();
  await page.waitForURL(/model\.html$/);
  assert.equal(await page.textContent("h1"), "How the model works");
  for (const id of ["conventions", "road", "vehicle", "traffic", "load", "ground", "integral", "method2", "site", "railways", "limits", "sources"]) {
    assert.equal(await page.locator(`section#${id} h2`).count(), 1, `section ${id}`);
  }
  const headings = (await page.$$eval("main h2", (hs) => hs.map((h) => h.textContent))).join(" | ");
  for (const eq of ["(eq. 7)", "(Fig. 2)", "(eq. 9)", "(eqs. 8 and 10, corrected)", "(eq. 13)", "(eq. 6)", "(eq. 11)"]) {
    assert.ok(headings.includes(eq), `${eq} in ${headings}`);
  }
  // the chain's diagram: six stages in order, each a link to a section that exists, none cut off
  const stages = await page.$$eval(".chain-diagram a", (as) =>
    as.map((a) => ({ href: a.getAttribute("href"), there: Boolean(document.querySelector(a.getAttribute("href"))), right: a.getBoundingClientRect().right })),
  );
  assert.deepEqual(stages.map((x) => x.href), ["#road", "#vehicle", "#traffic", "#load", "#ground", "#integral"]);
  assert.ok(stages.every((x) => x.there && x.right <= page.viewportSize().width + 1), JSON.stringify(stages));
    // its own stylesheet loaded (a border on the equation boxes)
  const border = await page.$eval(".eq", (el) => getComputedStyle(el).borderLeftStyle);
  assert.equal(border, "solid");
  const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', "content");
  assert.match(csp, /default-src 'self'/);
  await page.click('footer a[href="index.html"]');
  await page.waitForFunction(() => document.getElementById("status")?.textContent.startsWith("Redrawn"));
  assert.deepEqual(session.consoleErrors, []);
  assert.deepEqual(session.offOrigin, []);
  assert.deepEqual(session.failed, []);
});

test("the header and each stage of the chain link to their section of the model page, which exists", async () => {
  await page.waitForFunction(() => document.getElementById("status")?.textContent.startsWith("Redrawn"));
  assert.equal(await page.locator('header a[href="model.html"]').count(), 1, "the header links the model page");
  const want = {
    "chain-road": ["model.html#road", "model.html#railways"],
    "chain-vehicle": ["model.html#vehicle"],
    "chain-mass": ["model.html#traffic", "model.html#railways"],
    "chain-load": ["model.html#load"],
    "chain-halfspace": ["model.html#ground"],
    integrand: ["model.html#integral"],
  };
  for (const [id, hrefs] of Object.entries(want)) {
    const got = await page.$$eval(`#${id} ~ figcaption a`, (as) => as.map((a) => a.getAttribute("href")));
    assert.deepEqual(got, hrefs, id);
  }
  // every link of the explorer into model.html lands on a section that is there
  const targets = await page.$$eval('a[href^="model.html#"]', (as) => [...new Set(as.map((a) => a.getAttribute("href").slice("model.html#".length)))]);
  const m = await session.open("model.html", { ready: false });
  for (const id of targets) assert.equal(await m.locator(`section#${id}`).count(), 1, `model.html#${id}`);
  await m.close();
});

test("the example page points to its code and the API's description, not to a README that is not on the site", async () => {
  const p = await session.open("example.html", { ready: false });
  const text = await p.textContent("main");
  assert.doesNotMatch(text, /README/);
  for (const href of ["example.js", "api.js", "model.html"]) {
    assert.equal(await p.locator(`main a[href="${href}"]`).count(), 1, href);
    const r = await p.request.get(new URL(href, p.url()).href);
    assert.equal(r.status(), 200, `${href} is on the site`);
  }
  await p.close();
  assert.deepEqual(session.consoleErrors, []);
  assert.deepEqual(session.failed, []);
});
