// The lesson player (issue 27, web/player/): every shipped lesson is played step by step, at
// the suite's size (desktop or phone): each step's state is set through the page's link
// reader, a prediction is made before its change (the curve before is pinned), each number
// question is answered with the value of `groundvib lesson answers` (correct) and with twice
// it (incorrect), each choice question with its right and a wrong option; the page's answers
// equal the CLI's key to 1e-9. Then the player's own parts: keys, progress kept in this
// browser, a teacher's own file (good, broken, too large, another site's URL), reveal=0, a
// state copied as a lesson step, the worksheet and the presentation.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, writeFileSync, mkdirSync } from "node:fs";
import { execFileSync } from "node:child_process";
import { ROOT, OUT, openPage, settle, cli, runJson, VIEWPORT, axeViolations, screenshot } from "./helpers.mjs";

const LESSONS = `${ROOT}web/lessons`;
const index = JSON.parse(readFileSync(`${LESSONS}/index.json`, "utf8"));
const lessonFile = (l) => JSON.parse(readFileSync(`${LESSONS}/${l.file}`, "utf8"));

let session, bin;

before(async () => {
  session = await openPage();
  bin = await cli();
});

after(async () => {
  await session?.close();
});

/** The player's step shown: {id, step, steps}, once its step is set up. */
async function current(page) {
  await page.waitForFunction(() => document.getElementById("lesson-body").dataset.step);
  await settle(page);
  return page.evaluate(() => ({ step: Number(document.getElementById("lesson-body").dataset.step), title: document.getElementById("lesson-title").textContent, hash: location.hash }));
}

/** Type `text` as the answer and check it: the verdict's data-verdict. */
async function answer(page, text) {
  await page.evaluate(() => {
    const v = document.querySelector("[data-lesson-verdict]");
    delete v.dataset.verdict;
  });
  await page.fill("[data-lesson-answer]", text);
  await page.click("[data-lesson-check]");
  await page.waitForFunction(() => document.querySelector("[data-lesson-verdict]").dataset.verdict);
  return page.evaluate(() => document.querySelector("[data-lesson-verdict]").dataset.verdict);
}

async function choose(page, i) {
  await page.evaluate(() => delete document.querySelector("[data-lesson-verdict]").dataset.verdict);
  await page.check(`[data-lesson-option="${i}"]`);
  await page.click("[data-lesson-check]");
  await page.waitForFunction(() => document.querySelector("[data-lesson-verdict]").dataset.verdict);
  return page.evaluate(() => document.querySelector("[data-lesson-verdict]").dataset.verdict);
}

test("player: every shipped lesson plays end to end, answers judged by the model as the CLI's key", { timeout: 900_000 }, async () => {
  assert.ok(index.lessons.length >= 8);
  for (const l of index.lessons) {
    const lesson = lessonFile(l);
    const key = bin ? runJson(bin, ["lesson", "answers", `${LESSONS}/${l.file}`, "--format", "json"]) : null;
    const page = await session.open(`#lesson=${l.id}&step=1`);
    for (const [i, step] of lesson.steps.entries()) {
      const n = i + 1;
      const at = await current(page);
      assert.equal(at.step, n, `${l.id}: step ${n}`);
      assert.equal(at.title, lesson.title);
      assert.ok(at.hash.includes(`lesson=${l.id}`) && at.hash.includes(`step=${n}`), `${l.id} ${n}: the link keeps the place: ${at.hash}`);
      if (step.predict) {
        assert.equal(await page.isVisible("[data-lesson-check]"), !step.question, `${l.id} ${n}: the question waits for the prediction`);
        const pins = await page.evaluate(() => window.groundvibPage.model.get().pins.length);
        await page.click("[data-lesson-look]");
        await page.waitForFunction(() => document.querySelector("[data-lesson-predict]").dataset.looked === "true");
        await settle(page);
        assert.equal(await page.evaluate(() => window.groundvibPage.model.get().pins.length), pins + 1, `${l.id} ${n}: the curve before is pinned`);
      }
      const q = step.question;
      if (q && q.kind === "number") {
        const mine = await page.evaluate(({ state, q }) => window.groundvibPage.lessonAnswer(state, q), { state: step.state, q });
        if (key) {
          const want = key.answers.find((a) => a.step === n);
          assert.ok(want, `${l.id} ${n}: the CLI's key has the step`);
          assert.ok(Math.abs(mine.value / want.value - 1) <= 1e-9, `${l.id} ${n}: page ${mine.value} against the CLI's ${want.value}`);
          assert.equal(mine.unit, want.unit);
        }
        const value = key ? key.answers.find((a) => a.step === n).value : mine.value;
        assert.equal(await answer(page, String(value)), "correct", `${l.id} ${n}: the key's value`);
        assert.equal(await answer(page, String(2 * value)), "incorrect", `${l.id} ${n}: twice the key's value`);
        assert.equal(await answer(page, String(value).replace(".", ",")), "correct", `${l.id} ${n}: with a decimal comma`);
      } else if (q) {
        assert.equal(await choose(page, q.answer), "correct", `${l.id} ${n}: the right option`);
        assert.equal(await choose(page, (q.answer + 1) % q.options.length), "incorrect", `${l.id} ${n}: a wrong option`);
      }
      if (n < lesson.steps.length) await page.click("[data-lesson-next]");
      else assert.equal(await page.isDisabled("[data-lesson-next]"), true, "the last step has no next");
    }
    await page.close();
  }
  assert.deepEqual(session.consoleErrors, []);
  assert.deepEqual(session.offOrigin, []);
});

