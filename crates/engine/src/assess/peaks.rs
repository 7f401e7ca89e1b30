//! A sampled record's own maxima and up-crossings, beside what theory predicts for a
//! stationary Gaussian process of the same PSD (issue 14).
//!
//! * [`count_record`]: on samples `x_i` every `dt` seconds, the zero (mean-level)
//!   up-crossings, the local maxima and their heights, the RMS and the largest values.
//! * [`peak_density`]: the density of the heights of the maxima of a Gaussian process of
//!   irregularity factor `α = m2/√(m0 m4)`, by Rice (1944–45) and Cartwright &
//!   Longuet-Higgins (1956); Rayleigh for `α → 1`, Gaussian for `α → 0`.
//! * [`synthesis_lines`] and [`SampledRates`]: the spectral moments of the lines of
//!   [`crate::assess::synthesis::synthesize`] (the record's own spectrum, not an integral of the
//!   curve) and the rates expected in the *sampled* record, which misses maxima closer
//!   together than one step.
//!
//! All rates are in Hz (per second), heights in the record's unit.

use crate::assess::stats::Moments;
use crate::error::Error;

const TAU: f64 = core::f64::consts::TAU;

/// What [`count_record`] counts on a record.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordCounts {
    /// Samples counted.
    pub samples: usize,
    /// The record's duration `n dt`, s.
    pub duration_s: f64,
    /// Up-crossings of zero: `x_{i−1} < 0 ≤ x_i`.
    pub zero_upcrossings: usize,
    /// Heights of the local maxima `x_{i−1} < x_i ≥ x_{i+1}` (interior samples; a flat top
    /// counts once, at its first sample), in the record's order.
    pub maxima: Vec<f64>,
    /// `√(Σ x_i² / n)`, the RMS about zero.
    pub rms: f64,
    /// The largest sample `max x_i`.
    pub largest: f64,
    /// The largest magnitude `max |x_i|`.
    pub largest_abs: f64,
}

impl RecordCounts {
    /// Zero up-crossings per second.
    pub fn upcrossing_rate_hz(&self) -> f64 {
        self.zero_upcrossings as f64 / self.duration_s
    }

    /// Local maxima per second.
    pub fn maxima_rate_hz(&self) -> f64 {
        self.maxima.len() as f64 / self.duration_s
    }
}

/// Count the zero up-crossings and the local maxima of samples `x` taken every `dt_s`
/// seconds, with the RMS (about zero) and the largest value and magnitude. The level is
/// zero, the mean of a record from [`crate::assess::synthesis`] (whose DC term is zero).
///
/// # Errors
/// [`Error::InvalidRecord`] for fewer than 3 samples, a non-finite sample, or a step that is
/// not finite and positive.
///
/// ```
/// use groundvib_engine::assess::peaks::count_record;
/// // Two periods of a sine, 16 samples per period, started just after a maximum's phase.
/// let x: Vec<f64> = (0..32).map(|i| (std::f64::consts::TAU * (i as f64 + 0.3) / 16.0).sin()).collect();
/// let c = count_record(&x, 1.0 / 16.0).unwrap();
/// assert_eq!(c.maxima.len(), 2);
/// assert_eq!(c.zero_upcrossings, 1); // the first one would be before the first sample
/// ```
pub fn count_record(x: &[f64], dt_s: f64) -> Result<RecordCounts, Error> {
    if x.len() < 3 {
        return Err(Error::InvalidRecord {
            message: format!("counting maxima: {} samples, expected at least 3", x.len()),
        });
    }
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(Error::InvalidRecord {
            message: format!("counting maxima: time step {dt_s} s must be finite and > 0"),
        });
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(Error::InvalidRecord {
            message: format!("counting maxima: sample {i} is {}", x[i]),
        });
    }
    let zero_upcrossings = x.windows(2).filter(|w| w[0] < 0.0 && w[1] >= 0.0).count();
    let maxima = x
        .windows(3)
        .filter(|w| w[0] < w[1] && w[1] >= w[2])
        .map(|w| w[1])
        .collect();
    let rms = (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
    Ok(RecordCounts {
        samples: x.len(),
        duration_s: x.len() as f64 * dt_s,
        zero_upcrossings,
        maxima,
        rms,
        largest: x.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        largest_abs: x.iter().fold(0.0, |m, v| m.max(v.abs())),
    })
}

