//! A vehicle mix as the page gives it (issue 14): a list of streams `[{preset, flow_per_hour,
//! axles, label?, values?}]` (the keys of a `groundvib psd --mix` file's streams), read into the
//! engine's [`StreamSpec`]s for the core module (the plot) and the assess module (the time
//! statistics and the summary of the total).

use std::collections::BTreeMap;

use groundvib_engine::model::mix::{Mix, StreamSpec};
use groundvib_engine::Params;
use serde::Deserialize;
use wasm_bindgen::JsValue;

use crate::convert::{option_error, to_js_error};

/// One stream as the page gives it: `{preset, flow_per_hour, axles, label?, values?}` (the
/// keys of a `groundvib psd --mix` file's streams).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct StreamJs {
    #[serde(default)]
    label: Option<String>,
    #[serde(default)]
    preset: Option<String>,
    #[serde(default)]
    values: BTreeMap<String, f64>,
    flow_per_hour: f64,
    /// Axles per vehicle (2 when not given, as in a mix file).
    #[serde(default = "two_axles")]
    axles: f64,
}

/// The axles of a stream that does not say (as `groundvib psd --mix`).
fn two_axles() -> f64 {
    groundvib_engine::model::traffic::DEFAULT_AXLES_PER_VEHICLE
}

impl From<StreamJs> for StreamSpec {
    fn from(s: StreamJs) -> Self {
        StreamSpec {
            label: s.label,
            preset: s.preset,
            values: s.values.into_iter().collect(),
            flow_per_hour: s.flow_per_hour,
            axles: s.axles,
        }
    }
}

/// Read a list of streams from JS (`null`/`undefined`: none).
///
/// # Errors
/// A JS `Error` (key `streams`) for a value that is not a list of stream objects.
pub fn specs_from_js(streams: &JsValue) -> Result<Vec<StreamSpec>, JsValue> {
    if streams.is_null() || streams.is_undefined() {
        return Ok(Vec::new());
    }
    let list: Vec<StreamJs> = serde_wasm_bindgen::from_value(streams.clone()).map_err(|e| {
        to_js_error(option_error(
            "streams",
            format!("expected a list of {{preset, flow_per_hour, axles}}: {e}"),
        ))
    })?;
    Ok(list.into_iter().map(StreamSpec::from).collect())
}

/// The mix of `streams` (`null`/`undefined` or an empty list: none) on the parameters `p`.
///
/// # Errors
/// As [`specs_from_js`], and the engine's checks of a mix ([`Mix::new`]), keyed by stream and
/// field.
pub fn mix_from_js(p: &Params, streams: &JsValue) -> Result<Option<Mix>, JsValue> {
    let specs = specs_from_js(streams)?;
    if specs.is_empty() {
        return Ok(None);
    }
    Mix::new(p, &specs).map(Some).map_err(to_js_error)
}
