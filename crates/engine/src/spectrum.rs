//! Output spectra: quantity (displacement, velocity, acceleration), convention (one-sided per
//! Hz or two-sided per rad/s), frequency grids, whole curves, band RMS, local maxima and the
//! intermediate spectra of the chain.
//!
//! Conventions: the engine's native output is the two-sided displacement PSD per rad/s,
//! `S_ww(ω)` with `R(0) = ∫_{-∞}^{∞} S dω`. The one-sided PSD per Hz is `G(f) = 4π S(2πf)`;
//! velocity and acceleration are `ω² S_ww` and `ω⁴ S_ww`.

use serde::{Deserialize, Serialize};

use crate::budget::{Meter, INTEGRAL_MAX_EVALS};
use crate::error::Error;
use crate::model::ground::{Method, Model};
use crate::model::train::TrainStream;
use crate::quad::{integrate_noisy, Map, Plan};
use crate::tolerances::{
    BAND_MAX_EVALS, BAND_NOISE_FACTOR, BAND_REL_TOL, GROUND_REL_TOL, PEAK_REL_TOL,
    RAIL_BAND_POINTS_PER_DECADE,
};

const TAU: f64 = core::f64::consts::TAU;

/// Lowest frequency the engine evaluates, Hz.
pub const F_MIN_HZ: f64 = 1e-3;
/// Highest frequency the engine evaluates, Hz.
pub const F_MAX_HZ: f64 = 1e4;
/// Largest number of points of a frequency grid.
pub const MAX_POINTS: usize = 1_000_000;

/// Which ground motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Vertical displacement (m).
    Displacement,
    /// Vertical velocity (m/s).
    Velocity,
    /// Vertical acceleration (m/s²).
    #[default]
    Acceleration,
}

/// Which spectral convention.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Convention {
    /// One-sided, per Hz: `G(f) = 4π S(2πf)`.
    #[default]
    OneSidedHz,
    /// Two-sided, per rad/s: `S(ω)` (Newland).
    TwoSidedRad,
}

impl Quantity {
    /// Factor `ω^(2p)` from displacement PSD to this quantity's PSD.
    pub fn factor(self, omega: f64) -> f64 {
        match self {
            Quantity::Displacement => 1.0,
            Quantity::Velocity => omega * omega,
            Quantity::Acceleration => omega * omega * omega * omega,
        }
    }

    /// Unit of the quantity itself.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Displacement => "m",
            Quantity::Velocity => "m/s",
            Quantity::Acceleration => "m/s^2",
        }
    }

    /// Every quantity, in the order the page and the CLI list them.
    pub const ALL: [Quantity; 3] = [
        Quantity::Acceleration,
        Quantity::Velocity,
        Quantity::Displacement,
    ];

    /// The quantity's name, as serde and [`Quantity::parse`] read it.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Displacement => "displacement",
            Quantity::Velocity => "velocity",
            Quantity::Acceleration => "acceleration",
        }
    }

    /// Parse `"acceleration" | "velocity" | "displacement"`; `None` for anything else.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|q| q.name() == s)
    }
}

impl Convention {
    /// Both conventions, the default first.
    pub const ALL: [Convention; 2] = [Convention::OneSidedHz, Convention::TwoSidedRad];

    /// The convention's name, as serde and [`Convention::parse`] read it.
    pub fn name(self) -> &'static str {
        match self {
            Convention::OneSidedHz => "one-sided-hz",
            Convention::TwoSidedRad => "two-sided-rad",
        }
    }

    /// Parse `"one-sided-hz" | "two-sided-rad"`; `None` for anything else.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == s)
    }

    /// Factor from the two-sided per-rad/s PSD to this convention.
    pub fn factor(self) -> f64 {
        match self {
            Convention::OneSidedHz => 2.0 * TAU,
            Convention::TwoSidedRad => 1.0,
        }
    }

    /// PSD unit of `q` in this convention, e.g. `(m/s^2)^2/Hz`.
    ///
    /// ```
    /// use groundvib_engine::{Convention, Quantity};
    /// assert_eq!(Convention::OneSidedHz.unit(Quantity::Acceleration), "(m/s^2)^2/Hz");
    /// assert_eq!(Convention::TwoSidedRad.unit(Quantity::Displacement), "m^2/(rad/s)");
    /// ```
    pub fn unit(self, q: Quantity) -> String {
        let base = match q {
            Quantity::Displacement => "m^2".to_owned(),
            _ => format!("({})^2", q.unit()),
        };
        match self {
            Convention::OneSidedHz => format!("{base}/Hz"),
            Convention::TwoSidedRad => format!("{base}/(rad/s)"),
        }
    }
}

/// A PSD value at `f_hz` (> 0) converted from `from` (quantity, convention) to `to`:
/// quantities differ by powers of `ω² = (2πf)²` ([`Quantity::factor`]), conventions by
/// [`Convention::factor`] (`G(f) = 4π S(2πf)`).
///
/// ```
/// use groundvib_engine::spectrum::convert_psd;
/// use groundvib_engine::{Convention, Quantity};
/// let w = 2.0 * std::f64::consts::PI * 3.0;
/// let acc = (Quantity::Acceleration, Convention::OneSidedHz);
/// let vel = (Quantity::Velocity, Convention::OneSidedHz);
/// assert!((convert_psd(3.0, 1.0, acc, vel) - 1.0 / (w * w)).abs() < 1e-15);
/// ```
pub fn convert_psd(
    f_hz: f64,
    value: f64,
    from: (Quantity, Convention),
    to: (Quantity, Convention),
) -> f64 {
    let w = TAU * f_hz;
    value / from.1.factor() * to.1.factor() * to.0.factor(w) / from.0.factor(w)
}

