//! The one contract between JS and the engine: JS values in (parameter objects, display
//! options, the railway), validated once into the engine's types; JS values out; and every
//! error as one kind of JS `Error` with a `key`.

use groundvib_engine::model::railway::{not_a_number, RailwayConfig};
use groundvib_engine::params::{spec, ParamSpec};
use groundvib_engine::tolerances::ECHO_MAX_CHARS;
use groundvib_engine::{Error, Params, RawParams};
use serde::de::{DeserializeOwned, Visitor};
use serde::{Deserializer, Serialize};
use wasm_bindgen::JsValue;

use crate::options::Options;

/// Serialize to a plain JS object (maps as objects, not `Map`s).
pub fn to_js<T: Serialize + ?Sized>(v: &T) -> JsValue {
    let ser = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true);
    v.serialize(&ser).unwrap_or(JsValue::NULL)
}

/// Everything the binding throws.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// Bad input: the engine's error, whose key names the parameter, field or option.
    Input(Error),
    /// A call the explorer cannot serve in its present state (no curve yet, a reader that
    /// has finished, records not analysed): key `"state"`.
    State(String),
    /// A canvas that cannot be drawn on: key `"canvas"`.
    Canvas(String),
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        Self::Input(e)
    }
}

impl Failure {
    /// The `key` property of the thrown `Error`.
    pub fn key(&self) -> &str {
        match self {
            Self::Input(e) => e.key().unwrap_or("input"),
            Self::State(_) => "state",
            Self::Canvas(_) => "canvas",
        }
    }
}

impl core::fmt::Display for Failure {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Input(Error::OverBudget { key, message }) => {
                f.write_str(&page_over_budget(key, message))
            }
            Self::Input(e) => e.fmt(f),
            Self::State(m) | Self::Canvas(m) => f.write_str(m),
        }
    }
}

/// A refusal by the work budget in the page's words: the engine's account of the cost and
/// what to change on the page (the page has no budget to raise, unlike the command line's
/// `--budget`): the control of `key` and the value of it that fits, when the engine gives one.
pub fn page_over_budget(key: &str, message: &str) -> String {
    // The engine's message ends "…; KEY = FIT would fit" when a value fits.
    let fit = message
        .rsplit_once(&format!("{key} = "))
        .and_then(|(_, t)| t.strip_suffix(" would fit"))
        .map(str::to_owned);
    let advice = match (key, &fit) {
        ("realisations", Some(x)) => format!(
            "On the page, lower the number of realisations to {x} (or fewer) and simulate again."
        ),
        ("samples", Some(x)) => {
            format!("On the page, lower Samples N to {x} (or fewer) and compute again.")
        }
        ("fmax", _) => "On the page, move a damping slider (soil damping D, the damping ratios \
             ξ1 and ξ2) or the speed back from the end of its range: the panel cannot resolve \
             peaks this sharp within its time. The command line's groundvib bands computes it \
             with a larger budget."
            .to_owned(),
        (k, x) => match (spec(k), x) {
            (Ok(s), Some(x)) => format!(
                "On the page, set {} ({}) to {x} {} and try again.",
                s.description, s.symbol, s.unit
            ),
            (Ok(s), None) => format!(
                "On the page, move {} ({}) back from the end of its range.",
                s.description, s.symbol
            ),
            _ => "On the page, move the last changed value back from the end of its range."
                .to_owned(),
        },
    };
    // The page has no budget of its own to raise and no band range to narrow: its limit, in
    // its words, and no advice about the command line's options.
    let mut said = message.replace("the budget's", "the page's limit of");
    if key == "fmax" {
        if let Some((_, rest)) = said.split_once(": ") {
            said = rest.to_owned();
        }
        said = said.replace(", and a lower fmax takes less", "");
    }
    format!("Too much work for the page at once: {said}. {advice}")
}

