// groundvib explorer: a lesson step's question (web/player/step-view.js). A number question's
// answer is not in the lesson file: the engine computes it for the step's state in the
// player's worker (`lesson_answer`, as `groundvib lesson answers`) and judges a typed answer
// within the question's relative tolerance (`judge_answer`: a decimal comma is accepted). A
// choice question names its right option. A wrong answer gets the hint and may be tried again.
import { fmt } from "../core/format.js";
import { el } from "./dom.js";

/** A typed number as the engine reads it (lesson::read_answer: one decimal comma allowed), or NaN. */
export function readTyped(text) {
  const t = text.trim();
  if (!/^[+-]?(\d+([.,]\d*)?|[.,]\d+)([eE][+-]?\d+)?$/.test(t)) return NaN;
  return Number(t.replace(",", "."));
}

/** The question of `step` (number `n`): a fieldset with the hooks data-lesson-answer, -check and data-verdict. */
export function questionView(step, n, { call, onRight }) {
  const q = step.question;
  const box = el("fieldset", { className: "lesson-question" });
  box.append(el("legend", {}, "Question"));
  const prompt = el("p", { id: `lesson-q-${n}` }, q.prompt);
  box.append(prompt);
  const verdict = el("p", { className: "lesson-verdict" });
  verdict.setAttribute("role", "status");
  verdict.setAttribute("aria-live", "polite");
  verdict.dataset.lessonVerdict = "";
  const check = el("button", { type: "button" }, "Check");
  check.dataset.lessonCheck = "";
  const judged = (right, words) => {
    verdict.dataset.verdict = right ? "correct" : "incorrect";
    verdict.textContent = words;
    if (right) onRight(n);
  };
  if (q.kind === "choice") choice(box, q, n, check, judged, verdict);
  else number(box, q, n, { call, check, judged, verdict, state: step.state });
  box.append(check, verdict);
  return box;
}

function choice(box, q, n, check, judged, verdict) {
  const list = el("div", { className: "lesson-options", role: "radiogroup" });
  list.setAttribute("aria-labelledby", `lesson-q-${n}`);
  q.options.forEach((text, i) => {
    const id = `lesson-option-${n}-${i}`;
    const input = el("input", { type: "radio", name: `lesson-option-${n}`, id, value: String(i) });
    input.dataset.lessonOption = String(i);
    const row = el("span", { className: "radio" });
    row.append(input, el("label", { htmlFor: id }, text));
    list.append(row);
  });
  box.append(list);
  check.addEventListener("click", () => {
    const picked = list.querySelector("input:checked");
    if (!picked) {
      delete verdict.dataset.verdict;
      verdict.textContent = "Pick one of the answers first.";
      return;
    }
    const right = Number(picked.value) === q.answer;
    judged(right, right ? `Correct. ${q.explain || ""}`.trim() : `Not this one. ${q.hint ? `Hint: ${q.hint} ` : ""}Try again.`);
  });
}

function number(box, q, n, { call, check, judged, verdict, state }) {
  const id = `lesson-answer-${n}`;
  const label = el("label", { htmlFor: id }, "Your answer");
  const input = el("input", { type: "text", id, inputMode: "decimal", autocomplete: "off", spellcheck: false });
  input.dataset.lessonAnswer = "";
  input.setAttribute("aria-describedby", `lesson-q-${n}`);
  const tolerance = q.tolerance;
  // the model's answer for the step's own state (not the sliders as the student left them), once
  const model = call("answer", { state, question: q });
  model.then(
    (a) => (label.textContent = `Your answer, in ${a.unit}`),
    (e) => (verdict.textContent = `The model cannot answer this question: ${e.message}`),
  );
  const show = el("button", { type: "button", hidden: true }, "Show the model's answer");
  show.dataset.lessonShow = "";
  async function checkIt() {
    const typed = input.value;
    if (!Number.isFinite(readTyped(typed))) {
      delete verdict.dataset.verdict;
      verdict.textContent = typed.trim() ? `“${typed.trim().slice(0, 40)}” is not a number: type one, e.g. 1.5e-5 or 1,5e-5.` : "Type a number first.";
      return;
    }
    const a = await model;
    const right = await call("judge", { text: typed, expected: a.value, tolerance });
    const pct = fmt(tolerance * 100);
    if (right) judged(true, `Correct. The model gives ${fmt(a.value)} ${a.unit}. ${q.explain || ""}`.trim());
    else {
      judged(false, `Not within ${pct} % of the model's answer. ${q.hint ? `Hint: ${q.hint} ` : ""}Try again.`);
      show.hidden = false;
    }
  }
  check.addEventListener("click", () => checkIt().catch((e) => (verdict.textContent = `The answer could not be checked: ${e.message}`)));
  input.addEventListener("keydown", (e) => {
    if (e.key === "Enter") {
      e.preventDefault();
      check.click();
    }
  });
  show.addEventListener("click", async () => {
    const a = await model;
    verdict.textContent = `The model gives ${fmt(a.value)} ${a.unit}. ${q.explain || ""}`.trim();
  });
  box.append(label, input, show);
}
