//! The peaks panel: the last record's maxima and up-crossings beside the predictions.

use groundvib_chart::palette;
use groundvib_chart::{Bars, Chart, Dash, Legend, Line};
use groundvib_engine::assess::peaks::{count_record, peak_density_of, SampledRates};
use groundvib_engine::assess::stats::{Moments, TimeStats};
use groundvib_engine::format::sig4;
use groundvib_wasm_shared::canvas;
use groundvib_wasm_shared::convert::{self, canvas_error, option_error, state_error, to_js_error};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::OffscreenCanvas;

use crate::{AxesJs, Teach};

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

/// What a Gaussian process with the moments `m` predicts, with the rates `sampled` expected
/// in its samples and Davenport's largest values over `duration_s`.
fn predicted(m: &Moments, sampled: &SampledRates, duration_s: f64) -> PredictedJs {
    let tau = std::f64::consts::TAU;
    let sigma = m.m0.sqrt();
    let alpha = m.m2 / (m.m0 * m.m4).sqrt();
    let stats = TimeStats::new(m, duration_s).ok();
    let abs = stats.as_ref().map(TimeStats::expected_abs_max);
    PredictedJs {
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
    }
}

/// The histogram of the heights `maxima`, normalised to a density (count / (N × bin width)),
/// over a range reaching at least `−σ/2` and `3σ`: `(lo, hi, bins, [lo, hi, density] per bin)`.
fn histogram(maxima: &[f64], sigma: f64) -> (f64, f64, usize, Vec<[f64; 3]>) {
    let lo = maxima.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = maxima.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = (lo.min(-0.5 * sigma), hi.max(3.0 * sigma));
    let nbins = ((maxima.len() as f64).sqrt().round() as usize).clamp(PEAK_BINS.0, PEAK_BINS.1);
    let width = (hi - lo) / nbins as f64;
    let mut counts = vec![0usize; nbins];
    for h in maxima {
        let k = (((h - lo) / width) as usize).min(nbins - 1);
        counts[k] += 1;
    }
    let total = maxima.len() as f64;
    let bins: Vec<[f64; 3]> = counts
        .iter()
        .enumerate()
        .map(|(k, &n)| {
            let a = lo + k as f64 * width;
            [a, a + width, n as f64 / (total * width)]
        })
        .collect();
    (lo, hi, nbins, bins)
}

#[wasm_bindgen]
impl Teach {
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
        let sigma = m.m0.sqrt();
        let alpha = m.m2 / (m.m0 * m.m4).sqrt();
        let predicted = predicted(&m, &sampled, c.duration_s);
        let (lo, hi, nbins, bins) = histogram(&c.maxima, sigma);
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
}
