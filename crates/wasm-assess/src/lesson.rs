//! Guided lessons for the page's lesson player (run in the decision panels' worker, so that
//! the core module stays small and the answers are computed off the page's thread), kept thin: the engine reads and checks a
//! lesson file (`groundvib_engine::lesson`) and computes a number question's answer for a
//! step's state (`groundvib_engine::assess::quantity`), by the same path as `groundvib
//! lesson answers`, so that the page and the CLI agree exactly.

use groundvib_engine::assess::quantity::{self, Args, Kind};
use groundvib_engine::lesson;
use groundvib_engine::link;
use groundvib_wasm_shared::convert::{option_error, to_js, to_js_error};
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

// The link reader's bounds are the page's (the core module checks its pins and receivers
// against the same engine constants).
const _: () = assert!(link::PICK_MAX_HZ == groundvib_wasm_shared::limits::PICK_MAX_HZ);
const _: () = assert!(link::PICK_DEFAULT_HZ == groundvib_wasm_shared::limits::PICK_DEFAULT_HZ);

/// A question as the page passes it: a lesson's number question (its other fields are
/// allowed and not used), or just `{quantity, args}`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Asked {
    #[serde(default)]
    #[allow(dead_code)]
    kind: Option<String>,
    #[serde(default)]
    #[allow(dead_code)]
    prompt: Option<String>,
    quantity: String,
    #[serde(default)]
    args: Args,
    #[serde(default)]
    #[allow(dead_code)]
    tolerance: Option<f64>,
    #[serde(default)]
    #[allow(dead_code)]
    hint: Option<String>,
    #[serde(default)]
    #[allow(dead_code)]
    explain: Option<String>,
}

/// The fields of a question the binding reads (a number question's, as the lesson reader).
const QUESTION_FIELDS: [&str; 7] = lesson::NUMBER_QUESTION_FIELDS;

/// A lesson answer: `{value, unit}`.
#[derive(Serialize)]
struct AnswerJs {
    value: f64,
    unit: String,
}

/// Read and check a lesson file's text (engine `lesson::parse`): the validated lesson
/// `{id, title, minutes, goals, teacher_note, steps: [{text, state, open, highlight?,
/// predict?, question?}]}`, every question with its `kind` and every number question with
/// its `tolerance` (default 0.05).
///
/// # Errors
/// A JS `Error` with key `lesson` whose message names the step (counted from 1) and the
/// field: `lesson: step 3: question.tolerance: …`.
#[wasm_bindgen]
pub fn parse_lesson(text: &str) -> Result<JsValue, JsValue> {
    let l = lesson::parse(text).map_err(to_js_error)?;
    Ok(to_js(&l))
}

/// The answer to a number question for a step's state: `fragment` is the state (a link
/// fragment, with or without `#`), `question` the lesson's number question (or `{quantity,
/// args}`). Returns `{value, unit}`, the same numbers as `groundvib lesson answers`.
///
/// # Errors
/// A JS `Error` whose key names what is wrong: `link.<name>` for the fragment, `question`
/// for a question that is not one, `quantity` for an unknown quantity or an answer that cannot
/// be had or is not finite, `args.<name>` for its arguments.
#[wasm_bindgen]
pub fn lesson_answer(fragment: &str, question: JsValue) -> Result<JsValue, JsValue> {
    let state = link::parse(fragment).map_err(to_js_error)?;
    // serde-wasm-bindgen reads only a struct's own fields: refuse the others here.
    if question.is_object() {
        for k in js_sys::Object::keys(&js_sys::Object::from(question.clone())).iter() {
            let k = k.as_string().unwrap_or_default();
            if !QUESTION_FIELDS.contains(&k.as_str()) {
                return Err(to_js_error(option_error(
                    "question",
                    format!(
                        "unknown field `{k}` of a question; expected {}",
                        QUESTION_FIELDS.join(", ")
                    ),
                )));
            }
        }
    }
    let asked: Asked = serde_wasm_bindgen::from_value(question).map_err(|e| {
        to_js_error(option_error(
            "question",
            format!("expected a number question {{quantity, args}}: {e}"),
        ))
    })?;
    let kind = Kind::parse(&asked.quantity).map_err(to_js_error)?;
    let a = quantity::answer(&state, kind, &asked.args).map_err(to_js_error)?;
    Ok(to_js(&AnswerJs {
        value: a.value,
        unit: a.unit,
    }))
}

/// Judge a student's typed answer (a decimal comma is accepted) against the model's value
/// within the relative `tolerance`: `true` when right.
#[wasm_bindgen]
pub fn judge_answer(text: &str, expected: f64, tolerance: f64) -> bool {
    lesson::read_answer(text).is_some_and(|x| lesson::judge(x, expected, tolerance))
}

/// The new entries of a link that the page's player applies beside the model's state, read
/// and checked by the engine: `{open, receivers, criteria, duration_s, record: {seed,
/// duration_s}, presets, reveal, lesson?, step?, lesson_url?}`.
///
/// # Errors
/// A JS `Error` with key `link.<name>` naming the entry, the value and what is allowed.
#[wasm_bindgen]
pub fn read_link(fragment: &str) -> Result<JsValue, JsValue> {
    #[derive(Serialize)]
    struct View<'a> {
        open: &'a [&'static str],
        receivers: &'a [f64],
        criteria: Vec<&'static str>,
        duration_s: f64,
        record: link::Record,
        presets: &'a [String],
        reveal: bool,
        #[serde(skip_serializing_if = "Option::is_none")]
        lesson: Option<&'a str>,
        #[serde(skip_serializing_if = "Option::is_none")]
        step: Option<u32>,
        #[serde(skip_serializing_if = "Option::is_none")]
        lesson_url: Option<&'a str>,
    }
    let s = link::parse(fragment).map_err(to_js_error)?;
    Ok(to_js(&View {
        open: &s.open,
        receivers: &s.receivers,
        criteria: s.criteria.iter().map(|c| c.id).collect(),
        duration_s: s.duration_s,
        record: s.record,
        presets: &s.presets,
        reveal: s.reveal,
        lesson: s.lesson.as_deref(),
        step: s.step,
        lesson_url: s.lesson_url.as_deref(),
    }))
}
