//! The random process itself, simulated: vehicles arriving as a Poisson stream with random
//! axle masses drive over a random road profile drawn from eq. 7; each axle's force comes
//! from the two-degree-of-freedom vehicle; the half-space carries the load to the receiver.
//! Averaged over realisations, the periodogram of the ground record converges to the model's
//! PSD — the estimate's scatter shrinking as `1/√n` — which is what this module lets a student
//! watch (and what its tests check).
//!
//! # Method: a periodic road
//!
//! The road is a ring of length `L` (periodic in `x`); every vehicle drives at the speed `v`,
//! so the traffic pattern repeats after `T = L/v` and the ground record is periodic with
//! period `T`, resolved at the frequencies `f_s = s v/L`, `s = 1, 2, …`. Each realisation draws
//!
//! * the road profile `y(x) = Σ_k y_k e^{iβ_k x}`, `β_k = 2πk/L`, with independent complex
//!   Gaussian `y_k`, `E|y_k|² = S_yy(β_k) Δβ` (eq. 7, `Δβ = 2π/L`; `y_{−k} = conj y_k`, no mean);
//! * the axle field `z̈(x) = Σ_k z_k e^{iβ_k x}`, `z_k = H_z̈y(vβ_k) y_k`: every vehicle passing
//!   `x` has the same response to the profile behind it (Fig. 2, the complex frequency
//!   response of [`crate::model::vehicle::Vehicle::accel_frf`]);
//! * the axles: a Poisson number of mean `L/u0`, uniform positions `ξ_j` on the ring, masses
//!   from a gamma distribution of mean `m̄1` and standard deviation `σ_m1` (positive; only the
//!   first two moments enter eq. 9), each spread over the patch `w0`; their mass per metre
//!   has the Fourier coefficients `m_q = (1/L) Σ_j M_j sinc(κ_q w0/2) e^{−iκ_q ξ_j}` (exact).
//!
//! The load `p(x,t) = m(x − vt) z̈(x)` (eq. 10's construction) then has only the components
//! `(γ, ω) = (β_k − κ_s, κ_s v)`, and the receiver's displacement is, exactly,
//!
//! `w(t) = Σ_{s≠0} d_s e^{iω_s t}`, `d_s = 2π m_{−s} Σ_k G(a, β_k − ω_s/v, ω_s) z_k`
//!
//! with `G` the closed-form transform of eq. 5.1 ([`crate::model::halfspace::HalfSpace::transform_closed`]).
//! The periodogram of the record is `Ŝ(ω_s) = T|d_s|²/2π` (two-sided per rad/s, displacement),
//! whose expectation is the wavenumber integral of eq. 6 as a sum with step `Δβ = 2π/L`.
//!
//! # The discretisation, stated
//!
//! That sum is the physics of the ring: the traffic's periodic images `L` apart. It equals the
//! model's integral where the Rayleigh peaks (half-width `α = Dω²/2v_R`) are resolved by the
//! step, i.e. where the images are damped out: `α L ≥ 2π` (an image `L` away is weaker by
//! `e^{−αL} ≤ e^{−2π}`). Those are the *resolved frequencies* ([`Simulation::resolved`]);
//! [`Simulation::expected`] gives the sum itself, so the discretisation error can be read.
//!
//! # The confidence band of the estimate
//!
//! Each value `|d_s|²` is the product of two independent, nearly exponential variables (the
//! axles' `|m_{−s}|²` and the field's `|Σ G z|²`), so its relative variance is 3 rather than 1:
//! an average of `n` realisations behaves like a `χ²_ν/ν` variable with `ν = 2n/3` equivalent
//! degrees of freedom ([`chi2_band`]).

use num_complex::Complex64;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Gamma, StandardNormal};

use crate::budget::{count, largest_fit, smallest_fit, Budget, Cost};
use crate::error::Error;
use crate::model::ground::Model;
use crate::model::patch::sinc;
use crate::params::{spec, Params};
use crate::spectrum::{Convention, Quantity};
use crate::tolerances::{
    SIM_TAIL_EXPONENT, WEIGHT_FIELD, WEIGHT_PHASE, WEIGHT_SUM_TERM, WEIGHT_TRANSFORM,
};

const TAU: f64 = core::f64::consts::TAU;