/// The complementary error function, `erfc(x) = (2/√π) ∫_x^∞ e^{−t²} dt`, by the Chebyshev
/// fit of W. H. Press et al., *Numerical Recipes*, 2nd ed. 1992, §6.2 (`erfcc`): fractional
/// error below 1.2 × 10⁻⁷ everywhere.
pub fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

/// The standard normal distribution function `Φ(x) = erfc(−x/√2)/2`.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x / core::f64::consts::SQRT_2)
}

/// The density of the height of a maximum of a stationary Gaussian process of zero mean,
/// in standard units `η = x/σ`, for the irregularity factor `α = m2/√(m0 m4)` (the ratio of
/// zero up-crossings to maxima, `0 ≤ α ≤ 1`); D. E. Cartwright & M. S. Longuet-Higgins,
/// "The statistical distribution of the maxima of a random function", *Proc. R. Soc. Lond.
/// A* 237 (1956) 212–232 (their distribution of the maxima, which extends S. O. Rice's, *Bell Syst. Tech. J.*
/// 23–24, 1944–45),
/// written with `ε = √(1 − α²)`:
///
/// `p(η) = (ε/√(2π)) exp(−η²/(2ε²)) + α η exp(−η²/2) Φ(αη/ε)`.
///
/// For `α = 1` (narrow band) it is Rayleigh's `η exp(−η²/2)` for `η ≥ 0` (0 below); for
/// `α = 0` the standard Gaussian. `α` outside `[0, 1]` is clamped to it; a non-finite `α` or
/// `η` gives NaN. Multiply by `1/σ` (and take `η = x/σ`) for the density in the unit of `x`
/// ([`peak_density_of`]).
///
/// ```
/// use groundvib_engine::assess::peaks::peak_density;
/// let rayleigh = |x: f64| x * (-x * x / 2.0).exp();
/// assert!((peak_density(1.3, 1.0) - rayleigh(1.3)).abs() < 1e-15);
/// assert_eq!(peak_density(-0.5, 1.0), 0.0);
/// ```
pub fn peak_density(eta: f64, alpha: f64) -> f64 {
    if !(eta.is_finite() && alpha.is_finite()) {
        return f64::NAN;
    }
    let a = alpha.clamp(0.0, 1.0);
    let eps = (1.0 - a * a).max(0.0).sqrt();
    let rice = a * eta * (-eta * eta / 2.0).exp();
    if eps == 0.0 {
        return if eta >= 0.0 { rice } else { 0.0 };
    }
    let gauss = eps / (TAU.sqrt()) * (-eta * eta / (2.0 * eps * eps)).exp();
    gauss + rice * normal_cdf(a * eta / eps)
}

/// [`peak_density`] in the unit of the record: the density of a maximum's height `x` for a
/// process of RMS `sigma > 0`, `p(x/σ)/σ` (per unit of `x`).
pub fn peak_density_of(x: f64, sigma: f64, alpha: f64) -> f64 {
    peak_density(x / sigma, alpha) / sigma
}