test("player: the course list, keys, back, progress kept in this browser, close", async () => {
  const page = await session.open("");
  await page.evaluate(() => localStorage.clear()); // the first test's progress
  await page.click("#lessons-open");
  await page.waitForSelector("[data-lesson-open]");
  const listed = await page.$$eval("[data-lesson-open]", (bs) => bs.map((b) => b.dataset.lessonOpen));
  assert.deepEqual(listed, index.lessons.map((l) => l.id));
  await page.click('[data-lesson-open="moving-loads"]');
  assert.equal((await current(page)).step, 1);
  assert.equal(await page.isDisabled("[data-lesson-prev]"), true);
  // n and p with the focus in the lesson (not in a field)
  await page.focus(".lesson-text");
  await page.keyboard.press("n");
  await page.waitForFunction(() => document.getElementById("lesson-body").dataset.step === "2");
  await page.focus(".lesson-text");
  await page.keyboard.press("n");
  await page.waitForFunction(() => document.getElementById("lesson-body").dataset.step === "3");
  await page.click("[data-lesson-prev]");
  assert.equal((await current(page)).step, 2);
  // the student moves a slider; "set up this step again" puts the step's state back
  const before = await page.evaluate(() => window.groundvibPage.model.get().params.v);
  await page.evaluate(() => window.groundvibPage.model.set({ params: { ...window.groundvibPage.model.get().params, v: 7 } }));
  await settle(page);
  await page.click("[data-lesson-again]");
  await current(page);
  assert.equal(await page.evaluate(() => window.groundvibPage.model.get().params.v), before);
  // progress: a fresh open of the lesson without a step resumes at step 2
  const again = await session.open("#lesson=moving-loads");
  assert.equal((await current(again)).step, 2);
  await again.click("#lesson-close");
  assert.equal(await again.isHidden("#lesson"), true);
  await settle(again);
  assert.ok(!(await again.evaluate(() => location.hash)).includes("lesson="), "a closed lesson leaves the link");
  await again.close();
  await page.close();
});

