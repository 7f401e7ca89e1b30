//! Every bound and default the page needs, in one place: the page reads them with
//! [`limits`] (and the parameters' own ranges, labels, symbols and units with `specs()`), so
//! that no number the binding enforces is written again in JS. The bounds themselves live in
//! the shared crate, where every module (this one, the teaching and the measured-data
//! modules) checks them.

use groundvib_engine::analysis::DEFAULT_SEGMENT;
use groundvib_engine::spectrum::{F_MAX_HZ, F_MIN_HZ, MAX_POINTS};
use groundvib_engine::{Convention, Quantity};
use groundvib_wasm_shared::convert::to_js;
pub use groundvib_wasm_shared::limits::{
    DPR_MAX, DPR_MIN, MAX_RECORD_SAMPLES, PICK_DEFAULT_HZ, PICK_MAX_HZ,
};
use groundvib_wasm_shared::stage::Stage;
use groundvib_wasm_shared::Options;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::pins::MAX_PINS;
use crate::receivers::MAX_RECEIVERS;

/// A range with its default.
#[derive(Serialize)]
struct Range {
    min: f64,
    max: f64,
    default: f64,
}

/// The plotted frequency axis: its defaults and the engine's bounds.
#[derive(Serialize)]
struct Axis {
    fmin_hz: f64,
    fmax_hz: f64,
    points: usize,
    min_hz: f64,
    max_hz: f64,
    max_points: usize,
}

#[derive(Serialize)]
struct Synth {
    max_samples: usize,
}

#[derive(Serialize)]
struct Limits {
    max_pins: usize,
    max_receivers: usize,
    dpr: Range,
    axis: Axis,
    picked_hz: Range,
    quantities: Vec<&'static str>,
    conventions: Vec<&'static str>,
    welch_segment: usize,
    synth: Synth,
    chain_stages: [Stage; 5],
}

/// Every bound and default the page needs: `{max_pins, max_receivers, dpr: {min, max,
/// default}, axis: {fmin_hz, fmax_hz, points, min_hz, max_hz, max_points}, picked_hz: {min,
/// max, default} (0 < f <= max), quantities: [...], conventions: [...], welch_segment,
/// synth: {max_samples}, chain_stages: ["road", "vehicle", "mass", "load", "halfspace"]}`.
#[wasm_bindgen]
pub fn limits() -> JsValue {
    let o = Options::default();
    to_js(&Limits {
        max_pins: MAX_PINS,
        max_receivers: MAX_RECEIVERS,
        dpr: Range {
            min: DPR_MIN,
            max: DPR_MAX,
            default: o.dpr,
        },
        axis: Axis {
            fmin_hz: o.fmin,
            fmax_hz: o.fmax,
            points: o.points,
            min_hz: F_MIN_HZ,
            max_hz: F_MAX_HZ,
            max_points: MAX_POINTS,
        },
        picked_hz: Range {
            min: 0.0,
            max: PICK_MAX_HZ,
            default: PICK_DEFAULT_HZ,
        },
        quantities: Quantity::ALL.iter().map(|q| q.name()).collect(),
        conventions: Convention::ALL.iter().map(|c| c.name()).collect(),
        welch_segment: DEFAULT_SEGMENT,
        synth: Synth {
            max_samples: MAX_RECORD_SAMPLES,
        },
        chain_stages: Stage::ALL,
    })
}

/// The bounds of counted traffic for the page's boxes: `{axles_default, axles_max}` (axles
/// per vehicle: a whole number from 1 to the engine's `MAX_AXLES_PER_VEHICLE`).
#[wasm_bindgen]
pub fn traffic_limits() -> JsValue {
    #[derive(Serialize)]
    struct Out {
        axles_default: f64,
        axles_max: f64,
    }
    to_js(&Out {
        axles_default: groundvib_engine::traffic::DEFAULT_AXLES_PER_VEHICLE,
        axles_max: groundvib_engine::traffic::MAX_AXLES_PER_VEHICLE,
    })
}
