//! # groundvib-wasm
//!
//! The core browser module of groundvib: the explorer's parameters, its curve and its main
//! plot. It holds no physics. It turns a JS object of the canonical parameter keys into the
//! engine's validated [`Params`] (a bad key or value reaches JS as a thrown `Error` whose
//! `key` property names the parameter), computes the ground PSD with the engine, and draws it
//! with `plotters` on a `<canvas>`.
//!
//! The page's model builds one plain **scene** per redraw (the parameters, the display
//! options, the railway, the pins, the receivers, the mix, the measured stations, the record
//! and the band: module [`scene`]), and this module is stateless over it. The page asks what
//! to compute ([`plan`]), a pool of Web Workers computes blocks of the frequency grid with
//! [`compute_curve`] (no canvas), and the plot worker draws the merged curves ([`draw`]),
//! which returns the layout that the crosshair ([`probe`], [`band_at`]), the exports and the
//! readouts read:
//!
//! ```js
//! const items = plan(scene);                                  // [{part, id, key, params, options}]
//! const results = items.map((it) => ({ ...it, ...compute_curve(it.params, it.options, 0, it.options.points) }));
//! const layout = draw(canvas, scene, results);                // {summary, frame, curve, ...}
//! const at = probe(layout, 400);                              // the curve under pixel 400
//! ```
//!
//! [`render`] does all three on the calling thread. The teaching panels and the measured
//! data are other modules (`groundvib-wasm-teach`, `groundvib-wasm-measured`), loaded when first used,
//! each in its own worker; what they hand the plot (a station's PSD, a record's Welch PSD, a
//! percentile band) comes back as data, into the scene.

#![forbid(unsafe_code)]

mod band;
mod compute;
mod limits;
mod mix;
mod pins;
mod receivers;
pub mod scene;

use groundvib_engine::assess::criteria::{Shape, CRITERIA};
use groundvib_engine::model::railway::{RailField, RailwayConfig, RAILWAY_FIELDS};
use groundvib_engine::model::road::{IsoClass, TrackClass};
use groundvib_engine::presets::PresetKind;
use groundvib_engine::Curve;
use groundvib_wasm_shared::canvas::Surface;
use groundvib_wasm_shared::convert::{self, to_js_error};
use groundvib_wasm_shared::measured_options::MeasuredDefaults;
use groundvib_wasm_shared::psd_plot;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{HtmlCanvasElement, OffscreenCanvas};

use scene::Scene;

pub use compute::compute_curve;
pub use groundvib_wasm_shared::convert::to_js_error as js_error;
pub use groundvib_wasm_shared::convert::{params_from_js, Failure};
pub use limits::{
    limits, traffic_limits, DPR_MAX, DPR_MIN, MAX_RECORD_SAMPLES, PICK_DEFAULT_HZ, PICK_MAX_HZ,
};
pub use mix::validate_mix;
pub use pins::MAX_PINS;
pub use receivers::MAX_RECEIVERS;

// The engine's link reader (the CLI's and the lesson player's, in groundvib-wasm-assess)
// bounds the pins and receivers as this module does.
const _: () = assert!(groundvib_engine::link::MAX_PINS == MAX_PINS);
const _: () = assert!(groundvib_engine::link::MAX_RECEIVERS == MAX_RECEIVERS);

/// Install the panic hook (a panic would still be a bug: no input is meant to reach one).
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// The paper's parameters as a plain object `{v: 30, u0: 50, ...}`.
#[wasm_bindgen]
pub fn defaults() -> JsValue {
    convert::to_js(groundvib_engine::Params::paper().values())
}

/// Every parameter's description: `[{key, symbol, unit, description, default, min, max,
/// min_inclusive, max_inclusive, allowed, reason}]`, in canonical order.
#[wasm_bindgen]
pub fn specs() -> JsValue {
    let list: Vec<convert::SpecJs> = groundvib_engine::params::SPECS
        .iter()
        .map(convert::SpecJs::from)
        .collect();
    convert::to_js(&list)
}

/// Validate a (possibly partial) parameter object; returns the complete object.
///
/// # Errors
/// A JS `Error` naming the key (its `key` property), the value and the allowed range.
#[wasm_bindgen]
pub fn validate(params: JsValue) -> Result<JsValue, JsValue> {
    let p = params_from_js(&params)?;
    Ok(convert::to_js(p.values()))
}

