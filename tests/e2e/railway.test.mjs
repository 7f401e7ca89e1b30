// End-to-end test of the railway mode of the built page (dist/) in headless Chromium (issue 5):
// the Road / Railway switch (keyboard), the track and train inputs, the vehicle and soil
// presets with their sources, the trains' spectral lines in the exported CSV, a rejected entry
// that keeps the curve, the chain panel's railway stages, the URL fragment round trip, an
// axe-core audit in railway mode, and the redraw time in railway mode (target/e2e/railway.json).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile, writeFile } from "node:fs/promises";
import { axeViolations, commit, figurePath, openPage, canvasHash, distinctColours, screenshot, settle as settlePage, dragSlider, stepSlider } from "./helpers.mjs";

let session, page;

before(async () => {
  session = await openPage();
  page = session.page;
});

after(async () => {
  await session?.close();
});

const settle = async () => {
  await settlePage(page);
  await settlePage(page);
};
const hashOf = (p) => p.evaluate(() => location.hash);
const curveOf = (p) => p.evaluate(() => window.groundvibExplorer.curve());
/** The binding's presets() (the page's own source of the numbers). */
const presetsOf = (p) =>
  p.evaluate(async () => {
    const m = await import("./core/wasm.js");
    return (await m.loadWasm()).presets();
  });

async function readDownload(selector) {
  const [d] = await Promise.all([page.waitForEvent("download"), page.click(selector)]);
  return (await readFile(await d.path())).toString("utf8");
}

test("the Road / Railway switch: keyboard operable, changes the curve, the summary and the inputs", async () => {
  const road = { hash: await canvasHash(page), curve: await curveOf(page) };
  assert.equal(await page.isChecked("#mode-road"), true);
  assert.equal(await page.isVisible("#railway-box"), false);
  assert.match(await page.textContent("#mode-readout"), /^Road/);
  // a radio group: the arrow key moves to and checks "Railway"
  await page.focus("#mode-road");
  await page.keyboard.press("ArrowRight");
  await settle();
  assert.equal(await page.isChecked("#mode-rail"), true);
  assert.equal(await page.isVisible("#railway-box"), true);
  assert.match(await page.textContent("#status"), /^Redrawn/);
  assert.notEqual(await canvasHash(page), road.hash, "the plot changes");
  const rail = await curveOf(page);
  assert.notDeepEqual(rail.psd, road.curve.psd, "the curve changes");
  const summary = await page.textContent("#mode-readout");
  assert.match(summary, /^Railway: FRA class 4 \(Hamid & Yang 1981\)/);
  assert.match(summary, /spectral lines every 1\.2 Hz/, summary);
  assert.match(await page.textContent("#validity"), /railway mode/);
  // the rail vehicle preset comes with the switch
  assert.equal(await page.inputValue("#vehicle-preset"), "coach");
  assert.match(await page.textContent("#vehicle-source"), /Iwnicki \(1998\)/);
  // the road-only inputs are hidden, the track classes and the train fields are there
  for (const key of ["u0", "sigma_m1", "s_y0", "gamma0", "n"]) {
    assert.equal(await page.isVisible(`[data-key="${key}"]`), false, `${key} hidden`);
  }
  assert.equal(await page.isVisible("#road-class-box"), false);
  assert.equal(await page.locator("#track-class option").count(), 8);
  for (const id of ["cars", "car_m", "bogie_m", "axle_m", "trains_per_hour", "wheelset_ratio"]) {
    assert.equal(await page.isVisible(`#rail-${id}`), true, id);
    assert.match(await page.textContent(`label[for="rail-${id}"]`), /\d–\d/, `${id} states its range`);
  }
  // the sliders still work
  for (const key of ["v", "xi1", "xi2", "damping", "a"]) {
    const before = await canvasHash(page);
    const was = await page.getAttribute(`#${key}-number`, "data-value"); // the exact value (the box shows 4 digits)
    await page.focus(`#${key}`);
    for (let i = 0; i < 5; i++) await page.keyboard.press("ArrowRight");
    await settle();
    assert.notEqual(await canvasHash(page), before, `${key} redraws in railway mode`);
    await commit(page, `#${key}-number`, was); // back to the exact value (slider steps round)
    await settle();
  }
});

