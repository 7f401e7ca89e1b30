// End-to-end test of the uncertainty band on the main plot (dist/, issue 15): with a range
// given, the p10–p90 band is computed in the uncertainty worker once the sliders pause,
// announced under the plot ("computing band…", then done), shaded behind the curve (the
// canvas's pixels between p10 and p90 are the band's tint, not the white background) and
// named in the legend; a slider step marks it stale (faded, "updating") until the new band
// arrives; removing the range removes it.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { commit, openPage, settle } from "./helpers.mjs";

let session, page;

before(async () => {
  session = await openPage();
  page = session.page;
  await settle(page);
  await page.click("#uncertain > summary");
});

after(async () => {
  await session?.close();
});

const legend = () => page.$$eval("#plot-legend li", (lis) => lis.map((li) => li.textContent));
const bandState = () => page.getAttribute("#plot-band-status", "data-state");
const waitDone = () => page.waitForFunction(() => document.getElementById("plot-band-status").dataset.state === "done", null, { timeout: 60000 });

/**
 * Points inside the band and away from the lines: per canvas column across the plot where
 * the band is at least 14 device pixels tall, the row halfway between the p90 and the
 * curve (or the p10 and the curve, whichever gap is larger), with that pixel's colour.
 */
function bandPixels() {
  return page.evaluate(async () => {
    const ex = window.groundvibExplorer;
    // the pixels as drawn (by the plot worker, when it draws the plot)
    const c = await window.groundvibPage.plotPixels();
    const at = (x, y) => c.data.slice((y * c.width + x) * 4, (y * c.width + x) * 4 + 3);
    const out = [];
    for (let k = 1; k < 40; k++) {
      const x = Math.round((c.width * k) / 40);
      const b = ex.band_at(x);
      const p = ex.probe(x);
      if (!b || !p || b.y_p10 - b.y_p90 < 14) continue;
      const up = p.y - b.y_p90;
      const down = b.y_p10 - p.y;
      const y = Math.round(up > down ? (b.y_p90 + p.y) / 2 : (b.y_p10 + p.y) / 2);
      if (Math.max(up, down) < 8) continue;
      const [r, g, bl] = at(x, y);
      out.push({ x, y, r, g, b: bl, stale: b.stale });
    }
    return out;
  });
}

const tinted = (px) => px.r < 225 && px.b > px.r + 20; // the sky-blue shading on white
const white = (px) => px.r > 250 && px.g > 250 && px.b > 250;

test("band: shaded behind the main curve with a legend entry, stale after a slider step, gone with the range", async () => {
  await commit(page, "#vary-samples", "16");
  await page.click("#vary-add"); // soil damping D from 0.8 to 1.25 times its value
  await page.waitForFunction(() => /computing band/.test(document.getElementById("plot-band-status").textContent), null, { timeout: 10000 });
  await waitDone();
  await page.waitForFunction(() => [...document.querySelectorAll("#plot-legend li")].some((li) => li.textContent === "p10–p90 band (16 samples)"), null, { timeout: 10000 });
  assert.ok((await legend()).includes("p50 (16 samples)"));
  const band = await bandPixels();
  assert.ok(band.length >= 3, `${band.length} columns with a band at least 14 px tall`);
  const shaded = band.filter(tinted);
  assert.ok(shaded.length >= band.length * 0.7, `shaded: ${JSON.stringify(band.slice(0, 6))}`);
  assert.ok(band.every((p) => !p.stale));

  // a slider step: the band of the old state is marked stale (faded) until the new one comes
  await page.focus("#v");
  await page.keyboard.press("ArrowRight");
  await settle(page);
  assert.equal(await bandState(), "stale");
  assert.match(await page.textContent("#plot-band-status"), /computing band/);
  assert.ok((await legend()).includes("p10–p90 band (16 samples, updating)"), (await legend()).join(" | "));
  const faded = await page.evaluate(() => window.groundvibExplorer.band_at(window.groundvibPage.plotSize().width / 2));
  assert.equal(faded.stale, true);
  await waitDone();
  assert.ok((await legend()).includes("p10–p90 band (16 samples)"));
  const fresh = await bandPixels();
  assert.ok(fresh.length >= 3 && fresh.every((p) => !p.stale) && fresh.filter(tinted).length >= fresh.length * 0.7, JSON.stringify(fresh.slice(0, 6)));

  // removing the range removes the band: those pixels are the background again
  await page.click(".vary-row .vary-remove");
  await settle(page);
  await page.waitForFunction(() => window.groundvibExplorer.band_at(window.groundvibPage.plotSize().width / 2) === null, null, { timeout: 10000 });
  assert.ok(!(await legend()).some((t) => /p10–p90/.test(t)));
  const gone = await page.evaluate(async (pts) => {
    const c = await window.groundvibPage.plotPixels();
    return pts.map(({ x, y }) => {
      const [r, g, b] = c.data.slice((y * c.width + x) * 4, (y * c.width + x) * 4 + 3);
      return { r, g, b };
    });
  }, fresh);
  assert.ok(gone.filter(white).length >= gone.length * 0.6, `after removing: ${JSON.stringify(gone.slice(0, 6))}`);
  assert.ok(await page.isHidden("#plot-band-status"));
});