/// A validated list of frequencies in Hz (each finite, within `[F_MIN_HZ, F_MAX_HZ]`).
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyGrid(Vec<f64>);

impl FrequencyGrid {
    /// Explicit frequencies.
    ///
    /// # Errors
    /// [`Error::InvalidFrequencies`] naming the first bad value, or an empty list.
    pub fn from_hz(f: Vec<f64>) -> Result<Self, Error> {
        if f.is_empty() {
            return Err(Error::InvalidFrequencies {
                message: "the list is empty".into(),
            });
        }
        if f.len() > MAX_POINTS {
            return Err(Error::InvalidFrequencies {
                message: format!("{} points requested, at most {MAX_POINTS}", f.len()),
            });
        }
        if let Some(bad) = f
            .iter()
            .find(|x| !(x.is_finite() && **x >= F_MIN_HZ && **x <= F_MAX_HZ))
        {
            return Err(Error::InvalidFrequencies {
                message: format!(
                    "{} Hz is outside {F_MIN_HZ} <= f <= {F_MAX_HZ} Hz",
                    crate::format::shortest(*bad)
                ),
            });
        }
        Ok(Self(f))
    }

    /// `points` log-spaced frequencies from `fmin` to `fmax` Hz inclusive.
    ///
    /// # Errors
    /// [`Error::InvalidFrequencies`] for bad bounds, `fmin >= fmax`, or `points < 2`.
    ///
    /// ```
    /// use groundvib_engine::FrequencyGrid;
    /// let g = FrequencyGrid::log_spaced(0.5, 100.0, 512).unwrap();
    /// assert_eq!(g.hz().len(), 512);
    /// assert!((g.hz()[511] - 100.0).abs() < 1e-12);
    /// assert!(FrequencyGrid::log_spaced(10.0, 1.0, 5).is_err());
    /// ```
    pub fn log_spaced(fmin: f64, fmax: f64, points: usize) -> Result<Self, Error> {
        for (name, x) in [("fmin", fmin), ("fmax", fmax)] {
            if !(x.is_finite() && (F_MIN_HZ..=F_MAX_HZ).contains(&x)) {
                return Err(Error::InvalidFrequencies {
                    message: format!(
                        "{name} = {} Hz is outside {F_MIN_HZ} <= f <= {F_MAX_HZ} Hz",
                        crate::format::shortest(x)
                    ),
                });
            }
        }
        if fmin >= fmax {
            return Err(Error::InvalidFrequencies {
                message: format!("fmin = {fmin} Hz must be below fmax = {fmax} Hz"),
            });
        }
        if !(2..=MAX_POINTS).contains(&points) {
            return Err(Error::InvalidFrequencies {
                message: format!("points = {points} is outside 2 <= points <= {MAX_POINTS}"),
            });
        }
        let (l0, l1) = (fmin.ln(), fmax.ln());
        let last = (points - 1) as f64;
        let mut f: Vec<f64> = (0..points)
            .map(|i| (l0 + (l1 - l0) * i as f64 / last).exp())
            .collect();
        f[0] = fmin;
        f[points - 1] = fmax;
        Ok(Self(f))
    }

    /// The default axis: 512 log-spaced points from 0.5 to 100 Hz.
    pub fn default_axis() -> Self {
        Self::log_spaced(0.5, 100.0, 512).expect("constant grid is valid")
    }

    /// The frequencies, Hz.
    pub fn hz(&self) -> &[f64] {
        &self.0
    }
}

/// A computed ground PSD curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Curve {
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// PSD values in `unit`.
    pub psd: Vec<f64>,
    /// Unit of `psd`.
    pub unit: String,
    /// Quantity.
    #[serde(skip)]
    pub quantity: Quantity,
    /// Convention.
    #[serde(skip)]
    pub convention: Convention,
    /// Integrand evaluations per frequency.
    #[serde(skip)]
    pub evaluations: Vec<usize>,
    /// Whether every frequency met the quadrature tolerance.
    #[serde(skip)]
    pub converged: bool,
    /// Whether each value is the mean over its grid cell (railway mode, see
    /// [`Model::curve`]) rather than the value at its frequency; [`Curve::band_rms`] then
    /// integrates the cells as steps.
    #[serde(skip)]
    pub cell_averaged: bool,
}