test("presets: the coach on switching to railway, soils in both modes, their sources shown", async () => {
  const P = await presetsOf(page);
  const coach = P.presets.find((p) => p.key === "coach");
  assert.equal(await page.inputValue("#vehicle-preset"), "coach");
  // the exact value in use (the box shows 4 significant digits of it)
  assert.equal(Number(await page.getAttribute("#xi1-number", "data-value")), coach.values.xi1);
  assert.equal(await page.inputValue("#xi1-number"), String(Number(coach.values.xi1.toPrecision(4))));
  assert.match(await page.textContent("#vehicle-source"), /Iwnicki \(1998\)/);
  assert.equal(Number(await page.inputValue("#w0")), coach.values.w0);
  assert.equal(Number(await page.inputValue("#rail-car_m")), P.manchester.car_m);
  const gravel = P.presets.find((p) => p.key === "dense-gravel");
  await page.selectOption("#soil-preset", "dense-gravel");
  await settle();
  assert.equal(Number(await page.getAttribute("#v_r", "data-value")), gravel.values.v_r);
  assert.equal(await page.inputValue("#v_r"), String(Number(gravel.values.v_r.toPrecision(4))));
  assert.equal(Number(await page.inputValue("#rho")), gravel.values.rho);
  assert.match(await page.textContent("#soil-source"), /EN 1998-1/);
  // editing a preset's value turns the select to "custom"
  await page.click("#all-params > summary");
  await commit(page, "#rho", "2000");
  await settle();
  assert.equal(await page.inputValue("#soil-preset"), "custom");
  await page.selectOption("#soil-preset", "sandy-clay");
  await settle();
  assert.match(await page.textContent("#soil-source"), /Benčat \(1993\)/);
  await page.click("#all-params > summary");
  // back to the road: the truck again, then railway again: the coach
  await page.check("#mode-road");
  await settle();
  assert.equal(await page.inputValue("#vehicle-preset"), "truck");
  assert.equal(await hashOf(page), "", "the default state again");
  await page.selectOption("#vehicle-preset", "car");
  await settle();
  assert.match(await page.textContent("#vehicle-source"), /Golden Car/);
  await page.check("#mode-rail");
  await settle();
  assert.equal(await page.inputValue("#vehicle-preset"), "coach");
});

test("the trains' lines: peaks of the exported curve at multiples of v/car length, CSV header with the railway", async () => {
  const text = await readDownload("#export-csv");
  const header = text.split("\n").filter((l) => l.startsWith("#"));
  assert.ok(header.some((l) => l.startsWith("# mode: rail")), header.join("\n"));
  assert.ok(header.includes("# quantity: acceleration"));
  assert.ok(header.includes("#   track = fra4 (FRA class 4 (Hamid & Yang 1981))"), header.join("\n"));
  assert.ok(header.includes("#   cars = 8 -"));
  assert.ok(header.includes("#   car_m = 25 m"));
  assert.ok(header.includes("#   trains_per_hour = 10 1/h"));
  const rows = text
    .split("\n")
    .filter((l) => l && !l.startsWith("#") && !l.startsWith("frequency_hz"))
    .map((l) => l.split(",").map(Number));
  const f = rows.map((r) => r[0]);
  const g = rows.map((r) => r[1]);
  assert.equal(f.length, 512);
  const spacing = 30 / 25; // v / car length, Hz
  const peaks = [];
  for (let i = 2; i < f.length - 2; i++) {
    if (f[i] < 10 || f[i] > 30) continue;
    if (g[i] > g[i - 1] && g[i] >= g[i + 1] && g[i] > 1.5 * Math.min(g[i - 2], g[i + 2])) peaks.push(f[i]);
  }
  assert.ok(peaks.length >= 8, `${peaks.length} peaks between 10 and 30 Hz: ${peaks.join(", ")}`);
  for (const p of peaks) {
    const cell = p * Math.log(100 / 0.5) / 511;
    const off = Math.abs(p - Math.round(p / spacing) * spacing);
    assert.ok(off <= Math.max(0.15, 1.5 * cell), `peak at ${p} Hz is ${off} Hz off a line k·${spacing} Hz`);
  }
});

