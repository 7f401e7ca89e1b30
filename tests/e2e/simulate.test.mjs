// End-to-end test of the "Simulate traffic" panel's settings and empty plot boxes (issue 15):
// the road length, top frequency and number of realisations change what is run (the progress
// and the result say the count), a bad value is named at its box and nothing runs, the link
// and the JSON export carry the settings (a bad link entry is said in the URL note), railway
// mode says plainly that it cannot be simulated, and the empty plot boxes carry a hint until
// there is something to draw.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import { commit, openPage, distinctColours, settle } from "./helpers.mjs";

let session, page;

before(async () => {
  session = await openPage();
  page = session.page;
  await page.click("#uncertain > summary");
  await settle(page);
});

after(async () => {
  await session?.close();
});

const HINTS = ["sim-road-hint", "sim-record-hint", "sim-spectrum-hint"];

test("the empty plot boxes say what will be drawn in them", async () => {
  for (const id of HINTS) assert.equal(await page.isVisible(`#${id}`), true, `${id} shown before anything is drawn`);
});

test("a bad setting is named at its box and nothing is run", async () => {
  await commit(page, "#sim-count", "0");
  const text = await page.textContent("#sim-count-error");
  assert.match(text, /Number of realisations 0 is not allowed: it must be a whole number between 1 and 4096/);
  assert.equal(await page.getAttribute("#sim-count", "aria-invalid"), "true");
  await page.click("#sim-run");
  assert.match(await page.textContent("#sim-status"), /^Not run: the number of realisations box has a refused entry/);
  assert.equal(await page.getAttribute("#sim-status", "data-refused"), "realisations");
  await page.waitForTimeout(500);
  assert.equal(await page.getAttribute("#sim-status", "data-done"), null, "no realisation ran");
  for (const [id, value, words] of [
    ["#sim-length", "10", /Road length 10 m is not allowed: it must be between 64 and 65536 m/],
    ["#sim-fmax", "1000", /Top frequency 1000 Hz is not allowed: it must be between 1 and 100 Hz/],
    ["#sim-count", "2.5", /Number of realisations 2\.5 is not allowed/],
  ]) {
    await commit(page, id, value);
    assert.match(await page.textContent(`${id}-error`), words);
  }
  // leaving the boxes puts the values in use back
  for (const [id, v] of [["#sim-length", "1024"], ["#sim-fmax", "30"], ["#sim-count", "64"]]) {
    await page.fill(id, v);
    await page.press(id, "Enter");
    assert.equal(await page.isHidden(`${id}-error`), true);
  }
});

test("the settings change what is run: 4 realisations on a 512 m road up to 20 Hz", async () => {
  await commit(page, "#sim-length", "512");
  await commit(page, "#sim-fmax", "20");
  await commit(page, "#sim-count", "4");
  assert.equal(await page.textContent("#sim-run"), "Simulate 4 realisations");
  await page.click("#sim-run");
  await page.waitForFunction(() => /^Done/.test(document.getElementById("sim-status").textContent), null, { timeout: 120000 });
  assert.equal(await page.getAttribute("#sim-status", "data-total"), "4");
  assert.equal(await page.getAttribute("#sim-status", "data-done"), "4");
  assert.match(await page.textContent("#sim-status"), /Done: 4 realisations \(road 512 m, up to 20 Hz\)/);
  assert.equal(await page.getAttribute("#sim-share", "data-realisations"), "4");
  assert.match(await page.textContent("#sim-share"), /After 4 realisations/);
  assert.match(await page.getAttribute("#sim-spectrum", "aria-label"), /averaged periodogram of 4 realisations .* to (1[5-9](\.\d+)?|20) Hz/);
  assert.match(await page.getAttribute("#sim-road", "aria-label"), /on a 512 m ring road/);
  for (const id of ["sim-road", "sim-record", "sim-spectrum"]) {
    assert.ok((await distinctColours(page, id)) > 3, `${id} drawn`);
    assert.equal(await page.isVisible(`#${id}-hint`), false, `${id}'s hint hidden once drawn`);
  }
});

test("the settings round-trip through the link, the JSON export and its import; a bad entry is noted", async () => {
  await page.waitForFunction(() => /sim=512:20:4/.test(location.hash), null, { timeout: 10000 });
  const [d] = await Promise.all([page.waitForEvent("download"), page.click("#export-json")]);
  const view = JSON.parse((await readFile(await d.path())).toString("utf8")).view;
  assert.deepEqual(view.simulation, { length_m: 512, f_max_hz: 20, realisations: 4 });
  const other = await session.open("#sim=256:12.5:2");
  assert.equal(await other.inputValue("#sim-length"), "256");
  assert.equal(await other.inputValue("#sim-fmax"), "12.5");
  assert.equal(await other.inputValue("#sim-count"), "2");
  assert.equal(await other.textContent("#sim-run"), "Simulate 2 realisations");
  assert.equal(await other.isVisible("#url-note"), false, "no note for a good link");
  await other.close();
  const bad = await session.open("#sim=10:30:4");
  await bad.waitForSelector("#url-note", { state: "visible" });
  assert.match(await bad.textContent("#url-note"), /sim=10:30:4.*Road length 10 m is not allowed/s);
  assert.equal(await bad.inputValue("#sim-length"), "1024", "the default kept");
  await bad.close();
  // the exported file, opened in another tab with other settings, restores them; a bad
  // entry is refused in words and changes nothing
  const file = JSON.parse((await readFile(await d.path())).toString("utf8"));
  const tab = await session.open("");
  const upload = (json, name) => tab.setInputFiles("#import-json", { name, mimeType: "application/json", buffer: Buffer.from(JSON.stringify(json)) });
  await upload({ ...file, view: { ...file.view, simulation: { length_m: 256, f_max_hz: 12.5, realisations: 2 } } }, "sim.json");
  await tab.waitForFunction(() => document.getElementById("sim-length").value === "256", null, { timeout: 10000 });
  assert.equal(await tab.inputValue("#sim-fmax"), "12.5");
  assert.equal(await tab.inputValue("#sim-count"), "2");
  assert.equal(await tab.textContent("#sim-run"), "Simulate 2 realisations");
  assert.equal(await tab.isVisible("#import-error"), false);
  await upload({ ...file, view: { ...file.view, simulation: { length_m: 10, f_max_hz: 20, realisations: 4 } } }, "badsim.json");
  await tab.waitForFunction(() => !document.getElementById("import-error").hidden, null, { timeout: 10000 });
  assert.match(await tab.textContent("#import-error"), /“badsim\.json”.*simulation.*Road length 10 m is not allowed: it must be between 64 and 65536 m/s);
  assert.equal(await tab.inputValue("#sim-length"), "256", "the settings kept");
  await tab.close();
  // back to the defaults: the entry leaves the link
  await commit(page, "#sim-length", "1024");
  await commit(page, "#sim-fmax", "30");
  await commit(page, "#sim-count", "64");
  await page.waitForFunction(() => !/sim=/.test(location.hash), null, { timeout: 10000 });
});

test("railway mode says plainly that it cannot be simulated", async () => {
  assert.equal(await page.isVisible("#sim-rail"), false);
  await page.check("#mode-rail");
  await settle(page);
  assert.equal(await page.isVisible("#sim-rail"), true);
  assert.match(await page.textContent("#sim-rail"), /road traffic only: in railway mode .* it cannot be\s+run/);
  assert.equal(await page.isDisabled("#sim-run"), true);
  await page.check("#mode-road");
  await settle(page);
  assert.equal(await page.isDisabled("#sim-run"), false);
  assert.deepEqual(session.consoleErrors, []);
});
