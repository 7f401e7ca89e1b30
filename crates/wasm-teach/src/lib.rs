//! # groundvib-wasm-teach
//!
//! The teaching panels of the explorer, a wasm module of its own, loaded when a panel is
//! first opened and run in a Web Worker: the stages of the chain (eqs. 7, 9, 10, 13 and
//! Fig. 2), the wavenumber integrand of eq. (6) at a picked frequency with its Rayleigh,
//! vehicle and roughness features, one-third-octave bands with criteria, the band RMS against
//! distance, and a random record synthesised from the curve (its Welch PSD, CSV). Each plot is
//! drawn on an `OffscreenCanvas` (the worker hands the page an `ImageBitmap`) from the state
//! the page sets ([`Teach::set_state`]: the parameters, the options and the main curve as
//! computed): no main-curve integral is evaluated here.
//!
//! ```js
//! const t = new Teach();
//! t.set_state(params, { quantity, spectrum, dpr, railway }, curve.frequency_hz, curve.psd);
//! const info = t.draw_chain([c0, c1, c2, c3, c4], 8); // OffscreenCanvases
//! ```

#![forbid(unsafe_code)]

use std::f64::consts::TAU;

use groundvib_chart::layout::PlacedText;
use groundvib_chart::palette::{self, hex};
use groundvib_chart::{Bars, Chart, Dash, Layout, Legend, Line, Marker};
use groundvib_engine::analysis::{welch, Record, WelchOptions};
use groundvib_engine::assess::solve::criterion_margin;
use groundvib_engine::bands::{curve_band_rms, velocity_level_db, V_REF_ISO_M_S, V_REF_VDB_M_S};
use groundvib_engine::criteria::{Criterion, Shape};
use groundvib_engine::format::sig4;
use groundvib_engine::ground::FeatureKind;
use groundvib_engine::peaks::{count_record, peak_density_of, synthesis_lines, SampledRates};
use groundvib_engine::stats::{Moments, TimeStats};
use groundvib_engine::synthesis::{curve_psd, from_curve};
use groundvib_engine::{Convention, Curve, Error, FrequencyGrid, Model, Quantity};
use groundvib_wasm_shared::canvas;
use groundvib_wasm_shared::convert::{self, canvas_error, option_error, state_error, to_js_error};
use groundvib_wasm_shared::drawn::Drawn;
use groundvib_wasm_shared::limits::{check_picked_hz, MAX_RECORD_SAMPLES};
use groundvib_wasm_shared::psd_plot::SwatchStyle;
use groundvib_wasm_shared::stage::Stage;
use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::OffscreenCanvas;

/// Frequencies of the chain's stage plots.
const CHAIN_POINTS: usize = 160;
/// Frequencies of the chain's stage plots in railway mode: enough to resolve the trains'
/// spectral lines (width about `v/L_train` Hz) on the mass and load stages.
const CHAIN_POINTS_RAIL: usize = 1200;
/// Wavenumbers of the integrand plot (plus points around each feature).
const INTEGRAND_POINTS: usize = 700;

/// The numbered ticks of a plot as drawn, for checking what a reader sees.
#[derive(Serialize)]
struct AxesJs {
    /// Tick labels of the x axis, left to right.
    x_ticks: Vec<String>,
    /// Tick labels of the y axis, bottom to top.
    y_ticks: Vec<String>,
    /// The y range of the axis.
    y_range: [f64; 2],
    /// Where a curve leaves the y range ("below 10⁻¹⁶"), if it does.
    clipped: Option<String>,
    /// Whether every text box (ticks, axis titles, marker labels) lies inside the canvas and
    /// none meets another.
    legible: bool,
    /// Whether the plot has no legend or one outside the plot area (covering no line).
    legend_outside: bool,
}

impl AxesJs {
    fn of(p: &Layout) -> Self {
        let (x_ticks, y_ticks) = p.tick_texts();
        let boxes = p.text_boxes();
        let legible = boxes
            .iter()
            .enumerate()
            .all(|(i, a)| a.within(&p.canvas) && boxes[i + 1..].iter().all(|b| !a.intersects(b)));
        Self {
            x_ticks,
            y_ticks,
            y_range: [p.y.lo, p.y.hi],
            clipped: p.clip_text.as_ref().map(|t| t.text.clone()),
            legible,
            legend_outside: p
                .legend
                .as_ref()
                .is_none_or(|l| !l.inside && !l.frame.intersects(&p.plot)),
        }
    }
}

/// One stage plot as drawn.
#[derive(Serialize)]
struct StageJs {
    id: Stage,
    title: String,
    explanation: String,
    aria: String,
    axes: AxesJs,
}

#[derive(Serialize)]
struct ChainJs {
    stages: Vec<StageJs>,
    modes_hz: [f64; 2],
    picked_hz: f64,
}

#[derive(Serialize)]
struct MarkJs {
    kind: FeatureKind,
    gamma: f64,
    label: String,
}

#[derive(Serialize)]
struct DopplerJs {
    mode_hz: f64,
    toward_hz: f64,
    away_hz: f64,
}

#[derive(Serialize)]
struct IntegrandJs {
    frequency_hz: f64,
    rayleigh_rad_m: f64,
    marks: Vec<MarkJs>,
    doppler: Vec<DopplerJs>,
    ratio: f64,
    sentence: String,
    aria: String,
    /// `∫ integrand dγ` by the trapezoid rule on the plotted points, m²·s/rad (a rough
    /// check against the main curve; the engine's quadrature is the accurate value).
    trapezoid: f64,
    /// The marker labels as drawn: `[{text, x0, y0, x1, y1}]` in canvas pixels (filled in
    /// after drawing).
    label_boxes: Vec<PlacedText>,
    /// The axes as drawn (filled in after drawing).
    axes: Option<AxesJs>,
}

#[derive(Serialize)]
struct BandRowJs {
    nominal_hz: f64,
    centre_hz: f64,
    lower_hz: f64,
    upper_hz: f64,
    acceleration_rms: f64,
    velocity_rms: f64,
    level_db: f64,
    vdb: f64,
}

#[derive(Serialize)]
struct CriterionResultJs {
    id: &'static str,
    label: &'static str,
    source: &'static str,
    shape: Shape,
    vdb: f64,
    /// Level minus limit, dB: positive exceeds (band curves: the worst band).
    margin_db: f64,
    /// The worst band's nominal frequency (band curves), Hz.
    at_hz: Option<f64>,
    color: String,
    /// The line style on the velocity plot (band curves; `null` for overall levels).
    dash: Option<SwatchStyle>,
}