test("a bad entry (too many trains per hour) is named at its box, keeps the curve, and the page goes on", async () => {
  await commit(page, "#rail-cars", "100");
  await settle();
  const kept = { hash: await canvasHash(page), curve: await curveOf(page) };
  await commit(page, "#rail-trains_per_hour", "60");
  await settle();
  const message = await page.textContent("#rail-trains_per_hour-error");
  assert.match(message, /too many trains per hour for this speed and train length/, message);
  assert.match(message, /2500 m train/);
  assert.equal(await page.getAttribute("#rail-trains_per_hour", "aria-invalid"), "true");
  assert.deepEqual(await curveOf(page), kept.curve, "the previous curve stays");
  assert.equal(await canvasHash(page), kept.hash);
  // A slider that makes the trains overlap (v = 5 m/s: a train every 1800 m of track, shorter
  // than the 2500 m train): the message is at the slider's box and the slider rolls back.
  await commit(page, "#v-number", "5");
  await settle();
  assert.match(await page.textContent("#v-error"), /too many trains per hour/);
  assert.deepEqual(await curveOf(page), kept.curve, "the previous curve stays");
  // not a number, out of range: named too
  await commit(page, "#rail-car_m", "long");
  await settle();
  assert.match(await page.textContent("#rail-car_m-error"), /^Car length must be between 5 and 50 m: “long” is not a number$/);
  await commit(page, "#rail-car_m", "80");
  await settle();
  assert.match(await page.textContent("#rail-car_m-error"), /^Car length must be between 5 and 50 m$/);
  // the module is alive: good values draw again and clear the messages
  await commit(page, "#rail-car_m", "25");
  await commit(page, "#rail-trains_per_hour", "10");
  await commit(page, "#rail-cars", "8");
  await commit(page, "#v-number", "25");
  await settle();
  assert.match(await page.textContent("#status"), /^Redrawn/);
  assert.match(await page.textContent("#mode-readout"), /lines every 1 Hz/);
  for (const id of ["trains_per_hour", "car_m"]) assert.equal(await page.isVisible(`#rail-${id}-error`), false, id);
  await commit(page, "#v-number", "30");
  await settle();
  assert.deepEqual(session.consoleErrors, []);
});

test("the chain panel reads 'track irregularity' and shows the trains' lines", async () => {
  await page.click("#chain > summary");
  await settle();
  assert.match(await page.getAttribute("#chain-road", "aria-label"), /Track irregularity/);
  assert.match(await page.getAttribute("#chain-mass", "aria-label"), /lines every v\/car = 1\.2 Hz/);
  assert.equal(await page.isVisible("#chain .rail-text >> nth=0"), true);
  assert.equal(await page.isVisible("#chain .road-text >> nth=0"), false);
  for (const s of ["road", "mass", "load"]) assert.ok((await distinctColours(page, `chain-${s}`)) > 10, `${s} drawn`);
  await page.click("#chain > summary");
  await settle();
});