impl Curve {
    /// The same curve in another quantity and convention ([`convert_psd`] at each frequency;
    /// the evaluation counts are not carried over).
    ///
    /// ```
    /// use groundvib_engine::{Convention, FrequencyGrid, Method, Model, Params, Quantity};
    /// let m = Model::new(&Params::paper());
    /// let grid = FrequencyGrid::from_hz(vec![2.0, 8.5]).unwrap();
    /// let acc = m.curve(&grid, Quantity::Acceleration, Convention::OneSidedHz, Method::ClosedForm);
    /// let vel = m.curve(&grid, Quantity::Velocity, Convention::TwoSidedRad, Method::ClosedForm);
    /// let c = acc.converted(Quantity::Velocity, Convention::TwoSidedRad);
    /// assert!((c.psd[1] / vel.psd[1] - 1.0).abs() < 1e-12);
    /// assert_eq!(c.unit, vel.unit);
    /// ```
    pub fn converted(&self, quantity: Quantity, convention: Convention) -> Curve {
        let psd = self
            .frequency_hz
            .iter()
            .zip(&self.psd)
            .map(|(f, y)| {
                convert_psd(
                    *f,
                    *y,
                    (self.quantity, self.convention),
                    (quantity, convention),
                )
            })
            .collect();
        Curve {
            frequency_hz: self.frequency_hz.clone(),
            psd,
            unit: convention.unit(quantity),
            quantity,
            convention,
            evaluations: Vec::new(),
            converged: self.converged,
            cell_averaged: self.cell_averaged,
        }
    }

    /// RMS over `[f_lo, f_hi]` Hz from the sampled curve: `sqrt(∫ G(f) df)` with the PSD taken
    /// as a power law between neighbouring samples (exact for straight lines on log-log axes).
    /// Uses the one-sided per-Hz form whatever the curve's convention. Cheap (no model
    /// evaluations): meant for live readouts; [`Model::band_rms`] is the accurate form.
    ///
    /// ```
    /// use groundvib_engine::{Convention, FrequencyGrid, Method, Model, Params, Quantity};
    /// let m = Model::new(&Params::paper());
    /// let c = m.curve(&FrequencyGrid::default_axis(), Quantity::Acceleration, Convention::OneSidedHz, Method::ClosedForm);
    /// let fast = c.band_rms(1.0, 20.0);
    /// let exact = m.band_rms(Quantity::Acceleration, 1.0, 20.0).unwrap();
    /// assert!((fast / exact - 1.0).abs() < 1e-2);
    /// ```
    pub fn band_rms(&self, f_lo: f64, f_hi: f64) -> f64 {
        finite_or_zero(self.weighted_integral(0, f_lo, f_hi).max(0.0).sqrt())
    }

    /// `∫ (2πf)^k G(f) df` over `[f_lo, f_hi]` (clipped to the curve) of the one-sided
    /// per-Hz form of the curve as drawn: a power law between neighbouring samples (a straight
    /// line where a value is not positive), or a constant over each cell of a cell-averaged
    /// curve; exact for that curve. `k = 0` is the mean square; see
    /// [`crate::assess::stats::Moments::from_curve`] for the others.
    pub fn weighted_integral(&self, k: i32, f_lo: f64, f_hi: f64) -> f64 {
        let to_one_sided = Convention::OneSidedHz.factor() / self.convention.factor();
        let f = &self.frequency_hz;
        let mut sum = 0.0;
        if self.cell_averaged && !f.is_empty() {
            let e = cell_edges(f);
            for (i, y) in self.psd.iter().enumerate() {
                let (a, b) = (e[i].max(f_lo), e[i + 1].min(f_hi));
                if b > a {
                    let kk = f64::from(k + 1);
                    sum += y * to_one_sided * TAU.powi(k) * (b.powi(k + 1) - a.powi(k + 1)) / kk;
                }
            }
        } else {
            for i in 1..f.len() {
                let (a, b) = (f[i - 1].max(f_lo), f[i].min(f_hi));
                if b <= a || b.is_nan() || a.is_nan() {
                    continue;
                }
                let (f1, f2) = (f[i - 1], f[i]);
                let (y1, y2) = (self.psd[i - 1] * to_one_sided, self.psd[i] * to_one_sided);
                sum += power_law_integral(k, f1, y1, f2, y2, a, b);
            }
        }
        sum
    }

    /// Local maxima of the sampled curve (no model evaluations), refined by a parabola through
    /// the three samples in `(ln f, ln PSD)`; ordered by frequency.
    pub fn sampled_maxima(&self) -> Vec<Peak> {
        let (f, y) = (&self.frequency_hz, &self.psd);
        let mut out = Vec::new();
        for i in 1..f.len().saturating_sub(1) {
            if y[i] > y[i - 1] && y[i] >= y[i + 1] && y[i - 1] > 0.0 && y[i + 1] > 0.0 {
                let (x0, x1, x2) = (f[i - 1].ln(), f[i].ln(), f[i + 1].ln());
                let (z0, z1, z2) = (y[i - 1].ln(), y[i].ln(), y[i + 1].ln());
                let d = (x0 - x1) * (x0 - x2) * (x1 - x2);
                let a = (x2 * (z1 - z0) + x1 * (z0 - z2) + x0 * (z2 - z1)) / d;
                let b = (x2 * x2 * (z0 - z1) + x1 * x1 * (z2 - z0) + x0 * x0 * (z1 - z2)) / d;
                let c = z1 - a * x1 * x1 - b * x1;
                let xv = if a < 0.0 {
                    (-b / (2.0 * a)).clamp(x0, x2)
                } else {
                    x1
                };
                let zv = a * xv * xv + b * xv + c;
                let (fp, yp) = if zv.is_finite() {
                    (xv.exp(), zv.exp().max(y[i]))
                } else {
                    (f[i], y[i])
                };
                out.push(Peak {
                    frequency_hz: fp,
                    psd: yp,
                });
            }
        }
        out
    }
}