#[derive(Serialize)]
struct BandsJs {
    rows: Vec<BandRowJs>,
    /// Edges of the bands' union, Hz.
    covered_hz: [f64; 2],
    /// RMS over `covered_hz` from the curve (acceleration m/s², velocity m/s).
    covered_acceleration_rms: f64,
    covered_velocity_rms: f64,
    /// Overall velocity over the plotted band.
    band_hz: [f64; 2],
    overall_velocity_rms: f64,
    overall_db: f64,
    overall_vdb: f64,
    criteria: Vec<CriterionResultJs>,
    aria_acceleration: String,
    aria_velocity: String,
    /// The two plots' axes as drawn (filled in after drawing).
    axes_acceleration: Option<AxesJs>,
    axes_velocity: Option<AxesJs>,
}

fn canvases(list: &js_sys::Array, n: usize) -> Result<Vec<OffscreenCanvas>, JsValue> {
    let out: Vec<OffscreenCanvas> = list
        .iter()
        .filter_map(|c| c.dyn_into::<OffscreenCanvas>().ok())
        .collect();
    if out.len() == n {
        Ok(out)
    } else {
        Err(to_js_error(option_error(
            "canvases",
            format!("expected {n} canvases, got {}", out.len()),
        )))
    }
}

/// Distances of the distance plot.
pub const DISTANCE_POINTS: usize = 14;
/// Frequencies of the curve behind each point of the distance plot.
pub const DISTANCE_FREQS: usize = 48;

fn range_text(points: &[(f64, f64)]) -> String {
    let ys: Vec<f64> = points
        .iter()
        .map(|p| p.1)
        .filter(|y| y.is_finite() && *y > 0.0)
        .collect();
    let lo = ys.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ys.iter().copied().fold(0.0, f64::max);
    if ys.is_empty() {
        "no positive values".into()
    } else {
        format!("from {} to {}", sig4(lo), sig4(hi))
    }
}

/// Criterion line colours and patterns, in the order the page lists the checked ones.
const CRITERION_STYLE: [(plotters::style::RGBColor, Dash); 6] = palette::LINE_STYLES;

/// The stage's value at angular frequency `w`.
fn value(stage: Stage, model: &Model, w: f64) -> f64 {
    let beta = w / model.traffic().v;
    match stage {
        Stage::Road => model.road().psd(beta),
        Stage::Vehicle => model.vehicle().accel_gain_sq(w),
        Stage::Mass => model.mass_psd(beta),
        Stage::Load => model.load_psd(0.0, w),
        Stage::Halfspace => model
            .halfspace()
            .frf_literal(model.params().values().a, w)
            .norm_sqr(),
    }
}

/// What the panels draw from: the last state the page set.
/// The main plot's state as drawn.
type State = Drawn;

/// A synthesised record and its Welch PSD (one-sided per Hz, in the record's quantity).
struct Synth {
    record: Record,
    quantity: Quantity,
    seed: u64,
    welch_hz: Vec<f64>,
    welch_psd: Vec<f64>,
    /// The moments of the record's own spectral lines and the rates expected in its samples.
    lines: (Moments, SampledRates),
}

/// Bins of the peak-height histogram: about `√N` for `N` maxima, within these bounds.
const PEAK_BINS: (usize, usize) = (8, 40);
/// Points of the predicted density's line.
const PEAK_DENSITY_POINTS: usize = 200;

/// Counted in the record.
#[derive(Serialize)]
struct CountedJs {
    upcrossings: usize,
    maxima: usize,
    upcrossing_rate_hz: f64,
    maxima_rate_hz: f64,
    rms: f64,
    largest: f64,
    largest_abs: f64,
}

/// Predicted for a Gaussian process with the record's own spectrum (its lines up to the
/// Nyquist frequency).
#[derive(Serialize)]
struct PredictedJs {
    /// Rice's `ν0`, Hz.
    upcrossing_rate_hz: f64,
    /// Rice's rate of maxima, Hz.
    maxima_rate_hz: f64,
    /// The rates exactly expected in samples `1/fs` apart (they miss close maxima), Hz.
    sampled_upcrossing_rate_hz: f64,
    sampled_maxima_rate_hz: f64,
    rms: f64,
    irregularity_factor: f64,
    /// Davenport's expected largest value over the duration and its standard deviation
    /// (`null` when `ν0 T ≤ 1`).
    expected_max: Option<f64>,
    expected_max_sd: Option<f64>,
    expected_abs_max: Option<f64>,
    expected_abs_max_sd: Option<f64>,
}

#[derive(Serialize)]
struct PeaksJs {
    duration_s: f64,
    sample_rate_hz: f64,
    unit: &'static str,
    counted: CountedJs,
    predicted: PredictedJs,
    /// The histogram as drawn: `[lo, hi, density]` per bin (density per unit of height).
    bins: Vec<[f64; 3]>,
    aria: String,
    axes: AxesJs,
}

/// Seconds of a record plotted.
const RECORD_PLOT_S: f64 = 5.0;

/// The teaching panels' drawer: the state of the last drawing of the main plot, and the last
/// random record.
#[wasm_bindgen]
pub struct Teach {
    state: Option<State>,
    synth: Option<Synth>,
}

impl Default for Teach {
    fn default() -> Self {
        Self::new()
    }
}

#[derive(Serialize)]
struct SynthJs {
    samples: usize,
    sample_rate_hz: f64,
    duration_s: f64,
    seed: u64,
    quantity: Quantity,
    unit: &'static str,
    rms: f64,
    /// RMS of the curve over the part of its band below the Nyquist frequency.
    expected_rms: f64,
    nyquist_hz: f64,
    /// Whether the curve reaches above the Nyquist frequency (that part is left out).
    cut: bool,
    welch_segment: usize,
    welch_averages: usize,
    aria: String,
}