/// The spectral lines of [`crate::assess::synthesis::synthesize`] of `n` samples at `sample_rate_hz`
/// with the one-sided PSD `psd`: their moments `m_k = Σ (2πf_j)^k G(f_j) Δf` (the record's
/// own spectrum: the curve up to the Nyquist frequency, as a sum over the lines) and the
/// correlation coefficients `ρ1, ρ2` of samples one and two steps apart,
/// `ρ_l = Σ G(f_j) Δf cos(2π f_j l/f_s) / m0` (Wiener–Khinchin for the sum of cosines).
/// Negative or non-finite PSD values count as zero, as in the synthesis.
pub fn synthesis_lines(
    psd: impl Fn(f64) -> f64,
    sample_rate_hz: f64,
    n: usize,
) -> (Moments, SampledRates) {
    let df = sample_rate_hz / n as f64;
    let (mut m, mut r1, mut r2) = ([0.0f64; 4], 0.0, 0.0);
    for k in 1..n / 2 {
        let f = k as f64 * df;
        let g = psd(f);
        if !(g.is_finite() && g > 0.0) {
            continue;
        }
        let p = g * df;
        let w = TAU * f;
        m[0] += p;
        m[1] += p * w;
        m[2] += p * w * w;
        m[3] += p * w.powi(4);
        let phase = TAU * k as f64 / n as f64;
        r1 += p * phase.cos();
        r2 += p * (2.0 * phase).cos();
    }
    let moments = Moments {
        m0: m[0],
        m1: m[1],
        m2: m[2],
        m4: m[3],
        band_hz: (df, (n / 2 - 1) as f64 * df),
    };
    let (rho1, rho2) = if m[0] > 0.0 {
        (r1 / m[0], r2 / m[0])
    } else {
        (f64::NAN, f64::NAN)
    };
    (moments, SampledRates::new(rho1, rho2, sample_rate_hz))
}

/// The rates expected in a *sampled* stationary Gaussian sequence of zero mean whose samples
/// one and two steps apart have correlation coefficients `ρ1` and `ρ2`: exact for the
/// counting rules of [`count_record`], by the orthant probability of two correlated standard
/// Gaussians of correlation `r`, `P(U > 0, V > 0) = 1/4 + arcsin(r)/(2π)` (W. F. Sheppard,
/// *Phil. Trans. R. Soc. A* 192, 1899):
///
/// * an up-crossing between two samples: `P(x_{i−1} < 0 < x_i) = 1/4 − arcsin(ρ1)/(2π)`;
/// * a maximum at a sample: with `d1 = x_i − x_{i−1}`, `d2 = x_i − x_{i+1}` of correlation
///   `r = (1 − 2ρ1 + ρ2)/(2(1 − ρ1))`, `P(d1 > 0, d2 > 0) = 1/4 + arcsin(r)/(2π)`.
///
/// Per second: the probabilities times `f_s`. As `f_s → ∞` they tend to Rice's
/// `(1/2π)√(m2/m0)` and `(1/2π)√(m4/m2)`; at a finite rate the samples miss the maxima
/// closer together than about one step, and so count fewer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledRates {
    /// Up-crossings of zero per second expected in the samples.
    pub upcrossing_rate_hz: f64,
    /// Local maxima per second expected in the samples.
    pub maxima_rate_hz: f64,
}

