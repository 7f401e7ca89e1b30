//! # groundvib-wasm
//!
//! The core browser module of groundvib: the explorer's parameters, its curve and its main
//! plot. It holds no physics. It turns a JS object of the canonical parameter keys into the
//! engine's validated [`Params`] (a bad key or value reaches JS as a thrown `Error` whose
//! `key` property names the parameter), computes the ground PSD with the engine, and draws it
//! with `plotters` on a `<canvas>`.
//!
//! ```js
//! const ex = new Explorer(document.getElementById("psd-plot"));
//! const summary = ex.update({ v: 25, a: 60 }, { quantity: "acceleration" }); // compute + draw
//! ```
//!
//! The page computes off its thread: the same module runs in a pool of Web Workers, each
//! computing a block of the frequency grid with [`compute_curve`] (no canvas); the page asks
//! the explorer what to compute ([`Explorer::plan`]: the curve, the pins, the measured
//! stations' and the receivers' lines) and hands the merged blocks to [`Explorer::show`],
//! which draws and summarises without computing:
//!
//! ```js
//! const plan = ex.plan(params, options);                     // [{part, id, params, options}]
//! const results = plan.map((it) => ({ ...it, ...compute_curve(it.params, it.options, 0, it.options.points) }));
//! const summary = ex.show(params, options, results);
//! ```
//!
//! The teaching panels and the measured data are other modules (`groundvib-wasm-teach`,
//! `groundvib-wasm-measured`), loaded when first used, each in its own worker; what they hand the
//! plot (a station's PSD, a record's Welch PSD) comes back as data
//! ([`Explorer::set_measured`], [`Explorer::set_record`]).

#![forbid(unsafe_code)]

mod band;
mod compute;
mod limits;
mod mix;
mod pins;
mod receivers;

use groundvib_chart::palette::station_color;
use groundvib_chart::Dash;
use groundvib_engine::criteria::{Shape, CRITERIA};
use groundvib_engine::format::sig4;
use groundvib_engine::presets::PresetKind;
use groundvib_engine::railway::{RailField, RailwayConfig, RAILWAY_FIELDS};
use groundvib_engine::road::{IsoClass, TrackClass};
use groundvib_engine::spectrum::convert_psd;
use groundvib_engine::{Curve, Model, Params, Warning};
use groundvib_wasm_shared::canvas::Surface;
use groundvib_wasm_shared::convert::{self, options_from_js, to_js_error};
use groundvib_wasm_shared::measured_options::MeasuredDefaults;
use groundvib_wasm_shared::overlay::OverlayStation;
use groundvib_wasm_shared::psd_plot::{self, LegendEntry, Role, Series};
use groundvib_wasm_shared::Options;
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::{HtmlCanvasElement, OffscreenCanvas};

use compute::{model_of, Item, Part};

pub use compute::compute_curve;
pub use groundvib_wasm_shared::convert::to_js_error as js_error;
pub use groundvib_wasm_shared::convert::{params_from_js, Failure};
pub use limits::{
    limits, traffic_limits, DPR_MAX, DPR_MIN, MAX_RECORD_SAMPLES, PICK_DEFAULT_HZ, PICK_MAX_HZ,
};
pub use mix::validate_mix;
pub use pins::MAX_PINS;
pub use receivers::MAX_RECEIVERS;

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
/// [`Explorer::update`]; `undefined` or `null`: the defaults) with parameters `params` (for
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

/// What the page shows beside the plot after an update.
#[derive(Debug, Clone, Serialize)]
struct Summary {
    unit: String,
    rms: f64,
    rms_unit: &'static str,
    band_hz: [f64; 2],
    peaks: Vec<groundvib_engine::Peak>,
    undamped_hz: [f64; 2],
    warnings: Vec<String>,
    evaluations_per_frequency: f64,
    /// The lines of the plot when measured stations are overlaid (empty otherwise).
    legend: Vec<LegendEntry>,
    /// `"road"` or `"rail"`.
    mode: Mode,
    /// Railway mode: the track class's label.
    #[serde(skip_serializing_if = "Option::is_none")]
    track_label: Option<String>,
    /// Railway mode: the spacing of the trains' spectral lines, `v/car_m`, Hz.
    #[serde(skip_serializing_if = "Option::is_none")]
    line_spacing_hz: Option<f64>,
    /// Railway mode: mean distance between trains `v·3600/trains_per_hour`, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    headway_m: Option<f64>,
    /// Railway mode: a train's length, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    train_length_m: Option<f64>,
}