#[wasm_bindgen]
impl Teach {
    /// A drawer without a state.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Teach {
        console_error_panic_hook::set_once();
        Teach {
            state: None,
            synth: None,
        }
    }

    /// The state the panels draw: `params` and `options` as drawn on the main plot (as for
    /// the scene's `options`: `{quantity, spectrum, dpr, railway, ...}`) and the main curve as
    /// computed (`frequency_hz`, `psd` in the options' quantity and convention).
    ///
    /// # Errors
    /// A JS `Error` naming the bad key, or (key `curve`) for a curve of fewer than two
    /// frequencies or arrays of different lengths.
    pub fn set_state(
        &mut self,
        params: JsValue,
        options: JsValue,
        frequency_hz: Vec<f64>,
        psd: Vec<f64>,
    ) -> Result<(), JsValue> {
        self.state = Some(Drawn::from_js(&params, &options, frequency_hz, psd)?);
        Ok(())
    }

    /// A random record of `duration_s × sample_rate_hz` samples (rounded up to even) whose
    /// one-sided PSD is the state's curve (engine `from_curve`, seeded), its Welch PSD (Hann,
    /// 1024-sample segments, half overlap) kept for the plot overlay ([`Teach::record_welch`]),
    /// and its first seconds drawn on `canvas`. Returns `{samples, sample_rate_hz,
    /// duration_s, seed, quantity, unit, rms, expected_rms, nyquist_hz, cut, welch_segment,
    /// welch_averages, aria}`.
    ///
    /// # Errors
    /// A JS `Error` without a state, for a seed that is not a whole number in `0..=2^53`, a
    /// non-positive duration or rate, a record longer than `MAX_RECORD_SAMPLES`, or if the
    /// canvas cannot be drawn on.
    pub fn synthesize(
        &mut self,
        seed: f64,
        duration_s: f64,
        sample_rate_hz: f64,
        canvas: OffscreenCanvas,
    ) -> Result<JsValue, JsValue> {
        let s = self
            .state
            .as_ref()
            .ok_or_else(|| state_error("no curve yet"))?;
        let bad = |key: &str, message: String| to_js_error(option_error(key, message));
        if !(seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed <= 2f64.powi(53)) {
            return Err(bad(
                "synth.seed",
                format!("seed {seed} must be a whole number from 0 to 2^53"),
            ));
        }
        if !(duration_s.is_finite() && duration_s > 0.0) {
            return Err(bad(
                "synth.duration_s",
                format!("duration {duration_s} s must be positive"),
            ));
        }
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
            return Err(bad(
                "synth.sample_rate_hz",
                format!("sample rate {sample_rate_hz} Hz must be positive"),
            ));
        }
        let n_exact = (duration_s * sample_rate_hz).round();
        if n_exact > MAX_RECORD_SAMPLES as f64 {
            return Err(bad(
                "synth.duration_s",
                format!("{n_exact} samples: at most {MAX_RECORD_SAMPLES} (shorten the duration or lower the rate)"),
            ));
        }
        let mut n = n_exact as usize;
        n += n % 2;
        let seed = seed as u64;
        let record = from_curve(&s.curve, sample_rate_hz, n, seed).map_err(to_js_error)?;
        let spectrum = welch(&record, &WelchOptions::default()).map_err(to_js_error)?;
        let lines = synthesis_lines(curve_psd(&s.curve), sample_rate_hz, n);
        let quantity = s.curve.quantity;
        let f = &s.curve.frequency_hz;
        let nyquist = sample_rate_hz / 2.0;
        let (f0, f1) = (f[0], f[f.len() - 1]);
        let expected_rms = if f0 < nyquist {
            s.curve.band_rms(f0, f1.min(nyquist))
        } else {
            0.0
        };
        let samples = record.samples();
        let rms = (samples.iter().map(|x| x * x).sum::<f64>() / samples.len() as f64).sqrt();
        let shown = ((RECORD_PLOT_S * sample_rate_hz).ceil() as usize).clamp(2, samples.len());
        let unit = quantity.unit();
        let mut plot = Chart::new(
            &format!(
                "Random record, seed {seed}: first {} s",
                sig4(shown as f64 / sample_rate_hz)
            ),
            "Time (s)",
            &format!("{quantity:?} ({})", unit.replace("^2", "²")).to_lowercase(),
            (0.0, (shown - 1) as f64 / sample_rate_hz),
        );
        plot.x_log = false;
        plot.y_log = false;
        plot.dpr = s.options.dpr;
        plot.lines.push(Line {
            label: "record".into(),
            color: palette::BLUE,
            dash: Dash::Solid,
            width: 1.0,
            points: samples[..shown]
                .iter()
                .enumerate()
                .map(|(i, x)| (i as f64 / sample_rate_hz, *x))
                .collect(),
        });
        canvas::draw(&canvas, &plot).map_err(canvas_error)?;
        let out = SynthJs {
            samples: n,
            sample_rate_hz,
            duration_s: n as f64 / sample_rate_hz,
            seed,
            quantity,
            unit,
            rms,
            expected_rms,
            nyquist_hz: nyquist,
            cut: f1 > nyquist,
            welch_segment: spectrum.segment,
            welch_averages: spectrum.averages,
            aria: format!(
                "Random {} record against time, first {} s of {} s at {} Hz, seed {seed}; RMS {} {unit}",
                format!("{quantity:?}").to_lowercase(),
                sig4(shown as f64 / sample_rate_hz),
                sig4(n as f64 / sample_rate_hz),
                sig4(sample_rate_hz),
                sig4(rms)
            ),
        };
        self.synth = Some(Synth {
            record,
            quantity,
            seed,
            welch_hz: spectrum.frequency_hz,
            welch_psd: spectrum.psd,
            lines,
        });
        Ok(convert::to_js(&out))
    }

    /// The last record's own maxima and zero up-crossings beside the predictions (engine
    /// `peaks`): on `canvas` a histogram of the heights of its local maxima as a density, with
    /// the Cartwright & Longuet-Higgins density of maxima for the record's irregularity factor
    /// drawn over it. Returns `{duration_s, sample_rate_hz, unit, counted: {upcrossings,
    /// maxima, upcrossing_rate_hz, maxima_rate_hz, rms, largest, largest_abs}, predicted:
    /// {upcrossing_rate_hz, maxima_rate_hz, sampled_upcrossing_rate_hz,
    /// sampled_maxima_rate_hz, rms, irregularity_factor, expected_max, expected_max_sd,
    /// expected_abs_max, expected_abs_max_sd}, bins: [[lo, hi, density]], aria, axes}`: the
    /// predictions are those of a Gaussian process with the record's own spectrum (the curve up
    /// to the Nyquist frequency, as the synthesis' lines), Davenport's for its duration.
    ///
    /// # Errors
    /// A JS `Error` without a record, for a record with fewer than two maxima or zero variance,
    /// or if the canvas cannot be drawn on.
    pub fn draw_peaks(&self, canvas: OffscreenCanvas) -> Result<JsValue, JsValue> {
        let syn = self
            .synth
            .as_ref()
            .ok_or_else(|| state_error("no record yet"))?;
        let dpr = self.state.as_ref().map_or(1.0, |s| s.options.dpr);
        let fs = syn.record.sample_rate_hz();
        let c = count_record(syn.record.samples(), 1.0 / fs).map_err(to_js_error)?;
        let (m, sampled) = syn.lines;
        if c.maxima.len() < 2 || !(m.m0 > 0.0 && m.m2 > 0.0 && m.m4 > 0.0) {
            return Err(to_js_error(option_error(
                "record",
                format!(
                    "{} maxima and variance {} {}²: a histogram needs at least two maxima of a varying record",
                    c.maxima.len(),
                    sig4(m.m0),
                    syn.quantity.unit()
                ),
            )));
        }
        let tau = std::f64::consts::TAU;
        let sigma = m.m0.sqrt();
        let alpha = m.m2 / (m.m0 * m.m4).sqrt();
        let stats = TimeStats::new(&m, c.duration_s).ok();
        let abs = stats.as_ref().map(TimeStats::expected_abs_max);
        let predicted = PredictedJs {
            upcrossing_rate_hz: (m.m2 / m.m0).sqrt() / tau,
            maxima_rate_hz: (m.m4 / m.m2).sqrt() / tau,
            sampled_upcrossing_rate_hz: sampled.upcrossing_rate_hz,
            sampled_maxima_rate_hz: sampled.maxima_rate_hz,
            rms: sigma,
            irregularity_factor: alpha,
            expected_max: stats.as_ref().map(|t| t.expected_max),
            expected_max_sd: stats.as_ref().map(|t| t.expected_max_sd),
            expected_abs_max: abs.map(|a| a.0),
            expected_abs_max_sd: abs.map(|a| a.1),
        };
        // the histogram, normalised to a density: count / (N × bin width)
        let lo = c.maxima.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = c.maxima.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let (lo, hi) = (lo.min(-0.5 * sigma), hi.max(3.0 * sigma));
        let nbins =
            ((c.maxima.len() as f64).sqrt().round() as usize).clamp(PEAK_BINS.0, PEAK_BINS.1);
        let width = (hi - lo) / nbins as f64;
        let mut counts = vec![0usize; nbins];
        for h in &c.maxima {
            let k = (((h - lo) / width) as usize).min(nbins - 1);
            counts[k] += 1;
        }
        let total = c.maxima.len() as f64;
        let bins: Vec<[f64; 3]> = counts
            .iter()
            .enumerate()
            .map(|(k, &n)| {
                let a = lo + k as f64 * width;
                [a, a + width, n as f64 / (total * width)]
            })
            .collect();
        let line: Vec<(f64, f64)> = (0..PEAK_DENSITY_POINTS)
            .map(|i| {
                let x = lo + (hi - lo) * i as f64 / (PEAK_DENSITY_POINTS - 1) as f64;
                (x, peak_density_of(x, sigma, alpha))
            })
            .collect();
        let unit = syn.quantity.unit();
        let pretty = unit.replace("^2", "²");
        let mut p = Chart::new(
            &format!("Heights of the record's {} maxima", c.maxima.len()),
            &format!("Height of a maximum ({pretty})"),
            &format!("Probability density (1/({pretty}))"),
            (lo, hi),
        );
        p.x_log = false;
        p.y_log = false;
        p.dpr = dpr;
        p.legend = Legend::Above;
        let top = bins
            .iter()
            .map(|b| b[2])
            .chain(line.iter().map(|q| q.1))
            .fold(0.0, f64::max);
        p.y_fixed = Some((0.0, top * 1.1));
        p.bars = Some(Bars {
            label: "counted in this record".into(),
            color: palette::SKY,
            bars: bins.iter().map(|b| (b[0], b[1], b[2])).collect(),
            alpha: 0.55,
        });
        p.lines.push(Line {
            label: format!("predicted (α = {})", sig4(alpha)),
            color: palette::VERMILLION,
            dash: Dash::Solid,
            width: 2.0,
            points: line,
        });
        let drawn = canvas::draw(&canvas, &p).map_err(canvas_error)?;
        let aria = format!(
            "Histogram of the heights of the record's {} local maxima, {} bars from {} to {} {unit}, as a probability density, with the predicted density of maxima for irregularity factor {} drawn as a line (Rayleigh for a narrow band, Gaussian for a broad one)",
            c.maxima.len(),
            nbins,
            sig4(lo),
            sig4(hi),
            sig4(alpha)
        );
        Ok(convert::to_js(&PeaksJs {
            duration_s: c.duration_s,
            sample_rate_hz: fs,
            unit,
            counted: CountedJs {
                upcrossings: c.zero_upcrossings,
                maxima: c.maxima.len(),
                upcrossing_rate_hz: c.upcrossing_rate_hz(),
                maxima_rate_hz: c.maxima_rate_hz(),
                rms: c.rms,
                largest: c.largest,
                largest_abs: c.largest_abs,
            },
            predicted,
            bins,
            aria,
            axes: AxesJs::of(&drawn),
        }))
    }

    /// The last record's Welch PSD for the main plot's overlay: `{frequency_hz, psd,
    /// quantity, seed}` (one-sided per Hz, in the record's quantity), or `null` without a
    /// record.
    pub fn record_welch(&self) -> JsValue {
        #[derive(Serialize)]
        struct Out<'a> {
            frequency_hz: &'a [f64],
            psd: &'a [f64],
            quantity: &'static str,
            seed: u64,
        }
        self.synth.as_ref().map_or(JsValue::NULL, |s| {
            convert::to_js(&Out {
                frequency_hz: &s.welch_hz,
                psd: &s.welch_psd,
                quantity: s.quantity.name(),
                seed: s.seed,
            })
        })
    }

    /// The record as CSV text, `time_s,<quantity> [<unit>]` then one row per sample, or
    /// `null` without a record.
    pub fn record_csv(&self) -> Option<String> {
        let s = self.synth.as_ref()?;
        Some(record_csv(&s.record, s.quantity))
    }

    /// The record's samples (in its quantity's unit) and rate, for the page's WAV writer
    /// (web/wav.js): `{samples: Float64Array, sample_rate_hz}`, or `null` without a record.
    pub fn record_samples(&self) -> JsValue {
        let Some(s) = self.synth.as_ref() else {
            return JsValue::NULL;
        };
        let o = js_sys::Object::new();
        let _ = js_sys::Reflect::set(
            &o,
            &"samples".into(),
            &js_sys::Float64Array::from(s.record.samples()).into(),
        );
        let _ = js_sys::Reflect::set(
            &o,
            &"sample_rate_hz".into(),
            &s.record.sample_rate_hz().into(),
        );
        o.into()
    }
}

