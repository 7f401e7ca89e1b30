//! Guided lessons: the lesson file, read and checked once into a typed [`Lesson`], and its
//! answer key computed by the engine.
//!
//! A lesson is one JSON file (its schema is shipped as `web/lessons/schema.json`; the guide's
//! "Teaching with groundvib" sections describe it):
//!
//! ```json
//! {
//!   "id": "psd-basics", "title": "What a PSD is", "minutes": 15,
//!   "goals": ["Read a PSD's units"], "teacher_note": "…",
//!   "steps": [
//!     {"text": "…", "state": "quantity=velocity", "open": ["timestats"], "highlight": "rms",
//!      "question": {"kind": "number", "prompt": "…", "quantity": "rms",
//!                   "tolerance": 0.05, "hint": "…", "explain": "…"}}
//!   ]
//! }
//! ```
//!
//! A step's `state` is a link fragment as the page writes it ([`crate::link`]). A number
//! question names a quantity ([`crate::assess::quantity`]) and stores no answer: the page
//! and `groundvib lesson answers` compute it from the step's state. A choice question has its
//! options and the index (from 0) of the right one.
//!
//! [`parse`] checks the form: unknown fields are refused, every state must parse, the panels
//! and highlights must be the page's, a tolerance must lie in `0 < tol <= 0.5`, a choice's
//! answer must be one of its options, and a question's arguments must fit its quantity.
//! [`answers`] computes every number question's answer (an error names the step whose answer
//! is not computable or not finite). Errors name the step, counted from 1, and the field:
//! `step 3: question.tolerance: …`.

use serde::Serialize;
use serde_json::{Map, Value};

use crate::assess::quantity::{self, Answer, Args, Kind};
use crate::error::Error;
use crate::link::{self, LinkState, PANELS};

/// The largest lesson file, bytes.
pub const MAX_LESSON_BYTES: usize = 4 << 20;
/// The most steps of a lesson.
pub const MAX_STEPS: usize = 200;
/// The most goals of a lesson.
pub const MAX_GOALS: usize = 20;
/// The most options of a choice question.
pub const MAX_OPTIONS: usize = 10;
/// The longest text of a field, characters.
pub const MAX_TEXT: usize = 20_000;
/// The longest lesson, minutes.
pub const MAX_MINUTES: f64 = 240.0;
/// The fields a number question may have (the page's binding refuses any other too).
pub const NUMBER_QUESTION_FIELDS: [&str; 7] = [
    "kind",
    "prompt",
    "quantity",
    "args",
    "tolerance",
    "hint",
    "explain",
];
/// The default relative tolerance of a number question.
pub const DEFAULT_TOLERANCE: f64 = 0.05;
/// The largest relative tolerance of a number question.
pub const MAX_TOLERANCE: f64 = 0.5;

/// What a step may highlight, besides the panels ([`PANELS`]): the six sliders (their ids
/// are their parameter keys), the page's sections, readouts and plots, by their ids in
/// `web/index.html`.
pub const HIGHLIGHTS: [&str; 37] = [
    "v",
    "u0",
    "xi1",
    "xi2",
    "damping",
    "a",
    "psd-plot",
    "sliders",
    "readouts",
    "rms",
    "peaks",
    "mode-readout",
    "teach",
    "measured",
    "receivers",
    "flow",
    "axles",
    "speed-kmh",
    "vehicle-preset",
    "soil-preset",
    "road-class",
    "track-class",
    "quantity",
    "spectrum",
    "pick-hz",
    "integrand",
    "doppler",
    "chain-road",
    "chain-vehicle",
    "chain-mass",
    "chain-load",
    "chain-halfspace",
    "bands-velocity",
    "criteria-list",
    "solve-result",
    "ts-duration",
    "distance-plot",
];

/// A lesson, validated.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Lesson {
    /// Its id: 1 to 64 of `a-z`, `0-9`, `-` (as in `#lesson=<id>`).
    pub id: String,
    /// Its title.
    pub title: String,
    /// How long it takes, minutes.
    pub minutes: f64,
    /// What a student should be able to do after it.
    pub goals: Vec<String>,
    /// A note for the teacher.
    pub teacher_note: String,
    /// The steps, in order.
    pub steps: Vec<Step>,
}