/// Road or railway.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
enum Mode {
    /// Poisson axles on a rough road (the paper's model).
    Road,
    /// Trains on a track.
    Rail,
}

/// The legend entry of the current curve when pins or receivers head the legend.
pub(crate) fn current_entry(p: &Params) -> LegendEntry {
    LegendEntry::model(
        format!("current: model at a = {} m", sig4(p.values().a)),
        p.values().a,
    )
}

/// The railway mode's standing caveat (the summary's only warning in that mode).
const RAIL_NOTE: &str = "railway mode: a long-term average PSD of intermittent pass-bys (one train's pass-by is louder while it lasts); short-wavelength rail roughness is not included, so levels above about 30–50 Hz are underestimated.";

/// Frequencies of the model predicted at each station's distance (the overlay's dashed lines).
const STATION_POINTS: usize = 128;

/// What an explorer draws on: a page's `<canvas>`, or an `OffscreenCanvas` (in the page's plot
/// worker, `web/plot-worker.js`, the canvas above the main plot handed over by
/// `transferControlToOffscreen`), or a page's canvas it lays out on without painting.
enum Target {
    Element(HtmlCanvasElement),
    Offscreen(OffscreenCanvas),
    /// Laid out on the canvas's context, not painted (the page's plot once the plot worker
    /// paints it: [`Explorer::stop_painting`]).
    LayoutOnly(HtmlCanvasElement),
}

impl Surface for Target {
    fn context_2d(&self) -> Option<(web_sys::CanvasRenderingContext2d, u32, u32)> {
        match self {
            Target::Element(c) | Target::LayoutOnly(c) => c.context_2d(),
            Target::Offscreen(c) => c.context_2d(),
        }
    }

    fn dry(&self) -> bool {
        matches!(self, Target::LayoutOnly(_))
    }
}

/// A live explorer bound to one canvas: keeps the last good curve, so that a rejected input
/// leaves the plot as it was.
#[wasm_bindgen]
pub struct Explorer {
    canvas: Target,
    state: Option<State>,
    stations: Vec<OverlayStation>,
    pins: Vec<pins::Pin>,
    /// The last pin id given.
    pin_ids: usize,
    record: Option<pins::RecordLine>,
    /// Extra receivers' distances, m (`receivers.rs`).
    receivers: Vec<f64>,
    /// The vehicle mix's streams as given (`mix.rs`; empty: no mix).
    mix: Vec<groundvib_engine::mix::StreamSpec>,
    /// The percentile band shaded behind the curve (`band.rs`).
    band: Option<band::BandLine>,
}

struct State {
    model: Model,
    /// Railway mode's configuration (`None`: road).
    railway: Option<RailwayConfig>,
    options: Options,
    curve: Curve,
    main_label: String,
    extra: Vec<Series>,
    /// The model's entry, then one per line of `extra`.
    legend: Vec<LegendEntry>,
    frame: Option<psd_plot::Frame>,
}

/// A line of the overlay as drawn: its legend entry and its points in the plot's unit.
#[derive(Serialize)]
struct OverlayCurveJs<'a> {
    #[serde(flatten)]
    entry: &'a LegendEntry,
    frequency_hz: Vec<f64>,
    psd: Vec<f64>,
}

/// The parameters, display options and railway of an `update`, validated.
struct Input {
    p: Params,
    options: Options,
    railway: Option<RailwayConfig>,
    model: Model,
    /// The vehicle mix on these parameters (road mode with streams set).
    mix: Option<groundvib_engine::mix::Mix>,
}