/// Shortest and longest ring, m.
pub const SIM_LENGTH_RANGE_M: (f64, f64) = (64.0, 65_536.0);
/// Most resolved frequencies `s` of a simulation.
pub const SIM_MAX_FREQUENCIES: usize = 20_000;
/// Most realisations run at once.
pub const SIM_MAX_REALISATIONS: usize = 4096;

/// A simulation set-up: the model, the ring, the frequencies.
#[derive(Debug, Clone)]
pub struct Simulation {
    params: Params,
    model: Model,
    length_m: f64,
    /// `ω_s`, rad/s, `s = 1..=S`.
    omegas: Vec<f64>,
    /// Highest `k` of the field needed.
    k_max: usize,
}

/// One realisation: the receiver's displacement coefficients `d_s` and the axles.
#[derive(Debug, Clone, PartialEq)]
pub struct Realisation {
    /// `d_s` for `s = 1..=S`, m.
    pub coefficients: Vec<Complex64>,
    /// The axles at `t = 0`: `(position m, mass kg)`.
    pub axles: Vec<(f64, f64)>,
}

impl Simulation {
    /// A ring of `length_m` metres for the road model of `params`, resolving the frequencies
    /// `s v/L` up to `f_max_hz`.
    ///
    /// # Errors
    /// [`Error::InvalidOption`] (key `length_m` or `f_max_hz`) for a ring outside
    /// [`SIM_LENGTH_RANGE_M`] or a frequency range with no, or more than
    /// [`SIM_MAX_FREQUENCIES`], frequencies.
    pub fn new(params: &Params, length_m: f64, f_max_hz: f64) -> Result<Self, Error> {
        let (lo, hi) = SIM_LENGTH_RANGE_M;
        if !(length_m.is_finite() && (lo..=hi).contains(&length_m)) {
            return Err(Error::InvalidOption {
                key: "length_m".into(),
                message: format!("a ring of {length_m} m: expected {lo} to {hi} m"),
            });
        }
        let v = params.values().v;
        let df = v / length_m;
        let count = (f_max_hz / df).floor();
        if !(count.is_finite() && count >= 1.0 && count <= SIM_MAX_FREQUENCIES as f64) {
            return Err(Error::InvalidOption {
                key: "f_max_hz".into(),
                message: format!(
                    "up to {f_max_hz} Hz at a spacing of v/L = {} Hz gives {count} frequencies: expected 1 to {SIM_MAX_FREQUENCIES}",
                    crate::format::sig4(df)
                ),
            });
        }
        let model = Model::new(params);
        let omegas: Vec<f64> = (1..=count as usize).map(|s| TAU * s as f64 * df).collect();
        let w_max = omegas[omegas.len() - 1];
        let k_max = (((w_max / v + gamma_cut(&model, w_max)) * length_m / TAU).ceil() as usize)
            .saturating_add(1);
        Ok(Self {
            params: *params,
            model,
            length_m,
            omegas,
            k_max,
        })
    }