/// One step of a lesson.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Step {
    /// A few sentences, plain text (formulas in Unicode).
    pub text: String,
    /// The state to set: a link fragment as the page writes it.
    pub state: String,
    /// The panels to open.
    pub open: Vec<String>,
    /// What to highlight: a panel, slider, readout or section id, or none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub highlight: Option<String>,
    /// A prediction prompt shown before the step's state is applied.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub predict: Option<String>,
    /// A question.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub question: Option<Question>,
}

/// A question of a step.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Question {
    /// A number computed by the engine from the step's state.
    Number {
        /// The question asked.
        prompt: String,
        /// The quantity.
        quantity: Kind,
        /// Its arguments.
        args: Args,
        /// Relative tolerance of a right answer.
        tolerance: f64,
        /// Shown after a wrong answer.
        hint: String,
        /// Shown with the model's answer.
        explain: String,
    },
    /// One right option of several.
    Choice {
        /// The question asked.
        prompt: String,
        /// The options.
        options: Vec<String>,
        /// The index of the right option, from 0.
        answer: usize,
        /// Shown after a wrong answer.
        hint: String,
        /// Shown with the right answer.
        explain: String,
    },
}

/// One number question's answer in the key.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KeyEntry {
    /// The step, counted from 1.
    pub step: usize,
    /// The quantity's name.
    pub quantity: &'static str,
    /// The value.
    pub value: f64,
    /// Its unit.
    pub unit: String,
}

/// An error about `field` of step `step` (counted from 1), or of the lesson (`step` 0): key
/// `lesson`, the message `step N: FIELD: …` (or `lesson: FIELD: …`).
fn at(step: usize, field: &str, message: impl std::fmt::Display) -> Error {
    let place = if step == 0 {
        format!("lesson: {field}")
    } else {
        format!("step {step}: {field}")
    };
    Error::InvalidOption {
        key: "lesson".into(),
        message: format!("{place}: {message}"),
    }
}

/// An engine error as the detail of a lesson's error: a quantity's own message without its
/// key (the step and field say where), any other error whole.
fn detail(e: &Error) -> String {
    match e {
        Error::InvalidOption { key, message } if key == "quantity" || key.starts_with("args.") => {
            message.clone()
        }
        e => e.to_string(),
    }
}