/// Named presets and the railway's choices, for the page's selects (the page holds no
/// physics numbers): `{presets: [{key, label, kind: "vehicle" | "rail_vehicle" | "soil",
/// source, values: {key: number}}], manchester: {car_m, bogie_m, axle_m, wheelset_ratio},
/// track_classes: [{key, label}], railway_fields: [{key, label, unit, min, max, integer,
/// default}], railway_defaults: {track, cars, car_m, bogie_m, axle_m, trains_per_hour,
/// wheelset_ratio}}` (the engine's [`RailwayConfig`]).
#[wasm_bindgen]
pub fn presets() -> JsValue {
    #[derive(Serialize)]
    struct PresetJs {
        key: &'static str,
        label: &'static str,
        kind: PresetKind,
        source: &'static str,
        values: std::collections::BTreeMap<&'static str, f64>,
    }
    #[derive(Serialize)]
    struct TrackJs {
        key: TrackClass,
        label: String,
    }
    #[derive(Serialize)]
    struct Out {
        presets: Vec<PresetJs>,
        manchester: groundvib_engine::presets::RailPreset,
        track_classes: Vec<TrackJs>,
        railway_fields: [RailField; 6],
        railway_defaults: RailwayConfig,
    }
    convert::to_js(&Out {
        presets: groundvib_engine::presets::all()
            .into_iter()
            .map(|p| PresetJs {
                key: p.key,
                label: p.label,
                kind: p.kind,
                source: p.source,
                values: p.values.into_iter().collect(),
            })
            .collect(),
        manchester: groundvib_engine::presets::MANCHESTER,
        track_classes: TrackClass::ALL
            .iter()
            .map(|&c| TrackJs {
                key: c,
                label: c.label(),
            })
            .collect(),
        railway_fields: RAILWAY_FIELDS,
        railway_defaults: RailwayConfig::default(),
    })
}

/// Validate railway options `railway` (possibly partial, as `options.railway` of
/// a scene (see [`scene`]); `undefined` or `null`: the defaults) with parameters `params` (for
/// the speed, the axle mass and the headway check); returns the complete railway object.
///
/// # Errors
/// A JS `Error` whose `key` is `railway.<field>` (or a parameter key), naming the value and
/// the allowed range.
#[wasm_bindgen]
pub fn validate_railway(params: JsValue, railway: JsValue) -> Result<JsValue, JsValue> {
    let p = params_from_js(&params)?;
    let config = if railway.is_undefined() || railway.is_null() {
        RailwayConfig::default()
    } else {
        convert::railway_from_js(&railway)
            .map_err(to_js_error)?
            .unwrap_or_default()
    };
    config.build(&p).map_err(to_js_error)?;
    Ok(convert::to_js(&config))
}

/// The default settings of the measured-data analysis and fit (the module that runs them is
/// loaded with the first file; the page fills its boxes before): `{analysis: {segment,
/// overlap, window, band_lo_hz, band_hi_hz, rho, f_re, max_lag_s}, fit: {spreading,
/// absolute, vary, f_lo_hz, f_hi_hz, max_bins}}` (`null` segment: 1024 samples, clamped to
/// the record; `null` `max_lag_s`: the separation over 30 m/s).
#[wasm_bindgen]
pub fn measured_defaults() -> JsValue {
    convert::to_js(&MeasuredDefaults::default())
}

#[derive(Serialize)]
struct CriterionJs {
    id: &'static str,
    label: &'static str,
    vdb: f64,
    shape: Shape,
    source: &'static str,
    group: &'static str,
}

#[derive(Serialize)]
struct RoadClassJs {
    letter: String,
    gd_n0: f64,
    s_y0: f64,
}

/// The published criteria the band panel can overlay: `[{id, label, vdb, shape, source,
/// group}]` (`shape`: `"iso2631" | "flat" | "overall"`). `group` is the heading to list the
/// entry under, one of three texts in this order: `"Band criteria (FTA 2018 Table 6-8 and
/// ISO 2631-2)"` (band curves for people in buildings), `"Vibration-sensitive equipment (VC
/// curves, FTA 2018 Table 6-8)"` and `"Overall levels (FTA 2018 Table 6-3)"`; entries of one
/// group are consecutive.
#[wasm_bindgen]
pub fn criteria() -> JsValue {
    let list: Vec<CriterionJs> = CRITERIA
        .iter()
        .map(|c| CriterionJs {
            id: c.id,
            label: c.label,
            vdb: c.vdb,
            shape: c.shape,
            source: c.source,
            group: c.group,
        })
        .collect();
    convert::to_js(&list)
}

/// ISO 8608 road classes A–H: `[{letter, gd_n0, s_y0}]` (class-mean `G_d(n0)` in m³ and this
/// model's `S_y0` in m³/rad, with `n = 2`, `gamma0 = 1`).
#[wasm_bindgen]
pub fn road_classes() -> JsValue {
    let list: Vec<RoadClassJs> = IsoClass::ALL
        .iter()
        .map(|c| RoadClassJs {
            letter: c.letter().to_string(),
            gd_n0: c.gd_n0(),
            s_y0: c.s_y0(),
        })
        .collect();
    convert::to_js(&list)
}

