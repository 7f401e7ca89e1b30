//! The work budget (issue 26): what a computation will cost, estimated from its validated
//! parameters before it allocates or loops, and refused at once when that is more than a
//! documented budget.
//!
//! A [`Cost`] counts
//!
//! * `evaluations`: the kernel evaluations of explicit loops (a closed-form transform of
//!   eq. 5.1, a vehicle frequency response of Fig. 2, an axle's phase, one term of the
//!   simulation's wavenumber sum), each weighted by its measured cost in units of about 5 ns
//!   (`WEIGHT_*` in [`crate::tolerances`]);
//! * `integrals`: the adaptive wavenumber integrals of eq. (6), one per frequency of a curve,
//!   each at most [`GROUND_MAX_EVALS`] integrand evaluations (plus a few probes), typically
//!   100 to 300;
//! * `samples` and `realisations`: the values and the realisations the computation returns;
//! * `bytes`: what it allocates at its peak, from the same counts.
//!
//! Every count is an upper bound (the property tests of `crates/engine/tests/checks/budget.rs`
//! count the work actually done and compare), computed in saturating `u64` arithmetic from
//! `f64` estimates, so that no user number can overflow it. [`Budget::check`] compares a cost
//! with the [`Budget`]; the refusal ([`Error::OverBudget`]) names the parameter that drives the
//! cost and the value of it that would fit ([`largest_fit`], [`smallest_fit`]). The default
//! budget ([`BUDGET_EVALUATIONS`], [`BUDGET_INTEGRALS`], [`BUDGET_BYTES`]) is about ten seconds
//! of one core and half a GiB; the command line's `--budget FACTOR` scales it.

use crate::error::Error;
use crate::format::sig4;
pub use crate::tolerances::LITERAL_INTEGRAL_WEIGHT;
use crate::tolerances::{
    BUDGET_BYTES, BUDGET_EVALUATIONS, BUDGET_INTEGRALS, BUDGET_MAX_FACTOR, GROUND_MAX_EVALS,
    WEIGHT_INTEGRAND,
};

/// Integrand evaluations one eq. (6) integral can take at most: the quadrature's cap
/// [`GROUND_MAX_EVALS`] plus its significance probes (at most 9: the features and the broadside
/// point) and one rule's overshoot (63 points).
pub const INTEGRAL_MAX_EVALS: u64 = GROUND_MAX_EVALS as u64 + 9 + 63;

/// The estimated cost of one computation (upper bounds; see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Cost {
    /// Kernel evaluations of explicit loops.
    pub evaluations: u64,
    /// Adaptive eq. (6) integrals (each at most [`INTEGRAL_MAX_EVALS`] integrand evaluations).
    pub integrals: u64,
    /// Values returned.
    pub samples: u64,
    /// Realisations of a simulation.
    pub realisations: u64,
    /// Peak bytes allocated.
    pub bytes: u64,
}

/// `x` as a count: rounded up, saturating at `u64::MAX` (and 0 for a negative or NaN `x`).
pub fn count(x: f64) -> u64 {
    if x.is_nan() || x <= 0.0 {
        0
    } else if x >= u64::MAX as f64 {
        u64::MAX
    } else {
        x.ceil() as u64
    }
}

impl Cost {
    /// The sum of two costs, field by field (saturating).
    #[must_use]
    pub fn plus(self, o: Cost) -> Cost {
        Cost {
            evaluations: self.evaluations.saturating_add(o.evaluations),
            integrals: self.integrals.saturating_add(o.integrals),
            samples: self.samples.saturating_add(o.samples),
            realisations: self.realisations.saturating_add(o.realisations),
            bytes: self.bytes.saturating_add(o.bytes),
        }
    }

    /// Whether every field is within `other`'s (for the tests: actual work against the
    /// estimate).
    pub fn within(&self, other: &Cost) -> bool {
        self.evaluations <= other.evaluations
            && self.integrals <= other.integrals
            && self.samples <= other.samples
            && self.realisations <= other.realisations
            && self.bytes <= other.bytes
    }
}

/// The most work a computation may take: see the [module docs](self).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Budget {
    /// Most kernel evaluations ([`Cost::evaluations`]).
    pub evaluations: u64,
    /// Most eq. (6) integrals ([`Cost::integrals`]).
    pub integrals: u64,
    /// Most bytes at the peak ([`Cost::bytes`]).
    pub bytes: u64,
}