/// A [`Failure::State`] (no curve yet, a finished reader, …).
pub fn state_error(message: &str) -> JsValue {
    to_js_error(Failure::State(message.to_owned()))
}

/// A [`Failure::Canvas`] from a drawing routine's message.
pub fn canvas_error(message: String) -> JsValue {
    to_js_error(Failure::Canvas(message))
}

/// An [`Error::InvalidOption`] about `key`.
pub fn option_error(key: &str, message: String) -> Error {
    Error::InvalidOption {
        key: key.to_owned(),
        message,
    }
}

/// The JS `Error` of any failure: the message, a `key` property (the parameter key, a
/// railway field `railway.<field>`, an option `options.<field>`, `analysis`, `fit`, …;
/// `state` or `canvas` for calls that cannot be served), and for a measured-data file
/// `line` and `column` properties (1-based; 0 when the error is about the whole file or
/// line).
pub fn to_js_error(e: impl Into<Failure>) -> JsValue {
    let e = e.into();
    let err = js_sys::Error::new(&e.to_string());
    let _ = js_sys::Reflect::set(&err, &JsValue::from_str("key"), &JsValue::from_str(e.key()));
    if let Failure::Input(Error::Parse { line, column, .. }) = e {
        for (name, v) in [("line", line), ("column", column)] {
            let _ = js_sys::Reflect::set(&err, &JsValue::from_str(name), &JsValue::from(v as f64));
        }
    }
    err.into()
}

/// `s` cut to [`ECHO_MAX_CHARS`] characters with "…" and its length, for echoing a name or a
/// value the user gave (as the command line's readers do).
pub fn cut(s: &str) -> String {
    let n = s.chars().count();
    if n > ECHO_MAX_CHARS {
        format!(
            "{}… ({n} characters)",
            s.chars().take(ECHO_MAX_CHARS).collect::<String>()
        )
    } else {
        s.to_owned()
    }
}

/// A value for a message: its text, or its debug form.
fn shown(value: &JsValue) -> String {
    value.as_string().unwrap_or_else(|| format!("{value:?}"))
}

/// The `(key, value)` entries of a JS object.
fn entries(obj: &JsValue) -> impl Iterator<Item = (String, JsValue)> {
    js_sys::Object::entries(&js_sys::Object::from(obj.clone()))
        .iter()
        .map(|entry| {
            let pair = js_sys::Array::from(&entry);
            (pair.get(0).as_string().unwrap_or_default(), pair.get(1))
        })
        .collect::<Vec<_>>()
        .into_iter()
}

/// Read a JS object `{key: number, ...}` (missing keys take the paper's values) and validate.
///
/// # Errors
/// A JS `Error` naming the first unknown key, non-number value or out-of-range value (or
/// `params` when the value is not an object at all).
pub fn params_from_js(obj: &JsValue) -> Result<Params, JsValue> {
    read_params(obj).map_err(to_js_error)
}

fn read_params(obj: &JsValue) -> Result<Params, Error> {
    let mut raw = RawParams::default();
    if !(obj.is_undefined() || obj.is_null()) {
        if !obj.is_object() {
            return Err(option_error(
                "params",
                format!("expected an object of parameter keys, found {}", shown(obj)),
            ));
        }
        for (key, value) in entries(obj) {
            // A name or value the user gave is echoed cut (a 200 000-character key from an
            // imported file was written back whole into the page's message).
            spec(&key).map_err(|e| match e {
                Error::UnknownKey { known, .. } => Error::UnknownKey {
                    key: cut(&key),
                    known,
                },
                e => e,
            })?;
            let x = value.as_f64().ok_or_else(|| Error::NotANumber {
                key: key.clone(),
                text: cut(&shown(&value)),
            })?;
            raw.set(&key, x)?;
        }
    }
    Params::new(raw)
}

