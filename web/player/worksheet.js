// groundvib explorer: a lesson printed as a worksheet (issue 27, part 5): each step's text, the
// plot for its state (each step's state is set in turn and the plot drawn, as the player would
// show it) and its question with blank lines for the answer; the model's answers only when the
// teacher asks for the key. The worksheet is the page's #worksheet section, shown by the print
// style sheet alone (body.print-worksheet); the student's step is set up again afterwards.
import { fmt } from "../core/format.js";
import { applyStep } from "./step-view.js";
import { el } from "./dom.js";

/**
 * Build the worksheet of the lesson `open` ({lesson}) and print it. `ctx`: the player's page
 * context (applyLink, idle, plotImage); `call`: the player's worker; `key`: with the answers;
 * `back()`: set up the student's step again.
 */
export async function printWorksheet(open, { ctx, call, key, back }) {
  const { lesson } = open;
  const sheet = document.getElementById("worksheet");
  const status = document.getElementById("lesson-status");
  status.textContent = "Drawing the worksheet's plots…";
  const parts = [el("h2", {}, lesson.title), el("p", { className: "worksheet-meta" }, `${lesson.minutes} minutes · ${lesson.steps.length} steps`)];
  const goals = el("ul");
  for (const g of lesson.goals) goals.append(el("li", {}, g));
  parts.push(el("h3", {}, "Goals"), goals);
  try {
    for (const [i, step] of lesson.steps.entries()) parts.push(await sheetStep(step, i + 1, { ctx, call, key }));
  } finally {
    await back();
  }
  if (key) parts.push(el("h3", {}, "For the teacher"), el("p", {}, lesson.teacher_note));
  sheet.replaceChildren(...parts);
  sheet.dataset.steps = String(lesson.steps.length);
  sheet.dataset.key = String(key);
  status.textContent = "The worksheet is ready: your browser's print dialog prints it.";
  document.body.classList.add("print-worksheet");
  const done = () => document.body.classList.remove("print-worksheet");
  window.addEventListener("afterprint", done, { once: true });
  window.print();
}

async function sheetStep(step, n, { ctx, call, key }) {
  const part = el("section", { className: "worksheet-step" });
  part.dataset.step = String(n);
  part.append(el("h3", {}, `Step ${n}`), el("p", {}, step.text));
  await applyStep(step, { ctx });
  await ctx.idle();
  const img = el("img", { src: ctx.plotImage(), alt: `The plot for step ${n}` });
  part.append(img);
  if (step.predict) part.append(el("p", { className: "worksheet-q" }, `Predict: ${step.predict}`), blankLines(2));
  const q = step.question;
  if (q) {
    part.append(el("p", { className: "worksheet-q" }, q.prompt));
    if (q.kind === "choice") {
      const list = el("ol", { type: "a" });
      for (const o of q.options) list.append(el("li", {}, o));
      part.append(list);
      if (key) part.append(el("p", { className: "worksheet-key" }, `Answer: ${q.options[q.answer]}`));
    } else {
      part.append(blankLines(2));
      if (key) {
        const a = await call("answer", { state: step.state, question: q });
        const answer = el("p", { className: "worksheet-key" }, `Answer (the model, within ${fmt(q.tolerance * 100)} %): ${fmt(a.value)} ${a.unit}`);
        answer.dataset.value = String(a.value);
        part.append(answer);
      }
    }
  }
  return part;
}

function blankLines(n) {
  const box = el("div", { className: "blank-lines" });
  for (let i = 0; i < n; i++) box.append(el("div", { className: "blank-line" }));
  return box;
}