fn kind_of(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// Refuse keys of `obj` not in `known`.
fn only(obj: &Map<String, Value>, known: &[&str], step: usize, prefix: &str) -> Result<(), Error> {
    for k in obj.keys() {
        if !known.contains(&k.as_str()) {
            let field = format!("{prefix}{}", k.chars().take(40).collect::<String>());
            return Err(at(
                step,
                &field,
                format!("unknown field; expected one of {}", known.join(", ")),
            ));
        }
    }
    Ok(())
}

/// A text field: a string of 1 to [`MAX_TEXT`] characters (`None` when absent).
fn text(
    obj: &Map<String, Value>,
    name: &str,
    step: usize,
    field: &str,
) -> Result<Option<String>, Error> {
    match obj.get(name) {
        None => Ok(None),
        Some(Value::String(s)) => {
            let n = s.chars().count();
            if n == 0 || n > MAX_TEXT {
                return Err(at(
                    step,
                    field,
                    format!("a text of 1 to {MAX_TEXT} characters, found {n}"),
                ));
            }
            if s.chars().any(|c| c.is_control() && c != '\n' && c != '\t') {
                return Err(at(
                    step,
                    field,
                    "control characters other than newlines and tabs are not allowed",
                ));
            }
            Ok(Some(s.clone()))
        }
        Some(v) => Err(at(
            step,
            field,
            format!("expected a string, found {}", kind_of(v)),
        )),
    }
}

fn required<T>(x: Option<T>, step: usize, field: &str) -> Result<T, Error> {
    x.ok_or_else(|| at(step, field, "missing"))
}

/// A list of texts.
fn texts(
    obj: &Map<String, Value>,
    name: &str,
    step: usize,
    most: usize,
) -> Result<Option<Vec<String>>, Error> {
    match obj.get(name) {
        None => Ok(None),
        Some(Value::Array(list)) => {
            if list.len() > most {
                return Err(at(
                    step,
                    name,
                    format!("{} items: at most {most}", list.len()),
                ));
            }
            list.iter()
                .enumerate()
                .map(|(i, v)| match v {
                    Value::String(s) if !s.is_empty() && s.chars().count() <= MAX_TEXT => {
                        Ok(s.clone())
                    }
                    _ => Err(at(
                        step,
                        &format!("{name}[{i}]"),
                        format!(
                            "expected a text of 1 to {MAX_TEXT} characters, found {}",
                            kind_of(v)
                        ),
                    )),
                })
                .collect::<Result<Vec<_>, _>>()
                .map(Some)
        }
        Some(v) => Err(at(
            step,
            name,
            format!("expected an array of strings, found {}", kind_of(v)),
        )),
    }
}

/// Read and check a lesson file's text (see the [module docs](self)).
///
/// # Errors
/// [`Error::InvalidOption`] naming the step (counted from 1) and field, the value and what
/// is allowed; key `lesson` for a file too large or not JSON.
///
/// ```
/// use groundvib_engine::lesson::parse;
/// let text = r#"{"id": "demo", "title": "Demo", "minutes": 10, "goals": ["g"],
///   "teacher_note": "n", "steps": [{"text": "t", "state": "v=25",
///   "question": {"kind": "number", "prompt": "RMS?", "quantity": "rms",
///                "hint": "h", "explain": "e", "tolerance": 0.9}}]}"#;
/// let e = parse(text).unwrap_err();
/// assert!(e.to_string().contains("step 1: question.tolerance"), "{e}");
/// ```
pub fn parse(text: &str) -> Result<Lesson, Error> {
    if text.len() > MAX_LESSON_BYTES {
        return Err(Error::InvalidOption {
            key: "lesson".into(),
            message: format!(
                "the lesson file is {} bytes: at most {MAX_LESSON_BYTES}",
                text.len()
            ),
        });
    }
    let value: Value = serde_json::from_str(text).map_err(|e| Error::InvalidOption {
        key: "lesson".into(),
        message: format!("the lesson file is not valid JSON: {e}"),
    })?;
    let Value::Object(top) = value else {
        return Err(at(
            0,
            "(top)",
            format!("expected an object, found {}", kind_of(&value)),
        ));
    };
    only(
        &top,
        &[
            "$schema",
            "id",
            "title",
            "minutes",
            "goals",
            "teacher_note",
            "steps",
        ],
        0,
        "",
    )?;
    let id = required(text_field(&top, "id")?, 0, "id")?;
    if !link::is_lesson_id(&id) {
        return Err(at(0, "id", format!("“{id}”: 1 to 64 of a-z, 0-9 and -")));
    }
    let title = required(text_field(&top, "title")?, 0, "title")?;
    let minutes = match top.get("minutes") {
        Some(Value::Number(n)) => n.as_f64().unwrap_or(f64::NAN),
        Some(v) => {
            return Err(at(
                0,
                "minutes",
                format!("expected a number, found {}", kind_of(v)),
            ))
        }
        None => return Err(at(0, "minutes", "missing")),
    };
    if !(minutes > 0.0 && minutes <= MAX_MINUTES) {
        return Err(at(
            0,
            "minutes",
            format!("{minutes}: more than 0 and at most {MAX_MINUTES}"),
        ));
    }
    let goals = required(texts(&top, "goals", 0, MAX_GOALS)?, 0, "goals")?;
    if goals.is_empty() {
        return Err(at(0, "goals", "at least one goal"));
    }
    let teacher_note = required(text_field(&top, "teacher_note")?, 0, "teacher_note")?;
    let steps = match top.get("steps") {
        Some(Value::Array(list)) => list,
        Some(v) => {
            return Err(at(
                0,
                "steps",
                format!("expected an array, found {}", kind_of(v)),
            ))
        }
        None => return Err(at(0, "steps", "missing")),
    };
    if steps.is_empty() || steps.len() > MAX_STEPS {
        return Err(at(
            0,
            "steps",
            format!("{} steps: 1 to {MAX_STEPS}", steps.len()),
        ));
    }
    let steps = steps
        .iter()
        .enumerate()
        .map(|(i, v)| step(i + 1, v))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Lesson {
        id,
        title,
        minutes,
        goals,
        teacher_note,
        steps,
    })
}

fn text_field(obj: &Map<String, Value>, name: &str) -> Result<Option<String>, Error> {
    text(obj, name, 0, name)
}