/// `∫_a^b (2πf)^k y(f) df` with `y` the power law through `(f1, y1)` and `(f2, y2)`,
/// `f1 ≤ a < b ≤ f2` (the straight line when a sample is not positive).
#[allow(clippy::too_many_arguments)]
fn power_law_integral(k: i32, f1: f64, y1: f64, f2: f64, y2: f64, a: f64, b: f64) -> f64 {
    let w = TAU.powi(k);
    if !(y1 > 0.0 && y2 > 0.0) {
        // A straight line G = c0 + c1 f: ∫ f^k (c0 + c1 f) df.
        let c1 = (y2 - y1) / (f2 - f1);
        let c0 = y1 - c1 * f1;
        let kk = f64::from(k);
        return w
            * (c0 * (b.powi(k + 1) - a.powi(k + 1)) / (kk + 1.0)
                + c1 * (b.powi(k + 2) - a.powi(k + 2)) / (kk + 2.0));
    }
    // G f^k is the power law of exponent p.
    let p = (y2 / y1).ln() / (f2 / f1).ln() + f64::from(k);
    let q = p + 1.0;
    let ya = w * y1 * (a / f1).powf(p - f64::from(k)) * a.powi(k);
    if q.abs() < 1e-9 {
        ya * a * (b / a).ln()
    } else {
        ya * a / q * ((b / a).powf(q) - 1.0)
    }
}

/// A local maximum of a PSD curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// PSD value at the peak.
    pub psd: f64,
}

impl Model {
    /// Ground PSD of `quantity` in `convention` at one frequency `f_hz` (> 0).
    pub fn psd_at(&self, f_hz: f64, quantity: Quantity, convention: Convention) -> f64 {
        let w = TAU * f_hz;
        self.ground_displacement_psd(w).value * quantity.factor(w) * convention.factor()
    }

    /// The ground PSD curve over `grid`.
    ///
    /// In railway mode ([`Model::railway`]) each value is the PSD averaged over the grid
    /// cell around its frequency (edges at the geometric midpoints between neighbouring
    /// frequencies), so that the trains' spectral lines keep their power at any resolution;
    /// [`Model::psd_at`] gives the value at one frequency. The literal method is not used
    /// in railway mode.
    ///
    /// ```
    /// use groundvib_engine::{Convention, FrequencyGrid, Method, Model, Params, Quantity};
    /// let m = Model::new(&Params::paper());
    /// let g = FrequencyGrid::from_hz(vec![2.0, 5.0]).unwrap();
    /// let c = m.curve(&g, Quantity::Acceleration, Convention::OneSidedHz, Method::ClosedForm);
    /// assert_eq!(c.unit, "(m/s^2)^2/Hz");
    /// assert!((c.psd[0] / 3.975666e-10 - 1.0).abs() < 1e-5);
    /// ```
    pub fn curve(
        &self,
        grid: &FrequencyGrid,
        quantity: Quantity,
        convention: Convention,
        method: Method,
    ) -> Curve {
        self.curve_on(grid, quantity, convention, method, 1)
    }

    /// [`Model::curve`] with the frequencies split into contiguous chunks dealt round-robin
    /// over `threads` threads (`std::thread::scope`); the result is bit-identical to [`Model::curve`], since
    /// every frequency is computed by the same code whichever thread runs it. Grids shorter
    /// than [`PARALLEL_MIN_POINTS`], `threads <= 1`, and wasm32 (no threads) run on the
    /// calling thread.
    ///
    /// ```
    /// use groundvib_engine::{Convention, FrequencyGrid, Method, Model, Params, Quantity};
    /// let m = Model::new(&Params::paper());
    /// let g = FrequencyGrid::log_spaced(0.5, 100.0, 200).unwrap();
    /// let (q, c) = (Quantity::Acceleration, Convention::OneSidedHz);
    /// let serial = m.curve(&g, q, c, Method::ClosedForm);
    /// assert_eq!(m.curve_parallel(&g, q, c, Method::ClosedForm, 4), serial);
    /// ```
    pub fn curve_parallel(
        &self,
        grid: &FrequencyGrid,
        quantity: Quantity,
        convention: Convention,
        method: Method,
        threads: usize,
    ) -> Curve {
        self.curve_on(grid, quantity, convention, method, threads)
    }

