//! # groundvib-wasm
//!
//! The thin browser binding of the groundvib engine: it holds no physics. It turns a JS object
//! of the canonical parameter keys into the engine's validated [`Params`] (a bad key or value
//! reaches JS as a thrown `Error` whose `key` property names the parameter), computes the
//! ground PSD with the engine, and draws it with `plotters` on a `<canvas>`.
//!
//! ```js
//! const ex = new Explorer(document.getElementById("psd-plot"));
//! const summary = ex.update({ v: 25, a: 60 }, { quantity: "acceleration" });
//! ```
//!
//! Measured data ([`MeasuredReader`], [`Measured`]): the page pushes a file in chunks, reads
//! it as records or spectra, runs the engine's site analysis and fit on it, and overlays each
//! station's PSD and the model at the station's distance on the plot
//! ([`Explorer::set_measured`]).

#![forbid(unsafe_code)]

mod backend;
mod convert;
mod decide;
mod limits;
mod measured;
mod measured_plot;
mod plot;
mod receivers;
mod small;
mod teach;
mod uncertain;
mod whatif;

use groundvib_engine::format::sig4;
use groundvib_engine::presets::PresetKind;
use groundvib_engine::railway::{RailField, RailwayConfig, RAILWAY_FIELDS};
use groundvib_engine::road::TrackClass;
use groundvib_engine::spectrum::F_MAX_HZ;
use groundvib_engine::{
    Convention, Curve, Error, FrequencyGrid, Method, Model, Params, Quantity, Warning,
};
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use groundvib_engine::spectrum::convert_psd;
use plot::{LegendEntry, Role};
use small::Dash;

pub use convert::{params_from_js, to_js_error, Failure};
pub use decide::solve_criterion;
pub use limits::{limits, DPR_MAX, DPR_MIN, PICK_DEFAULT_HZ, PICK_MAX_HZ};
pub use measured::{measured_defaults, Measured, MeasuredReader};
pub use teach::{criteria, road_classes};
pub use uncertain::{sensitivities, simulate_batch, uncertainty_band};
pub use whatif::{MAX_PINS, MAX_RECORD_SAMPLES};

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

/// Display options of a curve (`options` of [`Explorer::update`] without its `railway`).
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[serde(default, deny_unknown_fields, rename_all = "snake_case")]
pub struct Options {
    /// `"acceleration" | "velocity" | "displacement"`.
    pub quantity: Quantity,
    /// `"one-sided-hz" | "two-sided-rad"`.
    pub spectrum: Convention,
    /// Plot the PSD in dB (`10 log10`) instead of on a log axis.
    pub db: bool,
    /// Lowest frequency, Hz.
    pub fmin: f64,
    /// Highest frequency, Hz.
    pub fmax: f64,
    /// Number of log-spaced frequencies.
    pub points: usize,
    /// Device pixel ratio (line widths and fonts scale with it).
    pub dpr: f64,
}

impl Options {
    /// The device pixel ratio in range (the other fields are checked where they are used:
    /// the frequency axis by the engine's [`FrequencyGrid`]).
    ///
    /// # Errors
    /// [`Error::InvalidOption`] (`options.dpr`) outside [`DPR_MIN`]`..=`[`DPR_MAX`].
    fn check(&self) -> Result<(), Error> {
        limits::check_dpr("options.dpr", self.dpr).map(|_| ())
    }
}

impl Default for Options {
    fn default() -> Self {
        Self {
            quantity: Quantity::Acceleration,
            spectrum: Convention::OneSidedHz,
            db: false,
            fmin: 0.5,
            fmax: 100.0,
            points: 512,
            dpr: 1.0,
        }
    }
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
fn current_entry(p: &Params) -> LegendEntry {
    LegendEntry::model(
        format!("current: model at a = {} m", sig4(p.values().a)),
        p.values().a,
    )
}

/// The railway mode's standing caveat (the summary's only warning in that mode).
const RAIL_NOTE: &str = "railway mode: a long-term average PSD of intermittent pass-bys (one train's pass-by is louder while it lasts); short-wavelength rail roughness is not included, so levels above about 30–50 Hz are underestimated.";

/// Frequencies of the model predicted at each station's distance (the overlay's dashed lines).
const STATION_POINTS: usize = 128;

/// A live explorer bound to one canvas: keeps the last good curve, so that a rejected input
/// leaves the plot as it was.
#[wasm_bindgen]
pub struct Explorer {
    canvas: HtmlCanvasElement,
    state: Option<State>,
    stations: Vec<measured::OverlayStation>,
    pins: Vec<whatif::Pin>,
    synth: Option<whatif::Synth>,
    /// Extra receivers' distances, m (`receivers.rs`).
    receivers: Vec<f64>,
}

struct State {
    model: Model,
    /// Railway mode's configuration (`None`: road).
    railway: Option<RailwayConfig>,
    options: Options,
    curve: Curve,
    main_label: String,
    extra: Vec<plot::Series>,
    /// The model's entry, then one per line of `extra`.
    legend: Vec<LegendEntry>,
    frame: Option<plot::Frame>,
}

/// A line of the overlay as drawn: its legend entry and its points in the plot's unit.
#[derive(Serialize)]
struct OverlayCurveJs<'a> {
    #[serde(flatten)]
    entry: &'a LegendEntry,
    frequency_hz: Vec<f64>,
    psd: Vec<f64>,
}