    /// The frequencies `f_s = s v/L`, Hz.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.omegas.iter().map(|w| w / TAU).collect()
    }

    /// The ring's length, m.
    pub fn length_m(&self) -> f64 {
        self.length_m
    }

    /// The period `T = L/v` of the traffic pattern and of the record, s.
    pub fn period_s(&self) -> f64 {
        self.length_m / self.params.values().v
    }

    /// Whether each frequency is resolved: `α L ≥ 2π` (see the module docs).
    pub fn resolved(&self) -> Vec<bool> {
        self.omegas
            .iter()
            .map(|&w| self.model.halfspace().wavenumber(w).1 * self.length_m >= TAU)
            .collect()
    }

    /// The field coefficients `k` that meet frequency `ω`: `β_k` within the cut-off of
    /// `ω/v`.
    fn k_range(&self, w: f64) -> (i64, i64) {
        let v = self.params.values().v;
        let step = TAU / self.length_m;
        let g = gamma_cut(&self.model, w);
        let c = w / v;
        (
            ((c - g) / step).floor() as i64,
            ((c + g) / step).ceil() as i64,
        )
    }

    /// The expectation of the periodogram at each frequency (displacement, two-sided per
    /// rad/s): eq. 6 as the ring's sum with step `Δβ = 2π/L`.
    pub fn expected(&self) -> Vec<f64> {
        let v = self.params.values().v;
        let step = TAU / self.length_m;
        let a = self.params.values().a;
        let hs = self.model.halfspace();
        self.omegas
            .iter()
            .map(|&w| {
                let (k0, k1) = self.k_range(w);
                let mut sum = 0.0;
                for k in k0..=k1 {
                    let beta = k as f64 * step;
                    if k == 0 {
                        continue;
                    }
                    sum += hs.transform_closed_sq(a, beta - w / v, w)
                        * self.model.accel_field_psd(beta);
                }
                TAU * TAU * self.model.mass_psd(w / v) / v * sum * step
            })
            .collect()
    }

    /// The model's PSD at the simulation's frequencies in `quantity` and `convention`.
    pub fn theory(&self, quantity: Quantity, convention: Convention) -> Vec<f64> {
        self.omegas
            .iter()
            .map(|&w| self.model.psd_at(w / TAU, quantity, convention))
            .collect()
    }

    /// The number of realisations, checked: `1 <= n <= SIM_MAX_REALISATIONS` (before any
    /// seed is made).
    ///
    /// # Errors
    /// [`Error::InvalidOption`] (key `realisations`) otherwise.
    pub fn check_realisations(n: u64) -> Result<usize, Error> {
        if n == 0 || n > SIM_MAX_REALISATIONS as u64 {
            return Err(Error::InvalidOption {
                key: "realisations".into(),
                message: format!("{n} realisations: expected 1 to {SIM_MAX_REALISATIONS}"),
            });
        }
        Ok(n as usize)
    }

    /// The cost of [`Simulation::run`] with `realisations` realisations and of one
    /// [`Simulation::theory`] (upper bounds, from the counts alone; [`crate::budget`]):
    ///
    /// * per realisation, the field `z_k`, `k = 1..=k_max` (one frequency response each), the
    ///   axles (a Poisson count of mean `L/u0`, cut at `mean + 6√mean + 12`, which a
    ///   draw exceeds with a probability below 1e-9) and their phases at every frequency, and
    ///   one term of the wavenumber sum for every `(s, k)` pair;
    /// * once, the closed-form transform for every `(s, k)` pair, and one eq. (6) integral per
    ///   frequency for the theory;
    /// * the bytes of the fields, axles, mass coefficients, coefficients and seeds.
    pub fn cost(&self, realisations: usize) -> Cost {
        let r = realisations as f64;
        let s = self.omegas.len() as f64;
        let pairs: f64 = self
            .omegas
            .iter()
            .map(|&w| {
                let (k0, k1) = self.k_range_f(w);
                k1 - k0 + 1.0
            })
            .sum();
        let widest = self
            .omegas
            .iter()
            .map(|&w| {
                let (k0, k1) = self.k_range_f(w);
                k1 - k0 + 1.0
            })
            .fold(0.0, f64::max);
        let axles = self.axle_bound();
        let k_max = self.k_max_f();
        let evaluations = r
            * (WEIGHT_FIELD * k_max + WEIGHT_PHASE * s * axles + WEIGHT_SUM_TERM * pairs)
            + WEIGHT_TRANSFORM * pairs;
        let bytes = r * (16.0 * (k_max + 1.0) + 16.0 * axles + 16.0 * 3.0 * s + 8.0)
            + 32.0 * widest
            + 8.0 * s;
        Cost {
            evaluations: count(evaluations),
            integrals: count(s),
            samples: count(r * s),
            realisations: realisations as u64,
            bytes: count(bytes),
        }
    }

    /// The most axles one realisation draws: `mean + 6√mean + 12`, `mean = L/u0` (a Poisson
    /// draw above it, probability below 1e-9, is cut to it).
    fn axle_bound(&self) -> f64 {
        let mean = self.length_m / self.params.values().u0;
        (mean + 6.0 * mean.sqrt() + 12.0).floor()
    }

    /// `k_max` as a real number (no cast of a huge count).
    fn k_max_f(&self) -> f64 {
        let v = self.params.values().v;
        let w_max = self.omegas.last().copied().unwrap_or(0.0);
        ((w_max / v + gamma_cut(&self.model, w_max)) * self.length_m / TAU).ceil() + 1.0
    }

    /// [`Simulation::k_range`] as real numbers.
    fn k_range_f(&self, w: f64) -> (f64, f64) {
        let v = self.params.values().v;
        let step = TAU / self.length_m;
        let g = gamma_cut(&self.model, w);
        let c = w / v;
        (((c - g) / step).floor(), ((c + g) / step).ceil())
    }

    /// Refuse a run of `realisations` (and its theory) whose [`Simulation::cost`] is over
    /// `budget`, before anything is allocated, naming what drives the cost: the realisations
    /// when one would fit (with the most that fit), else the mean axle spacing `u0` when the
    /// axles' phases dominate, else the Rayleigh velocity `v_r` (the field's and the sum's
    /// wavenumbers reach `ω/v_R`), each with the value that would fit.
    ///
    /// # Errors
    /// [`Error::OverBudget`] as above; [`Error::InvalidOption`] (key `realisations`) outside
    /// `1..=SIM_MAX_REALISATIONS`.
    pub fn check_budget(&self, realisations: usize, budget: &Budget) -> Result<(), Error> {
        let n = Self::check_realisations(realisations as u64)?;
        let cost = self.cost(n);
        if budget.fits(&cost) {
            return Ok(());
        }
        let what = format!(
            "a simulation of {n} realisation{} on a {} m ring at {} frequencies",
            if n == 1 { "" } else { "s" },
            crate::format::sig4(self.length_m),
            self.omegas.len()
        );
        if n > 1 && budget.fits(&self.cost(1)) {
            let fit = largest_fit(1.0, n as f64, true, |x| budget.fits(&self.cost(x as usize)));
            return budget.check(&what, &cost, "realisations", n as f64, fit);
        }
        let p = self.params.values();
        let s = self.omegas.len() as f64;
        let axle_terms = WEIGHT_PHASE * s * self.axle_bound();
        let wave_terms = cost.evaluations as f64 / n as f64 - axle_terms;
        let with = |key: &str, x: f64| -> bool {
            self.params
                .with(key, x)
                .ok()
                .and_then(|q| Simulation::new(&q, self.length_m, self.omegas_f_max()).ok())
                .is_some_and(|sim| budget.fits(&sim.cost(n)))
        };
        let (key, value) = if axle_terms >= wave_terms {
            ("u0", p.u0)
        } else {
            ("v_r", p.v_r)
        };
        let hi = spec(key).map_or(value, |s| s.max);
        let fit = smallest_fit(value, hi, false, |x| with(key, x));
        budget.check(&what, &cost, key, value, fit)
    }

    /// The top frequency asked for, Hz (the highest resolved one).
    fn omegas_f_max(&self) -> f64 {
        self.omegas.last().copied().unwrap_or(0.0) / TAU * (1.0 + 1e-12)
    }

    /// Run realisations with the seeds `seeds` (realisation `i` from `ChaCha8Rng` seeded with
    /// `seeds[i]`; the same seed gives the same realisation everywhere), within the default
    /// [`Budget`]. `progress(done)` is called after each block of frequencies with the
    /// fraction done (for a page's progress mark); returning `false` from it cancels, and the
    /// realisations so far are dropped (`None`).
    ///
    /// # Errors
    /// [`Error::InvalidOption`] (key `realisations`) for none or more than
    /// [`SIM_MAX_REALISATIONS`]; [`Error::OverBudget`] for a run over the budget
    /// ([`Simulation::check_budget`]), before anything is allocated.
    pub fn run(
        &self,
        seeds: &[u64],
        progress: impl FnMut(f64) -> bool,
    ) -> Result<Option<Vec<Realisation>>, Error> {
        self.run_within(seeds, &Budget::default(), progress)
    }

    /// [`Simulation::run`] within `budget`.
    ///
    /// # Errors
    /// As [`Simulation::run`].
    pub fn run_within(
        &self,
        seeds: &[u64],
        budget: &Budget,
        progress: impl FnMut(f64) -> bool,
    ) -> Result<Option<Vec<Realisation>>, Error> {
        self.check_budget(seeds.len(), budget)?;
        let mut work = Cost::default();
        Ok(self.run_counted(seeds, progress, &mut work))
    }

    /// [`Simulation::run`] without the budget check, with the work it did counted in the units
    /// of [`Simulation::cost`]: for the property test that the estimate bounds it.
    ///
    /// # Errors
    /// [`Error::InvalidOption`] (key `realisations`) as [`Simulation::run`].
    pub fn run_counting(&self, seeds: &[u64]) -> Result<(Vec<Realisation>, Cost), Error> {
        Self::check_realisations(seeds.len() as u64)?;
        let mut work = Cost::default();
        let runs = self
            .run_counted(seeds, |_| true, &mut work)
            .unwrap_or_default();
        Ok((runs, work))
    }

    /// The body of [`Simulation::run`]: `seeds` checked, the budget too; the work done is
    /// added to `work`.
    fn run_counted(
        &self,
        seeds: &[u64],
        mut progress: impl FnMut(f64) -> bool,
        work: &mut Cost,
    ) -> Option<Vec<Realisation>> {
        let p = self.params.values();
        let v = p.v;
        let step = TAU / self.length_m;
        let s_count = self.omegas.len();
        // The most axles of one realisation (the bound of `cost`; a Poisson draw exceeds it
        // with a probability below 1e-9, and is cut to it).
        let axle_cap = self.axle_bound() as usize;
        // Per realisation: the field z_k for k = 0..=k_max (z_{−k} = conj z_k), the axles and
        // the mass coefficients m_{−s}.
        let mut fields = Vec::with_capacity(seeds.len());
        let mut masses = Vec::with_capacity(seeds.len());
        let mut axle_lists = Vec::with_capacity(seeds.len());
        let gamma = (p.sigma_m1 > 0.0).then(|| {
            let shape = p.m1 * p.m1 / (p.sigma_m1 * p.sigma_m1);
            Gamma::new(shape, p.m1 / shape).ok()
        });
        let mut bytes = 8 * (seeds.len() + s_count) as u64;
        let mut evaluations = 0u64;
        for &seed in seeds {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let mut z = vec![Complex64::new(0.0, 0.0); self.k_max + 1];
            for (k, zk) in z.iter_mut().enumerate().skip(1) {
                let beta = k as f64 * step;
                let sd = (self.model.road().psd(beta) * step / 2.0).sqrt();
                let re: f64 = StandardNormal.sample(&mut rng);
                let im: f64 = StandardNormal.sample(&mut rng);
                let y = Complex64::new(sd * re, sd * im);
                *zk = self.model.vehicle().accel_frf(v * beta) * y;
            }
            let n = poisson(&mut rng, self.length_m / p.u0).min(axle_cap);
            let axles: Vec<(f64, f64)> = (0..n)
                .map(|_| {
                    let x = rng.random::<f64>() * self.length_m;
                    let m = match &gamma {
                        Some(Some(g)) => g.sample(&mut rng),
                        _ => p.m1,
                    };
                    (x, m)
                })
                .collect();
            let m: Vec<Complex64> = self
                .omegas
                .iter()
                .map(|&w| {
                    let kappa = w / v;
                    let patch = sinc(0.5 * kappa * p.w0);
                    let sum: Complex64 = axles
                        .iter()
                        .map(|&(x, mass)| Complex64::from_polar(mass, kappa * x))
                        .sum();
                    sum * patch / self.length_m
                })
                .collect();
            evaluations +=
                count(WEIGHT_FIELD * self.k_max as f64 + WEIGHT_PHASE * (n * s_count) as f64);
            bytes += 16 * (z.capacity() + axles.capacity() + m.capacity()) as u64;
            fields.push(z);
            masses.push(m);
            axle_lists.push(axles);
        }
        let a = p.a;
        let hs = self.model.halfspace();
        let mut coefficients = vec![Vec::with_capacity(s_count); seeds.len()];
        bytes += 16 * (s_count * seeds.len()) as u64;
        // The widest row, known from the counts (and within the budget checked before).
        let widest = self
            .omegas
            .iter()
            .map(|&w| {
                let (k0, k1) = self.k_range(w);
                (k1 - k0 + 1).max(0) as usize
            })
            .max()
            .unwrap_or(0);
        let mut row: Vec<(usize, bool, Complex64)> = Vec::with_capacity(widest);
        let blocks = 50usize.min(s_count);
        let mut cancelled = false;
        for (s, &w) in self.omegas.iter().enumerate() {
            let (k0, k1) = self.k_range(w);
            row.clear();
            for k in k0..=k1 {
                if k == 0 || k.unsigned_abs() as usize > self.k_max {
                    continue;
                }
                let g = hs.transform_closed(a, k as f64 * step - w / v, w);
                row.push((k.unsigned_abs() as usize, k < 0, g));
            }
            evaluations +=
                count((WEIGHT_TRANSFORM + WEIGHT_SUM_TERM * seeds.len() as f64) * row.len() as f64);
            for (r, c) in coefficients.iter_mut().enumerate() {
                let z = &fields[r];
                let sum: Complex64 = row
                    .iter()
                    .map(|&(k, neg, g)| g * if neg { z[k].conj() } else { z[k] })
                    .sum();
                c.push(TAU * masses[r][s] * sum);
            }
            if (s + 1) % (s_count.div_ceil(blocks)) == 0
                && !progress((s + 1) as f64 / s_count as f64)
            {
                cancelled = true;
                break;
            }
        }
        bytes += 32 * row.capacity() as u64;
        *work = work.plus(Cost {
            evaluations,
            integrals: 0,
            samples: (s_count * seeds.len()) as u64,
            realisations: seeds.len() as u64,
            bytes,
        });
        if cancelled {
            return None;
        }
        Some(
            coefficients
                .into_iter()
                .zip(axle_lists)
                .map(|(coefficients, axles)| Realisation {
                    coefficients,
                    axles,
                })
                .collect(),
        )
    }

    /// The periodogram of a realisation's record in `quantity` and `convention`:
    /// `T|d_s|²/2π` (two-sided per rad/s, displacement) times the quantity's and
    /// convention's factors.
    pub fn periodogram(
        &self,
        r: &Realisation,
        quantity: Quantity,
        convention: Convention,
    ) -> Vec<f64> {
        let t = self.period_s();
        r.coefficients
            .iter()
            .zip(&self.omegas)
            .map(|(d, &w)| t * d.norm_sqr() / TAU * quantity.factor(w) * convention.factor())
            .collect()
    }

    /// The record of a realisation at the receiver, `samples` values over one period `T` of
    /// `quantity` (`w`, `ẇ` or `ẅ`, from the coefficients by an inverse DFT): `(time s,
    /// value)`.
    pub fn record(&self, r: &Realisation, quantity: Quantity, samples: usize) -> Vec<(f64, f64)> {
        let t = self.period_s();
        let n = samples.max(2);
        (0..n)
            .map(|i| {
                let ti = t * i as f64 / n as f64;
                let x: f64 = r
                    .coefficients
                    .iter()
                    .zip(&self.omegas)
                    .map(|(d, &w)| {
                        let factor = match quantity {
                            Quantity::Displacement => Complex64::new(1.0, 0.0),
                            Quantity::Velocity => Complex64::new(0.0, w),
                            Quantity::Acceleration => Complex64::new(-w * w, 0.0),
                        };
                        2.0 * (d * factor * Complex64::from_polar(1.0, w * ti)).re
                    })
                    .sum();
                (ti, x)
            })
            .collect()
    }
}