    /// [`Model::curve`] on `threads` threads (see [`Model::curve_parallel`]).
    fn curve_on(
        &self,
        grid: &FrequencyGrid,
        quantity: Quantity,
        convention: Convention,
        method: Method,
        threads: usize,
    ) -> Curve {
        if let Some(t) = self.trains() {
            return self.rail_curve(t, grid, quantity, convention, threads);
        }
        let f = grid.hz();
        let points = in_blocks(f.len(), threads, |range| {
            let mut planner = rustfft::FftPlanner::new();
            range
                .map(|i| {
                    let w = TAU * f[i];
                    let r = match method {
                        Method::ClosedForm => self.ground_displacement_psd(w),
                        Method::Literal => self.ground_displacement_psd_literal(w, &mut planner),
                    };
                    let y = finite_or_zero(r.value * quantity.factor(w) * convention.factor());
                    (y, r.evaluations, r.converged)
                })
                .collect()
        });
        Curve {
            frequency_hz: f.to_vec(),
            psd: points.iter().map(|p| p.0).collect(),
            unit: convention.unit(quantity),
            quantity,
            convention,
            evaluations: points.iter().map(|p| p.1).collect(),
            converged: points.iter().all(|p| p.2),
            cell_averaged: false,
        }
    }

    /// [`Model::curve`] in railway mode: eq. (6) per unit mass spectrum at the grid
    /// frequencies, interpolated as a power law between them, times the trains' mass spectrum
    /// sampled densely across each cell ([`TrainStream::cell_samples`]); each value is the
    /// cell's mean. Both passes are split over `threads` ([`Model::curve_parallel`]).
    fn rail_curve(
        &self,
        trains: &TrainStream,
        grid: &FrequencyGrid,
        quantity: Quantity,
        convention: Convention,
        threads: usize,
    ) -> Curve {
        let f = grid.hz();
        let v = self.traffic().v;
        // Per unit mass spectrum, already in the output quantity and convention.
        let points = in_blocks(f.len(), threads, |range| {
            range
                .map(|i| {
                    let w = TAU * f[i];
                    let r = self.ground_displacement_psd_mass(w, 1.0, GROUND_REL_TOL);
                    let y = finite_or_zero(r.value * quantity.factor(w) * convention.factor());
                    (y, r.evaluations, r.converged)
                })
                .collect()
        });
        let unit: Vec<f64> = points.iter().map(|p| p.0).collect();
        let edges = cell_edges(f);
        let n = f.len();
        let interp = |x: f64, i: usize| {
            // Power law through the neighbours of cell i on the side of x.
            if n == 1 {
                return unit[0];
            }
            let j = if x < f[i] { i.max(1) - 1 } else { i.min(n - 2) };
            let (y0, y1) = (unit[j], unit[j + 1]);
            if y0 <= 0.0 || y1 <= 0.0 {
                return if x < f[i] {
                    y0.min(unit[i])
                } else {
                    y1.min(unit[i])
                };
            }
            let t = (x / f[j]).ln() / (f[j + 1] / f[j]).ln();
            y0 * (y1 / y0).powf(t)
        };
        let psd = in_blocks(n, threads, |range| {
            range
                .map(|i| {
                    let (lo, hi) = (edges[i], edges[i + 1]);
                    let m = trains.cell_samples(TAU * lo / v, TAU * hi / v);
                    let h = (hi - lo) / m as f64;
                    let sum: f64 = (0..m)
                        .map(|s| {
                            let x = lo + (s as f64 + 0.5) * h;
                            interp(x, i) * trains.mass_psd(TAU * x / v)
                        })
                        .sum();
                    finite_or_zero(sum / m as f64)
                })
                .collect()
        });
        Curve {
            frequency_hz: f.to_vec(),
            psd,
            unit: convention.unit(quantity),
            quantity,
            convention,
            evaluations: points.iter().map(|p| p.1).collect(),
            converged: points.iter().all(|p| p.2),
            cell_averaged: true,
        }
    }

    /// RMS of `quantity` in the band `[f_lo, f_hi]` Hz: `sqrt(∫ G(f) df)` with the one-sided
    /// PSD, by adaptive quadrature in `ln f` with breaks at the Doppler-shifted vehicle modes.
    ///
    /// # Errors
    /// [`Error::InvalidFrequencies`] if the band is not inside the engine's frequency range or
    /// `f_lo >= f_hi`; [`Error::OverBudget`] (key `fmax`) if it would take more than the
    /// default work budget's integrand evaluations ([`crate::budget::Meter`]).
    pub fn band_rms(&self, quantity: Quantity, f_lo: f64, f_hi: f64) -> Result<f64, Error> {
        let mut meter = Meter::new(&crate::budget::Budget::default());
        match self.band_rms_metered(quantity, f_lo, f_hi, &mut meter)? {
            Some(rms) => Ok(rms),
            None => Err(crate::assess::bands::over_bands(&meter, f_lo, f_hi)),
        }
    }

    /// [`Model::band_rms`] and the eq. (6) integrand evaluations it took.
    ///
    /// # Errors
    /// As [`Model::band_rms`].
    pub fn band_rms_counted(
        &self,
        quantity: Quantity,
        f_lo: f64,
        f_hi: f64,
    ) -> Result<(f64, u64), Error> {
        let mut meter = Meter::with_allowance(u64::MAX);
        let rms = self.band_rms_metered(quantity, f_lo, f_hi, &mut meter)?;
        Ok((rms.unwrap_or(0.0), meter.used))
    }