impl Input {
    fn from_js(params: &JsValue, options: &JsValue) -> Result<Self, JsValue> {
        let p = params_from_js(params)?;
        let (options, railway) = options_from_js(options).map_err(to_js_error)?;
        compute::grid_of(&options).map_err(to_js_error)?;
        let (_, model) = model_of(&p, railway.as_ref(), None).map_err(to_js_error)?;
        Ok(Self {
            p,
            options,
            railway,
            model,
            mix: None,
        })
    }
}

#[wasm_bindgen]
impl Explorer {
    /// Bind to a canvas.
    #[wasm_bindgen(constructor)]
    pub fn new(canvas: HtmlCanvasElement) -> Explorer {
        Explorer::on(Target::Element(canvas))
    }

    /// Bind to an `OffscreenCanvas` (in a worker: the page's main plot handed over with
    /// `transferControlToOffscreen`, drawn by `web/plot-worker.js` as the page's own explorer
    /// draws its copy, so that a curve is on screen without waiting for the page's thread).
    pub fn offscreen(canvas: OffscreenCanvas) -> Explorer {
        Explorer::on(Target::Offscreen(canvas))
    }

    /// From the next drawing on, lay the plot out on this explorer's canvas without painting
    /// it: the page's explorer once the plot worker paints the main plot on a canvas above
    /// it (`web/plotter.js`). Everything that reads the drawing works as on a painted plot
    /// ([`Explorer::probe`], the legend, the curves, [`Explorer::draw_on`], which paints on
    /// the canvas it is given), at no painting cost. An `OffscreenCanvas` explorer paints on.
    pub fn stop_painting(&mut self) {
        if let Target::Element(c) = &self.canvas {
            self.canvas = Target::LayoutOnly(c.clone());
        }
    }

    /// Paint again from the next drawing on (after [`Explorer::stop_painting`]): the page takes
    /// the main plot back when its plot worker has stopped.
    pub fn start_painting(&mut self) {
        if let Target::LayoutOnly(c) = &self.canvas {
            self.canvas = Target::Element(c.clone());
        }
    }
}

impl Explorer {
    fn on(canvas: Target) -> Explorer {
        Explorer {
            canvas,
            state: None,
            stations: Vec::new(),
            pins: Vec::new(),
            pin_ids: 0,
            record: None,
            receivers: Vec::new(),
            mix: Vec::new(),
            band: None,
        }
    }
}

#[wasm_bindgen]
impl Explorer {
    /// Overlay measured stations on the plot from the next drawing: `stations`, as the
    /// measured-data module's `Measured.overlay_stations()` gives them (`[{name, column,
    /// distance_m, frequency_hz, psd, quantity, convention}]`): each station's PSD, converted
    /// to the plot's quantity and convention, and the model at the station's distance
    /// (dashed). Returns the number of stations overlaid.
    ///
    /// # Errors
    /// A JS `Error` (key `stations`) for a list that is not of that shape.
    pub fn set_measured(&mut self, stations: JsValue) -> Result<usize, JsValue> {
        let list: Vec<OverlayStation> = serde_wasm_bindgen::from_value(stations)
            .map_err(|e| to_js_error(convert::option_error("stations", e.to_string())))?;
        self.stations = list;
        Ok(self.stations.len())
    }

    /// Remove the measured overlay (from the next drawing).
    pub fn clear_measured(&mut self) {
        self.stations.clear();
    }