impl Default for Budget {
    fn default() -> Self {
        Self {
            evaluations: BUDGET_EVALUATIONS,
            integrals: BUDGET_INTEGRALS,
            bytes: BUDGET_BYTES,
        }
    }
}

impl Budget {
    /// The default budget times `factor` (`--budget FACTOR`).
    ///
    /// # Errors
    /// [`Error::InvalidOption`] (key `budget`) unless `0 < factor <= BUDGET_MAX_FACTOR`.
    ///
    /// ```
    /// use groundvib_engine::budget::Budget;
    /// let b = Budget::scaled(10.0).unwrap();
    /// assert_eq!(b.integrals, 10 * Budget::default().integrals);
    /// assert!(Budget::scaled(0.0).is_err() && Budget::scaled(f64::NAN).is_err());
    /// ```
    pub fn scaled(factor: f64) -> Result<Self, Error> {
        if !(factor.is_finite() && factor > 0.0 && factor <= BUDGET_MAX_FACTOR) {
            return Err(Error::InvalidOption {
                key: "budget".into(),
                message: format!(
                    "a factor of {factor}: expected a number with 0 < factor <= {BUDGET_MAX_FACTOR}"
                ),
            });
        }
        let d = Self::default();
        Ok(Self {
            evaluations: count(d.evaluations as f64 * factor),
            integrals: count(d.integrals as f64 * factor),
            bytes: count(d.bytes as f64 * factor),
        })
    }

    /// Whether `cost` fits.
    pub fn fits(&self, cost: &Cost) -> bool {
        cost.evaluations <= self.evaluations
            && cost.integrals <= self.integrals
            && cost.bytes <= self.bytes
    }

    /// What of `cost` is over this budget, in words (`None` when it fits): e.g. "about
    /// 3.2e10 kernel evaluations, more than the budget's 6e8".
    pub fn excess(&self, cost: &Cost) -> Option<String> {
        let mut parts = Vec::new();
        if cost.evaluations > self.evaluations {
            parts.push(format!(
                "about {} weighted kernel evaluations, more than the budget's {}",
                figure(cost.evaluations as f64),
                figure(self.evaluations as f64)
            ));
        }
        if cost.integrals > self.integrals {
            parts.push(format!(
                "{} wavenumber integrals, more than the budget's {}",
                figure(cost.integrals as f64),
                figure(self.integrals as f64)
            ));
        }
        if cost.bytes > self.bytes {
            parts.push(format!(
                "about {} of memory, more than the budget's {}",
                bytes_words(cost.bytes),
                bytes_words(self.bytes)
            ));
        }
        (!parts.is_empty()).then(|| parts.join(" and "))
    }

    /// `Ok` when `cost` fits; else [`Error::OverBudget`] naming `what` is computed, the
    /// parameter `key` = `value` that drives the cost and `fit`, the value of it that would
    /// fit (`None`: no value in its range does).
    ///
    /// # Errors
    /// [`Error::OverBudget`] as above.
    pub fn check(
        &self,
        what: &str,
        cost: &Cost,
        key: &str,
        value: f64,
        fit: Option<f64>,
    ) -> Result<(), Error> {
        let Some(excess) = self.excess(cost) else {
            return Ok(());
        };
        let advice = match fit {
            Some(x) => format!("{key} = {} would fit", shown(x)),
            None => format!("no value of {key} alone would fit"),
        };
        // How to raise the budget is the caller's to say (the command line's `--budget`; the
        // page has no such control).
        Err(Error::OverBudget {
            key: key.to_owned(),
            message: format!(
                "{key} = {}: {what} would take {excess}; {advice}",
                shown(value)
            ),
        })
    }
}

/// The cost of a curve on `points` frequencies at `weight` integrals each (1 for eq. (6) in
/// closed form, the number of streams of a vehicle mix, [`LITERAL_INTEGRAL_WEIGHT`] for the
/// literal eq. (13)).
/// The bytes are those of the curve and, for a mix, one curve per stream (`weight` of them).
pub fn curve_cost(points: usize, weight: f64) -> Cost {
    let curves = if weight == LITERAL_INTEGRAL_WEIGHT {
        1.0
    } else {
        weight.max(1.0) + 1.0
    };
    Cost {
        evaluations: 0,
        integrals: count(points as f64 * weight),
        samples: points as u64,
        realisations: 0,
        bytes: count(64.0 * points as f64 * curves),
    }
}