    /// One value of a metered band integrand in `ln f` (for [`integrate_noisy`]): the
    /// one-sided per-Hz PSD of `quantity` times `f` at `f = exp(lnf)`, the relative noise of
    /// its eq. (6) value where that is worse than eq. (6)'s own tolerance (else 0: its error
    /// estimates are otherwise far above its actual errors), and `ω = 2πf`; the wavenumber
    /// integral's evaluations are added to `used`. The band levels and the spectral moments
    /// (`assess::stats`, which weight it by `ω^k`) share it.
    pub(crate) fn band_integrand(
        &self,
        quantity: Quantity,
        lnf: f64,
        used: &core::cell::Cell<u64>,
    ) -> (f64, f64, f64) {
        let f = lnf.exp();
        let w = TAU * f;
        let g = self.ground_displacement_psd(w);
        used.set(used.get().saturating_add(g.evaluations as u64));
        let rel = g.abs_error / g.value;
        let noise = if g.value > 0.0 && rel > GROUND_REL_TOL {
            rel
        } else {
            0.0
        };
        (
            g.value * quantity.factor(w) * Convention::OneSidedHz.factor() * f,
            noise,
            w,
        )
    }
    /// [`Model::band_rms`] on a work meter shared with other band integrals
    /// ([`crate::budget::Meter`]): the integral starts only if the meter has room, and its
    /// rule stops refining when the meter has none; `Ok(None)` then (the meter's `ran_out`
    /// set), else the RMS, with the band and its evaluations noted in `meter.done`.
    ///
    /// The band's tolerance is no tighter than its integrand is known: where eq. (6) stops at
    /// its attainable accuracy (a feature narrower than double precision resolves), its values
    /// carry that relative noise, and a band rule asked for more spends its whole cap on the
    /// noise (issue 26: 4,000 values of up to 20,000 evaluations each per band, 28 s for one
    /// random set). [`BAND_NOISE_FACTOR`] times the largest relative error of the values seen
    /// so far raises the tolerance, where that error is above eq. (6)'s own tolerance
    /// [`GROUND_REL_TOL`].
    ///
    /// # Errors
    /// As [`Model::band_rms`].
    pub fn band_rms_metered(
        &self,
        quantity: Quantity,
        f_lo: f64,
        f_hi: f64,
        meter: &mut Meter,
    ) -> Result<Option<f64>, Error> {
        FrequencyGrid::log_spaced(f_lo, f_hi, 2)?;
        if !meter.has_room() {
            meter.ran_out = true;
            return Ok(None);
        }
        if self.trains().is_some() {
            // Lines: cell averages on a fine grid carry their power exactly.
            let decades = (f_hi / f_lo).log10();
            let points = ((RAIL_BAND_POINTS_PER_DECADE * decades).ceil() as usize).max(16);
            meter.first_step = meter.first_step.max(points as u64 * INTEGRAL_MAX_EVALS);
            let grid = FrequencyGrid::log_spaced(f_lo, f_hi, points)?;
            let c = self.curve(&grid, quantity, Convention::OneSidedHz, Method::ClosedForm);
            let evals: u64 = c.evaluations.iter().map(|&e| e as u64).sum();
            meter.add(evals);
            meter.done.push((f_lo, f_hi, evals));
            return Ok(Some(c.band_rms(f_lo, f_hi)));
        }
        let segs: Vec<_> = self
            .band_breaks(f_lo, f_hi)
            .windows(2)
            .map(|w| Map::Identity.segment(w[0], w[1]))
            .collect();
        meter.first_step = meter.first_step.max(Meter::road_first_step(segs.len()));
        let used = core::cell::Cell::new(meter.used);
        let allowance = meter.allowance;
        let plan = Plan {
            rel_tol: BAND_REL_TOL,
            abs_tol: 0.0,
            max_evals: BAND_MAX_EVALS,
            noise_factor: BAND_NOISE_FACTOR,
        };
        let r = integrate_noisy(
            |lnf| {
                let (y, noise, _) = self.band_integrand(quantity, lnf, &used);
                (y, noise)
            },
            &segs,
            plan,
            || used.get() < allowance,
        );
        let evals = used.get() - meter.used;
        meter.used = used.get();
        if !r.converged && !meter.has_room() {
            meter.ran_out = true;
            return Ok(None);
        }
        meter.done.push((f_lo, f_hi, evals));
        Ok(Some(r.value.max(0.0).sqrt()))
    }

    /// Breakpoints (in `ln f`) of a band integral over `[f_lo, f_hi]` Hz: the ends and every
    /// vehicle mode `f0` with its Doppler-shifted images `f0/(1 ± v/v_R)` inside the band.
    pub(crate) fn band_breaks(&self, f_lo: f64, f_hi: f64) -> Vec<f64> {
        let ratio = self.traffic().v / self.halfspace().v_r;
        let mut breaks: Vec<f64> = vec![f_lo.ln(), f_hi.ln()];
        for m in &self.modes().damped {
            let f0 = m.natural_hz();
            for f in [f0, f0 / (1.0 + ratio), f0 / (1.0 - ratio).abs().max(1e-9)] {
                if f > f_lo && f < f_hi {
                    breaks.push(f.ln());
                }
            }
        }
        breaks.sort_by(f64::total_cmp);
        breaks.dedup();
        breaks
    }

