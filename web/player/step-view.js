// groundvib explorer: one step of a lesson in the player (web/player/player.js): its text, the
// state it sets (through the page's link reader), the panels it opens, what it highlights, a
// prediction to make before its change is applied, and its question (web/player/question.js).
import { questionView } from "./question.js";
import { el } from "./dom.js";

/** The state drawn now as a pin ({params, railway}), or null before the first curve. */
function currentPin(model) {
  const shown = model.shown && model.shown.state;
  return shown ? { params: shown.params, railway: shown.mode === "rail" ? shown.railway : null } : null;
}

/**
 * Set step `step`'s state: its link fragment, then its panels; `pin` keeps the curve drawn
 * before as a pin (predict, then look: both curves are seen).
 */
export async function applyStep(step, { ctx, pin = false }) {
  const before = pin ? currentPin(ctx.model) : null;
  ctx.applyLink(`#${step.state}`);
  if (step.open && step.open.length) {
    await ctx.panels; // the panels below the plot are in the page once the first plot is drawn
    for (const id of step.open) {
      const d = document.getElementById(id);
      if (d && "open" in d) d.open = true;
    }
  }
  if (before) {
    try {
      ctx.model.set({ pins: [...ctx.model.get().pins, before] }, { source: "lesson" });
    } catch {
      // the pins are full: the change is seen without the curve before
    }
  }
}

/** Outline what the step highlights (a slider's row, a readout, a panel: opened), and nothing else; the page does not scroll. */
export function highlight(name) {
  for (const e of document.querySelectorAll(".lesson-highlight")) e.classList.remove("lesson-highlight");
  if (!name) return;
  let target = document.getElementById(name);
  if (!target) return;
  if (target.matches("input[type=range]")) target = target.closest("div") || target;
  if (target.matches("details")) target.open = true;
  if (target.matches("canvas")) target = target.closest(".canvas-wrap") || target;
  // outlined, not scrolled to: scrolling would take the plot and the lesson's text out of sight
  target.classList.add("lesson-highlight");
}

/**
 * Show step `n` (from 1) of the lesson `open` in `body`, and set its state when `apply`
 * (a step with a prediction waits for "Apply the change and look"). `nav`: {next, prev,
 * again, print(key)}; `onRight(n)`: its question was answered right.
 */
export async function showStep(open, n, { ctx, call, apply, body, status, onRight, nav }) {
  const { lesson } = open;
  const step = lesson.steps[n - 1];
  const count = lesson.steps.length;
  const parts = [el("p", { className: "lesson-meta" }, `Step ${n} of ${count}`)];
  if (n === 1 && lesson.goals.length) {
    const goals = el("details", { className: "lesson-goals", open: true });
    goals.append(el("summary", {}, "Goals"), el("ul"));
    for (const g of lesson.goals) goals.lastChild.append(el("li", {}, g));
    parts.push(goals);
  }
  const text = el("p", { className: "lesson-text", tabIndex: -1 }, step.text);
  parts.push(text);
  const question = step.question ? questionView(step, n, { call, onRight }) : null;
  const waiting = apply && step.predict;
  if (waiting) parts.push(predictBox(step, { ctx, question, status }));
  if (question) {
    question.hidden = Boolean(waiting);
    parts.push(question);
  }
  parts.push(navigation(n, count, nav), teacherNote(lesson));
  body.replaceChildren(...parts);
  body.dataset.step = String(n);
  status.textContent = "";
  if (apply && !waiting) await applyStep(step, { ctx });
  highlight(step.highlight);
}

/** Predict, then look: the prediction is the student's own (not marked); the change comes on request. */
function predictBox(step, { ctx, question, status }) {
  const box = el("div", { className: "lesson-predict" });
  box.dataset.lessonPredict = "";
  const id = "lesson-prediction";
  const label = el("label", { htmlFor: id }, `Predict first: ${step.predict}`);
  const input = el("textarea", { id, rows: 2 });
  input.setAttribute("aria-describedby", "lesson-predict-hint");
  const hint = el("p", { className: "hint", id: "lesson-predict-hint" }, "Your prediction is not marked: write it down, then look. The curve now stays on the plot as a pin.");
  const look = el("button", { type: "button" }, "Apply the change and look");
  look.dataset.lessonLook = "";
  look.addEventListener("click", async () => {
    look.disabled = true;
    await applyStep(step, { ctx, pin: true });
    highlight(step.highlight);
    status.textContent = "The change is applied: the curve before it is pinned on the plot.";
    if (question) question.hidden = false;
    box.dataset.looked = "true";
  });
  box.append(label, input, hint, look);
  return box;
}

function navigation(n, count, nav) {
  const row = el("div", { className: "lesson-nav" });
  const button = (label, hook, keys, on, disabled = false) => {
    const b = el("button", { type: "button", disabled }, label);
    b.dataset[hook] = "";
    if (keys) b.setAttribute("aria-keyshortcuts", keys);
    b.addEventListener("click", on);
    row.append(b);
    return b;
  };
  button("Back", "lessonPrev", "p", nav.prev, n <= 1);
  button("Set up this step again", "lessonAgain", "r", nav.again);
  button(n < count ? "Next" : "Last step", "lessonNext", "n", nav.next, n >= count);
  const print = el("span", { className: "lesson-print" });
  const key = el("input", { type: "checkbox", id: "lesson-print-key" });
  const keyLabel = el("label", { htmlFor: key.id }, "with the answer key");
  const printButton = el("button", { type: "button" }, "Print a worksheet");
  printButton.dataset.lessonPrint = "";
  printButton.addEventListener("click", () => nav.print(key.checked));
  print.append(printButton, key, keyLabel);
  const keysHint = el("p", { className: "hint" }, "Keys, with the focus in the lesson: n next, p back, r set up again.");
  const wrap = el("div");
  wrap.append(row, print, keysHint);
  return wrap;
}

function teacherNote(lesson) {
  const d = el("details", { className: "teacher-note" });
  d.append(el("summary", {}, "For the teacher"), el("p", {}, lesson.teacher_note));
  return d;
}
