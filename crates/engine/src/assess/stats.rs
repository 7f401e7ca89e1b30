//! Time statistics of the ground vibration from its PSD: the step from a spectrum to the
//! statistics of the time history that random-vibration theory makes for a stationary
//! Gaussian process (e.g. Newland, *An Introduction to Random Vibrations, Spectral and
//! Wavelet Analysis*, 3rd ed. 1993, chs. 8–9; Lutes & Sarkani, *Random Vibrations*, 2004,
//! chs. 7 and 11).
//!
//! With `G(f)` the one-sided per-Hz PSD of the chosen quantity over a band `[f_lo, f_hi]`:
//!
//! * spectral moments `m_k = ∫ ω^k G(f) df`, `ω = 2πf`, for `k = 0, 1, 2, 4` ([`Moments`]);
//!   `σ² = m0` is the variance;
//! * Rice's mean rate of zero up-crossings `ν0 = (1/2π)√(m2/m0)` and of up-crossings of a level
//!   `x`, `ν0 exp(−x²/2σ²)`; the mean rate of maxima `(1/2π)√(m4/m2)`; the irregularity factor
//!   `m2/√(m0 m4)` (1 for a narrow band); Vanmarcke's (1972) bandwidth `√(1 − m1²/(m0 m2))`
//!   (0 for a narrow band);
//! * Davenport's (1964) expected largest value in a duration `T`,
//!   `E[max] ≈ σ(√(2 ln ν0T) + γ_E/√(2 ln ν0T))` with Euler's `γ_E = 0.5772`, and its standard
//!   deviation `σ (π/√6)/√(2 ln ν0T)`; the peak factor `E[max]/σ`. These are asymptotic forms,
//!   good when `ν0 T` is well above 1 ([`TimeStats::davenport_reliable`]: `ν0T ≥ 10`);
//! * with up-crossings of a level `x` as a Poisson stream, the probability that `x` is
//!   exceeded at least once in `T`: `1 − exp(−ν0 T exp(−x²/2σ²))`.
//!
//! The model's PSD is a long-term average over the traffic; the statistics are those of a
//! Gaussian process with that PSD. Close to the road (`a < u0`) the real record is a series of
//! pass-bys whose peaks are higher than these (see [`crate::params::Warning`]).

use serde::Serialize;

use crate::assess::bands::over_bands;
use crate::budget::{Budget, Meter};
use crate::error::Error;
use crate::model::ground::{Method, Model};
use crate::quad::Map;
use crate::quad::{integrate_noisy, Plan};
use crate::spectrum::{Convention, Curve, FrequencyGrid, Quantity};
use crate::tolerances::{
    BAND_MAX_EVALS, BAND_NOISE_FACTOR, BAND_REL_TOL, RAIL_BAND_POINTS_PER_DECADE,
};

const TAU: f64 = core::f64::consts::TAU;

/// Euler's constant `γ_E` of Davenport's expected maximum.
pub const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// `ν0 T` from which Davenport's asymptotic forms are taken as reliable.
pub const DAVENPORT_MIN_CROSSINGS: f64 = 10.0;

/// Spectral moments `m_k = ∫ (2πf)^k G(f) df` of a one-sided per-Hz PSD over a band, in the
/// quantity's unit squared times `(rad/s)^k`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Moments {
    /// `m0`, the variance.
    pub m0: f64,
    /// `m1`.
    pub m1: f64,
    /// `m2`, the variance of the derivative.
    pub m2: f64,
    /// `m4`, the variance of the second derivative.
    pub m4: f64,
    /// The band, Hz.
    pub band_hz: (f64, f64),
}

/// The moment orders of [`Moments`].
const ORDERS: [i32; 4] = [0, 1, 2, 4];

impl Moments {
    fn from_array(m: [f64; 4], band_hz: (f64, f64)) -> Self {
        Self {
            m0: m[0],
            m1: m[1],
            m2: m[2],
            m4: m[3],
            band_hz,
        }
    }