    /// Local maxima of the PSD sampled on `grid`, each refined by golden-section search on the
    /// model between its neighbours; ordered by frequency.
    pub fn local_maxima(
        &self,
        grid: &FrequencyGrid,
        quantity: Quantity,
        convention: Convention,
    ) -> Vec<Peak> {
        let c = self.curve(grid, quantity, convention, Method::ClosedForm);
        let f = &c.frequency_hz;
        let y = &c.psd;
        let mut peaks = Vec::new();
        for i in 1..f.len().saturating_sub(1) {
            if y[i] > y[i - 1] && y[i] >= y[i + 1] {
                let (fp, yp) =
                    golden_max(|x| self.psd_at(x, quantity, convention), f[i - 1], f[i + 1]);
                peaks.push(Peak {
                    frequency_hz: fp,
                    psd: yp,
                });
            }
        }
        peaks
    }

    /// The intermediate spectra of the chain sampled on `grid`, for teaching.
    pub fn chain(&self, grid: &FrequencyGrid) -> Chain {
        let v = self.traffic().v;
        let a = self.params().values().a;
        let mut out = Chain::default();
        for &f in grid.hz() {
            let w = TAU * f;
            let beta = w / v;
            out.frequency_hz.push(f);
            out.road_wavenumber.push(beta);
            out.road_psd.push(self.road().psd(beta));
            out.vehicle_gain_sq.push(self.vehicle().accel_gain_sq(w));
            out.vehicle_accel_psd.push(self.accel_field_psd(beta) / v);
            out.mass_psd.push(self.mass_psd(beta));
            out.halfspace_gain_sq
                .push(self.halfspace().frf_literal(a, w).norm_sqr());
            out.ground_displacement_psd
                .push(self.ground_displacement_psd(w).value);
        }
        out
    }
}

/// The stages of the chain on a frequency axis (all two-sided, per rad/s or per rad/m).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Chain {
    /// Frequencies `f`, Hz.
    pub frequency_hz: Vec<f64>,
    /// Road wavenumber `β = 2πf/v` that a vehicle turns into frequency `f`, rad/m.
    pub road_wavenumber: Vec<f64>,
    /// Road roughness `S_yy(β)` (eq. 7), m³/rad.
    pub road_psd: Vec<f64>,
    /// Vehicle gain `|H_z̈y(2πf)|²` (Fig. 2), 1/s⁴.
    pub vehicle_gain_sq: Vec<f64>,
    /// Weighted acceleration of one vehicle in time, `S_z̈z̈(β)/v` (eq. 8), (m/s²)²/(rad/s).
    pub vehicle_accel_psd: Vec<f64>,
    /// Axle-mass spectrum `S_mm(β)` (eq. 9), kg²/m.
    pub mass_psd: Vec<f64>,
    /// Half-space gain `|H(a,ω)|²` at the receiver distance (eq. 13), (m/N)².
    pub halfspace_gain_sq: Vec<f64>,
    /// Ground displacement PSD `S_ww(a,ω)` (eq. 6), m²/(rad/s).
    pub ground_displacement_psd: Vec<f64>,
}

/// Golden-section search for the maximum of `g` on `[lo, hi]` (to
/// [`PEAK_REL_TOL`](crate::tolerances::PEAK_REL_TOL)): the argument and the value.
pub(crate) fn golden_max(g: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> (f64, f64) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = hi - r * (hi - lo);
    let mut x2 = lo + r * (hi - lo);
    let (mut g1, mut g2) = (g(x1), g(x2));
    for _ in 0..200 {
        if hi - lo <= PEAK_REL_TOL * hi {
            break;
        }
        if g1 < g2 {
            lo = x1;
            x1 = x2;
            g1 = g2;
            x2 = lo + r * (hi - lo);
            g2 = g(x2);
        } else {
            hi = x2;
            x2 = x1;
            g2 = g1;
            x1 = hi - r * (hi - lo);
            g1 = g(x1);
        }
    }
    if g1 > g2 {
        (x1, g1)
    } else {
        (x2, g2)
    }
}

/// Band RMS of `quantity` over `[f_lo, f_hi]` Hz at each distance of `distances_m`, from
/// `model` (road or railway) moved to each distance (`a`), by [`Curve::band_rms`] on `points`
/// log-spaced frequencies: the live form of the distance plot (the accurate form is
/// [`Model::band_rms`] per distance). Returns `(distance m, RMS)` pairs.
///
/// # Errors
/// [`Error::InvalidFrequencies`] for a bad band or fewer than 2 points;
/// [`Error::OutOfRange`] naming `a` for a distance outside its range.
///
/// ```
/// use groundvib_engine::spectrum::rms_vs_distance;
/// use groundvib_engine::{Model, Params, Quantity};
/// let m = Model::new(&Params::paper());
/// let r = rms_vs_distance(&m, Quantity::Acceleration, 1.0, 20.0, &[20.0, 80.0], 64).unwrap();
/// assert!(r[1].1 < r[0].1);
/// ```
pub fn rms_vs_distance(
    model: &Model,
    quantity: Quantity,
    f_lo: f64,
    f_hi: f64,
    distances_m: &[f64],
    points: usize,
) -> Result<Vec<(f64, f64)>, Error> {
    let grid = FrequencyGrid::log_spaced(f_lo, f_hi, points)?;
    let mut out = Vec::with_capacity(distances_m.len());
    for &d in distances_m {
        let m = model.with_params(&model.params().with("a", d)?);
        let c = m.curve(&grid, quantity, Convention::OneSidedHz, Method::ClosedForm);
        out.push((d, c.band_rms(f_lo, f_hi)));
    }
    Ok(out)
}

