// The page fuzzed as a hostile user would (issue 26, part 4), seeded: mutated record files
// through the measured-data panel (truncations, binary garbage, 1 MiB lines, mixed
// separators, NaN and 1e400 values), mutated JSON imports, hostile link fragments, and every
// parameter's box and slider at both ends of its range. After each case: no uncaught error and
// no console error, a refusal shown as a plain message, no request off the page's origin, and
// the wasm modules not poisoned: the next valid input redraws the plot with a finite curve.
//
// Seeds: 26 at desktop size, 2026 at phone size (GROUNDVIB_E2E_VIEWPORT=phone); FUZZ_SEED
// overrides. Counts: CASES below (docs/testing.md, "The page, fuzzed").
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdir, readFile, writeFile } from "node:fs/promises";
import { OUT, ROOT, VIEWPORT, commit, openPage, settle } from "./helpers.mjs";

const SEED = Number(process.env.FUZZ_SEED || (VIEWPORT === "phone" ? 2026 : 26));
const CASES = { records: 50, imports: 60, fragments: 60 };

/** mulberry32: a small seeded generator of numbers in [0, 1). */
function generator(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const rand = generator(SEED);
const int = (n) => Math.floor(rand() * n);
const pick = (xs) => xs[int(xs.length)];

let session, page;

before(async () => {
  await mkdir(OUT, { recursive: true });
  session = await openPage();
  page = session.page;
});

after(async () => {
  await session?.close();
});

/** Text that is not a plain message: a developer's error, a panic, an unfilled template. */
const NOT_PLAIN = /RuntimeError|unreachable|panicked|\[object |undefined|at src\/|wasm-function|TypeError|ReferenceError/;

/** The messages of the page's error paragraphs now shown (every `.error` not hidden). */
function shownErrors() {
  return page.$$eval(".error", (ps) => ps.filter((p) => !p.hidden && p.textContent.trim()).map((p) => p.textContent.trim()));
}

/** The number of redraws so far (performance.measure "redraw", web/core/redraw.js). */
function redraws() {
  return page.evaluate(() => performance.getEntriesByName("redraw").length);
}

let speed = 20;
/**
 * The page is alive after case `what`: no new console error, nothing off the origin, every
 * shown message plain, and a valid speed typed in the box redraws a finite curve.
 */
async function alive(what, errorsBefore) {
  await settle(page);
  assert.deepEqual(session.consoleErrors.slice(errorsBefore), [], `${what}: console errors`);
  assert.deepEqual(session.offOrigin, [], `${what}: requests off the origin`);
  for (const m of await shownErrors()) assert.doesNotMatch(m, NOT_PLAIN, `${what}: message “${m}”`);
  const n = await redraws();
  speed = speed === 20 ? 25 : 20;
  await commit(page, "#v-number", String(speed));
  await page.waitForFunction((k) => performance.getEntriesByName("redraw").length > k, n, { timeout: 60_000 });
  await settle(page);
  const finite = await page.evaluate(() => window.groundvibExplorer.curve().psd.every((y) => Number.isFinite(y) && y >= 0));
  assert.ok(finite, `${what}: the next valid input draws a finite curve`);
}

// ---- records ---------------------------------------------------------------------------

/** A mutated record file from `base` (the three-station fixture). */
function mutateRecord(base) {
  const lines = base.split("\n");
  const cell = () => pick(["NaN", "1e400", "-1e400", "inf", "", "0x10", "1,5", "١٢", "\u0000"]);
  switch (int(8)) {
    case 0: // truncated anywhere
      return { what: "truncated", text: base.slice(0, int(base.length)) };
    case 1: {
      // binary garbage
      const bytes = new Uint8Array(1 + int(4096)).map(() => int(256));
      return { what: "binary", bytes };
    }
    case 2: // a 1 MiB line
      return { what: "1 MiB line", text: lines.slice(0, 4).join("\n") + "\n" + "1".repeat(1 << 20) + "\n" + lines.slice(4).join("\n") };
    case 3: // mixed separators
      return { what: "mixed separators", text: lines.map((l) => (rand() < 0.3 ? l.replaceAll(",", pick(["\t", ";", " ", " , "])) : l)).join("\n") };
    case 4: {
      // a bad value in a random cell
      const i = 4 + int(lines.length - 5);
      const cells = lines[i].split(",");
      cells[int(cells.length)] = cell();
      lines[i] = cells.join(",");
      return { what: `cell ${cells.join(",")}`, text: lines.join("\n") };
    }
    case 5: // a header only, or nothing
      return { what: "header only", text: rand() < 0.5 ? lines.slice(0, 4).join("\n") : "" };
    case 6: // duplicated or shuffled rows
      return { what: "rows out of order", text: lines.slice(0, 4).concat(lines.slice(4).sort(() => rand() - 0.5)).join("\n") };
    default: // a value far out of any record
      return { what: "1e200 sample", text: base.replace(/\n0\.260,[^\n]*/, "\n0.260,1e200,0,0") };
  }
}

async function uploadRecord({ what, text, bytes }) {
  const buffer = bytes ? Buffer.from(bytes) : Buffer.from(text);
  await page.setInputFiles("#measured-file", { name: "fuzz.csv", mimeType: "text/csv", buffer });
  await page.waitForFunction(() => !["loading", "analysing"].includes(document.getElementById("measured").dataset.state), null, { timeout: 60_000 });
  const state = await page.evaluate(() => document.getElementById("measured").dataset.state);
  if (state === "error") {
    const m = (await page.textContent("#measured-error")).trim();
    assert.ok(m.length > 0 && m.length < 2000, `${what}: a message is shown (${m.length} characters)`);
    assert.doesNotMatch(m, NOT_PLAIN, `${what}: “${m}”`);
  }
}

test(`records: ${CASES.records} mutated files through the measured-data panel (seed ${SEED})`, async () => {
  const base = await readFile(`${ROOT}tests/data/records/three_stations.csv`, "utf8");
  await page.evaluate(() => document.getElementById("measured").scrollIntoView());
  for (let i = 0; i < CASES.records; i++) {
    const c = mutateRecord(base);
    const errors = session.consoleErrors.length;
    await uploadRecord(c);
    await alive(`record ${i} (${c.what})`, errors);
  }
  // and a good file is still read (its stations' distances wait for the user)
  await page.setInputFiles("#measured-file", `${ROOT}tests/data/records/three_stations.csv`);
  await page.waitForFunction(() => !["loading", "analysing", "error"].includes(document.getElementById("measured").dataset.state), null, { timeout: 60_000 });
  assert.equal(await page.isVisible("#measured-error"), false);
});

// ---- JSON imports ----------------------------------------------------------------------

/** A mutated parameter file from `base` (the page's own export form: values and a view). */
function mutateJson(base) {
  const s = JSON.stringify(base);
  switch (int(9)) {
    case 0:
      return s.slice(0, int(s.length));
    case 1: {
      const i = int(s.length);
      return s.slice(0, i) + String.fromCharCode(int(128)) + s.slice(i + 1);
    }
    case 2:
      return s.replace(/"v":[^,}]*/, `"v":${pick(["1e400", "-1e400", "NaN", "Infinity", "null", "true", '"30"', "[30]", "{}", "1e-400"])}`);
    case 3:
      return "[".repeat(1 + int(20000)) + "]".repeat(int(3));
    case 4:
      return `{"${"k".repeat(1 + int(200000))}": 1}`;
    case 5:
      return s.replace("{", '{"v": 10, ');
    case 6:
      return "\ufeff" + s;
    case 7:
      return JSON.stringify({ ...base, view: { ...base.view, mode: pick([3, -1, "train", null, [], 1e400]) } }).replace('"mode":null', '"mode":1e400');
    default:
      return JSON.stringify({ [pick(Object.keys(base))]: pick([0, -1, 1e308, 5e-324, -0, 1e9, 1e-15]) });
  }
}

async function importJson(text, what) {
  await page.evaluate(() => {
    document.getElementById("import-error").hidden = true;
  });
  await page.setInputFiles("#import-json", { name: "fuzz.json", mimeType: "application/json", buffer: Buffer.from(text) });
  await settle(page);
  await settle(page);
  if (await page.isVisible("#import-error")) {
    const m = (await page.textContent("#import-error")).trim();
    assert.ok(m.length > 0 && m.length < 2000, `${what}: a message is shown (${m.length} characters)`);
    assert.doesNotMatch(m, NOT_PLAIN, `${what}: “${m}”`);
  }
}

test(`JSON imports: ${CASES.imports} mutated parameter files (seed ${SEED})`, async () => {
  const base = { v: 20, a: 60, damping: 0.00146, view: { mode: 0, quantity: "velocity" } };
  for (let i = 0; i < CASES.imports; i++) {
    const text = mutateJson(base);
    const errors = session.consoleErrors.length;
    await importJson(text, `import ${i} (${text.slice(0, 60)})`);
    await alive(`import ${i} (${text.slice(0, 60)})`, errors);
  }
  await page.click("#reset");
  await settle(page);
});

// ---- link fragments --------------------------------------------------------------------

/** A hostile fragment. */
function hostileFragment() {
  const key = pick(["v", "a", "u0", "damping", "n", "q", "mix", "open", "criteria", "solve", "rseed", "rdur", "presets", "mode", "pins", "recv"]);
  const value = pick([
    "1e400",
    "-1e400",
    "NaN",
    "-0",
    "0x1f",
    "",
    "%",
    "%E0%A4%A",
    "%00",
    "<script>alert(1)</script>",
    "x".repeat(1 + int(100000)),
    "1,2,3,".repeat(1 + int(2000)),
    "../../etc/passwd",
    "\u202e\u0000",
    String(rand() * 10 ** (int(40) - 20)),
  ]);
  const parts = [`${key}=${value}`];
  for (let j = int(4); j > 0; j--) parts.push(rand() < 0.5 ? `${key}=${pick(["1", "2"])}` : pick(["&", "=", "==", "v", "&&&"]));
  return "#" + parts.join("&");
}

test(`fragments: ${CASES.fragments} hostile link fragments read as a pasted link (seed ${SEED})`, async () => {
  for (let i = 0; i < CASES.fragments; i++) {
    const hash = hostileFragment();
    const errors = session.consoleErrors.length;
    await page.evaluate((h) => {
      location.hash = h;
    }, hash);
    await settle(page);
    await alive(`fragment ${i} (${hash.slice(0, 60)})`, errors);
  }
  await page.evaluate(() => {
    location.hash = "";
  });
  await page.click("#reset");
  await settle(page);
});

// ---- the ends of every range -----------------------------------------------------------

/** Every key's range from the README's parameter table: [{key, lo, hi, def}]. */
async function ranges() {
  const readme = await readFile(`${ROOT}README.md`, "utf8");
  const rows = [...readme.matchAll(/^\| `(\w+)` \| [^|]+ \| [^|]+ \| ([^|]+) \| ([^|]+) \|/gm)];
  return rows.map(([, key, def, allowed]) => {
    const nums = allowed.match(/-?\d[\d.]*(?:e-?\d+)?/g).map(Number);
    return { key, def: def.trim(), lo: nums[0], hi: nums[nums.length - 1], open: allowed.includes("<") && !allowed.includes("≤") };
  });
}

test("every parameter's box at both ends of its range and just past them, and every slider at both ends", async () => {
  const specs = await ranges();
  assert.ok(specs.length >= 17, `${specs.length} keys read from the README`);
  await page.evaluate(() => document.querySelectorAll("details").forEach((d) => d.querySelector("#other-params") && (d.open = true)));
  for (const { key, def, lo, hi } of specs) {
    const box = (await page.$(`#${key}-number`)) ? `#${key}-number` : `#${key}`;
    for (const x of [lo, hi, lo === 0 ? -1e-300 : lo / 10, hi * 10, String(lo).replace("e", "E")]) {
      const errors = session.consoleErrors.length;
      await commit(page, box, String(x));
      await settle(page);
      await commit(page, box, def);
      await alive(`${key} = ${x}`, errors);
    }
    const slider = await page.$(`input[type=range]#${key}`);
    if (!slider) continue;
    for (const end of ["min", "max"]) {
      const errors = session.consoleErrors.length;
      await page.evaluate(
        ({ key, end }) => {
          const r = document.getElementById(key);
          r.value = r[end];
          r.dispatchEvent(new Event("input", { bubbles: true }));
          r.dispatchEvent(new Event("change", { bubbles: true }));
        },
        { key, end },
      );
      await settle(page);
      await commit(page, box, def);
      await alive(`${key} slider at its ${end}`, errors);
    }
  }
});

// ---- the bands panel at the sharpest sets ----------------------------------------------

test("the bands panel at the slowest random sets of the band quadrature: drawn, or refused in the page's words", async () => {
  // The slowest sets of examples/bandcost.rs (docs/performance.md) and the tiniest soil
  // damping; target/e2e/fuzz-bands.json keeps what the panel said and how long it took.
  const sets = [
    { v: 1e6, u0: 0.9874252404981921, sigma_m1: 0.008785817197920839, w0: 0.02096830909352011, omega1: 0.002196690802403077, omega2: 1e-6, xi1: 100, xi2: 5.6409204179168834e-8, s_y0: 1.1358795369045898e-22, gamma0: 1e9, n: 2.753046089853372, v_r: 1e9, rho: 1.6692868186344192e-11, k: 1000, damping: 2.868756523826938e-7, a: 141.49293350090744 },
    { v: 2.3763053559753903e-6, u0: 13.817201162311695, sigma_m1: 0, w0: 0.0029180325788419207, mu: 1.4171058133064869e-5, omega1: 1e-6, xi1: 3.3543349479428657, xi2: 2.4891117009886233e-5, s_y0: 4.909200566091152e-19, gamma0: 1e-9, n: 8.172316788627079e-4, rho: 1e-12, damping: 1e-15, a: 1e9 },
    { damping: 1e-15 },
    { v: 1e6, u0: 88060.27693519313, w0: 1.990365740328476e-6, mu: 7.67443294793045e-5, omega1: 2105.3396641253826, omega2: 12.045171179365674, xi2: 4.4228031698717696e-9, s_y0: 77.68896741746802, gamma0: 2.0204445835857555e-8, n: 2.662875251021488e-9, k: 0.002423978466768491, a: 1e-6 },
  ];
  await page.evaluate(() => {
    document.getElementById("bands").open = true;
  });
  const answers = [];
  for (const [i, set] of sets.entries()) {
    const errors = session.consoleErrors.length;
    const t0 = Date.now();
    await importJson(JSON.stringify(set), `bands set ${i}`);
    assert.equal(await page.isVisible("#import-error"), false, `bands set ${i} is valid`);
    // the panel answers: bars, or one line saying why not
    await settle(page);
    await settle(page);
    const said = await page.textContent("#criteria-result");
    const status = await page.textContent("#status");
    answers.push({ set: i, ms: Date.now() - t0, criteria: said.trim(), status: status.trim() });
    for (const m of [said, status]) {
      assert.doesNotMatch(m, NOT_PLAIN, `bands set ${i}: “${m}”`);
      assert.doesNotMatch(m, /raise the work budget|--budget|fmax/, `bands set ${i}: the page cannot raise a budget: “${m}”`);
      if (/Too much work/.test(m)) assert.match(m, /On the page, /, `bands set ${i}: says what to change on the page`);
    }
    // A slider's end is never refused: the soil damping at its smallest is drawn.
    if (Object.keys(set).length === 1) assert.doesNotMatch(said, /Not drawn/, `the bands at ${JSON.stringify(set)}: “${said}”`);
    await alive(`bands set ${i}`, errors);
  }
  await writeFile(`${OUT}/fuzz-bands${VIEWPORT === "phone" ? "-phone" : ""}.json`, JSON.stringify(answers, null, 2));
  await page.evaluate(() => {
    document.getElementById("bands").open = false;
  });
  await page.click("#reset");
  await settle(page);
});
