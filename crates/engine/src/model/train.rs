//! Axle-mass spectra of trains: the railway counterpart of eq. (9).
//!
//! A train is a fixed pattern of axles (positions `x_j` along the train, masses `m_j`), each
//! spread uniformly over a contact patch of length `w0`. Trains follow each other at random
//! (Poisson) headways of mean `H` (front to front, `H ≥` train length), so the mass per unit
//! length of track is a shot-noise process (Campbell's theorem; e.g. Papoulis, *Probability,
//! Random Variables and Stochastic Processes*, § 10-2) with the two-sided spectrum about its mean
//!
//! `S_mm(κ) = |F(κ)|² / (2π H)`,  `F(κ) = sinc(κ w0/2) Σ_j m_j e^{−iκx_j}`.
//!
//! A train of one axle at headway `u0` gives back eq. (9) with `σ_m = 0`. Regular axle, bogie
//! and car spacings make `|F|²` a product of interference factors, so the spectrum has sharp
//! lines at the car-passing wavenumbers `2πk/L_car` (and their bogie/axle envelopes): at speed
//! `v` the ground spectrum shows them at `f = k v/L_car`. For `N` identical cars of length
//! `L_c`, each with two bogies `L_b` apart and two axles `L_a` apart per bogie, all of mass `m`:
//!
//! `|F(κ)|² = m² sinc²(κw0/2) · 4cos²(κL_a/2) · 4cos²(κL_b/2) · sin²(NκL_c/2)/sin²(κL_c/2)`.

use num_complex::Complex64;

use crate::error::Error;
use crate::model::patch::sinc;
use crate::tolerances::TRAIN_CELL_MAX_SAMPLES;

const TAU: f64 = core::f64::consts::TAU;

/// Most axles a train may have.
pub const MAX_AXLES: usize = 4096;

/// An [`Error::InvalidTrain`] about `train.<part>`.
fn invalid(part: &str, message: String) -> Error {
    Error::InvalidTrain {
        key: format!("train.{part}"),
        message,
    }
}

/// `x` must be finite and positive; `part` is the key, `name` the words of the message.
fn positive(part: &str, name: &str, x: f64) -> Result<(), Error> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(invalid(
            part,
            format!("train: {name} = {x} must be finite and > 0"),
        ))
    }
}

/// A validated axle pattern.
#[derive(Debug, Clone, PartialEq)]
pub struct Train {
    /// `(position m, mass kg)` of every axle, positions in `[0, length]`.
    axles: Vec<(f64, f64)>,
    length_m: f64,
    w0: f64,
    /// The regular pattern of [`Train::uniform`], for the closed form of `|F|²`.
    uniform: Option<Uniform>,
}

/// `cars` identical cars (`car_m` long, bogie centres `bogie_m` apart, axles `axle_m` apart per
/// bogie, every axle `mass_kg`).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Uniform {
    cars: f64,
    car_m: f64,
    bogie_m: f64,
    axle_m: f64,
    mass_kg: f64,
}

impl Train {
    /// A train from its axles `(position m, mass kg)` within a length (m), with contact patch
    /// `w0` (m).
    ///
    /// # Errors
    /// [`Error::InvalidTrain`] naming the axle or value: no axles or more than
    /// [`MAX_AXLES`], a position outside `[0, length]`, a mass or length not finite and
    /// positive.
    pub fn new(axles: Vec<(f64, f64)>, length_m: f64, w0: f64) -> Result<Self, Error> {
        positive("length_m", "length", length_m)?;
        positive("w0", "w0", w0)?;
        if axles.is_empty() || axles.len() > MAX_AXLES {
            return Err(invalid(
                "axles",
                format!("train: {} axles, expected 1..={MAX_AXLES}", axles.len()),
            ));
        }
        for (i, &(x, m)) in axles.iter().enumerate() {
            if !(x.is_finite() && (0.0..=length_m).contains(&x)) {
                return Err(invalid(
                    "axles",
                    format!("train: axle {i} at {x} m lies outside the train (0..={length_m} m)"),
                ));
            }
            positive("axles", &format!("mass of axle {i}"), m)?;
        }
        Ok(Self {
            axles,
            length_m,
            w0,
            uniform: None,
        })
    }