/// Shortest grid that [`Model::curve_parallel`] splits over threads: below it, starting the
/// threads costs more than they save (a frequency takes a few microseconds).
pub const PARALLEL_MIN_POINTS: usize = 64;

/// Contiguous chunks of the grid dealt to each thread of [`Model::curve_parallel`].
#[cfg(not(target_arch = "wasm32"))]
const CHUNKS_PER_THREAD: usize = 8;

/// `work` over `0..n` on at most `threads` threads (each with at least
/// [`PARALLEL_MIN_POINTS`] / 2 points), the results concatenated in order; on the calling
/// thread when one thread would do. The grid is cut into [`CHUNKS_PER_THREAD`] contiguous
/// chunks per thread, dealt round-robin: the cost of a frequency varies along the axis (the
/// low frequencies have the most features), so that every thread gets a share of each part
/// instead of one thread the costly end. A panic in a chunk (an engine bug: the model is
/// infallible) is passed on to the caller.
#[cfg(not(target_arch = "wasm32"))]
fn in_blocks<T: Send>(
    n: usize,
    threads: usize,
    work: impl Fn(core::ops::Range<usize>) -> Vec<T> + Sync,
) -> Vec<T> {
    let workers = threads.min(n / (PARALLEL_MIN_POINTS / 2)).max(1);
    if workers == 1 || n < PARALLEL_MIN_POINTS {
        return work(0..n);
    }
    let size = n.div_ceil(workers * CHUNKS_PER_THREAD).max(1);
    let chunks: Vec<core::ops::Range<usize>> = (0..n)
        .step_by(size)
        .map(|lo| lo..(lo + size).min(n))
        .collect();
    std::thread::scope(|scope| {
        let (work, chunks) = (&work, &chunks);
        let run = move |t: usize| {
            chunks
                .iter()
                .skip(t)
                .step_by(workers)
                .map(|r| work(r.clone()))
                .collect::<Vec<_>>()
        };
        // A thread that cannot start (the system's limit) is no error: its share runs on
        // this thread, with the same result.
        let handles: Vec<_> = (0..workers)
            .map(|t| {
                std::thread::Builder::new()
                    .spawn_scoped(scope, move || run(t))
                    .map_err(|_| t)
            })
            .collect();
        let mut per_thread = Vec::with_capacity(workers);
        for h in handles {
            match h {
                Ok(h) => match h.join() {
                    Ok(done) => per_thread.push(done.into_iter()),
                    Err(panic) => std::panic::resume_unwind(panic),
                },
                Err(t) => per_thread.push(run(t).into_iter()),
            }
        }
        // Chunk c ran on thread c mod workers, as that thread's (c / workers)-th.
        let mut out = Vec::with_capacity(n);
        for c in 0..chunks.len() {
            if let Some(block) = per_thread[c % workers].next() {
                out.extend(block);
            }
        }
        out
    })
}

/// wasm32 has no threads: one block on the calling thread.
#[cfg(target_arch = "wasm32")]
fn in_blocks<T>(
    n: usize,
    _threads: usize,
    work: impl Fn(core::ops::Range<usize>) -> Vec<T>,
) -> Vec<T> {
    work(0..n)
}

/// `y` when it is finite and positive, else 0: the one clamp of every PSD and RMS output, so
/// that no NaN or infinity reaches a caller.
fn finite_or_zero(y: f64) -> f64 {
    if y.is_finite() && y > 0.0 {
        y
    } else {
        0.0
    }
}

/// Cell edges of a frequency list: geometric midpoints between neighbours, the end cells
/// mirrored (one frequency: a cell of ±1 % around it).
pub(crate) fn cell_edges(f: &[f64]) -> Vec<f64> {
    let n = f.len();
    let mut e = Vec::with_capacity(n + 1);
    if n == 1 {
        return vec![f[0] / 1.01, f[0] * 1.01];
    }
    e.push(f[0] * (f[0] / f[1]).sqrt());
    for w in f.windows(2) {
        e.push((w[0] * w[1]).sqrt());
    }
    e.push(f[n - 1] * (f[n - 1] / f[n - 2]).sqrt());
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn psd_conversions_use_omega_powers_and_4_pi() {
        let f = 3.0;
        let w = TAU * f;
        let acc = (Quantity::Acceleration, Convention::OneSidedHz);
        let vel = (Quantity::Velocity, Convention::OneSidedHz);
        let disp2 = (Quantity::Displacement, Convention::TwoSidedRad);
        assert!((convert_psd(f, 1.0, acc, vel) - 1.0 / (w * w)).abs() < 1e-15);
        let d = convert_psd(f, 1.0, acc, disp2);
        assert!((d / (1.0 / w.powi(4) / (2.0 * TAU)) - 1.0).abs() < 1e-12);
        assert!((convert_psd(f, d, disp2, acc) - 1.0).abs() < 1e-12);
    }
}
