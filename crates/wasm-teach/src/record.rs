//! The record panel: a random record synthesised from the curve, its Welch PSD, CSV and
//! samples.

use groundvib_chart::palette;
use groundvib_chart::{Chart, Dash, Line};
use groundvib_engine::assess::peaks::synthesis_lines;
use groundvib_engine::assess::synthesis::{curve_psd, from_curve};
use groundvib_engine::format::sig4;
use groundvib_engine::measured::analysis::{welch, Record, WelchOptions, MIN_SEGMENT};
use groundvib_engine::model::simulation::chi2_ratio_band;
use groundvib_engine::spectrum::Curve;
use groundvib_engine::Quantity;
use groundvib_wasm_shared::canvas;
use groundvib_wasm_shared::convert::{self, canvas_error, option_error, to_js_error};
use groundvib_wasm_shared::limits::MAX_RECORD_SAMPLES;
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::OffscreenCanvas;

use crate::{Synth, Teach};

/// Seconds of a record plotted.
const RECORD_PLOT_S: f64 = 5.0;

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
    /// The Welch estimate's equivalent degrees of freedom (engine `welch_dof`).
    welch_dof: f64,
    /// Its 95 % band of `G/E[G]`, `[lo, hi]` (engine `chi2_ratio_band`).
    welch_band: [f64; 2],
    /// Its resolution `fs/L`, Hz.
    resolution_hz: f64,
    /// Where the estimate's lowest bins leave the band about the curve: the highest of the
    /// lowest consecutive bins outside it (leakage from the larger content below), or `None`.
    leaves_below_hz: Option<f64>,
    aria: String,
}

/// A Welch estimate's band for the main plot's `record.band`: `G/E[G]` within `[lo, hi]`
/// with probability 0.95, `dof` equivalent degrees of freedom, resolution `fs/L` in Hz.
#[derive(Serialize, Clone, Copy)]
pub(crate) struct RecordBandJs {
    lo: f64,
    hi: f64,
    dof: f64,
    resolution_hz: f64,
}

/// The confidence of the Welch estimate's band on the main plot.
const WELCH_BAND_LEVEL: f64 = 0.95;

/// The lowest consecutive bins of the estimate `(f, G)` (from the first bin above 0 Hz and
/// inside the curve's band) that fall outside `[lo, hi]` times the curve: the highest such
/// frequency, or `None` when the first bin is inside.
fn leaves_below(curve: &Curve, f: &[f64], g: &[f64], (lo, hi): (f64, f64)) -> Option<f64> {
    let cf = &curve.frequency_hz;
    let (f0, f1) = (cf[0], cf[cf.len() - 1]);
    let mut last = None;
    for (&x, &y) in f.iter().zip(g).filter(|(x, _)| **x >= f0 && **x <= f1) {
        let i = cf.partition_point(|&c| c < x).clamp(1, cf.len() - 1);
        let t = ((x / cf[i - 1]).ln() / (cf[i] / cf[i - 1]).ln()).clamp(0.0, 1.0);
        let (a, b) = (curve.psd[i - 1], curve.psd[i]);
        let theory = if a > 0.0 && b > 0.0 {
            (a.ln() + t * (b / a).ln()).exp()
        } else {
            a + t * (b - a)
        };
        if theory > 0.0 && (y / theory < lo || y / theory > hi) {
            last = Some(x);
        } else {
            break;
        }
    }
    last
}

#[wasm_bindgen]
impl Teach {
    /// A random record of `duration_s × sample_rate_hz` samples (rounded up to even) whose
    /// one-sided PSD is the state's curve (engine `from_curve`, seeded), its Welch PSD (Hann,
    /// `segment`-sample segments, or 1024 clamped to the record for `segment` 0; half
    /// overlap) with its 95 % χ² band kept for the plot overlay ([`Teach::record_welch`]),
    /// and its first seconds drawn on `canvas`. Returns `{samples, sample_rate_hz,
    /// duration_s, seed, quantity, unit, rms, expected_rms, nyquist_hz, cut, welch_segment,
    /// welch_averages, welch_dof, welch_band, resolution_hz, leaves_below_hz, aria}`.
    ///
    /// # Errors
    /// A JS `Error` without a state, for a seed that is not a whole number in `0..=2^53`, a
    /// non-positive duration or rate, a record longer than `MAX_RECORD_SAMPLES`, a segment
    /// (`synth.segment`) that is not 0 or a whole number from `MIN_SEGMENT` to the record's
    /// length, or if the canvas cannot be drawn on.
    pub fn synthesize(
        &mut self,
        seed: f64,
        duration_s: f64,
        sample_rate_hz: f64,
        segment: f64,
        canvas: OffscreenCanvas,
    ) -> Result<JsValue, JsValue> {
        let s = self.state()?;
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
        if !(segment == 0.0
            || (segment.fract() == 0.0 && segment >= MIN_SEGMENT as f64 && segment <= n as f64))
        {
            return Err(bad(
                "synth.segment",
                format!(
                    "Welch segment {segment} samples: a whole number from {MIN_SEGMENT} to the record's {n} samples (or 0 for 1024)"
                ),
            ));
        }
        let record = from_curve(&s.curve, sample_rate_hz, n, seed).map_err(to_js_error)?;
        let options = WelchOptions {
            segment: (segment > 0.0).then_some(segment as usize),
            ..WelchOptions::default()
        };
        let spectrum = welch(&record, &options).map_err(to_js_error)?;
        let band = chi2_ratio_band(spectrum.dof, WELCH_BAND_LEVEL);
        let resolution_hz = sample_rate_hz / spectrum.segment as f64;
        let leaves_below_hz = leaves_below(&s.curve, &spectrum.frequency_hz, &spectrum.psd, band);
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
            welch_dof: spectrum.dof,
            welch_band: [band.0, band.1],
            resolution_hz,
            leaves_below_hz,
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
            band: RecordBandJs {
                lo: band.0,
                hi: band.1,
                dof: spectrum.dof,
                resolution_hz,
            },
            lines,
        });
        Ok(convert::to_js(&out))
    }

    /// The last record's Welch PSD for the main plot's overlay: `{frequency_hz, psd,
    /// quantity, seed, band: {lo, hi, dof, resolution_hz}}` (one-sided per Hz, in the
    /// record's quantity; the band's ratios about the theory), or `null` without a record.
    pub fn record_welch(&self) -> JsValue {
        #[derive(Serialize)]
        struct Out<'a> {
            frequency_hz: &'a [f64],
            psd: &'a [f64],
            quantity: &'static str,
            seed: u64,
            band: RecordBandJs,
        }
        self.synth.as_ref().map_or(JsValue::NULL, |s| {
            convert::to_js(&Out {
                frequency_hz: &s.welch_hz,
                psd: &s.welch_psd,
                quantity: s.quantity.name(),
                seed: s.seed,
                band: s.band,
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
    /// (web/share/wav.js): `{samples: Float64Array, sample_rate_hz}`, or `null` without a record.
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

#[cfg(test)]
mod tests {
    use super::*;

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