    /// Validate `params` and `options`, compute the curve (and, with measured stations set,
    /// the model at each station's distance; the pins' and receivers' curves), draw it;
    /// returns the summary (`{unit, rms, rms_unit, band_hz, peaks, undamped_hz, warnings,
    /// legend: [{label, color, style, role, distance_m}], mode, evaluations_per_frequency,
    /// ...}`; `legend` is empty without extra lines). All on the calling thread: the page
    /// computes in its workers instead ([`Explorer::plan`], [`Explorer::show`]).
    ///
    /// Railway mode: `options.railway = {track: "fra4", cars: 8, car_m: 25, bogie_m: 19,
    /// axle_m: 2.56, trains_per_hour: 10, wheelset_ratio: 0.2266}` (missing fields take these
    /// defaults; see [`presets`] for the ranges) replaces the road roughness by the track
    /// irregularity and the Poisson axles by trains of `m1` axles at a headway of
    /// `v·3600/trains_per_hour` m; `u0`, `sigma_m1`, `s_y0`, `gamma0`, `n` are then not used.
    /// The summary adds `mode: "rail"`, `track_label`, `line_spacing_hz` (`v/car_m`),
    /// `headway_m` and `train_length_m` (`mode: "road"` otherwise).
    ///
    /// # Errors
    /// A JS `Error` naming the bad key (`key` property; `railway.<field>` for the railway's
    /// fields); the previous curve stays drawn.
    pub fn update(&mut self, params: JsValue, options: JsValue) -> Result<JsValue, JsValue> {
        let input = self.input(&params, &options)?;
        let items = self.items(&input);
        let mut computed = Vec::with_capacity(items.len());
        for item in items {
            let r = item.request().map_err(to_js_error)?;
            let c = r.curve();
            computed.push((item, c));
        }
        self.draw_curves(input, computed)
    }

    /// What a drawing of `params` with `options` (as for [`Explorer::update`]) needs
    /// computed: `[{part, id, params, options}]`, `part` one of `"main"` (the curve),
    /// `"pin"` (a pinned curve not computed yet for these options; `id` names the pin),
    /// `"station"` (the model at a measured station's distance; `id` its index) and
    /// `"receiver"` (an extra receiver; `id` its index); `params` and `options` are the
    /// arguments of [`compute_curve`] (`options.points` frequencies).
    ///
    /// # Errors
    /// A JS `Error` naming the bad key, as [`Explorer::update`].
    pub fn plan(&self, params: JsValue, options: JsValue) -> Result<JsValue, JsValue> {
        let input = self.input(&params, &options)?;
        Ok(compute::plan_to_js(&self.items(&input)))
    }

    /// Draw `params` with `options` (the same as given to [`Explorer::plan`]) from the
    /// computed curves, without computing: `results`, one per item of the plan, `{part, id,
    /// psd: Float64Array, evaluations: Uint32Array, converged}` (the blocks of
    /// [`compute_curve`] merged over the whole grid). Returns the summary of
    /// [`Explorer::update`]. A result whose item is gone (a pin cleared meanwhile) is left out;
    /// a pin without a result is drawn from its last curve for these options, if any.
    ///
    /// # Errors
    /// A JS `Error` naming the bad key, or key `results` without the main curve or for a
    /// result of the wrong length.
    pub fn show(
        &mut self,
        params: JsValue,
        options: JsValue,
        results: js_sys::Array,
    ) -> Result<JsValue, JsValue> {
        let input = self.input(&params, &options)?;
        let items = self.all_items(&input);
        let mut computed = Vec::new();
        for r in results.iter() {
            let part = js_sys::Reflect::get(&r, &JsValue::from_str("part"))
                .ok()
                .and_then(|v| v.as_string());
            let id = js_sys::Reflect::get(&r, &JsValue::from_str("id"))
                .ok()
                .and_then(|v| v.as_f64())
                .map(|x| x as usize);
            let Some(item) = items
                .iter()
                .find(|it| part.as_deref() == Some(it.part.name()) && Some(it.id) == id)
            else {
                continue;
            };
            let (psd, evaluations, converged) = compute::read_result(&r, item.options.points)?;
            let req = item.request().map_err(to_js_error)?;
            computed.push((item.clone(), req.assemble(psd, evaluations, converged)));
        }
        let want = if input.mix.is_some() {
            Part::Stream
        } else {
            Part::Main
        };
        if !computed.iter().any(|(i, _)| i.part == want) {
            return Err(to_js_error(convert::option_error(
                "results",
                "no result for the main curve".into(),
            )));
        }
        self.draw_curves(input, computed)
    }