    /// The moments of a sampled curve over `[f_lo, f_hi]` (clipped to the curve's range),
    /// exactly for the curve as drawn: between neighbouring samples the PSD is a power law
    /// (cell-averaged railway curves: a constant over each cell), so `ω^k G` is one too and
    /// its integral has a closed form. Cheap (no model evaluations): for live readouts;
    /// [`Model::moments`] is the accurate form.
    ///
    /// ```
    /// use groundvib_engine::spectrum::{Convention, Curve, Quantity};
    /// use groundvib_engine::assess::stats::Moments;
    /// // A flat one-sided PSD of 2 per Hz from 1 to 3 Hz: m0 = 2 × 2 = 4,
    /// // m2 = 2 (2π)² (3³ − 1³)/3.
    /// let c = Curve { frequency_hz: vec![1.0, 3.0], psd: vec![2.0, 2.0], unit: String::new(),
    ///     quantity: Quantity::Velocity, convention: Convention::OneSidedHz,
    ///     evaluations: vec![], converged: true, cell_averaged: false };
    /// let m = Moments::from_curve(&c, 1.0, 3.0);
    /// assert!((m.m0 - 4.0).abs() < 1e-12);
    /// let tau2 = (2.0 * std::f64::consts::PI).powi(2);
    /// assert!((m.m2 / (2.0 * tau2 * 26.0 / 3.0) - 1.0).abs() < 1e-12);
    /// ```
    pub fn from_curve(curve: &Curve, f_lo: f64, f_hi: f64) -> Self {
        let m = ORDERS.map(|k| {
            let x = curve.weighted_integral(k, f_lo, f_hi);
            if x.is_finite() {
                x.max(0.0)
            } else {
                0.0
            }
        });
        Self::from_array(m, (f_lo, f_hi))
    }
}

impl Model {
    /// The spectral moments of `quantity` over `[f_lo, f_hi]` Hz, each by adaptive
    /// quadrature of `ω^k G(f)` in `ln f` with breaks at the (Doppler-shifted) vehicle modes,
    /// as [`Model::band_rms`]; in railway mode from cell averages on a fine grid (400 cells
    /// per decade), which carry the trains' lines.
    ///
    /// # Errors
    /// [`Error::InvalidFrequencies`] if the band is not inside the engine's frequency range or
    /// `f_lo >= f_hi`; [`Error::OverBudget`] (key `fmax`) if the four moments would take more
    /// than the default budget's integrand evaluations ([`crate::budget::Meter`]).
    ///
    /// ```
    /// use groundvib_engine::{Model, Params, Quantity};
    /// let m = Model::new(&Params::paper());
    /// let mo = m.moments(Quantity::Acceleration, 1.0, 20.0).unwrap();
    /// let rms = m.band_rms(Quantity::Acceleration, 1.0, 20.0).unwrap();
    /// assert!((mo.m0.sqrt() / rms - 1.0).abs() < 1e-6);
    /// ```
    pub fn moments(&self, quantity: Quantity, f_lo: f64, f_hi: f64) -> Result<Moments, Error> {
        FrequencyGrid::log_spaced(f_lo, f_hi, 2)?;
        if self.trains().is_some() {
            let decades = (f_hi / f_lo).log10();
            let points = ((RAIL_BAND_POINTS_PER_DECADE * decades).ceil() as usize).max(16);
            let grid = FrequencyGrid::log_spaced(f_lo, f_hi, points)?;
            let c = self.curve(&grid, quantity, Convention::OneSidedHz, Method::ClosedForm);
            return Ok(Moments::from_curve(&c, f_lo, f_hi));
        }
        let segs: Vec<_> = self
            .band_breaks(f_lo, f_hi)
            .windows(2)
            .map(|w| Map::Identity.segment(w[0], w[1]))
            .collect();
        // As the band RMS (`Model::band_rms_metered`): the rule stops at its integrand's
        // noise, and the four moments share one work meter of the default budget.
        let mut meter = Meter::new(&Budget::default());
        meter.first_step = Meter::road_first_step(segs.len());
        let plan = Plan {
            rel_tol: BAND_REL_TOL,
            abs_tol: 0.0,
            max_evals: BAND_MAX_EVALS,
            noise_factor: BAND_NOISE_FACTOR,
        };
        let mut m = [0.0; 4];
        for (mk, k) in m.iter_mut().zip(ORDERS) {
            if !meter.has_room() {
                return Err(over_bands(&meter, f_lo, f_hi));
            }
            let used = core::cell::Cell::new(meter.used);
            let r = integrate_noisy(
                |lnf| {
                    let (y, noise, w) = self.band_integrand(quantity, lnf, &used);
                    (y * w.powi(k), noise)
                },
                &segs,
                plan,
                || used.get() < meter.allowance,
            );
            meter.used = used.get();
            if !r.converged && !meter.has_room() {
                return Err(over_bands(&meter, f_lo, f_hi));
            }
            *mk = r.value.max(0.0);
        }
        Ok(Moments::from_array(m, (f_lo, f_hi)))
    }
}