/// Refuse a curve whose [`curve_cost`] is over `budget`, naming `points` and the most that
/// fit.
///
/// # Errors
/// [`Error::OverBudget`] (key `points`).
///
/// ```
/// use groundvib_engine::budget::{check_curve, Budget, LITERAL_INTEGRAL_WEIGHT};
/// let b = Budget::default();
/// assert!(check_curve("a curve", 512, 1.0, &b).is_ok());
/// let e = check_curve("a curve", 1_000_000, LITERAL_INTEGRAL_WEIGHT, &b).unwrap_err();
/// assert_eq!(e.key(), Some("points"));
/// ```
pub fn check_curve(what: &str, points: usize, weight: f64, budget: &Budget) -> Result<(), Error> {
    let cost = curve_cost(points, weight);
    if budget.fits(&cost) {
        return Ok(());
    }
    let fit = largest_fit(1.0, points as f64, true, |x| {
        budget.fits(&curve_cost(x as usize, weight))
    });
    budget.check(what, &cost, "points", points as f64, fit)
}

/// A parameter's value in a message: a whole number as it is, else 4 significant digits
/// (in the shorter of the plain and exponent forms).
fn shown(x: f64) -> String {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        format!("{x}")
    } else {
        figure(x)
    }
}

/// A count or size in a message: 4 significant digits in the shorter form (`2e9`, `1.202e17`,
/// `512`).
fn figure(x: f64) -> String {
    crate::format::shortest(sig4(x).parse().unwrap_or(x))
}

/// A byte count in words: `512 MiB`, `7.4 TB`-like figures in binary units.
fn bytes_words(b: u64) -> String {
    let b = b as f64;
    const UNITS: [&str; 5] = ["bytes", "KiB", "MiB", "GiB", "TiB"];
    let mut x = b;
    let mut i = 0;
    while x >= 1024.0 && i + 1 < UNITS.len() {
        x /= 1024.0;
        i += 1;
    }
    format!("{} {}", figure(x), UNITS[i])
}

/// The largest `x` in `[lo, hi]` (both > 0) with `fits(x)`, found by bisection in `ln x`
/// (60 steps, relative resolution far below the 4 digits it is shown with), for a cost that
/// grows with `x`; `None` when not even `lo` fits. With `integer`, the result is rounded down
/// to an integer (and is at least `lo`).
pub fn largest_fit(lo: f64, hi: f64, integer: bool, fits: impl Fn(f64) -> bool) -> Option<f64> {
    if !fits(lo) {
        return None;
    }
    if fits(hi) {
        return Some(hi);
    }
    let (mut a, mut b) = (lo.ln(), hi.ln());
    for _ in 0..60 {
        let m = 0.5 * (a + b);
        if fits(m.exp()) {
            a = m;
        } else {
            b = m;
        }
    }
    let x = a.exp();
    Some(if integer { x.floor().max(lo) } else { x })
}

/// The smallest `x` in `[lo, hi]` (both > 0) with `fits(x)`, for a cost that falls as `x`
/// grows (as [`largest_fit`]; rounded up with `integer`).
pub fn smallest_fit(lo: f64, hi: f64, integer: bool, fits: impl Fn(f64) -> bool) -> Option<f64> {
    if !fits(hi) {
        return None;
    }
    if fits(lo) {
        return Some(lo);
    }
    let (mut a, mut b) = (lo.ln(), hi.ln());
    for _ in 0..60 {
        let m = 0.5 * (a + b);
        if fits(m.exp()) {
            b = m;
        } else {
            a = m;
        }
    }
    // A little above the boundary, so that the value shown (4 digits) fits too.
    let x = b.exp() * (1.0 + 1e-3);
    Some(if integer { x.ceil().min(hi) } else { x.min(hi) })
}

/// Most segments of one band-RMS integral: the band's ends and, for each of the vehicle's at
/// most two damped modes, the mode and its two Doppler images (`Model::band_breaks`).
pub const BAND_MAX_SEGMENTS: u64 = 7;