/// The half-width of the wavenumbers that meet frequency `ω` at the receiver: beyond
/// `√(k² + (SIM_TAIL_EXPONENT/2a)²)` the evanescent field is below `e^{−SIM_TAIL_EXPONENT}`.
fn gamma_cut(model: &Model, w: f64) -> f64 {
    let (k, alpha) = model.halfspace().wavenumber(w);
    let a = model.params().values().a;
    let tail = SIM_TAIL_EXPONENT / (2.0 * a);
    (k * k + tail * tail).sqrt() + 20.0 * alpha
}

/// A Poisson count of mean `mean` (Knuth's product method below 30, a rounded normal with
/// continuity correction above).
fn poisson(rng: &mut ChaCha8Rng, mean: f64) -> usize {
    if mean < 30.0 {
        let limit = (-mean).exp();
        let mut k = 0usize;
        let mut p = rng.random::<f64>();
        while p > limit {
            k += 1;
            p *= rng.random::<f64>();
        }
        k
    } else {
        let z: f64 = StandardNormal.sample(rng);
        (mean + mean.sqrt() * z).round().max(0.0) as usize
    }
}

/// The seed of realisation `i` of a run seeded with `seed`: the SplitMix64 finaliser
/// (Steele, Lea & Flood 2014) of both, so that neighbouring seeds and realisations give
/// distinct streams. `groundvib simulate` and the page's simulation use it, so that one seed
/// gives the same realisations in both.
///
/// ```
/// use groundvib_engine::model::simulation::realisation_seed;
/// assert_eq!(realisation_seed(1, 0), realisation_seed(1, 0));
/// assert_ne!(realisation_seed(1, 0), realisation_seed(1, 1));
/// assert_ne!(realisation_seed(1, 0), realisation_seed(2, 0));
/// ```
pub fn realisation_seed(seed: u64, i: u64) -> u64 {
    let mut z = seed
        .wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add(i.wrapping_add(1).wrapping_mul(0xBF58_476D_1CE4_E5B9));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The ratio band of an average of `n` realisations' periodograms about its expectation at
/// confidence `level` (e.g. 0.95): the quantiles of `χ²_ν/ν` with `ν = 2n/3` equivalent
/// degrees of freedom (see the module docs), by the Wilson–Hilferty cube-root approximation
/// (accurate to about 1 % for `ν ≥ 3`).
///
/// ```
/// use groundvib_engine::model::simulation::chi2_band;
/// // 64 realisations: ν = 128/3; scipy.stats.chi2.ppf gives 0.62163 and 1.46686.
/// let (lo, hi) = chi2_band(64, 0.95);
/// assert!((lo - 0.62163).abs() < 1e-3 && (hi - 1.46686).abs() < 1e-3);
/// ```
pub fn chi2_band(n: usize, level: f64) -> (f64, f64) {
    chi2_ratio_band(2.0 * n.max(1) as f64 / 3.0, level)
}

/// The two-sided `level` band of `χ²_ν/ν` (a spectral estimate of `ν` equivalent degrees of
/// freedom about its expectation), by the Wilson–Hilferty cube-root approximation (accurate
/// to about 1 % for `ν ≥ 3`); `ν` below 1 is taken as 1.
///
/// ```
/// use groundvib_engine::model::simulation::chi2_ratio_band;
/// // ν = 20: scipy.stats.chi2.ppf([0.025, 0.975], 20) / 20 = 0.4796, 1.7085.
/// let (lo, hi) = chi2_ratio_band(20.0, 0.95);
/// assert!((lo - 0.4796).abs() < 5e-3 && (hi - 1.7085).abs() < 5e-3);
/// ```
pub fn chi2_ratio_band(nu: f64, level: f64) -> (f64, f64) {
    let nu = if nu.is_finite() { nu.max(1.0) } else { 1.0 };
    let z = normal_quantile(0.5 + 0.5 * level.clamp(0.0, 0.999_999));
    let c = 2.0 / (9.0 * nu);
    let q = |z: f64| (1.0 - c + z * c.sqrt()).max(0.0).powi(3);
    (q(-z), q(z))
}

/// The standard normal quantile (Acklam's rational approximation, relative error 1e-9).
fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969_683_028_665_376e1,
        2.209_460_984_245_205e2,
        -2.759_285_104_469_687e2,
        1.383_577_518_672_69e2,
        -3.066_479_806_614_716e1,
        2.506_628_277_459_239,
    ];
    const B: [f64; 5] = [
        -5.447_609_879_822_406e1,
        1.615_858_368_580_409e2,
        -1.556_989_798_598_866e2,
        6.680_131_188_771_972e1,
        -1.328_068_155_288_572e1,
    ];
    const C: [f64; 6] = [
        -7.784_894_002_430_293e-3,
        -3.223_964_580_411_365e-1,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    const D: [f64; 4] = [
        7.784_695_709_041_462e-3,
        3.224_671_290_700_398e-1,
        2.445_134_137_142_996,
        3.754_408_661_907_416,
    ];
    let p = p.clamp(1e-300, 1.0 - 1e-16);
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if p < 0.02425 {
        tail((-2.0 * p.ln()).sqrt())
    } else if p > 1.0 - 0.02425 {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    }
}