/// The field names of a serde struct, read from its own `Deserialize` (the names it asks
/// `deserialize_struct` for), so that no list of keys repeats the struct.
fn field_names<T: DeserializeOwned>() -> &'static [&'static str] {
    /// A deserializer that only records the fields a struct asks for.
    struct Probe<'a>(&'a mut &'static [&'static str]);
    impl<'de> Deserializer<'de> for Probe<'_> {
        type Error = serde::de::value::Error;
        fn deserialize_struct<V: Visitor<'de>>(
            self,
            _name: &'static str,
            fields: &'static [&'static str],
            _visitor: V,
        ) -> Result<V::Value, Self::Error> {
            *self.0 = fields;
            Err(serde::de::Error::custom("field names read"))
        }
        fn deserialize_any<V: Visitor<'de>>(self, _visitor: V) -> Result<V::Value, Self::Error> {
            Err(serde::de::Error::custom("not a struct"))
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes
            byte_buf option unit unit_struct newtype_struct seq tuple tuple_struct map enum
            identifier ignored_any
        }
    }
    let mut fields: &'static [&'static str] = &[];
    let _ = T::deserialize(Probe(&mut fields));
    fields
}

/// Read a settings object of `what` (`undefined`/`null`: the defaults) with serde. The
/// struct's `#[serde(default, deny_unknown_fields)]` states the rule; `serde-wasm-bindgen`
/// reads only the fields a struct asks for (its issue #39), so unknown fields are refused
/// here, against the struct's own field names.
///
/// # Errors
/// [`Error::UnknownField`] (key `what`) naming an unknown setting and the known ones;
/// [`Error::InvalidOption`] (key `what`) for a wrong type.
pub fn read_settings<T: DeserializeOwned + Default>(
    what: &str,
    value: JsValue,
) -> Result<T, Error> {
    if value.is_undefined() || value.is_null() {
        return Ok(T::default());
    }
    if !value.is_object() {
        return Err(option_error(
            what,
            format!("expected an object of settings, found {}", shown(&value)),
        ));
    }
    let known = field_names::<T>();
    for key in js_sys::Object::keys(&js_sys::Object::from(value.clone())).iter() {
        let key = key.as_string().unwrap_or_default();
        if !known.contains(&key.as_str()) {
            return Err(Error::UnknownField {
                key: what.to_owned(),
                name: key,
                known: known.iter().map(|k| (*k).to_owned()).collect(),
            });
        }
    }
    serde_wasm_bindgen::from_value(value).map_err(|e| option_error(what, e.to_string()))
}

/// Read display options and the railway from `options` (missing fields take defaults; the
/// railway's `options.railway`, absent, `null` or `false`, is road mode).
///
/// # Errors
/// [`Error::InvalidOption`] with key `options` (or `options.dpr`) for a wrong type, an
/// unknown field or a device pixel ratio out of range; the railway's errors as
/// [`railway_from_js`].
pub fn options_from_js(obj: &JsValue) -> Result<(Options, Option<RailwayConfig>), Error> {
    if obj.is_undefined() || obj.is_null() {
        return Ok((Options::default(), None));
    }
    if !obj.is_object() {
        return Err(option_error(
            "options",
            format!(
                "expected an object of display options, found {}",
                shown(obj)
            ),
        ));
    }
    // The railway has its own field-by-field reader (its messages name the field); the
    // rest goes through serde.
    let rest = js_sys::Object::assign(&js_sys::Object::new(), &js_sys::Object::from(obj.clone()));
    let railway =
        js_sys::Reflect::get(&rest, &JsValue::from_str("railway")).unwrap_or(JsValue::NULL);
    let _ = js_sys::Reflect::delete_property(&rest, &JsValue::from_str("railway"));
    let options: Options = read_settings("options", rest.into())?;
    options.check()?;
    Ok((options, railway_from_js(&railway)?))
}