fn step(n: usize, v: &Value) -> Result<Step, Error> {
    let Value::Object(obj) = v else {
        return Err(at(
            n,
            "(step)",
            format!("expected an object, found {}", kind_of(v)),
        ));
    };
    only(
        obj,
        &["text", "state", "open", "highlight", "predict", "question"],
        n,
        "",
    )?;
    let body = required(text(obj, "text", n, "text")?, n, "text")?;
    let state = match obj.get("state") {
        Some(Value::String(s)) => s.clone(),
        Some(v) => {
            return Err(at(
                n,
                "state",
                format!("expected a link fragment (a string), found {}", kind_of(v)),
            ))
        }
        None => String::new(),
    };
    let parsed = link::parse(&state).map_err(|e| at(n, "state", e))?;
    if parsed.lesson.is_some() || parsed.step.is_some() || parsed.lesson_url.is_some() {
        return Err(at(
            n,
            "state",
            "a step's state sets the model, not the player's place: no lesson, step or lesson-url",
        ));
    }
    let open = texts(obj, "open", n, PANELS.len())?.unwrap_or_default();
    for (i, id) in open.iter().enumerate() {
        if !PANELS.contains(&id.as_str()) {
            return Err(at(
                n,
                &format!("open[{i}]"),
                format!(
                    "“{id}” is not a panel; expected one of {}",
                    PANELS.join(", ")
                ),
            ));
        }
        if open[..i].contains(id) {
            return Err(at(
                n,
                &format!("open[{i}]"),
                format!("panel “{id}” is given twice"),
            ));
        }
    }
    let highlight = text(obj, "highlight", n, "highlight")?;
    if let Some(h) = &highlight {
        if !PANELS.contains(&h.as_str()) && !HIGHLIGHTS.contains(&h.as_str()) {
            return Err(at(
                n,
                "highlight",
                format!(
                    "“{h}” is not a panel, slider, readout or section of the page; expected one of {}, {}",
                    PANELS.join(", "),
                    HIGHLIGHTS.join(", ")
                ),
            ));
        }
    }
    let predict = text(obj, "predict", n, "predict")?;
    let question = obj
        .get("question")
        .map(|q| question(n, q, &parsed))
        .transpose()?;
    Ok(Step {
        text: body,
        state,
        open,
        highlight,
        predict,
        question,
    })
}

fn question(n: usize, v: &Value, state: &LinkState) -> Result<Question, Error> {
    let Value::Object(obj) = v else {
        return Err(at(
            n,
            "question",
            format!("expected an object, found {}", kind_of(v)),
        ));
    };
    let field = |name: &str| format!("question.{name}");
    let kind = match obj.get("kind") {
        Some(Value::String(s)) => s.as_str(),
        Some(v) => {
            return Err(at(
                n,
                "question.kind",
                format!("expected \"number\" or \"choice\", found {}", kind_of(v)),
            ))
        }
        None => return Err(at(n, "question.kind", "missing: \"number\" or \"choice\"")),
    };
    let prompt = required(
        text(obj, "prompt", n, &field("prompt"))?,
        n,
        &field("prompt"),
    )?;
    let hint = required(text(obj, "hint", n, &field("hint"))?, n, &field("hint"))?;
    let explain = required(
        text(obj, "explain", n, &field("explain"))?,
        n,
        &field("explain"),
    )?;
    match kind {
        "number" => {
            only(obj, &NUMBER_QUESTION_FIELDS, n, "question.")?;
            let name = match obj.get("quantity") {
                Some(Value::String(s)) => s,
                Some(v) => {
                    return Err(at(
                        n,
                        "question.quantity",
                        format!("expected a quantity's name, found {}", kind_of(v)),
                    ))
                }
                None => return Err(at(n, "question.quantity", "missing")),
            };
            let quantity = Kind::parse(name).map_err(|e| at(n, "question.quantity", detail(&e)))?;
            let args = match obj.get("args") {
                None => Args::default(),
                Some(Value::Object(a)) => args(n, a)?,
                Some(v) => {
                    return Err(at(
                        n,
                        "question.args",
                        format!("expected an object, found {}", kind_of(v)),
                    ))
                }
            };
            quantity::check_args(quantity, &args).map_err(|e| {
                let f = e
                    .key()
                    .map_or("question.args".to_owned(), |k| format!("question.{k}"));
                at(n, &f, detail(&e))
            })?;
            if matches!(
                quantity,
                Kind::MarginDb | Kind::SolveV | Kind::SolveA | Kind::SolveFlow
            ) && args.criterion.is_none()
                && state.criteria.is_empty()
            {
                return Err(at(
                    n,
                    "question.args.criterion",
                    format!("{} needs a criterion: give args.criterion, or criteria= in the step's state", quantity.name()),
                ));
            }
            let tolerance = match obj.get("tolerance") {
                None => DEFAULT_TOLERANCE,
                Some(Value::Number(x)) => x.as_f64().unwrap_or(f64::NAN),
                Some(v) => {
                    return Err(at(
                        n,
                        "question.tolerance",
                        format!("expected a number, found {}", kind_of(v)),
                    ))
                }
            };
            if !(tolerance > 0.0 && tolerance <= MAX_TOLERANCE) {
                return Err(at(
                    n,
                    "question.tolerance",
                    format!(
                        "{tolerance}: a relative tolerance more than 0 and at most {MAX_TOLERANCE}"
                    ),
                ));
            }
            Ok(Question::Number {
                prompt,
                quantity,
                args,
                tolerance,
                hint,
                explain,
            })
        }
        "choice" => {
            only(
                obj,
                &["kind", "prompt", "options", "answer", "hint", "explain"],
                n,
                "question.",
            )?;
            let options = texts(obj, "options", n, MAX_OPTIONS)
                .map_err(|e| at(n, "question.options", e))?
                .ok_or_else(|| at(n, "question.options", "missing"))?;
            if options.len() < 2 {
                return Err(at(
                    n,
                    "question.options",
                    format!("{} options: 2 to {MAX_OPTIONS}", options.len()),
                ));
            }
            let answer = match obj.get("answer") {
                Some(Value::Number(x)) => x
                    .as_u64()
                    .filter(|&i| (i as usize) < options.len())
                    .map(|i| i as usize),
                Some(v) => {
                    return Err(at(
                        n,
                        "question.answer",
                        format!("expected an option's index, found {}", kind_of(v)),
                    ))
                }
                None => return Err(at(n, "question.answer", "missing")),
            }
            .ok_or_else(|| {
                at(
                    n,
                    "question.answer",
                    format!(
                        "{}: the index of an option, from 0 to {}",
                        obj["answer"],
                        options.len() - 1
                    ),
                )
            })?;
            Ok(Question::Choice {
                prompt,
                options,
                answer,
                hint,
                explain,
            })
        }
        other => Err(at(
            n,
            "question.kind",
            format!(
                "“{}”: \"number\" or \"choice\"",
                other.chars().take(40).collect::<String>()
            ),
        )),
    }
}