test("player: a teacher's own lesson file from disk, a broken one, a too large one, another site's URL", async () => {
  mkdirSync(OUT, { recursive: true });
  const own = lessonFile(index.lessons[0]);
  own.id = "my-own-lesson";
  own.title = "My own lesson";
  const good = `${OUT}/own-lesson.json`;
  writeFileSync(good, JSON.stringify(own));
  const broken = structuredClone(own);
  broken.steps[1].question.tolerance = 3;
  const bad = `${OUT}/broken-lesson.json`;
  writeFileSync(bad, JSON.stringify(broken));
  const huge = `${OUT}/huge-lesson.json`;
  writeFileSync(huge, " ".repeat((4 << 20) + 1));

  const page = await session.open("");
  await page.click("#lessons-open");
  await page.waitForSelector("#lesson-file", { state: "attached" });
  await page.setInputFiles("#lesson-file", bad);
  await page.waitForFunction(() => document.getElementById("lesson-status").textContent.includes("cannot be used")).catch(async (e) => assert.fail(`${e.message}: ${await page.textContent("#lesson-status")} ${await page.textContent("#lesson-body")}`));
  const said = await page.textContent("#lesson-status");
  assert.match(said, /broken-lesson\.json/);
  assert.match(said, /step 2: question\.tolerance/, said);
  await page.setInputFiles("#lesson-file", huge);
  await page.waitForFunction(() => /at most \d+ bytes/.test(document.getElementById("lesson-status").textContent)).catch(async (e) => assert.fail(`${e.message}: ${await page.textContent("#lesson-status")}`));
  await page.setInputFiles("#lesson-file", good);
  const at = await current(page);
  assert.equal(at.title, "My own lesson");
  assert.equal(at.step, 1);
  await page.close();

  const byUrl = await session.open("#lesson-url=lessons%2Fpsd-basics.json&step=2");
  assert.equal((await current(byUrl)).step, 2);
  assert.match(await byUrl.evaluate(() => location.hash), /lesson-url=lessons%2Fpsd-basics\.json&step=2/);
  await byUrl.close();
  const away = await session.open("#lesson-url=https%3A%2F%2Fexample.org%2Fx.json");
  await away.waitForFunction(() => document.getElementById("lesson-status").textContent.includes("another site"));
  await away.close();
  assert.deepEqual(session.offOrigin, []);
});

test("player: reveal=0 hides the numbers until revealed, and the link keeps it", async () => {
  const page = await session.open("#reveal=0&v=25");
  await page.waitForSelector("#reveal-box", { state: "visible" });
  assert.equal(await page.$eval("#rms", (e) => getComputedStyle(e).visibility), "hidden");
  await settle(page);
  assert.match(await page.evaluate(() => location.hash), /reveal=0/);
  await page.click("#reveal-numbers");
  assert.equal(await page.$eval("#rms", (e) => getComputedStyle(e).visibility), "visible");
  await settle(page);
  assert.doesNotMatch(await page.evaluate(() => location.hash), /reveal=0/);
  await page.close();
});

test("player: the state copied as a lesson step is one that lesson check accepts", async () => {
  const page = await session.open("#v=25&a=45&open=chain");
  await page.click("#copy-step");
  await page.waitForSelector("#copy-step-box", { state: "visible" });
  const step = JSON.parse(await page.inputValue("#copy-step-text"));
  assert.match(step.state, /v=25/);
  assert.match(step.state, /a=45/);
  assert.deepEqual(step.open, ["chain"]);
  if (bin) {
    const own = lessonFile(index.lessons[0]);
    own.steps.push({ ...step, text: "A step made from the page's state." });
    const file = `${OUT}/copied-step-lesson.json`;
    writeFileSync(file, JSON.stringify(own));
    const said = execFileSync(bin, ["lesson", "check", file]).toString();
    assert.match(said, new RegExp(`${own.steps.length} steps`), said);
  }
  await page.close();
});

test("player: the worksheet has every step's plot and question, and the key only when asked", async () => {
  const l = index.lessons.find((x) => x.id === "time-statistics");
  const lesson = lessonFile(l);
  const page = await session.open(`#lesson=${l.id}&step=2`);
  await current(page);
  await page.evaluate(() => (window.print = () => (window.__printed = (window.__printed || 0) + 1)));
  await page.click("[data-lesson-print]");
  await page.waitForFunction(() => window.__printed === 1, null, { timeout: 120_000 });
  const sheet = await page.evaluate(() => ({
    steps: document.querySelectorAll("#worksheet .worksheet-step").length,
    images: [...document.querySelectorAll("#worksheet img")].filter((i) => i.src.startsWith("data:image/png")).length,
    keys: document.querySelectorAll("#worksheet .worksheet-key").length,
    lines: document.querySelectorAll("#worksheet .blank-line").length,
  }));
  assert.equal(sheet.steps, lesson.steps.length);
  assert.equal(sheet.images, lesson.steps.length);
  assert.equal(sheet.keys, 0, "no answers without the key");
  assert.ok(sheet.lines > 0);
  assert.equal((await current(page)).step, 2, "the student's step is set up again");
  await page.check("#lesson-print-key");
  await page.click("[data-lesson-print]");
  await page.waitForFunction(() => window.__printed === 2, null, { timeout: 120_000 });
  const values = await page.$$eval("#worksheet .worksheet-key[data-value]", (es) => es.map((e) => Number(e.dataset.value)));
  const numbers = lesson.steps.filter((s) => s.question && s.question.kind === "number").length;
  assert.equal(values.length, numbers);
  if (bin) {
    const key = runJson(bin, ["lesson", "answers", `${LESSONS}/${l.file}`, "--format", "json"]);
    assert.deepEqual(values.map((v, i) => Math.abs(v / key.answers[i].value - 1) < 1e-9), values.map(() => true));
  }
  await page.close();
});