test("band: the percentiles of the band RMS, the VdB and the ticked criteria's margins; with LO = HI they are the bands panel's values", async () => {
  await page.click("#bands > summary");
  await settle(page);
  const box = await page.$('#criteria-list input[type=checkbox][value="vc-e"]');
  if (!(await box.isChecked())) await box.check();
  await page.click("#vary-add"); // soil damping
  const key = await page.inputValue(".vary-row select");
  const value = await page.evaluate((k) => window.groundvibExplorer.params()[k], key);
  await commit(page, ".vary-row .vary-lo", String(value));
  await commit(page, ".vary-row .vary-hi", String(value));
  await page.waitForFunction(() => {
    const t = document.getElementById("band-stats");
    return !t.hidden && t.querySelector('tr[data-key="margin-vc-e"]');
  }, null, { timeout: 60000 });
  await settle(page);
  const rows = await page.$$eval("#band-stats tbody tr", (trs) =>
    trs.map((tr) => ({ key: tr.dataset.key, label: tr.cells[0].textContent, p: [...tr.cells].slice(1).map((c) => Number(c.dataset.value)) })),
  );
  const ticked = await page.$$eval("#criteria-list input:checked", (b) => b.map((x) => `margin-${x.value}`));
  assert.deepEqual(rows.map((r) => r.key), ["rms", "vdb", ...ticked], "the RMS, the VdB, then each ticked criterion");
  assert.match(rows[0].label, /^Band RMS of the acceleration \(m\/s²\)$/, "the plotted quantity, with its unit");
  const vce = rows.find((r) => r.key === "margin-vc-e");
  assert.match(vce.label, /^Margin to VC-E/);
  for (const r of rows) assert.ok(r.p[0] === r.p[1] && r.p[1] === r.p[2], `LO = HI: one value, ${JSON.stringify(r)}`);
  // the bands panel's own overall level and VC-E margin (printed to 0.1 dB)
  const total = await page.textContent("#bands-total");
  const vdb = Number(total.match(/= ([\d.-]+) VdB re 1 µin\/s/)[1]);
  assert.ok(Math.abs(rows[1].p[1] - vdb) <= 0.1, `VdB: band ${rows[1].p[1]}, bands panel ${vdb}`);
  const li = await page.$$eval("#criteria-result li", (lis) => lis.map((l) => l.textContent).find((t) => t.startsWith("VC-E")));
  const m = li.match(/is ([\d.]+) dB (above|below)/);
  const margin = Number(m[1]) * (m[2] === "above" ? 1 : -1);
  assert.ok(Math.abs(vce.p[1] - margin) <= 0.1, `margin: band ${vce.p[1]}, bands panel ${margin} (${li})`);
  // a real range: p10 < p50 < p90 for the RMS
  await commit(page, ".vary-row .vary-hi", String(value * 2));
  await page.waitForFunction(() => {
    const tr = document.querySelector('#band-stats tr[data-key="rms"]');
    return tr && Number(tr.cells[1].dataset.value) < Number(tr.cells[3].dataset.value);
  }, null, { timeout: 60000 });
  const rms = await page.$$eval('#band-stats tr[data-key="rms"] td', (tds) => tds.map((td) => Number(td.dataset.value)));
  assert.ok(rms[0] < rms[1] && rms[1] < rms[2], rms.join(" "));
  await page.click(".vary-row .vary-remove");
  await page.waitForFunction(() => document.getElementById("band-stats").hidden, null, { timeout: 10000 });
});

test("band: a Vary button beside each parameter adds its range in the uncertainty panel and focuses it", async () => {
  const buttons = await page.$$eval("#sliders .vary-here, #other-params .vary-here", (bs) => bs.map((b) => b.getAttribute("aria-label")));
  const sliders = await page.$$eval("#sliders > [data-key]", (rows) => rows.length);
  assert.ok(buttons.length >= sliders, `${buttons.length} Vary buttons for ${sliders} sliders`);
  assert.ok(buttons.some((l) => /^Vary Speed v/.test(l)), buttons.slice(0, 4).join(" | "));
  await page.click('#sliders > [data-key="xi1"] .vary-here');
  assert.equal(await page.evaluate(() => document.getElementById("uncertain").open), true, "the panel opens");
  const row = await page.evaluate(() => {
    const rows = [...document.querySelectorAll(".vary-row")];
    const r = rows.find((x) => x.querySelector("select").value === "xi1");
    return r && { lo: Number(r.querySelector(".vary-lo").value), hi: Number(r.querySelector(".vary-hi").value), focused: document.activeElement === r.querySelector(".vary-lo") };
  });
  const xi1 = await page.evaluate(() => window.groundvibExplorer.params().xi1);
  assert.ok(row, "a row for ξ₁");
  assert.ok(Math.abs(row.lo / (0.8 * xi1) - 1) < 1e-3 && Math.abs(row.hi / (1.25 * xi1) - 1) < 1e-3, JSON.stringify(row));
  assert.equal(row.focused, true, "the focus is on the range's lower end");
  // a second press finds the same row, it adds none
  const before = await page.$$eval(".vary-row", (r) => r.length);
  await page.click('#sliders > [data-key="xi1"] .vary-here');
  assert.equal(await page.$$eval(".vary-row", (r) => r.length), before);
  await page.waitForFunction(() => /vary=[^&]*xi1/.test(location.hash), null, { timeout: 10000 });
  await page.click(".vary-row .vary-remove");
  await settle(page);
});