/// CSV text of a record: header `time_s,<quantity> [<unit>]`, then `t,x` rows.
fn record_csv(record: &Record, quantity: Quantity) -> String {
    use std::fmt::Write as _;
    let fs = record.sample_rate_hz();
    let name = format!("{quantity:?}").to_lowercase();
    let mut out = String::with_capacity(record.len() * 24 + 40);
    let _ = writeln!(out, "time_s,{name} [{}]", quantity.unit());
    for (i, x) in record.samples().iter().enumerate() {
        let _ = writeln!(out, "{},{x:e}", i as f64 / fs);
    }
    out
}

#[wasm_bindgen]
impl Teach {
    /// Draw the chain's stages on five canvases (road, vehicle, mass, load, half-space), on
    /// the last update's frequency band, with the coupled vehicle modes and `picked_hz`
    /// marked. Returns `{stages: [{id, title, explanation, aria, axes}], modes_hz,
    /// picked_hz}`; `axes` (here and in the other panels' results) is the plot as drawn:
    /// `{x_ticks, y_ticks, y_range, clipped, legible, legend_outside}` (tick labels left to
    /// right and bottom to top; `clipped`, e.g. `"below 10⁻¹⁶"`, where a curve leaves the y
    /// range, else `null`; `legible`: every text box inside the canvas and apart;
    /// `legend_outside`: no legend over the plot area).
    ///
    /// # Errors
    /// A JS `Error` without a curve, with fewer than five canvases, or if a canvas cannot be
    /// drawn on.
    pub fn draw_chain(&self, canvases: js_sys::Array, picked_hz: f64) -> Result<JsValue, JsValue> {
        let s = self
            .state
            .as_ref()
            .ok_or_else(|| state_error("no curve yet"))?;
        let canvases = self::canvases(&canvases, Stage::ALL.len())?;
        let f = &s.curve.frequency_hz;
        let (f0, f1) = (f[0], f[f.len() - 1]);
        let rail = s.railway.as_ref();
        // Smooth stages on CHAIN_POINTS; in railway mode the mass and load stages on
        // CHAIN_POINTS_RAIL, which resolve the lines.
        let coarse = FrequencyGrid::log_spaced(f0, f1, CHAIN_POINTS).map_err(to_js_error)?;
        let fine = FrequencyGrid::log_spaced(f0, f1, CHAIN_POINTS_RAIL).map_err(to_js_error)?;
        let series: [Vec<(f64, f64)>; 5] = core::array::from_fn(|k| {
            let stage = Stage::ALL[k];
            let grid = if rail.is_some() && stage.has_lines() {
                &fine
            } else {
                &coarse
            };
            grid.hz()
                .iter()
                .map(|&fr| (fr, value(stage, &s.model, TAU * fr)))
                .collect()
        });
        let mut series = series;
        let modes_hz = s.model.modes().undamped_hz;
        let mut stages = Vec::new();
        for (k, id) in Stage::ALL.into_iter().enumerate() {
            let (title, y_desc, explanation) = id.texts();
            let (title, explanation) = match (rail, id) {
                (Some(r), Stage::Road) => (
                    format!(
                        "Track irregularity S_yy(β), β = ω/v ({})",
                        r.track.label()
                    ),
                    "The rail's vertical irregularity spectrum (the published one-sided level halved to two-sided), read at β = ω/v; short-wavelength rail roughness is not included.".to_owned(),
                ),
                (Some(r), Stage::Mass) => (
                    format!(
                        "Train mass spectrum S_mm(β), β = ω/v: lines every v/car = {} Hz",
                        sig4(s.model.traffic().v / r.car_m)
                    ),
                    format!(
                        "Identical trains of {} cars ({} m) at random headways: the mass along the track repeats every car, so the spectrum has lines at multiples of v/{} m, shaped by the bogie and axle spacings.",
                        r.cars,
                        sig4(r.car_m),
                        sig4(r.car_m)
                    ),
                ),
                _ => (title.to_owned(), explanation.to_owned()),
            };
            let title = title.as_str();
            let mut p = Chart::new(title, "Frequency (Hz)", y_desc, (f0, f1));
            p.dpr = s.options.dpr;
            p.y_floor = 1e-10;
            p.lines.push(Line {
                label: format!("{id:?}").to_lowercase(),
                color: palette::BLUE,
                dash: Dash::Solid,
                width: 1.8,
                points: std::mem::take(&mut series[k]),
            });
            if id == Stage::Vehicle {
                for (i, m) in modes_hz.iter().enumerate() {
                    p.markers.push(Marker {
                        x: *m,
                        label: format!("f{} = {} Hz", i + 1, sig4(*m)),
                        color: palette::GREEN,
                        dash: Dash::Dotted,
                    });
                }
            }
            if picked_hz.is_finite() && picked_hz > 0.0 {
                p.markers.push(Marker {
                    x: picked_hz,
                    label: String::new(),
                    color: palette::VERMILLION,
                    dash: Dash::Dashed,
                });
            }
            let drawn = canvas::draw(&canvases[k], &p).map_err(canvas_error)?;
            let extra = if id == Stage::Vehicle {
                format!(
                    "; coupled modes at {} Hz and {} Hz marked",
                    sig4(modes_hz[0]),
                    sig4(modes_hz[1])
                )
            } else {
                String::new()
            };
            stages.push(StageJs {
                id,
                title: title.into(),
                explanation,
                aria: format!(
                    "{title} against frequency {}–{} Hz, log-log axes; values {}{extra}; picked frequency {} Hz dashed",
                    sig4(f0),
                    sig4(f1),
                    range_text(&p.lines[0].points),
                    sig4(picked_hz)
                ),
                axes: AxesJs::of(&drawn),
            });
        }
        Ok(convert::to_js(&ChainJs {
            stages,
            modes_hz,
            picked_hz,
        }))
    }

