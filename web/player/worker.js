// groundvib explorer: the lesson player's worker (issue 27): the lesson calls of the
// groundvib-wasm-assess wasm module (crates/wasm-assess/src/lesson.rs, the engine's `lesson`
// and `assess::quantity`, as `groundvib lesson check` and `groundvib lesson answers`), so that
// neither reading a lesson nor computing an answer (a solve takes up to a second) holds the
// page's thread, and the core module that draws the first plot does not carry them. Started
// when a lesson is first opened; its side of the calls is web/rpc/worker-serve.js. Calls:
//   parse({text})                       → the lesson, checked (an Error keyed `lesson` names
//                                         the step and the field);
//   answer({state, question})           → {value, unit}: the model's answer for the step's state;
//   judge({text, expected, tolerance})  → whether a typed answer (decimal comma accepted) is right;
//   link({fragment})                    → the engine's reading of a link's demonstration (tests).
import init, { parse_lesson, lesson_answer, judge_answer, read_link } from "../groundvib-wasm-assess.js";
import { serve } from "../rpc/worker-serve.js";

const ready = init({ module_or_path: new URL("../groundvib-wasm-assess_bg.wasm", import.meta.url) });

serve(ready, {
  parse: ({ text }) => parse_lesson(text),
  answer: ({ state, question }) => lesson_answer(state, question),
  judge: ({ text, expected, tolerance }) => judge_answer(text, expected, tolerance),
  link: ({ fragment }) => read_link(fragment),
});