#[wasm_bindgen]
impl Explorer {
    /// Bind to a canvas.
    #[wasm_bindgen(constructor)]
    pub fn new(canvas: HtmlCanvasElement) -> Explorer {
        Explorer {
            canvas,
            state: None,
            stations: Vec::new(),
            pins: Vec::new(),
            synth: None,
            receivers: Vec::new(),
        }
    }

    /// Overlay the stations of `measured` that have a distance (records: as of the last
    /// analysis) on the plot from the next `update`: each station's PSD, converted to the
    /// plot's quantity and convention, and the model at the station's distance (dashed).
    /// Returns the number of stations overlaid.
    pub fn set_measured(&mut self, measured: &Measured) -> usize {
        self.stations = measured.overlay_stations();
        self.stations.len()
    }

    /// Remove the measured overlay (from the next `update`).
    pub fn clear_measured(&mut self) {
        self.stations.clear();
    }

    /// Validate `params` and `options`, compute the curve (and, with measured stations set,
    /// the model at each station's distance), draw it; returns the summary (`{unit, rms,
    /// rms_unit, band_hz, peaks, undamped_hz, warnings, legend: [{label, color, style, role,
    /// distance_m}], mode, ...}`; `legend` is empty without measured stations).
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
        let p = params_from_js(&params)?;
        let (options, railway) = convert::options_from_js(&options).map_err(to_js_error)?;
        let grid =
            FrequencyGrid::log_spaced(options.fmin, options.fmax.min(F_MAX_HZ), options.points)
                .map_err(to_js_error)?;
        let model = match &railway {
            Some(r) => Model::railway(&p, &r.build(&p).map_err(to_js_error)?),
            None => Model::new(&p),
        };
        let curve = model.curve(
            &grid,
            options.quantity,
            options.spectrum,
            Method::ClosedForm,
        );
        let mut extra = self.overlay(&p, &model, &curve, &options);
        self.what_if_lines(&p, railway.as_ref(), &curve, &options, &mut extra);
        self.receiver_lines(&p, &model, &curve, &options, &mut extra);
        // With measured stations the model's line is named by its distance; beside pins and
        // receivers as the current curve.
        let legend: Vec<LegendEntry> = if extra.is_empty() {
            Vec::new()
        } else {
            let a = p.values().a;
            let head = if self.stations.is_empty() {
                current_entry(&p)
            } else {
                LegendEntry::model(format!("model at a = {} m", sig4(a)), a)
            };
            std::iter::once(head)
                .chain(extra.iter().map(LegendEntry::of))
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

    /// Draw the last curve again (after a resize of the canvas).
    ///
    /// # Errors
    /// A JS `Error` if the canvas cannot be drawn on.
    pub fn redraw(&mut self) -> Result<(), JsValue> {
        if let Some(s) = self.state.as_mut() {
            s.frame = Some(
                plot::draw(&self.canvas, &s.curve, &s.main_label, &s.extra, &s.options)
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
        let dpr = limits::check_dpr("dpr", dpr).map_err(to_js_error)?;
        let options = Options { dpr, ..s.options };
        plot::draw(canvas, &s.curve, &s.main_label, &s.extra, &options)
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
    /// The overlay's lines for parameters `p`: per station the measured PSD (points inside
    /// the plotted band, converted) and the model at the station's distance.
    fn overlay(&self, p: &Params, model: &Model, curve: &Curve, o: &Options) -> Vec<plot::Series> {
        let mut extra = Vec::new();
        let f = &curve.frequency_hz;
        if self.stations.is_empty() || f.len() < 2 {
            return extra;
        }
        let (f0, f1) = (f[0], f[f.len() - 1]);
        // The grid of the curve's own band is valid; were it not, predictions are left out.
        // A quarter of the main curve's points (128 at the default 512), fewer while dragging.
        let grid = FrequencyGrid::log_spaced(f0, f1, (o.points / 4).clamp(2, STATION_POINTS)).ok();
        for s in &self.stations {
            let color = plot::station_color(s.column);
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
            extra.push(plot::Series {
                label: format!("{} measured ({d} m)", s.name),
                color,
                dash: Dash::Solid,
                role: Role::Measured,
                distance_m: s.distance_m,
                points,
            });
            let (Some(grid), Ok(at)) = (&grid, p.with("a", s.distance_m)) else {
                continue;
            };
            let c = model
                .with_params(&at)
                .curve(grid, o.quantity, o.spectrum, Method::ClosedForm);
            extra.push(plot::Series {
                label: format!("model at {d} m"),
                color,
                dash: Dash::Dashed,
                role: Role::Prediction,
                distance_m: s.distance_m,
                points: plot::positive_points(&c),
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