/// What a drawing paints on: a page's `<canvas>` or an `OffscreenCanvas` (in the page's plot
/// worker, `web/plot/worker.js`, the canvas above the main plot handed over by
/// `transferControlToOffscreen`).
enum Target {
    Element(HtmlCanvasElement),
    Offscreen(OffscreenCanvas),
}

impl Target {
    /// The canvas of a JS value.
    ///
    /// # Errors
    /// A JS `Error` (key `canvas`) for anything else.
    fn of(canvas: &JsValue) -> Result<Self, JsValue> {
        if let Some(c) = canvas.dyn_ref::<HtmlCanvasElement>() {
            return Ok(Target::Element(c.clone()));
        }
        if let Some(c) = canvas.dyn_ref::<OffscreenCanvas>() {
            return Ok(Target::Offscreen(c.clone()));
        }
        Err(convert::canvas_error(
            "expected a canvas or an OffscreenCanvas to draw on".into(),
        ))
    }
}

impl Surface for Target {
    fn context_2d(&self) -> Option<(web_sys::CanvasRenderingContext2d, u32, u32)> {
        match self {
            Target::Element(c) => c.context_2d(),
            Target::Offscreen(c) => c.context_2d(),
        }
    }
}

/// What a drawing of `scene` (see [`scene`](crate::scene)) needs computed: `[{part, id, key,
/// params, options}]`, `part` one of `"main"` (the curve), `"stream"` (a stream of the
/// vehicle mix, whose sum is then the curve; `id` its index), `"station"` (the model at a
/// measured station's distance; `id` its index), `"receiver"` (an extra receiver; `id` its
/// index) and `"pin"` (a pinned curve; `id` the pin's index); `params` and `options` are the
/// arguments of [`compute_curve`] (`options.points` frequencies), and `key` a text that is
/// the same for the same request (a curve computed for an earlier scene with the same key
/// can be given to [`draw`] again).
///
/// # Errors
/// A JS `Error` naming the bad entry of the scene (`key`: a parameter key,
/// `railway.<field>`, `options.<field>`, `pins`, `receivers`, `a`, `streams[i].<field>`,
/// `stations`, `record.<field>`, `band` or `scene`).
#[wasm_bindgen]
pub fn plan(scene: JsValue) -> Result<JsValue, JsValue> {
    let s = Scene::from_js(&scene)?;
    Ok(compute::plan_to_js(&s.items()))
}

/// Draw `scene` on `canvas` (a `<canvas>` or an `OffscreenCanvas`, sized by the caller) from
/// its computed curves, without computing: `results`, one per item of [`plan`], `{part, id,
/// psd: Float64Array, evaluations: Uint32Array, converged}` (the blocks of [`compute_curve`]
/// merged over the whole grid; a result of no item is left out, an item without a result is
/// not drawn). Returns the layout: `{summary: {unit, rms, rms_unit, band_hz, peaks,
/// undamped_hz, warnings, legend: [{label, color, style, role, distance_m}], mode,
/// evaluations_per_frequency, ...}, frame, curve: {frequency_hz, psd, unit, ...}, overlay:
/// [{label, color, style, role, distance_m, frequency_hz, psd}], band: {points, stale} |
/// null, params, pins: [{params, railway}]}`, which [`probe`] and [`band_at`] read.
///
/// Railway mode (`options.railway`, see [`presets`] for the fields) adds to the summary
/// `mode: "rail"`, `track_label`, `line_spacing_hz` (`v/car_m`), `headway_m` and
/// `train_length_m` (`mode: "road"` otherwise).
///
/// # Errors
/// A JS `Error` naming the bad entry of the scene, as [`plan`]; key `results` without the
/// main curve (or a stream of the mix) or for a result of the wrong length; key `canvas` if
/// the canvas cannot be drawn on.
#[wasm_bindgen]
pub fn draw(canvas: JsValue, scene: JsValue, results: js_sys::Array) -> Result<JsValue, JsValue> {
    let target = Target::of(&canvas)?;
    let s = Scene::from_js(&scene)?;
    let composed = s.compose(s.computed(&results)?)?;
    let layout = composed.paint(&target, &s, &s.options)?;
    Ok(layout.to_js())
}