/// A question's arguments, each read on its own so that an error names it.
fn args(n: usize, obj: &Map<String, Value>) -> Result<Args, Error> {
    let known = [
        "band_hz",
        "f_hz",
        "duration_s",
        "criterion",
        "bracket",
        "mode",
        "sign",
    ];
    only(obj, &known, n, "question.args.")?;
    let mut out = Args::default();
    for (k, v) in obj {
        let one: Args =
            serde_json::from_value(Value::Object(Map::from_iter([(k.clone(), v.clone())])))
                .map_err(|e| at(n, &format!("question.args.{k}"), e))?;
        match k.as_str() {
            "band_hz" => out.band_hz = one.band_hz,
            "f_hz" => out.f_hz = one.f_hz,
            "duration_s" => out.duration_s = one.duration_s,
            "criterion" => out.criterion = one.criterion,
            "bracket" => out.bracket = one.bracket,
            "mode" => out.mode = one.mode,
            _ => out.sign = one.sign,
        }
    }
    Ok(out)
}

/// The answer to the number question of step `step` (counted from 1) of `lesson`.
///
/// # Errors
/// [`Error::InvalidOption`] naming the step: no such step, no number question there, or an
/// answer that is not computable or not finite.
pub fn answer_of(lesson: &Lesson, step: usize) -> Result<Answer, Error> {
    let s = step
        .checked_sub(1)
        .and_then(|i| lesson.steps.get(i))
        .ok_or_else(|| {
            at(
                0,
                "steps",
                format!("no step {step}: the lesson has {}", lesson.steps.len()),
            )
        })?;
    let Some(Question::Number { quantity, args, .. }) = &s.question else {
        return Err(at(step, "question", "not a number question"));
    };
    let state = link::parse(&s.state).map_err(|e| at(step, "state", e))?;
    quantity::answer(&state, *quantity, args).map_err(|e| at(step, "question.quantity", detail(&e)))
}

/// The answer key: every number question's answer, by step.
///
/// # Errors
/// As [`answer_of`], for the first step whose answer cannot be had.
pub fn answers(lesson: &Lesson) -> Result<Vec<KeyEntry>, Error> {
    let mut out = Vec::new();
    for (i, s) in lesson.steps.iter().enumerate() {
        if let Some(Question::Number { quantity, .. }) = &s.question {
            let a = answer_of(lesson, i + 1)?;
            out.push(KeyEntry {
                step: i + 1,
                quantity: quantity.name(),
                value: a.value,
                unit: a.unit,
            });
        }
    }
    Ok(out)
}