    /// Draw the eq. (6) wavenumber integrand `(2π)² |G(a,γ,ω)|² S_pp(γ,ω)` against `γ` at
    /// `f_hz` on `canvas`, with the Rayleigh wavenumbers `±ω/v_R`, the Doppler-shifted vehicle
    /// resonances `γ = (±Ω_i − ω)/v` and the roughness point `γ = −ω/v` marked. Returns
    /// `{frequency_hz, rayleigh_rad_m, marks: [{kind, gamma, label}], doppler: [{mode_hz,
    /// toward_hz, away_hz}], ratio, sentence, aria, trapezoid, label_boxes: [{text, x0, y0,
    /// x1, y1}], axes}` (the marker labels' boxes in canvas pixels, laid out in rows above
    /// the plot so that no two meet).
    ///
    /// # Errors
    /// A JS `Error` without a curve, for a frequency that is not finite and positive (or
    /// above the engine's range), or if the canvas cannot be drawn on.
    pub fn draw_integrand(&self, canvas: OffscreenCanvas, f_hz: f64) -> Result<JsValue, JsValue> {
        let s = self
            .state
            .as_ref()
            .ok_or_else(|| state_error("no curve yet"))?;
        let r = integrand(&s.model, f_hz).map_err(to_js_error)?;
        let mut p = Chart::new(
            &format!(
                "Wavenumber integrand (2π)²|G(a,γ,ω)|² S_pp(γ,ω) at f = {} Hz (eq. 6)",
                sig4(f_hz)
            ),
            "Wavenumber γ along the road (rad/m)",
            "Integrand (m³·s/rad), log scale",
            r.range,
        );
        p.x_log = false;
        p.y_floor = 1e-9;
        p.dpr = s.options.dpr;
        p.lines.push(Line {
            label: "integrand".into(),
            color: palette::BLUE,
            dash: Dash::Solid,
            width: 1.6,
            points: r.points,
        });
        for m in &r.js.marks {
            let (color, dash) = match m.kind {
                FeatureKind::Rayleigh => (palette::VERMILLION, Dash::Dashed),
                FeatureKind::Vehicle => (palette::GREEN, Dash::Dotted),
                FeatureKind::Roughness => (palette::PURPLE, Dash::Long),
            };
            p.markers.push(Marker {
                x: m.gamma,
                label: m.label.clone(),
                color,
                dash,
            });
        }
        let drawn = canvas::draw(&canvas, &p).map_err(canvas_error)?;
        let mut js = r.js;
        js.label_boxes = drawn.marker_labels.iter().flatten().cloned().collect();
        js.axes = Some(AxesJs::of(&drawn));
        Ok(convert::to_js(&js))
    }