    /// Draw the last curve again (after a resize of the canvas).
    ///
    /// # Errors
    /// A JS `Error` if the canvas cannot be drawn on.
    pub fn redraw(&mut self) -> Result<(), JsValue> {
        let band = self.state.as_ref().and_then(|s| self.drawn_band(&s.curve));
        if let Some(s) = self.state.as_mut() {
            s.frame = Some(
                psd_plot::draw(
                    &self.canvas,
                    &s.curve,
                    &s.main_label,
                    &s.extra,
                    band.as_ref(),
                    &s.options,
                )
                .map_err(convert::canvas_error)?,
            );
        }
        Ok(())
    }

    /// Draw the last curve and its lines on another canvas (sized by the caller) at device
    /// pixel ratio `dpr` (line widths and fonts scale with it), leaving the explorer's own
    /// canvas and crosshair untouched: the page's PNG export at 1×, 2× or 4×.
    ///
    /// # Errors
    /// A JS `Error` without a curve, for `dpr` outside [`DPR_MIN`]`..=`[`DPR_MAX`] (key
    /// `dpr`), or if the canvas cannot be drawn on.
    pub fn draw_on(&self, canvas: &HtmlCanvasElement, dpr: f64) -> Result<(), JsValue> {
        let s = self
            .state
            .as_ref()
            .ok_or_else(|| convert::state_error("no curve to draw yet"))?;
        let dpr = groundvib_wasm_shared::limits::check_dpr("dpr", dpr).map_err(to_js_error)?;
        let options = Options { dpr, ..s.options };
        let band = self.drawn_band(&s.curve);
        psd_plot::draw(
            canvas,
            &s.curve,
            &s.main_label,
            &s.extra,
            band.as_ref(),
            &options,
        )
        .map(|_| ())
        .map_err(convert::canvas_error)
    }

    /// The curve under canvas pixel `x` (device pixels): `{frequency_hz, psd, db, shown, x,
    /// y}`, or `null` outside the plot area. `psd` is in the curve's unit; `db` tells whether
    /// the plot shows dB and `shown` is the value as plotted (`10 log10(psd)`, dB re 1 unit,
    /// when `db`; else the PSD again), the number a crosshair should print; `x`, `y` are the
    /// pixel position of the curve point (`y` at the axis edge for a value outside the axis).
    pub fn probe(&self, x: f64) -> JsValue {
        let Some(s) = &self.state else {
            return JsValue::NULL;
        };
        let Some(frame) = &s.frame else {
            return JsValue::NULL;
        };
        match frame.probe(&s.curve, x) {
            Some(p) => convert::to_js(&p),
            None => JsValue::NULL,
        }
    }

    /// The last curve: `{frequency_hz: [...], psd: [...], unit}`.
    pub fn curve(&self) -> JsValue {
        match &self.state {
            Some(s) => convert::to_js(&s.curve),
            None => JsValue::NULL,
        }
    }

    /// The overlay's lines as last drawn (measured stations and the model at their
    /// distances, in the plot's quantity and convention): `[{label, color, style, role,
    /// distance_m, frequency_hz, psd}]`; empty without an overlay.
    pub fn overlay_curves(&self) -> JsValue {
        let Some(s) = &self.state else {
            return convert::to_js(&Vec::<OverlayCurveJs<'_>>::new());
        };
        let list: Vec<OverlayCurveJs<'_>> = s
            .legend
            .iter()
            .skip(1)
            .zip(&s.extra)
            .map(|(entry, series)| OverlayCurveJs {
                entry,
                frequency_hz: series.points.iter().map(|p| p.0).collect(),
                psd: series.points.iter().map(|p| p.1).collect(),
            })
            .collect();
        convert::to_js(&list)
    }

    /// The last parameters (complete object), or `null`.
    pub fn params(&self) -> JsValue {
        match &self.state {
            Some(s) => convert::to_js(s.model.params().values()),
            None => JsValue::NULL,
        }
    }
}

impl Explorer {
    /// The validated input of a drawing, with the mix on its parameters.
    fn input(&self, params: &JsValue, options: &JsValue) -> Result<Input, JsValue> {
        let mut input = Input::from_js(params, options)?;
        input.mix = self
            .mix_of(&input.p, input.railway.is_some())
            .map_err(to_js_error)?;
        Ok(input)
    }