test("the URL fragment round-trips the mode and the railway; bad entries are reported", async () => {
  await page.selectOption("#track-class", "german-high");
  await commit(page, "#rail-cars", "6");
  await commit(page, "#rail-trains_per_hour", "12");
  await settle();
  const hash = await hashOf(page);
  assert.match(hash, /^#mode=rail&/);
  for (const e of ["track=german-high", "cars=6", "tph=12"]) assert.ok(hash.includes(e), `${e} in ${hash}`);
  assert.ok(!hash.includes("car_m="), "only what differs from the defaults");
  const want = { curve: await curveOf(page), pixels: await canvasHash(page) };
  const p2 = await session.open(hash);
  assert.equal(await p2.isChecked("#mode-rail"), true);
  assert.equal(await p2.inputValue("#track-class"), "german-high");
  assert.equal(await p2.inputValue("#rail-cars"), "6");
  assert.equal(await p2.inputValue("#rail-trains_per_hour"), "12");
  assert.equal(await p2.inputValue("#vehicle-preset"), "coach");
  assert.deepEqual(await curveOf(p2), want.curve, "same curve");
  assert.equal(await canvasHash(p2), want.pixels, "same pixels");
  assert.equal(await p2.isVisible("#url-note"), false);
  assert.equal(await hashOf(p2), hash);
  await p2.close();
  const p3 = await session.open("#mode=boat&track=fra9&tph=abc&cars=2.5&wheelset=-1");
  const note = await p3.textContent("#url-note");
  assert.match(note, /5 entries of the link could not be used/);
  assert.match(note, /mode is one of road, rail/);
  assert.match(note, /“track=fra9”: “fra9” is not a track class/);
  assert.match(note, /tph=abc.*not a number/);
  assert.match(note, /“cars=2\.5”: Cars per train must be a whole number between 1 and 100/);
  assert.match(note, /“wheelset=-1”: Wheelset mass ratio m_w\/m1 must be between 0 and 5/);
  assert.equal(await p3.isChecked("#mode-road"), true);
  assert.match(await p3.textContent("#status"), /^Redrawn/);
  await p3.close();
  // trains that overlap at the linked speed: reported, the railway defaults used
  const p4 = await session.open("#mode=rail&v=2&tph=60");
  assert.match(await p4.textContent("#url-note"), /too many trains per hour/);
  assert.equal(await p4.inputValue("#rail-trains_per_hour"), "10");
  assert.match(await p4.textContent("#status"), /^Redrawn/);
  await p4.close();
  await page.bringToFront(); // a page in the background gets no animation frames
  await page.selectOption("#track-class", "fra4");
  await commit(page, "#rail-cars", "8");
  await commit(page, "#rail-trains_per_hour", "10");
  await settle();
  const back = await hashOf(page);
  assert.match(back, /^#mode=rail&/);
  for (const name of ["track=", "cars=", "tph="]) assert.ok(!back.includes(name), `${name} back at its default: ${back}`);
});

test("pins keep their mode through a link: a railway pin and a road pin", async () => {
  // A railway pin (German high track, 12 trains an hour), then a road pin at v = 25.
  await page.selectOption("#track-class", "german-high");
  await commit(page, "#rail-trains_per_hour", "12");
  await settle();
  await page.click("#pin");
  await page.click("#mode-road");
  await commit(page, "#v-number", "25");
  await settle();
  await page.click("#pin");
  await settle();
  const hash = await hashOf(page);
  assert.match(hash, /pin=mode:rail,track:german-high,tph:12,/);
  const pins = () => [window.groundvibExplorer.pinned_railways(), window.groundvibExplorer.pinned_params().map((p) => p.v)];
  const want = await page.evaluate(pins);
  assert.equal(want[0][0].track, "german-high");
  assert.equal(want[0][1], null, "the second pin is a road pin");
  const p2 = await session.open(hash);
  assert.equal(await p2.isChecked("#mode-road"), true);
  assert.deepEqual(await p2.evaluate(pins), want, "both pins with their modes");
  assert.equal(await p2.isVisible("#url-note"), false);
  await p2.close();
  // A bad railway pin is left out and named; railway fields need mode:rail.
  const p3 = await session.open("#pin=mode:rail,track:fra9&pin=tph:12&pin=mode:boat");
  const note = await p3.textContent("#url-note");
  assert.match(note, /pin left out.*fra9/);
  assert.match(note, /pin left out, railway fields without mode:rail/);
  assert.match(note, /pin left out, mode is one of road, rail/);
  assert.equal(await p3.evaluate(() => window.groundvibExplorer.pinned_params().length), 0);
  await p3.close();
  await page.bringToFront();
  await page.click("#clear-pins");
  await commit(page, "#v-number", "30");
  await page.click("#mode-rail");
  await page.selectOption("#track-class", "fra4");
  await commit(page, "#rail-trains_per_hour", "10");
  await settle();
});

test("axe-core audit in railway mode with the panels open: no violations", async () => {
  // axe is injected as an inline script, which the page's CSP forbids: a context that
  // bypasses CSP, for this test only.
  const audit = await openPage({ bypassCSP: true, path: "#mode=rail&cars=6" });
  try {
    const p = audit.page;
    assert.equal(await p.isChecked("#mode-rail"), true);
    for (const id of ["all-params", "chain", "bands", "plot-table-box"]) {
      await p.evaluate((id) => {
        document.getElementById(id).open = true;
      }, id);
    }
    await commit(p, "#rail-trains_per_hour", "abc"); // an error message on show
    await settlePage(p);
    await settlePage(p);
    assert.deepEqual(await axeViolations(p), []);
    assert.deepEqual(await audit.cspViolations(), []);
  } finally {
    await audit.close();
  }
});

test("the JS API: railway option, getRailway/setRailway with named errors, summary with the mode", async () => {
  const p = await session.open("example.html", { ready: false });
  await p.waitForFunction(() => window.groundvibView);
  const r = await p.evaluate(async () => {
    const view = window.groundvibView;
    const frame = () => view.idle(); // every change asked for is drawn (computed in the workers)
    const out = { road: view.getSummary().mode, railwayBefore: view.getRailway() };
    const events = [];
    const off = view.on("change", (e) => events.push(e.railway));
    view.setRailway({ track: "fra2", cars: 4 });
    await frame();
    out.rail = view.getSummary();
    out.railway = view.getRailway();
    try {
      view.setRailway({ trains_per_hour: 1000 });
    } catch (e) {
      out.error = { key: e.key, message: e.message };
    }
    try {
      view.setParams({ v: 0.5 });
      view.setRailway({ trains_per_hour: 60 });
      view.setParams({ v: 1 });
    } catch (e) {
      out.error2 = { key: e.key, message: e.message };
    }
    view.setParams({ v: 25 });
    view.setRailway(null);
    await frame();
    out.back = view.getSummary().mode;
    out.events = events;
    off();
    return out;
  });
  assert.equal(r.road, "road");
  assert.equal(r.railwayBefore, null);
  assert.equal(r.rail.mode, "rail");
  assert.match(r.rail.track_label, /FRA class 2/);
  assert.equal(r.rail.line_spacing_hz, 1); // v = 25 m/s, 25 m cars
  assert.equal(r.railway.cars, 4);
  assert.equal(r.railway.car_m, 25);
  assert.equal(r.error.key, "railway.trains_per_hour");
  assert.match(r.error.message, /outside 0\.1 <= trains_per_hour <= 60/);
  assert.equal(r.error2.key, "railway.trains_per_hour");
  assert.match(r.error2.message, /too many trains per hour/);
  assert.equal(r.back, "road");
  assert.ok(r.events.some((e) => e && e.track === "fra2"), JSON.stringify(r.events));
  await p.close();
  await page.bringToFront();
});

test("redraw time in railway mode, screenshot, no console errors, no request off the origin", async () => {
  assert.equal(await page.isChecked("#mode-rail"), true);
  const times = await stepSlider(page, "v", 40);
  assert.ok(times.length >= 20, `${times.length} redraws measured`);
  // again with the chain panel open (its stages sample 1200 frequencies in railway mode)
  await page.click("#chain > summary");
  await settle();
  const chainTimes = await stepSlider(page, "v", 20);
  // and while the v slider is dragged by the mouse, chain still open (half the frequencies)
  const drag = await dragSlider(page, "v");
  assert.equal(drag.during, 256);
  assert.equal(drag.after, 512);
  await page.click("#chain > summary");
  const stats = (t) => {
    const s = [...t].sort((a, b) => a - b);
    return { median_ms: s[Math.floor(s.length / 2)], p90_ms: s[Math.floor(s.length * 0.9)], samples: s.length };
  };
  const plain = stats(times);
  const chain = stats(chainTimes);
  await writeFile(
    figurePath("railway"),
    JSON.stringify(
      {
        note: "railway mode (FRA 4, 8 cars of 25 m, 10 trains/h), v slider, 512 frequencies; compute + draw per redraw (performance.measure)",
        panels_closed: { ...plain, times },
        chain_open: { ...chain, times: chainTimes },
        chain_open_dragging: { ...stats(drag.times), times: drag.times },
      },
      null,
      1,
    ),
  );
  console.log(
    `railway redraw median ${plain.median_ms.toFixed(2)} ms (p90 ${plain.p90_ms.toFixed(2)}) over ${plain.samples}; with the chain open ${chain.median_ms.toFixed(2)} ms (p90 ${chain.p90_ms.toFixed(2)}) over ${chain.samples}; dragging with the chain open ${stats(drag.times).median_ms.toFixed(2)} ms`,
  );
  await screenshot(page, "railway");
  assert.deepEqual(session.consoleErrors, []);
  assert.deepEqual(session.offOrigin, []);
  assert.deepEqual(session.failed, []);
});