    /// Band RMS of the shown quantity over the plotted band against distance from the road
    /// (log-log), [`DISTANCE_POINTS`] distances from 5 to 500 m, each from a curve of
    /// [`DISTANCE_FREQS`] frequencies; the validity limit `a >= u0` and the current `a` are
    /// marked. Returns `{points: [[distance_m, rms]], unit, band_hz, u0_m, a_m, aria, axes}`.
    ///
    /// # Errors
    /// A JS `Error` without a curve, or if the canvas cannot be drawn on.
    pub fn draw_distance(&self, canvas: OffscreenCanvas) -> Result<JsValue, JsValue> {
        let s = self
            .state
            .as_ref()
            .ok_or_else(|| state_error("no curve yet"))?;
        let f = &s.curve.frequency_hz;
        let band = (f[0], f[f.len() - 1]);
        let q = s.options.quantity;
        let (d0, d1) = (5.0f64, 500.0f64);
        let distances: Vec<f64> = (0..DISTANCE_POINTS)
            .map(|i| d0 * (d1 / d0).powf(i as f64 / (DISTANCE_POINTS - 1) as f64))
            .collect();
        let params = s.model.params();
        let points = groundvib_engine::spectrum::rms_vs_distance(
            &s.model,
            q,
            band.0,
            band.1,
            &distances,
            DISTANCE_FREQS,
        )
        .map_err(to_js_error)?;
        let v = params.values();
        let unit = q.unit();
        let mut p = Chart::new(
            &format!(
                "Band RMS {} ({}–{} Hz) against distance",
                q.name(),
                sig4(band.0),
                sig4(band.1)
            ),
            "Distance from the road a (m)",
            &format!("RMS ({})", unit.replace("^2", "²")),
            (d0, d1),
        );
        p.dpr = s.options.dpr;
        p.y_floor = 1e-6;
        p.lines.push(Line {
            label: "band RMS".into(),
            color: palette::BLUE,
            dash: Dash::Solid,
            width: 1.8,
            points: points.clone(),
        });
        let rail = s.railway.is_some();
        if !rail && v.u0 > d0 && v.u0 < d1 {
            p.markers.push(Marker {
                x: v.u0,
                label: format!("a = u0 = {} m: valid beyond", sig4(v.u0)),
                color: palette::VERMILLION,
                dash: Dash::Dashed,
            });
        }
        if v.a > d0 && v.a < d1 {
            p.markers.push(Marker {
                x: v.a,
                label: format!("a = {} m", sig4(v.a)),
                color: palette::GREEN,
                dash: Dash::Dotted,
            });
        }
        let drawn = canvas::draw(&canvas, &p).map_err(canvas_error)?;
        // The computed point nearest to a distance (on a log scale).
        let near = |d: f64| {
            points
                .iter()
                .copied()
                .min_by(|x, y| (x.0 / d).ln().abs().total_cmp(&(y.0 / d).ln().abs()))
                .unwrap_or((f64::NAN, f64::NAN))
        };
        let (n10, n100) = (near(10.0), near(100.0));
        let validity = if rail {
            "railway mode".to_owned()
        } else {
            format!("the model holds for a at least u0 = {} m", sig4(v.u0))
        };
        let aria = format!(
            "Band RMS {} against distance, {}–{} Hz: {} {unit} at {} m, {} {unit} at {} m; {validity}.",
            q.name(),
            sig4(band.0),
            sig4(band.1),
            sig4(n10.1),
            sig4(n10.0),
            sig4(n100.1),
            sig4(n100.0),
        );
        #[derive(Serialize)]
        struct Out<'a> {
            points: Vec<[f64; 2]>,
            unit: &'a str,
            band_hz: [f64; 2],
            u0_m: f64,
            a_m: f64,
            aria: String,
            axes: AxesJs,
        }
        Ok(convert::to_js(&Out {
            points: points.iter().map(|x| [x.0, x.1]).collect(),
            unit,
            band_hz: [band.0, band.1],
            u0_m: v.u0,
            a_m: v.a,
            aria,
            axes: AxesJs::of(&drawn),
        }))
    }

    /// One-third-octave band RMS (IEC 61260 nominal centres) of the last curve, converted to
    /// acceleration and velocity, as bars on two canvases; the velocity plot overlays the
    /// band-shaped criteria among `criteria` (ids). Returns `{rows: [{nominal_hz, centre_hz,
    /// lower_hz, upper_hz, acceleration_rms, velocity_rms, level_db, vdb}], covered_hz,
    /// covered_acceleration_rms, covered_velocity_rms, band_hz, overall_velocity_rms,
    /// overall_db, overall_vdb, criteria: [{id, label, source, shape, vdb, margin_db, at_hz,
    /// color, dash}], aria_acceleration, aria_velocity, axes_acceleration, axes_velocity}`.
    /// The velocity plot's legend stands above its plot area, covering no bar or line.
    ///
    /// # Errors
    /// A JS `Error` without a curve, when no band fits in the plotted range, or if a canvas
    /// cannot be drawn on.
    pub fn draw_bands(
        &self,
        acceleration: OffscreenCanvas,
        velocity: OffscreenCanvas,
        criteria: js_sys::Array,
    ) -> Result<JsValue, JsValue> {
        let s = self
            .state
            .as_ref()
            .ok_or_else(|| state_error("no curve yet"))?;
        let ids: Vec<String> = criteria.iter().filter_map(|x| x.as_string()).collect();
        let mut b = bands(&s.curve, &ids).map_err(to_js_error)?;
        let x_range = (b.covered_hz[0], b.covered_hz[1]);
        let mut pa = Chart::new(
            "One-third-octave band RMS acceleration",
            "Band centre frequency (Hz)",
            "RMS (m/s²)",
            x_range,
        );
        pa.dpr = s.options.dpr;
        pa.bars = Some(Bars {
            label: "band RMS".into(),
            color: palette::BLUE,
            bars: b
                .rows
                .iter()
                .map(|r| (r.lower_hz, r.upper_hz, r.acceleration_rms))
                .collect(),
            alpha: 0.55,
        });
        let drawn_a = canvas::draw(&acceleration, &pa).map_err(canvas_error)?;
        let mut pv = Chart::new(
            "One-third-octave band RMS velocity, with criteria",
            "Band centre frequency (Hz)",
            "RMS (m/s)",
            x_range,
        );
        pv.dpr = s.options.dpr;
        pv.legend = Legend::Above;
        pv.bars = Some(Bars {
            label: "band RMS velocity".into(),
            color: palette::SKY,
            bars: b
                .rows
                .iter()
                .map(|r| (r.lower_hz, r.upper_hz, r.velocity_rms))
                .collect(),
            alpha: 0.55,
        });
        let mut k = 0;
        for c in ids.iter().filter_map(|id| Criterion::by_id(id)) {
            if c.shape == Shape::Overall {
                continue;
            }
            let (color, dash) = CRITERION_STYLE[k % CRITERION_STYLE.len()];
            k += 1;
            let mut points = Vec::new();
            for r in &b.rows {
                if let Some(l) = c.band_velocity_m_s(r.centre_hz) {
                    points.push((r.lower_hz, l));
                    points.push((r.upper_hz, l));
                }
            }
            pv.lines.push(Line {
                label: c.label.into(),
                color,
                dash,
                width: 1.6,
                points,
            });
        }
        let drawn_v = canvas::draw(&velocity, &pv).map_err(canvas_error)?;
        b.axes_acceleration = Some(AxesJs::of(&drawn_a));
        b.axes_velocity = Some(AxesJs::of(&drawn_v));
        Ok(convert::to_js(&b))
    }
}