    /// The items of a drawing: the curve, the stations' and receivers' lines, the pins not
    /// cached for the options.
    fn items(&self, input: &Input) -> Vec<Item> {
        let mut items = self.line_items(input);
        self.pin_items(&input.options, &mut items);
        items
    }

    /// The items of a drawing with every pin, cached or not (to match results against).
    fn all_items(&self, input: &Input) -> Vec<Item> {
        let mut items = self.line_items(input);
        self.every_pin_item(&input.options, &mut items);
        items
    }

    fn line_items(&self, input: &Input) -> Vec<Item> {
        let (p, o, r) = (&input.p, &input.options, input.railway);
        let mut items = match &input.mix {
            Some(mix) => Self::stream_items(mix, o),
            None => vec![Item::new(Part::Main, 0, p, r, o, o.points, None)],
        };
        if !self.stations.is_empty() {
            // A quarter of the main curve's points (128 at the default 512), fewer while dragging.
            let points = (o.points / 4).clamp(2, STATION_POINTS);
            for (i, s) in self.stations.iter().enumerate() {
                if p.with("a", s.distance_m).is_ok() {
                    items.push(Item::new(
                        Part::Station,
                        i,
                        p,
                        r,
                        o,
                        points,
                        Some(s.distance_m),
                    ));
                }
            }
        }
        self.receiver_items(p, r, o, &mut items);
        items
    }

    /// Draw a computed drawing: the lines in their order, the legend, the summary.
    fn draw_curves(
        &mut self,
        input: Input,
        computed: Vec<(Item, Curve)>,
    ) -> Result<JsValue, JsValue> {
        let Input {
            p,
            options,
            railway,
            model,
            mix,
        } = input;
        let mut curve = None;
        let mut lines = Vec::new();
        let mut streams = Vec::new();
        for (item, c) in computed {
            match item.part {
                Part::Main => curve = Some(c),
                Part::Pin => self.keep_pin_curve(&item, c),
                Part::Stream => streams.push((item.id, c)),
                _ => lines.push((item, c)),
            }
        }
        streams.sort_by_key(|(id, _)| *id);
        let streams: Vec<Curve> = streams.into_iter().map(|(_, c)| c).collect();
        let mut extra = Vec::new();
        if let Some(m) = &mix {
            if streams.len() != m.streams().len() {
                return Err(convert::state_error("a stream of the mix was not computed"));
            }
            curve = groundvib_engine::mix::total(&streams);
            extra = self.stream_lines(m, &streams);
        }
        let curve = curve.ok_or_else(|| convert::state_error("no main curve"))?;
        extra.extend(self.overlay(&p, &curve, &options, &lines));
        self.what_if_lines(&p, railway.as_ref(), &curve, &options, &mut extra);
        self.receiver_lines(&lines, &mut extra);
        // With measured stations the model's line is named by its distance; beside pins and
        // receivers as the current curve.
        let band = self.drawn_band(&curve);
        let legend: Vec<LegendEntry> = if extra.is_empty() && band.is_none() {
            Vec::new()
        } else {
            let a = p.values().a;
            let head = if let Some(m) = &mix {
                LegendEntry::model(mix::total_label(m.streams().len(), a), a)
            } else if self.stations.is_empty() {
                current_entry(&p)
            } else {
                LegendEntry::model(format!("model at a = {} m", sig4(a)), a)
            };
            std::iter::once(head)
                .chain(extra.iter().map(LegendEntry::of))
                .chain(band.iter().flat_map(|b| band::band_entries(b, a)))
                .collect()
        };
        let mut summary = summarize(&p, &model, &curve, &options);
        summary.legend = legend.clone();
        if let Some(r) = &railway {
            summary.mode = Mode::Rail;
            summary.track_label = Some(r.track.label());
            summary.line_spacing_hz = Some(p.values().v / r.car_m);
            summary.headway_m = Some(r.headway_m(p.values().v));
            summary.train_length_m = Some(r.train_length_m());
            // a >= u0 is about the road's axle stream; the railway has its own caveats.
            summary.warnings = p
                .warnings()
                .iter()
                .filter(|w| !matches!(w, Warning::DistanceBelowSpacing { .. }))
                .map(ToString::to_string)
                .chain(std::iter::once(RAIL_NOTE.to_owned()))
                .collect();
        }
        let main_label = legend.first().map_or_else(
            || format!("model at a = {} m", sig4(p.values().a)),
            |e| e.label.clone(),
        );
        self.state = Some(State {
            model,
            railway,
            options,
            curve,
            main_label,
            extra,
            legend,
            frame: None,
        });
        self.redraw()?;
        Ok(convert::to_js(&summary))
    }