/// Compute and draw `scene` on `canvas` on the calling thread (as [`plan`], then
/// [`compute_curve`] for every item, then [`draw`]); returns the layout of [`draw`]. For a
/// page without workers; the explorer computes in its workers instead.
///
/// # Errors
/// As [`plan`] and [`draw`].
#[wasm_bindgen]
pub fn render(canvas: JsValue, scene: JsValue) -> Result<JsValue, JsValue> {
    let target = Target::of(&canvas)?;
    let s = Scene::from_js(&scene)?;
    let mut computed = Vec::new();
    for item in s.items() {
        let c = item.request().map_err(to_js_error)?.curve();
        computed.push((item, c));
    }
    let layout = s.compose(computed)?.paint(&target, &s, &s.options)?;
    Ok(layout.to_js())
}

/// The fields of a layout that [`probe`] and [`band_at`] read (the curve's values are typed
/// arrays, read by [`numbers`]).
#[derive(Deserialize)]
struct Drawn {
    frame: psd_plot::Frame,
    #[serde(default)]
    band: Option<band::BandDrawn>,
}

impl Drawn {
    fn of(layout: &JsValue) -> Option<Self> {
        if scene::absent(layout) {
            return None;
        }
        serde_wasm_bindgen::from_value(layout.clone()).ok()
    }
}

/// The numbers of a `Float64Array` or of an array of numbers (`None` for anything else).
fn numbers(v: &JsValue) -> Option<Vec<f64>> {
    if let Some(a) = v.dyn_ref::<js_sys::Float64Array>() {
        return Some(a.to_vec());
    }
    if !js_sys::Array::is_array(v) {
        return None;
    }
    js_sys::Array::from(v).iter().map(|x| x.as_f64()).collect()
}

/// The curve of a drawing's `layout` (as [`draw`] returned it) under canvas pixel `x`
/// (device pixels): `{frequency_hz, psd, db, shown, x, y}`, or `null` outside the plot area
/// (or without a layout). `psd` is in the curve's unit; `db` tells whether the plot shows dB
/// and `shown` is the value as plotted (`10 log10(psd)`, dB re 1 unit, when `db`; else the
/// PSD again), the number a crosshair should print; `x`, `y` are the pixel position of the
/// curve point (`y` at the axis edge for a value outside the axis).
#[wasm_bindgen]
pub fn probe(layout: JsValue, x: f64) -> JsValue {
    let Some(d) = Drawn::of(&layout) else {
        return JsValue::NULL;
    };
    let c = scene::field(&layout, "curve");
    let (Some(frequency_hz), Some(psd)) = (
        numbers(&scene::field(&c, "frequency_hz")),
        numbers(&scene::field(&c, "psd")),
    ) else {
        return JsValue::NULL;
    };
    let n = frequency_hz.len();
    if n < 2 || psd.len() != n {
        return JsValue::NULL;
    }
    let curve = Curve {
        frequency_hz,
        psd,
        unit: String::new(),
        quantity: groundvib_engine::Quantity::Acceleration,
        convention: groundvib_engine::Convention::OneSidedHz,
        evaluations: Vec::new(),
        converged: true,
        cell_averaged: false,
    };
    match d.frame.probe(&curve, x) {
        Some(p) => convert::to_js(&p),
        None => JsValue::NULL,
    }
}

/// The band of a drawing's `layout` under canvas column `x` (device pixels): `{frequency_hz,
/// y_p10, y_p50, y_p90, stale}` (the pixel rows of the percentiles), or `null` without a
/// drawn band or outside the plot.
#[wasm_bindgen]
pub fn band_at(layout: JsValue, x: f64) -> JsValue {
    match Drawn::of(&layout) {
        Some(Drawn {
            frame,
            band: Some(b),
            ..
        }) => band::band_at(&frame, &b, x),
        _ => JsValue::NULL,
    }
}

/// Validate a list of pins `[{params, railway}]` (at most [`MAX_PINS`]), as a scene's
/// `pins`; returns them complete (missing keys at the paper's values, the railway's at its
/// defaults; `railway: null` for a road pin).
///
/// # Errors
/// A JS `Error` naming the bad key of a pin, or key `pins` for too many.
#[wasm_bindgen]
pub fn validate_pins(pins: JsValue) -> Result<JsValue, JsValue> {
    Ok(scene::to_js_nulls(&scene::pins_out(&pins::pins_from_js(
        &pins,
    )?)))
}

/// Validate the extra receivers' distances (m, at most [`MAX_RECEIVERS`]), as a scene's
/// `receivers`; returns their number.
///
/// # Errors
/// A JS `Error` (key `a`) naming a distance outside the range of `a`, or key `receivers`
/// for too many.
#[wasm_bindgen]
pub fn validate_receivers(distances_m: Vec<f64>) -> Result<usize, JsValue> {
    receivers::check_receivers(&distances_m)?;
    Ok(distances_m.len())
}