/// Read a railway object (`undefined`, `null` or `false`: road mode): missing fields take
/// the defaults of [`RailwayConfig`], every field is checked by the engine.
///
/// # Errors
/// The engine's [`Error::InvalidTrain`] (`railway.<field>`), [`Error::UnknownName`]
/// (`railway.track`) or [`Error::UnknownField`] (`railway`) naming the value and the allowed
/// range; the bogies must fit in a car.
pub fn railway_from_js(r: &JsValue) -> Result<Option<RailwayConfig>, Error> {
    if r.is_undefined() || r.is_null() || *r == JsValue::FALSE {
        return Ok(None);
    }
    if !r.is_object() {
        return Err(option_error(
            "railway",
            format!(
                "expected an object {{{}}}, found {}",
                RailwayConfig::keys().join(", "),
                shown(r)
            ),
        ));
    }
    let mut config = RailwayConfig::default();
    for (key, value) in entries(r) {
        if key == "track" {
            config.set_track(&shown(&value))?;
            continue;
        }
        let field = RailwayConfig::field(&key)?;
        let x = value
            .as_f64()
            .ok_or_else(|| not_a_number(field, &shown(&value)))?;
        config.set(&key, x)?;
    }
    config.validate()?;
    Ok(Some(config))
}

/// A [`ParamSpec`] as plain data for JS.
#[derive(Serialize)]
pub struct SpecJs {
    key: &'static str,
    symbol: &'static str,
    unit: &'static str,
    description: &'static str,
    default: f64,
    min: f64,
    min_inclusive: bool,
    max: f64,
    max_inclusive: bool,
    allowed: &'static str,
    reason: &'static str,
}

impl From<&ParamSpec> for SpecJs {
    fn from(s: &ParamSpec) -> Self {
        Self {
            key: s.key,
            symbol: s.symbol,
            unit: s.unit,
            description: s.description,
            default: s.default,
            min: s.min,
            min_inclusive: s.min_inclusive,
            max: s.max,
            max_inclusive: s.max_inclusive,
            allowed: s.allowed,
            reason: s.reason,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::page_over_budget;
    use groundvib_engine::budget::Budget;
    use groundvib_engine::model::simulation::Simulation;
    use groundvib_engine::{Error, Params};

    #[test]
    fn the_page_says_what_to_change_on_the_page() {
        let p = Params::paper().with("u0", 1e-3).unwrap();
        let sim = Simulation::new(&p, 4096.0, 30.0).unwrap();
        let Err(Error::OverBudget { key, message }) = sim.check_budget(1, &Budget::default())
        else {
            panic!("u0 = 1e-3 fits")
        };
        let m = page_over_budget(&key, &message);
        assert!(
            m.contains("On the page, set Mean axle spacing (u0) to "),
            "{m}"
        );
        assert!(m.ends_with(" m and try again."), "{m}");
        assert!(!m.contains("raise") && !m.contains("--budget"), "{m}");
        let sim = Simulation::new(&Params::paper(), 4096.0, 30.0).unwrap();
        let Err(Error::OverBudget { key, message }) = sim.check_budget(4096, &Budget::default())
        else {
            panic!("4096 realisations fit")
        };
        let m = page_over_budget(&key, &message);
        assert!(m.contains("lower the number of realisations to "), "{m}");
        let m = page_over_budget(
            "fmax",
            "fmax = 100: the band levels of 0.5 to 100 Hz would take more than the budget's 4e7 \
             integrand evaluations; the bands up to 8.9 Hz took 3e7 of them, and a lower fmax \
             takes less",
        );
        assert!(m.contains("damping slider") && !m.contains("fmax"), "{m}");
        assert!(m.contains("the page's limit of 4e7"), "{m}");
    }

    #[test]
    fn an_echo_is_cut() {
        let long = "k".repeat(200_000);
        let c = super::cut(&long);
        assert!(
            c.len() < 120 && c.contains('…') && c.contains("200000 characters"),
            "{c}"
        );
        assert_eq!(super::cut("v"), "v");
    }
}
