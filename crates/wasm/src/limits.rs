//! Every bound and default the page needs, in one place: the page reads them with
//! [`limits`] (and the parameters' own ranges, labels, symbols and units with `specs()`), so
//! that no number the binding enforces is written again in JS. The bounds themselves live in
//! the shared crate, where every module (this one, the teaching and the measured-data
//! modules) checks them.

use groundvib_engine::measured::analysis::DEFAULT_SEGMENT;
use groundvib_engine::model::simulation::{SIM_LENGTH_RANGE_M, SIM_MAX_REALISATIONS};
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

/// The page's "Simulate traffic" settings: the ring's length, the top frequency and the
/// number of realisations, each with its range and default.
#[derive(Serialize)]
struct Simulation {
    length_m: Range,
    f_max_hz: Range,
    realisations: Range,
}

/// The default ring of the page's simulation, m (as `groundvib simulate --length 1024`).
pub const SIM_DEFAULT_LENGTH_M: f64 = 1024.0;
/// The page's simulation: the range of its top frequency, Hz (the engine refuses more than
/// `SIM_MAX_FREQUENCIES` resolved frequencies `v/L` apart, and says so), and its default.
pub const SIM_F_MAX_RANGE_HZ: (f64, f64) = (1.0, 100.0);
/// The default top frequency of the page's simulation, Hz.
pub const SIM_DEFAULT_F_MAX_HZ: f64 = 30.0;
/// The default number of realisations of the page's simulation.
pub const SIM_DEFAULT_REALISATIONS: usize = 64;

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
    simulation: Simulation,
}

/// Every bound and default the page needs: `{max_pins, max_receivers, dpr: {min, max,
/// default}, axis: {fmin_hz, fmax_hz, points, min_hz, max_hz, max_points}, picked_hz: {min,
/// max, default} (0 < f <= max), quantities: [...], conventions: [...], welch_segment,
/// synth: {max_samples}, chain_stages: ["road", "vehicle", "mass", "load", "halfspace"],
/// simulation: {length_m, f_max_hz, realisations} (each {min, max, default})}`.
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
        simulation: Simulation {
            length_m: Range {
                min: SIM_LENGTH_RANGE_M.0,
                max: SIM_LENGTH_RANGE_M.1,
                default: SIM_DEFAULT_LENGTH_M,
            },
            f_max_hz: Range {
                min: SIM_F_MAX_RANGE_HZ.0,
                max: SIM_F_MAX_RANGE_HZ.1,
                default: SIM_DEFAULT_F_MAX_HZ,
            },
            realisations: Range {
                min: 1.0,
                max: SIM_MAX_REALISATIONS as f64,
                default: SIM_DEFAULT_REALISATIONS as f64,
            },
        },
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
        axles_default: groundvib_engine::model::traffic::DEFAULT_AXLES_PER_VEHICLE,
        axles_max: groundvib_engine::model::traffic::MAX_AXLES_PER_VEHICLE,
    })
}