struct Integrand {
    js: IntegrandJs,
    points: Vec<(f64, f64)>,
    range: (f64, f64),
}

fn integrand(model: &Model, f_hz: f64) -> Result<Integrand, Error> {
    check_picked_hz(f_hz)?;
    let w = TAU * f_hz;
    let v = model.traffic().v;
    let v_r = model.halfspace().v_r;
    let (k, _alpha) = model.halfspace().wavenumber(w);
    let (_features, big_gamma) = model.features(w);
    let mut marks = vec![
        MarkJs {
            kind: FeatureKind::Rayleigh,
            gamma: -k,
            label: "−ω/v_R".into(),
        },
        MarkJs {
            kind: FeatureKind::Rayleigh,
            gamma: k,
            label: "+ω/v_R".into(),
        },
    ];
    for (i, m) in model.modes().damped.iter().enumerate() {
        for (sign, name) in [(1.0, "+"), (-1.0, "−")] {
            marks.push(MarkJs {
                kind: FeatureKind::Vehicle,
                gamma: (sign * m.damped_rad_s - w) / v,
                label: format!("({name}Ω{} − ω)/v", i + 1),
            });
        }
    }
    marks.push(MarkJs {
        kind: FeatureKind::Roughness,
        gamma: -w / v,
        label: "−ω/v".into(),
    });
    let reach = marks
        .iter()
        .map(|m| m.gamma.abs())
        .fold(k, f64::max)
        .max(1e-9);
    let half = (1.2 * reach).min(big_gamma.max(2.0 * k));
    let range = (-half, half);
    marks.retain(|m| m.gamma > range.0 && m.gamma < range.1);
    let mut gammas: Vec<f64> = (0..INTEGRAND_POINTS)
        .map(|i| range.0 + (range.1 - range.0) * i as f64 / (INTEGRAND_POINTS - 1) as f64)
        .collect();
    // Resolve the narrow peaks: points around each mark, on a geometric ladder of offsets.
    let step = (range.1 - range.0) / INTEGRAND_POINTS as f64;
    for m in &marks {
        for j in 0..24 {
            let d = step * 1.5f64.powi(-j);
            gammas.push(m.gamma - d);
            gammas.push(m.gamma + d);
        }
    }
    gammas.retain(|g| *g >= range.0 && *g <= range.1);
    gammas.sort_by(f64::total_cmp);
    gammas.dedup();
    let points: Vec<(f64, f64)> = gammas
        .iter()
        .map(|&g| (g, model.wavenumber_integrand(g, w)))
        .filter(|p| p.1.is_finite())
        .collect();
    let trapezoid = points
        .windows(2)
        .map(|p| 0.5 * (p[0].1 + p[1].1) * (p[1].0 - p[0].0))
        .sum();
    let ratio = v / v_r;
    let doppler: Vec<DopplerJs> = model
        .modes()
        .undamped_hz
        .iter()
        .map(|&f| DopplerJs {
            mode_hz: f,
            toward_hz: f / (1.0 + ratio),
            away_hz: f / (1.0 - ratio).abs().max(1e-12),
        })
        .collect();
    let split: Vec<String> = doppler
        .iter()
        .map(|d| {
            format!(
                "the {} Hz mode at {} Hz and {} Hz",
                sig4(d.mode_hz),
                sig4(d.toward_hz),
                sig4(d.away_hz)
            )
        })
        .collect();
    let supersonic = if ratio >= 1.0 {
        " (here v ≥ v_R: the vehicles outrun the Rayleigh wave and the 1 − v/v_R branch is taken in magnitude)"
    } else {
        ""
    };
    let sentence = format!(
        "A vehicle mode Ω rides with the load: in the integrand it sits at γ = (±Ω − ω)/v, and it reaches the ground strongly where that line meets a Rayleigh peak γ = ±ω/v_R, i.e. at the Doppler-split frequencies ω = Ω/(1 ± v/v_R). Here v/v_R = {}{supersonic}: {}.",
        sig4(ratio),
        split.join("; ")
    );
    let aria = format!(
        "Wavenumber integrand against γ from {} to {} rad/m at f = {} Hz, log vertical axis; Rayleigh wavenumbers ±{} rad/m, {} vehicle-resonance lines and the roughness point at {} rad/m marked",
        sig4(range.0),
        sig4(range.1),
        sig4(f_hz),
        sig4(k),
        marks.iter().filter(|m| m.kind == FeatureKind::Vehicle).count(),
        sig4(-w / v)
    );
    Ok(Integrand {
        js: IntegrandJs {
            frequency_hz: f_hz,
            rayleigh_rad_m: k,
            marks,
            doppler,
            ratio,
            sentence,
            aria,
            trapezoid,
            label_boxes: Vec::new(),
            axes: None,
        },
        points,
        range,
    })
}