    /// The overlay's lines: per station the measured PSD (points inside the plotted band,
    /// converted) and the model at the station's distance, from its computed curve.
    fn overlay(
        &self,
        p: &Params,
        curve: &Curve,
        o: &Options,
        lines: &[(Item, Curve)],
    ) -> Vec<Series> {
        let mut extra = Vec::new();
        let f = &curve.frequency_hz;
        if self.stations.is_empty() || f.len() < 2 {
            return extra;
        }
        let (f0, f1) = (f[0], f[f.len() - 1]);
        for (i, s) in self.stations.iter().enumerate() {
            let color = station_color(s.column);
            let points: Vec<(f64, f64)> = s
                .frequency_hz
                .iter()
                .zip(&s.psd)
                .filter(|(x, _)| **x >= f0 && **x <= f1 && **x > 0.0)
                .map(|(x, g)| {
                    let y =
                        convert_psd(*x, *g, (s.quantity, s.convention), (o.quantity, o.spectrum));
                    (*x, y)
                })
                .filter(|(_, y)| y.is_finite() && *y > 0.0)
                .collect();
            let d = sig4(s.distance_m);
            extra.push(Series {
                label: format!("{} measured ({d} m)", s.name),
                color,
                dash: Dash::Solid,
                role: Role::Measured,
                distance_m: s.distance_m,
                points,
            });
            let model_line = lines.iter().find(|(it, _)| {
                it.part == Part::Station && it.id == i && it.options.a_m == Some(s.distance_m)
            });
            let Some((_, c)) = model_line else { continue };
            let _ = p;
            extra.push(Series {
                label: format!("model at {d} m"),
                color,
                dash: Dash::Dashed,
                role: Role::Prediction,
                distance_m: s.distance_m,
                points: psd_plot::positive_points(c),
            });
        }
        extra
    }
}

fn summarize(p: &Params, model: &Model, curve: &Curve, options: &Options) -> Summary {
    let f = &curve.frequency_hz;
    let band_hz = [f[0], f[f.len() - 1]];
    let mut peaks = curve.sampled_maxima();
    peaks.sort_by(|a, b| b.psd.total_cmp(&a.psd));
    peaks.truncate(3);
    peaks.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    let evals: usize = curve.evaluations.iter().sum();
    Summary {
        unit: curve.unit.clone(),
        rms: curve.band_rms(band_hz[0], band_hz[1]),
        rms_unit: options.quantity.unit(),
        band_hz,
        peaks,
        undamped_hz: model.modes().undamped_hz,
        warnings: p.warnings().iter().map(ToString::to_string).collect(),
        evaluations_per_frequency: evals as f64 / f.len() as f64,
        legend: Vec::new(),
        mode: Mode::Road,
        track_label: None,
        line_spacing_hz: None,
        headway_m: None,
        train_length_m: None,
    }
}
