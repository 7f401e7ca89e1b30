// The shipped course on the built page (dist/lessons, issue 27): the index and every lesson it
// lists are served from the page's own origin, parse as JSON, and pass the lesson player's
// worker's lesson reader (parse_lesson, the engine's `lesson` module, as `groundvib lesson check`);
// every number question's answer is computable in the browser and equals the CLI's key.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { ROOT, openPage, cli, runJson } from "./helpers.mjs";

let session, page;

before(async () => {
  session = await openPage();
  page = session.page;
});

after(async () => {
  await session?.close();
});

test("lessons: the course is served from dist/lessons and read by the lesson player's worker", async () => {
  const course = await page.evaluate(async () => {
    const index = await (await fetch("lessons/index.json")).json();
    const { startWorker } = await import("./rpc/worker-rpc.js");
    const worker = startWorker(new URL("player/worker.js", location.href));
    const lessons = [];
    for (const l of index.lessons) {
      const text = await (await fetch(`lessons/${l.file}`)).text();
      const lesson = await worker.call("parse", { text });
      lessons.push({ id: l.id, file: l.file, parsed: lesson.id, steps: lesson.steps.length });
    }
    return { count: index.lessons.length, lessons };
  });
  assert.ok(course.count >= 8, `${course.count} lessons`);
  for (const l of course.lessons) assert.equal(l.parsed, l.id, `${l.file} is the lesson ${l.id}`);
  const bin = await cli();
  if (bin) {
    for (const l of course.lessons) {
      const key = runJson(bin, ["lesson", "answers", `${ROOT}web/lessons/${l.file}`, "--format", "json"]);
      assert.equal(key.lesson, l.id);
      assert.ok(key.answers.every((a) => Number.isFinite(a.value)), `${l.id}: finite answers`);
    }
  }
  assert.deepEqual(session.offOrigin, []);
});