/// The time statistics of a Gaussian process of given moments over a duration (see the
/// [module docs](self)). Build with [`TimeStats::new`]; all rates in Hz (per second), levels
/// in the quantity's unit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TimeStats {
    /// The spectral moments.
    pub moments: Moments,
    /// `σ = √m0`.
    pub rms: f64,
    /// Rice's `ν0 = (1/2π)√(m2/m0)`, Hz.
    pub zero_upcrossing_rate_hz: f64,
    /// The mean rate of maxima `(1/2π)√(m4/m2)`, Hz.
    pub maxima_rate_hz: f64,
    /// `m2/√(m0 m4)`, the ratio of zero up-crossings to maxima (≤ 1).
    pub irregularity_factor: f64,
    /// Vanmarcke's `q = √(1 − m1²/(m0 m2))`.
    pub bandwidth_vanmarcke: f64,
    /// The duration `T`, s.
    pub duration_s: f64,
    /// Davenport's expected largest value in `T`.
    pub expected_max: f64,
    /// Its standard deviation.
    pub expected_max_sd: f64,
    /// `E[max]/σ`.
    pub peak_factor: f64,
}

impl TimeStats {
    /// The statistics of moments `m` over `duration_s` seconds.
    ///
    /// # Errors
    /// [`Error::InvalidOption`] (key `duration_s`) unless the duration is finite and positive
    /// and long enough for more than one expected zero up-crossing (`ν0 T > 1`, where
    /// Davenport's `ln ν0T` is positive); [`Error::InvalidRecord`] for moments that are not
    /// finite and positive (a PSD that is zero over the band).
    ///
    /// ```
    /// use groundvib_engine::assess::stats::{Moments, TimeStats};
    /// // A narrow band at 5 Hz with unit variance: ν0 = 5 Hz, so over 100 s ν0T = 500 and
    /// // the expected maximum is σ(√(2 ln 500) + 0.5772/√(2 ln 500)) = 3.6892.
    /// let w = 2.0 * std::f64::consts::PI * 5.0;
    /// let m = Moments { m0: 1.0, m1: w, m2: w * w, m4: w.powi(4), band_hz: (4.9, 5.1) };
    /// let s = TimeStats::new(&m, 100.0).unwrap();
    /// assert!((s.zero_upcrossing_rate_hz - 5.0).abs() < 1e-12);
    /// assert!((s.expected_max - 3.6892).abs() < 1e-4);
    /// assert!(s.bandwidth_vanmarcke.abs() < 1e-6);
    /// ```
    pub fn new(m: &Moments, duration_s: f64) -> Result<Self, Error> {
        if !(m.m0 > 0.0 && m.m2 > 0.0 && m.m4 > 0.0 && m.m0.is_finite() && m.m4.is_finite()) {
            let why = if m.m0 == 0.0 {
                "the PSD underflows to 0 over the band (below about 1e-300)"
            } else {
                "the PSD's moments over the band are not all positive and finite"
            };
            return Err(Error::InvalidOption {
                key: "band".into(),
                message: format!(
                    "{why}, {}..{} Hz (m0 = {}, m2 = {}, m4 = {}): there are no time statistics",
                    crate::format::shortest(m.band_hz.0),
                    crate::format::shortest(m.band_hz.1),
                    crate::format::shortest(m.m0),
                    crate::format::shortest(m.m2),
                    crate::format::shortest(m.m4)
                ),
            });
        }
        let nu0 = (m.m2 / m.m0).sqrt() / TAU;
        if !(duration_s.is_finite() && duration_s > 0.0) {
            return Err(Error::InvalidOption {
                key: "duration_s".into(),
                message: format!("duration {duration_s} s must be a finite number above 0 s"),
            });
        }
        let n = nu0 * duration_s;
        if n <= 1.0 {
            return Err(Error::InvalidOption {
                key: "duration_s".into(),
                message: format!(
                    "duration {duration_s} s gives {} expected zero up-crossings (ν0 = {} Hz): the expected maximum needs more than one; use at least {} s",
                    crate::format::sig4(n),
                    crate::format::sig4(nu0),
                    crate::format::sig4(1.0 / nu0)
                ),
            });
        }
        let rms = m.m0.sqrt();
        let s = (2.0 * n.ln()).sqrt();
        let expected_max = rms * (s + EULER_GAMMA / s);
        let q2 = 1.0 - m.m1 * m.m1 / (m.m0 * m.m2);
        Ok(Self {
            moments: *m,
            rms,
            zero_upcrossing_rate_hz: nu0,
            maxima_rate_hz: (m.m4 / m.m2).sqrt() / TAU,
            irregularity_factor: m.m2 / (m.m0 * m.m4).sqrt(),
            bandwidth_vanmarcke: q2.max(0.0).sqrt(),
            duration_s,
            expected_max,
            expected_max_sd: rms * core::f64::consts::PI / 6f64.sqrt() / s,
            peak_factor: expected_max / rms,
        })
    }