/// A student's typed answer as a number: the page's number rule (`web/numbers.js`), with a
/// decimal comma accepted in place of the point (`1,5`); `None` for anything else (an empty
/// box, text, `NaN`, `1e400`, `1,5.2`).
pub fn read_answer(text: &str) -> Option<f64> {
    let t = text.trim();
    if t.contains(',') {
        if t.contains('.') || t.matches(',').count() > 1 {
            return None;
        }
        return link::parse_number(&t.replace(',', "."));
    }
    link::parse_number(t)
}

/// Whether `given` is a right answer to `expected` within the relative `tolerance`.
pub fn judge(given: f64, expected: f64, tolerance: f64) -> bool {
    given.is_finite() && (given - expected).abs() <= tolerance * expected.abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"{"id": "t", "title": "T", "minutes": 10, "goals": ["g"], "teacher_note": "n",
      "steps": [
        {"text": "a", "state": "v=25", "open": ["chain"], "highlight": "rms",
         "question": {"kind": "number", "prompt": "p", "quantity": "peak_hz", "hint": "h", "explain": "e"}},
        {"text": "b", "state": "", "predict": "guess",
         "question": {"kind": "choice", "prompt": "p", "options": ["x", "y"], "answer": 1, "hint": "h", "explain": "e"}}
      ]}"#;

    #[test]
    fn a_good_lesson_parses_and_has_a_key() {
        let l = parse(GOOD).unwrap();
        assert_eq!(l.steps.len(), 2);
        let key = answers(&l).unwrap();
        assert_eq!(key.len(), 1);
        assert_eq!(key[0].step, 1);
        assert_eq!(key[0].unit, "Hz");
    }

    #[test]
    fn errors_name_the_step_and_field() {
        for (from, to, field) in [
            (
                r#""open": ["chain"]"#,
                r#""open": ["kitchen"]"#,
                "step 1: open[0]",
            ),
            (
                r#""highlight": "rms""#,
                r#""highlight": "nose""#,
                "step 1: highlight",
            ),
            (
                r#""answer": 1"#,
                r#""answer": 2"#,
                "step 2: question.answer",
            ),
            (
                r#""state": "v=25""#,
                r#""state": "v=fast""#,
                "step 1: state",
            ),
            (
                r#""quantity": "peak_hz""#,
                r#""quantity": "peak""#,
                "step 1: question.quantity",
            ),
            (
                r#""quantity": "peak_hz""#,
                r#""quantity": "peak_hz", "args": {"f_hz": 3}"#,
                "step 1: question.args.f_hz",
            ),
            (
                r#""quantity": "peak_hz""#,
                r#""quantity": "psd_at", "args": {"f_hz": "3"}"#,
                "step 1: question.args.f_hz",
            ),
            (
                r#""quantity": "peak_hz""#,
                r#""quantity": "peak_hz", "tolerance": 0"#,
                "step 1: question.tolerance",
            ),
            (
                r#""predict": "guess""#,
                r#""predict": "guess", "colour": 1"#,
                "step 2: colour",
            ),
            (r#""minutes": 10"#, r#""minutes": "ten""#, "lesson: minutes"),
            (r#""id": "t""#, r#""id": "T T""#, "lesson: id"),
            (
                r#""quantity": "peak_hz""#,
                r#""quantity": "margin_db""#,
                "step 1: question.args.criterion",
            ),
        ] {
            let text = GOOD.replacen(from, to, 1);
            assert_ne!(text, GOOD, "{from}");
            let e = parse(&text).unwrap_err().to_string();
            assert!(e.contains(field), "{to}: {e}");
        }
    }

    #[test]
    fn typed_answers_take_a_decimal_comma() {
        assert_eq!(read_answer("1,5"), Some(1.5));
        assert_eq!(read_answer(" 2.5e-6 "), Some(2.5e-6));
        assert_eq!(read_answer("2,5e-6"), Some(2.5e-6));
        for t in ["", "abc", "1,5.2", "1,000,000", "NaN", "1e400"] {
            assert_eq!(read_answer(t), None, "{t}");
        }
    }

    #[test]
    fn judging_is_relative() {
        assert!(judge(1.04, 1.0, 0.05));
        assert!(!judge(2.0, 1.0, 0.05));
        assert!(!judge(f64::NAN, 1.0, 0.05));
    }
}