/// The work meter of the band-RMS integrals of one computation (a table of one-third-octave
/// bands, its overall level, the streams of a mix): the eq. (6) integrand evaluations they
/// take, against an allowance from the [`Budget`].
///
/// A band integral's cost cannot be told from its parameters before it runs (it is set by
/// how sharp the Rayleigh peaks and the vehicle's resonances are, and by how far the adaptive
/// rules must bisect towards them), and its a-priori bound (4,000 PSD values of up to 20,072
/// evaluations each) is a minute of one core. So the meter bounds the work instead: a band
/// integral starts only while the meter has room, and its rule stops refining as soon as it
/// has none, so that the work done never exceeds [`Meter::bound`]: the allowance plus one
/// integral's first rules (or one railway band's grid). A computation that ran the meter
/// out is refused ([`Meter::refusal`]); one that did not is exact to its tolerances.
#[derive(Debug, Clone, PartialEq)]
pub struct Meter {
    /// Integrand evaluations counted so far.
    pub used: u64,
    /// Evaluations allowed (refinement stops at this count).
    pub allowance: u64,
    /// The largest first step of an integral started so far (its first rules on every
    /// segment, or its whole railway grid), in evaluations.
    pub first_step: u64,
    /// The band integrals completed within the allowance: `(f_lo, f_hi, evaluations)`.
    pub done: Vec<(f64, f64, u64)>,
    /// Whether a refinement was stopped, or an integral not started, for want of room.
    pub ran_out: bool,
}

impl Meter {
    /// A meter allowing `budget.evaluations / WEIGHT_INTEGRAND` evaluations (2e8 by default:
    /// about 10 s of one core at the slowest measured 50 ns).
    pub fn new(budget: &Budget) -> Self {
        Self::with_allowance(count(budget.evaluations as f64 / WEIGHT_INTEGRAND))
    }

    /// A meter allowing `allowance` evaluations.
    pub fn with_allowance(allowance: u64) -> Self {
        Self {
            used: 0,
            allowance,
            first_step: 0,
            done: Vec::new(),
            ran_out: false,
        }
    }

    /// Whether there is room for more work.
    pub fn has_room(&self) -> bool {
        self.used < self.allowance
    }

    /// Count `n` evaluations.
    pub fn add(&mut self, n: u64) {
        self.used = self.used.saturating_add(n);
    }

    /// The most work the computation metered can have done: the allowance and one
    /// integral's first step (an upper bound, checked by the property tests).
    pub fn bound(&self) -> u64 {
        self.allowance.saturating_add(self.first_step)
    }

    /// The first step of a road band integral: the 15-point rules on its segments, each
    /// value an eq. (6) integral of at most [`INTEGRAL_MAX_EVALS`], and one refinement of
    /// 30 values.
    pub fn road_first_step(segments: usize) -> u64 {
        (15 * (segments as u64).min(BAND_MAX_SEGMENTS) + 30) * INTEGRAL_MAX_EVALS
    }

    /// The refusal of a computation that ran the meter out: `what` (e.g. "the one-third-octave
    /// bands of 1 to 80 Hz"), the key and value of the parameter that drives it, and, when
    /// some of the bands were done, how far they reached and what they took.
    pub fn refusal(&self, what: &str, key: &str, value: f64) -> Error {
        let reached = match self.done.iter().map(|d| d.1).reduce(f64::max) {
            Some(hi) => format!(
                "; the bands up to {} Hz took {:.3e} of them, and a lower fmax takes less",
                shown(hi),
                self.done.iter().map(|d| d.2).sum::<u64>() as f64
            ),
            None => String::new(),
        };
        Error::OverBudget {
            key: key.to_owned(),
            message: format!(
                "{key} = {}: {what} would take more than the budget's {} integrand evaluations \
                 (the band integrals resolve very sharp peaks here){reached}",
                shown(value),
                figure(self.allowance as f64)
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_saturate_and_fits_bisect() {
        assert_eq!(count(f64::INFINITY), u64::MAX);
        assert_eq!(count(f64::NAN), 0);
        assert_eq!(count(2.1), 3);
        let b = Budget::default();
        let huge = Cost {
            bytes: u64::MAX,
            ..Cost::default()
        };
        assert!(!b.fits(&huge));
        let e = b.check("a test", &huge, "u0", 1e-6, Some(0.5)).unwrap_err();
        assert!(e.to_string().contains("u0 = 0.5 would fit"), "{e}");
        // cost = 1000/x fits below 10: smallest x = 100.
        let x = smallest_fit(1e-6, 1e9, false, |x| 1000.0 / x <= 10.0).unwrap();
        assert!((x / 100.0 - 1.0).abs() < 2e-3 && 1000.0 / x <= 10.0);
        let n = largest_fit(1.0, 4096.0, true, |n| n * 3.0 <= 1000.0).unwrap();
        assert_eq!(n, 333.0);
        assert_eq!(largest_fit(1.0, 10.0, true, |_| false), None);
    }
}