    /// `cars` identical cars of length `car_m`, each with two bogies whose centres are
    /// `bogie_centres_m` apart (symmetric about the car's middle) and two axles `axle_m` apart
    /// per bogie, every axle of mass `axle_kg`; contact patch `w0` (m).
    ///
    /// # Errors
    /// As [`Train::new`], and if the axles of a car do not fit inside it
    /// (`bogie_centres_m + axle_m > car_m`).
    ///
    /// ```
    /// use groundvib_engine::model::train::Train;
    /// // A 10-car train of 26.4 m cars, bogies 19 m apart, 2.5 m wheelbase, 16 t axles.
    /// let t = Train::uniform(10, 26.4, 19.0, 2.5, 16_000.0, 0.01).unwrap();
    /// assert_eq!(t.axles().len(), 40);
    /// assert!((t.mass_kg() - 640_000.0).abs() < 1e-6);
    /// ```
    pub fn uniform(
        cars: usize,
        car_m: f64,
        bogie_centres_m: f64,
        axle_m: f64,
        axle_kg: f64,
        w0: f64,
    ) -> Result<Self, Error> {
        positive("car_m", "car length", car_m)?;
        positive("bogie_m", "bogie centres", bogie_centres_m)?;
        positive("axle_m", "axle spacing", axle_m)?;
        if bogie_centres_m + axle_m > car_m {
            return Err(invalid(
                "bogie_m",
                format!("train: bogie centres {bogie_centres_m} m + axle spacing {axle_m} m exceed the car length {car_m} m"),
            ));
        }
        if cars == 0 || cars * 4 > MAX_AXLES {
            return Err(invalid(
                "cars",
                format!("train: {cars} cars, expected 1..={}", MAX_AXLES / 4),
            ));
        }
        let mut axles = Vec::with_capacity(4 * cars);
        for c in 0..cars {
            let mid = (c as f64 + 0.5) * car_m;
            for b in [-0.5, 0.5] {
                for a in [-0.5, 0.5] {
                    axles.push((mid + b * bogie_centres_m + a * axle_m, axle_kg));
                }
            }
        }
        let mut t = Self::new(axles, cars as f64 * car_m, w0)?;
        t.uniform = Some(Uniform {
            cars: cars as f64,
            car_m,
            bogie_m: bogie_centres_m,
            axle_m,
            mass_kg: axle_kg,
        });
        Ok(t)
    }

    /// The axles, `(position m, mass kg)`.
    pub fn axles(&self) -> &[(f64, f64)] {
        &self.axles
    }

    /// Length, m.
    pub fn length_m(&self) -> f64 {
        self.length_m
    }

    /// Total mass, kg.
    pub fn mass_kg(&self) -> f64 {
        self.axles.iter().map(|a| a.1).sum()
    }

    /// `|F(κ)|²` of the module docs, kg², for wavenumber `κ` (rad/m): the closed form for
    /// [`Train::uniform`] trains, else [`Train::form_factor_sq_direct`].
    pub fn form_factor_sq(&self, kappa: f64) -> f64 {
        let Some(u) = self.uniform else {
            return self.form_factor_sq_direct(kappa);
        };
        let p = sinc(0.5 * kappa * self.w0);
        let ca = (0.5 * kappa * u.axle_m).cos();
        let cb = (0.5 * kappa * u.bogie_m).cos();
        let half = 0.5 * kappa * u.car_m;
        let sd = half.sin();
        let dirichlet = if sd.abs() < 1e-9 {
            u.cars * u.cars
        } else {
            let r = (u.cars * half).sin() / sd;
            r * r
        };
        u.mass_kg * u.mass_kg * p * p * 16.0 * ca * ca * cb * cb * dirichlet
    }

    /// `|F(κ)|²` summed axle by axle (any pattern), kg².
    pub fn form_factor_sq_direct(&self, kappa: f64) -> f64 {
        let s: Complex64 = self
            .axles
            .iter()
            .map(|&(x, m)| Complex64::from_polar(m, -kappa * x))
            .sum();
        let p = sinc(0.5 * kappa * self.w0);
        s.norm_sqr() * p * p
    }
}

/// A stream of identical trains at Poisson headways.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainStream {
    train: Train,
    headway_m: f64,
}

impl TrainStream {
    /// Trains `train` at a mean headway `headway_m` (m, front to front).
    ///
    /// # Errors
    /// [`Error::InvalidTrain`] if the headway is not finite or shorter than the train.
    pub fn new(train: Train, headway_m: f64) -> Result<Self, Error> {
        if !(headway_m.is_finite() && headway_m >= train.length_m) {
            return Err(invalid(
                "headway",
                format!(
                    "train stream: headway {headway_m} m must be finite and at least the train length {} m",
                    train.length_m
                ),
            ));
        }
        Ok(Self { train, headway_m })
    }

    /// The train.
    pub fn train(&self) -> &Train {
        &self.train
    }

    /// Two-sided spectrum of the mass per unit length, `S_mm(κ) = |F(κ)|²/(2πH)`, in
    /// (kg/m)² per rad/m = kg²/(m·rad) like eq. (9), for wavenumber `κ` in rad/m.
    pub fn mass_psd(&self, kappa: f64) -> f64 {
        self.train.form_factor_sq(kappa) / (TAU * self.headway_m)
    }

    /// Mean mass per metre of track, kg/m.
    pub fn mean_mass_per_m(&self) -> f64 {
        self.train.mass_kg() / self.headway_m
    }

    /// Mean headway, m.
    pub fn headway_m(&self) -> f64 {
        self.headway_m
    }

    /// How many midpoint samples resolve the lines of [`TrainStream::mass_psd`] over
    /// `κ_lo ≤ κ ≤ κ_hi`: at most a quarter of the line width `2π/L_train` apart, and no more
    /// than [`TRAIN_CELL_MAX_SAMPLES`] (at least 1).
    pub fn cell_samples(&self, kappa_lo: f64, kappa_hi: f64) -> usize {
        let width = kappa_hi - kappa_lo;
        if width.is_nan() || width <= 0.0 {
            return 1;
        }
        let step = TAU / (4.0 * self.train.length_m);
        ((width / step).ceil() as usize).clamp(1, TRAIN_CELL_MAX_SAMPLES)
    }
}
