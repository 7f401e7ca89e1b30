// groundvib explorer: where the lesson player's lessons come from (web/player/player.js): the
// course (lessons/index.json and its files, on the page's own origin), a teacher's own file
// (read in this browser, never uploaded) or a same-origin URL (#lesson-url=…), each refused
// over the engine's size cap before it is read whole.
import { progressOf } from "./store.js";

/** The largest lesson file read, bytes (the engine's lesson::MAX_LESSON_BYTES, 4 MiB). */
export const MAX_LESSON_BYTES = 4 << 20;

/** The course's lessons as a list of buttons, with this browser's progress; `onPick(entry)`. */
export function courseList(lessons, onPick) {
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

/** "Open your own lesson file": read in this browser; `onFile(file)`. */
export function ownFile(onFile) {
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
    if (f) onFile(f);
  });
  const hint = document.createElement("p");
  hint.className = "hint";
  hint.textContent = "The file is read in this browser and never uploaded. Check it first with groundvib lesson check FILE.";
  box.append(label, input, hint);
  return box;
}

/**
 * The text of a lesson from its source: {lesson} (the course's), {lessonUrl} (same origin
 * only) or {file}; refused over MAX_LESSON_BYTES before it is read whole.
 */
export async function lessonText(source) {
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

/** The JSON at `url`, or throws saying what the server answered. */
export async function fetchJson(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: the server answered ${r.status}`);
  return r.json();
}