fn bands(curve: &Curve, ids: &[String]) -> Result<BandsJs, Error> {
    let acc = curve.converted(Quantity::Acceleration, Convention::OneSidedHz);
    let vel = curve.converted(Quantity::Velocity, Convention::OneSidedHz);
    let ba = curve_band_rms(&acc);
    let bv = curve_band_rms(&vel);
    if ba.is_empty() {
        return Err(Error::InvalidFrequencies {
            message: "no one-third-octave band fits in the plotted frequency range".into(),
        });
    }
    let rows: Vec<BandRowJs> = ba
        .iter()
        .zip(&bv)
        .map(|(a, v)| BandRowJs {
            nominal_hz: a.band.nominal_hz,
            centre_hz: a.band.centre_hz,
            lower_hz: a.band.lower_hz,
            upper_hz: a.band.upper_hz,
            acceleration_rms: a.rms,
            velocity_rms: v.rms,
            level_db: velocity_level_db(v.rms, V_REF_ISO_M_S),
            vdb: velocity_level_db(v.rms, V_REF_VDB_M_S),
        })
        .collect();
    let covered_hz = [rows[0].lower_hz, rows[rows.len() - 1].upper_hz];
    let f = &curve.frequency_hz;
    let band_hz = [f[0], f[f.len() - 1]];
    let overall = vel.band_rms(band_hz[0], band_hz[1]);
    let overall_vdb = velocity_level_db(overall, V_REF_VDB_M_S);
    let mut results = Vec::new();
    let mut k = 0;
    for c in ids.iter().filter_map(|id| Criterion::by_id(id)) {
        let margin = criterion_margin(c, &bv, overall);
        let style = if c.shape == Shape::Overall {
            None
        } else {
            let st = CRITERION_STYLE[k % CRITERION_STYLE.len()];
            k += 1;
            Some(st)
        };
        results.push(CriterionResultJs {
            id: c.id,
            label: c.label,
            source: c.source,
            shape: c.shape,
            vdb: c.vdb,
            margin_db: margin.margin_db,
            at_hz: margin.worst_band_hz,
            color: style.map_or_else(String::new, |s| hex(s.0)),
            dash: style.map(|s| s.1.into()),
        });
    }
    let describe = |name: &str, unit: &str, pick: &dyn Fn(&BandRowJs) -> f64| {
        let max = rows
            .iter()
            .max_by(|a, b| pick(a).total_cmp(&pick(b)))
            .map(|r| (r.nominal_hz, pick(r)));
        format!(
            "Bar chart of one-third-octave band RMS {name}, {} bands from {} to {} Hz, log-log axes; largest {} {unit} in the {} Hz band",
            rows.len(),
            sig4(rows[0].nominal_hz),
            sig4(rows[rows.len() - 1].nominal_hz),
            sig4(max.map_or(0.0, |m| m.1)),
            sig4(max.map_or(0.0, |m| m.0)),
        )
    };
    let aria_acceleration = describe("acceleration", "m/s²", &|r| r.acceleration_rms);
    let mut aria_velocity = describe("velocity", "m/s", &|r| r.velocity_rms);
    let drawn: Vec<&str> = results
        .iter()
        .filter(|r| r.shape != Shape::Overall)
        .map(|r| r.label)
        .collect();
    if !drawn.is_empty() {
        aria_velocity.push_str(&format!("; criteria drawn: {}", drawn.join(", ")));
    }
    Ok(BandsJs {
        covered_acceleration_rms: acc.band_rms(covered_hz[0], covered_hz[1]),
        covered_velocity_rms: vel.band_rms(covered_hz[0], covered_hz[1]),
        rows,
        covered_hz,
        band_hz,
        overall_velocity_rms: overall,
        overall_db: velocity_level_db(overall, V_REF_ISO_M_S),
        overall_vdb,
        criteria: results,
        aria_acceleration,
        aria_velocity,
        axes_acceleration: None,
        axes_velocity: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use groundvib_engine::{Method, Params};

    fn paper_curve(q: Quantity, c: Convention) -> (Model, Curve) {
        let m = Model::new(&Params::paper());
        let g = FrequencyGrid::log_spaced(0.5, 100.0, 256).unwrap();
        let curve = m.curve(&g, q, c, Method::ClosedForm);
        (m, curve)
    }

    #[test]
    fn bands_do_not_depend_on_the_plotted_quantity_or_convention() {
        let (_, a) = paper_curve(Quantity::Acceleration, Convention::OneSidedHz);
        let (_, d) = paper_curve(Quantity::Displacement, Convention::TwoSidedRad);
        let ids = vec!["fta-cat1".to_string(), "vc-a".to_string()];
        let (ba, bd) = (bands(&a, &ids).unwrap(), bands(&d, &ids).unwrap());
        assert_eq!(ba.rows.len(), bd.rows.len());
        for (x, y) in ba.rows.iter().zip(&bd.rows) {
            assert!((x.velocity_rms / y.velocity_rms - 1.0).abs() < 1e-9);
            assert!((x.vdb - 20.0 * (x.velocity_rms / 2.54e-8).log10()).abs() < 1e-9);
        }
        // the bands add up to the RMS over their union
        let sum: f64 = ba.rows.iter().map(|r| r.acceleration_rms.powi(2)).sum();
        assert!((sum.sqrt() / ba.covered_acceleration_rms - 1.0).abs() < 1e-9);
        assert_eq!(ba.criteria.len(), 2);
        assert!(ba.criteria[0].at_hz.is_none() && ba.criteria[1].at_hz.is_some());
        assert!((ba.criteria[0].margin_db - (ba.overall_vdb - 65.0)).abs() < 1e-12);
    }

    #[test]
    fn integrand_marks_the_rayleigh_and_doppler_features() {
        let (m, _) = paper_curve(Quantity::Acceleration, Convention::OneSidedHz);
        let r = integrand(&m, 8.0).unwrap();
        let k = TAU * 8.0 / 180.38;
        assert!((r.js.rayleigh_rad_m - k).abs() < 1e-12);
        assert!(r.js.marks.iter().any(|x| x.kind == FeatureKind::Roughness));
        assert_eq!(
            r.js.marks
                .iter()
                .filter(|x| x.kind == FeatureKind::Rayleigh)
                .count(),
            2
        );
        let d = &r.js.doppler[0];
        assert!((d.toward_hz * (1.0 + 30.0 / 180.38) - d.mode_hz).abs() < 1e-9);
        assert!(r.points.len() > INTEGRAND_POINTS && r.js.trapezoid > 0.0);
        // the integral of the integrand is the two-sided displacement PSD (roughly, by trapezoids)
        let s = m.ground_displacement_psd(TAU * 8.0).value;
        assert!(
            (r.js.trapezoid / s - 1.0).abs() < 0.3,
            "{} vs {s}",
            r.js.trapezoid
        );
        assert!(integrand(&m, 0.0).is_err() && integrand(&m, f64::NAN).is_err());
    }

    #[test]
    fn csv_has_a_header_and_one_row_per_sample() {
        let mut x = vec![0.0; 16];
        x[1] = -1e-3;
        let r = Record::new(x, 4.0).unwrap();
        let csv = record_csv(&r, Quantity::Acceleration);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "time_s,acceleration [m/s^2]");
        assert_eq!(lines.len(), 17);
        assert_eq!(lines[2], "0.25,-1e-3");
        let back: f64 = lines[2].split(',').nth(1).unwrap().parse().unwrap();
        assert_eq!(back, -1e-3);
    }
}