    /// Whether Davenport's asymptotic forms are reliable: `ν0 T ≥ 10`.
    pub fn davenport_reliable(&self) -> bool {
        self.zero_upcrossing_rate_hz * self.duration_s >= DAVENPORT_MIN_CROSSINGS
    }

    /// Davenport's expected largest magnitude `E[max |x|]` in the duration and its standard
    /// deviation: as [`TimeStats::expected_max`], with the crossings of both `+x` and `−x`
    /// counted (rate `2ν0`, since the process is symmetric). This is the statistic of a peak
    /// particle velocity (PPV), the largest absolute velocity of a record.
    ///
    /// ```
    /// use groundvib_engine::assess::stats::{Moments, TimeStats};
    /// let w = 2.0 * std::f64::consts::PI * 5.0;
    /// let m = Moments { m0: 1.0, m1: w, m2: w * w, m4: w.powi(4), band_hz: (4.9, 5.1) };
    /// let s = TimeStats::new(&m, 100.0).unwrap();
    /// // 2ν0T = 1000: √(2 ln 1000) + 0.5772/√(2 ln 1000) = 3.7169 + 0.1553.
    /// let (peak, _) = s.expected_abs_max();
    /// assert!((peak - 3.8722).abs() < 1e-4);
    /// assert!(peak > s.expected_max);
    /// ```
    pub fn expected_abs_max(&self) -> (f64, f64) {
        let n = 2.0 * self.zero_upcrossing_rate_hz * self.duration_s;
        let r = (2.0 * n.ln()).sqrt();
        (
            self.rms * (r + EULER_GAMMA / r),
            self.rms * core::f64::consts::PI / 6f64.sqrt() / r,
        )
    }

    /// The probability that `|x|` passes the level `x ≥ 0` at least once in the duration:
    /// `1 − exp(−2ν_x T)` (the crossings of `+x` and of `−x`).
    ///
    /// # Errors
    /// As [`TimeStats::exceedance_probability`].
    pub fn abs_exceedance_probability(&self, x: f64) -> Result<f64, Error> {
        let p = self.exceedance_probability(x)?;
        // 1 − (1 − p)² = 1 − exp(−2 ν_x T).
        Ok(p * (2.0 - p))
    }

    /// Rice's mean rate of up-crossings of the level `x`, `ν0 exp(−x²/2σ²)`, Hz.
    pub fn upcrossing_rate_hz(&self, x: f64) -> f64 {
        self.zero_upcrossing_rate_hz * (-x * x / (2.0 * self.moments.m0)).exp()
    }

    /// The probability that the level `x` is exceeded at least once in the duration, with
    /// up-crossings of `x` as a Poisson stream: `1 − exp(−ν_x T)`.
    ///
    /// # Errors
    /// [`Error::InvalidOption`] (key `level`) unless `x` is finite and `>= 0`.
    pub fn exceedance_probability(&self, x: f64) -> Result<f64, Error> {
        if !(x.is_finite() && x >= 0.0) {
            return Err(Error::InvalidOption {
                key: "level".into(),
                message: format!("level {x} must be a finite number >= 0"),
            });
        }
        Ok(-(-self.upcrossing_rate_hz(x) * self.duration_s).exp_m1())
    }
}
