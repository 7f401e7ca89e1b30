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
import { printWorksheet } from "./worksheet.js";

const WORKER_URL = new URL("./worker.js", import.meta.url);
/** The largest lesson file read, bytes (the engine's lesson::MAX_LESSON_BYTES, 4 MiB). */
export const MAX_LESSON_BYTES = 4 << 20;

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
    body.replaceChildren(courseList(index.lessons || [], (l) => openLesson({ lesson: l.id }, 0)), ownFile());
    status.textContent = "";
    body.querySelector("button")?.focus();
  }

  function courseList(lessons, onPick) {
    const list = document.createElement("ol");
    list.className = "course";
    for (const l of lessons) {
      const li = document.createElement("li");
      const b = document.createElement("button");
      b.type = "button";
      b.dataset.lessonOpen = l.id;
      b.textContent = `${l.title}`;
      b.addEventListener("click", () => onPick(l));
      const p = progressOf(l.id);
      const note = document.createElement("span");
      note.className = "status";
      note.textContent = ` ${l.minutes} min${p.step ? `, you reached step ${p.step}` : ""}`;
      li.append(b, note);
      list.append(li);
    }
    return list;
  }

  /** "Open your own lesson file": a file read here, or a URL on this site. */
  function ownFile() {
    const box = document.createElement("div");
    box.className = "own-lesson";
    const label = document.createElement("label");
    label.className = "file-button";
    label.htmlFor = "lesson-file";
    label.textContent = "Open your own lesson file (JSON)";
    const input = document.createElement("input");
    Object.assign(input, { type: "file", id: "lesson-file", className: "file-input", accept: ".json,application/json" });
    input.addEventListener("change", () => {
      const f = input.files && input.files[0];
      input.value = "";
      if (f) openLesson({ file: f }, 0);
    });
    const hint = document.createElement("p");
    hint.className = "hint";
    hint.textContent = "The file is read in this browser and never uploaded. Check it first with groundvib lesson check FILE.";
    box.append(label, input, hint);
    return box;
  }

  /** The text of a lesson from its source: the course, a same-origin URL, or a file. */
  async function lessonText(source) {
    if (source.file) {
      if (source.file.size > MAX_LESSON_BYTES) throw new Error(`the file is ${source.file.size} bytes; a lesson file is at most ${MAX_LESSON_BYTES} bytes (4 MiB)`);
      return source.file.text();
    }
    let url;
    if (source.lesson) {
      const index = await fetchJson("lessons/index.json");
      const entry = (index.lessons || []).find((l) => l.id === source.lesson);
      if (!entry) throw new Error(`the course has no lesson “${source.lesson}”`);
      url = new URL(`lessons/${entry.file}`, location.href);
    } else {
      url = new URL(source.lessonUrl, location.href);
      if (url.origin !== location.origin) throw new Error(`lesson-url: ${url.origin} is another site; a lesson is read from this page's own site only`);
    }
    const r = await fetch(url);
    if (!r.ok) throw new Error(`${url.pathname}: the server answered ${r.status}`);
    const length = Number(r.headers.get("content-length"));
    if (length > MAX_LESSON_BYTES) throw new Error(`${url.pathname} is ${length} bytes; a lesson file is at most ${MAX_LESSON_BYTES} bytes (4 MiB)`);
    const text = await r.text();
    if (text.length > MAX_LESSON_BYTES) throw new Error(`${url.pathname} is over ${MAX_LESSON_BYTES} bytes; a lesson file is at most 4 MiB`);
    return text;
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
      body.replaceChildren(ownFile());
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
      const more = location.hash
        .replace(/^#/, "")
        .split("&")
        .some((e) => e && !["lesson", "step", "lesson-url", "reveal"].includes(decodeURIComponent(e.split("=")[0])));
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

async function fetchJson(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: the server answered ${r.status}`);
  return r.json();
}