test("player: presenting at 1920x1080, the plot and the lesson side by side in large text", { skip: VIEWPORT === "phone" && "a projector is a desktop's" }, async () => {
  const big = await openPage({ width: 1920, height: 1080, path: "?present=1#lesson=moving-loads&step=1" });
  try {
    await current(big.page);
    const look = await big.page.evaluate(() => {
      const box = (s) => document.querySelector(s).getBoundingClientRect();
      return {
        font: parseFloat(getComputedStyle(document.querySelector(".lesson-text")).fontSize),
        plot: box(".plot"),
        lesson: box("#lesson"),
        tools: getComputedStyle(document.querySelector(".tools")).display,
      };
    });
    assert.ok(look.font >= 24, `text ${look.font} px`);
    assert.ok(look.lesson.left >= look.plot.right - 1, "the lesson beside the plot");
    assert.ok(Math.abs(look.lesson.top - look.plot.top) < 40);
    assert.equal(look.tools, "none");
    assert.deepEqual(big.consoleErrors, []);
  } finally {
    await big.close();
  }
});

test("player: the picked frequency is marked on the main plot, and a tap (phone) or a pointer (desktop) reads the curve", async () => {
  const page = await session.open("#f=1.38&quantity=velocity");
  await settle(page);
  const mark = await page.evaluate(() => {
    const l = window.groundvibExplorer.layout();
    const { x_px: [x0, x1], f_range: [f0, f1] } = l.frame;
    const line = document.querySelector(".canvas-wrap .pick-line");
    const o = document.getElementById("psd-overlay");
    const r = line.getBoundingClientRect();
    const wrap = o.getBoundingClientRect();
    return {
      want: x0 + (Math.log(1.38 / f0) / Math.log(f1 / f0)) * (x1 - x0), // device column
      at: (r.left - wrap.left) * (o.width / wrap.width),
      shown: !line.hidden && r.height > 0.3 * wrap.height,
      label: line.textContent,
    };
  });
  assert.ok(mark.shown, JSON.stringify(mark));
  assert.ok(Math.abs(mark.at - mark.want) <= 3 * (await page.evaluate(() => devicePixelRatio)), `the dashed line at 1.38 Hz: ${JSON.stringify(mark)}`);
  assert.equal(mark.label, "picked 1.38 Hz");
  const box = await page.$eval("#psd-overlay", (e) => {
    const r = e.getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
  });
  if (VIEWPORT === "phone") await page.touchscreen.tap(box.x, box.y);
  else await page.mouse.move(box.x, box.y);
  await page.waitForFunction(() => document.getElementById("crosshair").textContent.startsWith("f = "));
  await page.close();
});

test("player: no accessibility violation (axe) on a step with a prediction and a question, nothing wider than the window", async () => {
  const audit = await openPage({ bypassCSP: true, path: "#lesson=moving-loads&step=3" });
  try {
    const p = audit.page;
    await current(p);
    assert.equal(await p.isVisible("[data-lesson-look]"), true);
    await p.click("[data-lesson-look]");
    await p.waitForFunction(() => document.querySelector("[data-lesson-predict]").dataset.looked === "true");
    await settle(p);
    const overflow = await p.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    assert.ok(overflow <= 1, `the page is ${overflow} px wider than the window`);
    assert.deepEqual(await axeViolations(p), []);
    await screenshot(p, "lesson");
  } finally {
    await audit.close();
  }
});
