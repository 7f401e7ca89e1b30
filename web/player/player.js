// groundvib explorer: the lesson player (issue 27; docs/guide-page.md, "Teaching with
// groundvib"). A lesson is one JSON file (web/lessons/schema.json): steps, each with a text, a
// state (a link fragment as the page writes it), panels to open, something to highlight and
// perhaps a prediction to make or a question. The player sets a step's state through the
// page's link reader, so a step shows exactly what its link would; the lesson is read and
// checked, and a number question answered, by the engine in the player's worker
// (web/player/worker.js: the same code as `groundvib lesson check` and `lesson answers`). The
// lessons of the course are served from lessons/ on the page's origin; a teacher's own file is
// read in the browser (never uploaded) or fetched from the same origin (#lesson-url=…). Every
// text of a lesson is put in the page with textContent: a lesson cannot inject HTML.
import { startWorker } from "../rpc/worker-rpc.js";
import { showStep } from "./step-view.js";
import { progressOf, saveProgress } from "./store.js";
import { courseList, fetchJson, lessonText, ownFile } from "./course.js";
import { printWorksheet } from "./worksheet.js";
import { PLACE_NAMES, fragmentEntries } from "../link/demo.js";

const WORKER_URL = new URL("./worker.js", import.meta.url);

/**
 * The player, in the page's #lesson section. `ctx`: {model, applyLink(hash), writeLink(),
 * idle(), plotImage(), reveal(yes)}. Returns {showCourse(), openFromLink({lesson, lessonUrl,
 * step}), place()}.
 */
export function createPlayer(ctx) {
  const byId = (id) => document.getElementById(id);
  const section = byId("lesson");
  const body = byId("lesson-body");
  const status = byId("lesson-status");
  const title = byId("lesson-title");
  let worker = null;
  const call = (method, args) => (worker ||= startWorker(WORKER_URL)).call(method, args);
  // the lesson open: {lesson, source: {lesson} | {lessonUrl} | {file}, step (from 1)}
  let open = null;

  function show() {
    section.hidden = false;
    document.body.classList.add("lesson-open");
  }
  function close() {
    section.hidden = true;
    document.body.classList.remove("lesson-open", "present");
    open = null;
    ctx.writeLink();
    byId("lessons-open").focus();
  }
  byId("lesson-close").addEventListener("click", close);
  byId("lesson-present").addEventListener("click", () => setPresent(!document.body.classList.contains("present")));
  function setPresent(on) {
    document.body.classList.toggle("present", on);
    byId("lesson-present").setAttribute("aria-pressed", String(on));
    byId("lesson-present").textContent = on ? "Leave presentation" : "Present";
    window.dispatchEvent(new Event("resize"));
  }
  if (new URLSearchParams(location.search).get("present") === "1") setPresent(true);

  const pickFile = (f) => openLesson({ file: f }, 0);

  /** The course's list, with each lesson's progress, and the ways to open one's own file. */
  async function showCourse() {
    show();
    title.textContent = "Lessons";
    status.textContent = "Reading the course…";
    let index;
    try {
      index = await fetchJson("lessons/index.json");
    } catch (e) {
      status.textContent = `The course could not be read: ${e.message}`;
      return;
    }
    body.replaceChildren(courseList(index.lessons || [], (l) => openLesson({ lesson: l.id }, 0)), ownFile(pickFile));
    status.textContent = "";
    body.querySelector("button")?.focus();
  }

  /**
   * Open a lesson at `step` (from 1; 0: where this browser left it, else the first).
   * `keepState`: the page already shows the step's state (a link with more than the place).
   */
  async function openLesson(source, step, { keepState = false } = {}) {
    show();
    status.textContent = "Reading the lesson…";
    let lesson;
    try {
      lesson = await call("parse", { text: await lessonText(source) });
    } catch (e) {
      const name = source.file ? source.file.name : source.lesson || source.lessonUrl;
      status.textContent = `This lesson cannot be used (${name}): ${e.message}`;
      body.replaceChildren(ownFile(pickFile));
      title.textContent = "Lessons";
      return;
    }
    if (source.lesson && lesson.id !== source.lesson) {
      status.textContent = `The course's file for “${source.lesson}” holds the lesson “${lesson.id}”.`;
      return;
    }
    open = { lesson, source, step: 0 };
    title.textContent = lesson.title;
    status.textContent = "";
    const n = lesson.steps.length;
    const at = step || progressOf(lesson.id).step || 1;
    await go(Math.min(Math.max(at, 1), n), { apply: !keepState });
  }

  /** Show step `n`, setting its state unless `apply` is false. */
  async function go(n, { apply = true, focus = true } = {}) {
    if (!open) return;
    open.step = n;
    saveProgress(open.lesson.id, { step: n });
    await showStep(open, n, {
      ctx,
      call,
      apply,
      body,
      status,
      onRight: (k) => saveProgress(open.lesson.id, { step: k, right: k }),
      nav: { next: () => go(n + 1), prev: () => go(n - 1), again: () => go(n), print: (key) => printWorksheet(open, { ctx, call, key, back: () => go(n, { focus: false }) }) },
    });
    ctx.writeLink();
    if (focus) body.querySelector(".lesson-text")?.focus();
  }

  // n / p / r: next, back and "set up again", when the focus is not in a field or a slider
  section.addEventListener("keydown", (e) => {
    if (!open || e.altKey || e.ctrlKey || e.metaKey || e.target.closest("input, textarea, select")) return;
    const n = open.step;
    const to = { n: n + 1, p: n - 1, r: n }[e.key];
    if (to === undefined || to < 1 || to > open.lesson.steps.length) return;
    e.preventDefault();
    go(to);
  });

  return {
    showCourse,
    async openFromLink({ lesson, lessonUrl, step }) {
      // a link with more than the place says the state itself (a student's or a teacher's)
      const more = fragmentEntries(location.hash).some((e) => !PLACE_NAMES.includes(e.name) && e.name !== "reveal");
      await openLesson(lesson ? { lesson } : { lessonUrl }, step || 0, { keepState: more });
    },
    /** The link's entries of the lesson open: {lesson | lessonUrl, step}. */
    place() {
      if (!open) return {};
      const where = open.source.lesson ? { lesson: open.source.lesson } : open.source.lessonUrl ? { lessonUrl: open.source.lessonUrl } : {};
      return { ...where, step: open.step };
    },
    /** The lesson open and its step, for the tests: {id, step, steps} or null. */
    current: () => (open ? { id: open.lesson.id, step: open.step, steps: open.lesson.steps.length } : null),
  };
}