impl SampledRates {
    /// The rates for correlation coefficients `rho1`, `rho2` at `sample_rate_hz` (NaN for
    /// `ρ1 ≥ 1`, a record with no variation between samples).
    pub fn new(rho1: f64, rho2: f64, sample_rate_hz: f64) -> Self {
        let orthant = |r: f64| 0.25 + r.clamp(-1.0, 1.0).asin() / TAU;
        let up = orthant(-rho1);
        let r = (1.0 - 2.0 * rho1 + rho2) / (2.0 * (1.0 - rho1));
        let max = if rho1 < 1.0 { orthant(r) } else { f64::NAN };
        Self {
            upcrossing_rate_hz: up * sample_rate_hz,
            maxima_rate_hz: max * sample_rate_hz,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assess::stats::TimeStats;
    use crate::assess::synthesis::synthesize;
    use crate::tolerances::{
        TEST_COUNT_STANDARD_ERRORS, TEST_PEAK_DENSITY_ABS, TEST_RECORD_STAT_REL,
    };

    /// Composite Simpson's rule on `[a, b]` with `n` (even) intervals: independent of the
    /// engine's adaptive quadrature.
    fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
        let h = (b - a) / n as f64;
        let s: f64 = (1..n)
            .map(|i| f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
            .sum();
        (f(a) + f(b) + s) * h / 3.0
    }

    #[test]
    fn a_sine_has_one_upcrossing_and_one_maximum_per_period() {
        let per = 20;
        let periods = 50;
        let x: Vec<f64> = (0..per * periods)
            .map(|i| (TAU * (i as f64 + 0.37) / per as f64).sin())
            .collect();
        let c = count_record(&x, 0.01).unwrap();
        assert_eq!(c.maxima.len(), periods);
        // the first up-crossing lies before the first sample
        assert_eq!(c.zero_upcrossings, periods - 1);
        assert!((c.duration_s - 10.0).abs() < 1e-12);
        assert!((c.rms - 0.5f64.sqrt()).abs() < 1e-3);
        assert!(c.largest <= 1.0 && c.largest > 0.98 && c.largest_abs >= c.largest);
        for h in &c.maxima {
            assert!(*h > 0.98);
        }
    }

    #[test]
    fn hand_made_signals_count_as_the_rules_say() {
        // a flat top counts once; a crossing onto zero counts
        let c = count_record(&[-1.0, 0.0, 2.0, 2.0, 1.0, -3.0, 0.5, -0.5], 0.5).unwrap();
        assert_eq!(c.maxima, vec![2.0, 0.5]);
        assert_eq!(c.zero_upcrossings, 2);
        assert_eq!(c.largest, 2.0);
        assert_eq!(c.largest_abs, 3.0);
        assert!((c.upcrossing_rate_hz() - 0.5).abs() < 1e-12);
        assert!(count_record(&[1.0, 2.0], 0.1).is_err());
        assert!(count_record(&[1.0, 2.0, 1.0], 0.0).is_err());
        assert!(count_record(&[1.0, f64::NAN, 1.0], 0.1).is_err());
    }

    #[test]
    fn the_peak_density_integrates_to_one_and_has_its_limits() {
        for alpha in [0.0, 0.05, 0.3, 0.6, 0.9, 0.99, 1.0] {
            let total = simpson(|x| peak_density(x, alpha), -12.0, 12.0, 24_000);
            assert!(
                (total - 1.0).abs() < TEST_PEAK_DENSITY_ABS,
                "α = {alpha}: ∫ = {total}"
            );
        }
        let gauss = |x: f64| (-x * x / 2.0).exp() / TAU.sqrt();
        let rayleigh = |x: f64| {
            if x >= 0.0 {
                x * (-x * x / 2.0).exp()
            } else {
                0.0
            }
        };
        for x in [-3.0, -1.0, 0.0, 0.4, 1.0, 2.5, 4.0] {
            assert!((peak_density(x, 1.0) - rayleigh(x)).abs() < 1e-15);
            assert!((peak_density(x, 0.0) - gauss(x)).abs() < 1e-15);
            // near the limits, near the limit forms
            assert!((peak_density(x, 1e-6) - gauss(x)).abs() < 1e-6);
            assert!((peak_density(x, 1.0 - 1e-14) - rayleigh(x)).abs() < TEST_PEAK_DENSITY_ABS);
        }
        // in the unit of x
        let s = 2.0e-3;
        assert!((peak_density_of(3e-3, s, 1.0) - rayleigh(1.5) / s).abs() < 1e-9);
        assert!(peak_density(f64::NAN, 0.5).is_nan());
    }

    #[test]
    fn erfc_matches_known_values() {
        // Abramowitz & Stegun table 7.1
        for (x, v) in [
            (0.0, 1.0),
            (0.5, 0.479_500_122),
            (1.0, 0.157_299_207),
            (2.0, 0.004_677_735),
        ] {
            assert!((erfc(x) / v - 1.0).abs() < 2e-7, "erfc({x}) = {}", erfc(x));
            assert!((erfc(-x) - (2.0 - v)).abs() < 2e-7);
        }
        assert!((normal_cdf(1.959_964) - 0.975).abs() < 1e-7);
    }

    /// A long seeded record of a broad band (1–20 Hz, falling as f⁻¹) and of a narrow band
    /// (9–11 Hz): the counted rates against Rice's, and the histogram against the density.
    #[test]
    fn a_long_synthesised_record_counts_as_rice_predicts() {
        let fs = 400.0;
        let n = 1 << 20; // 2621 s
        for (name, lo, hi) in [("broad", 1.0, 20.0), ("narrow", 9.0, 11.0)] {
            let psd = move |f: f64| {
                if (lo..=hi).contains(&f) {
                    1e-4 / f
                } else {
                    0.0
                }
            };
            let rec = synthesize(psd, fs, n, 2024).unwrap();
            let c = count_record(rec.samples(), 1.0 / fs).unwrap();
            let (m, sampled) = synthesis_lines(psd, fs, n);
            let s = TimeStats::new(&m, c.duration_s).unwrap();
            // Poisson standard error of a count N: √N; rates within k of them.
            let within = |counted: usize, predicted_hz: f64, what: &str| {
                let expected = predicted_hz * c.duration_s;
                let k = (counted as f64 - expected).abs() / expected.sqrt();
                assert!(
                    k < TEST_COUNT_STANDARD_ERRORS,
                    "{name} {what}: counted {counted}, predicted {expected:.0} ({k:.2} standard errors)"
                );
            };
            within(
                c.zero_upcrossings,
                s.zero_upcrossing_rate_hz,
                "up-crossings (Rice)",
            );
            within(c.maxima.len(), s.maxima_rate_hz, "maxima (Rice)");
            within(
                c.zero_upcrossings,
                sampled.upcrossing_rate_hz,
                "up-crossings (sampled)",
            );
            within(c.maxima.len(), sampled.maxima_rate_hz, "maxima (sampled)");
            assert!(
                (c.rms / s.rms - 1.0).abs() < TEST_RECORD_STAT_REL,
                "{name}: RMS {} vs {}",
                c.rms,
                s.rms
            );
            // the mean height of a maximum: ∫ x p(x) dx, against the record's maxima
            let mean_pred = simpson(
                |e| e * peak_density(e, s.irregularity_factor),
                -10.0,
                10.0,
                4000,
            ) * s.rms;
            let mean_count = c.maxima.iter().sum::<f64>() / c.maxima.len() as f64;
            assert!(
                (mean_count / mean_pred - 1.0).abs() < TEST_RECORD_STAT_REL,
                "{name}: mean maximum {mean_count} vs {mean_pred}"
            );
            // the largest value near Davenport's expectation (within 4 of his standard deviations)
            assert!((c.largest - s.expected_max).abs() < 4.0 * s.expected_max_sd);
        }
    }

    #[test]
    fn sampled_rates_tend_to_rices() {
        // a band 1–5 Hz sampled ever faster
        let psd = |f: f64| if (1.0..=5.0).contains(&f) { 1.0 } else { 0.0 };
        let n = 1 << 16;
        let (m, r) = synthesis_lines(psd, 1000.0, n);
        let s = TimeStats::new(&m, 100.0).unwrap();
        assert!((r.upcrossing_rate_hz / s.zero_upcrossing_rate_hz - 1.0).abs() < 1e-3);
        assert!((r.maxima_rate_hz / s.maxima_rate_hz - 1.0).abs() < 2e-3);
        let (_, coarse) = synthesis_lines(psd, 12.0, 1 << 12);
        assert!(coarse.maxima_rate_hz < r.maxima_rate_hz);
    }
}
