//! `groundvib presets`: the presets (vehicles, rail vehicle, soils) with their sources, and
//! the track classes, as JSON.

use groundvib_engine::model::road::TrackClass;
use groundvib_engine::presets;
use serde_json::Value;

use crate::output::{json_value, object, pretty_json, Failure, Output};

/// `groundvib presets`.
///
/// # Errors
/// [`Failure::Runtime`] if the JSON cannot be formatted.
pub fn run() -> Result<Output, Failure> {
    let tracks: Vec<Value> = TrackClass::ALL
        .iter()
        .map(|c| {
            let s = c.spectrum();
            object([
                ("key", Value::from(c.key())),
                ("label", Value::from(c.label())),
                ("a_m2_rad_per_m", Value::from(s.a)),
                ("omega_c_rad_per_m", Value::from(s.omega_c)),
                ("omega_r_rad_per_m", Value::from(s.omega_r)),
            ])
        })
        .collect();
    let out = object([
        ("presets", json_value(&presets::all())?),
        ("rail_train", json_value(&presets::MANCHESTER)?),
        ("tracks", Value::Array(tracks)),
    ]);
    pretty_json(&out)
}
