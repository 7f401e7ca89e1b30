//! Road roughness, eq. (7) of Benčat (1993): `S_yy(γ) = S_y0 (|γ|/γ0)^(-n)`.
//!
//! Two-sided spectral density per rad/m of the road profile `y(x)` (m), so that the mean-square
//! roughness in a wavenumber band is `∫ S_yy dγ` over both signs of γ. The ISO 8608
//! displacement PSD `G_d(n)` (one-sided, per cycle/m) relates by `G_d(n) = 4π S_yy(2πn)`.

use crate::params::Params;

// The track types at their old paths (`groundvib_engine::model::road::TrackClass`, …), now in
// [`crate::model::track`].
#[doc(no_inline)]
pub use crate::model::track::{
    TrackClass, TrackSpectrum, FRA_A_V_CM2, FRA_K, FRA_OMEGA_C, GERMAN_A_V, GERMAN_OMEGA_C,
    GERMAN_OMEGA_R,
};

/// Road profile spectrum, eq. (7), or a rail-irregularity spectrum in its place.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Road {
    /// `S_y0`, m³/rad.
    pub s_y0: f64,
    /// `γ0`, rad/m.
    pub gamma0: f64,
    /// Exponent `n`.
    pub n: f64,
    /// A track-irregularity spectrum that replaces eq. (7) (railway mode); `None` for roads.
    pub track: Option<TrackSpectrum>,
}

impl Road {
    /// From validated parameters.
    pub fn new(p: &Params) -> Self {
        let v = p.values();
        Self {
            s_y0: v.s_y0,
            gamma0: v.gamma0,
            n: v.n,
            track: None,
        }
    }

    /// A rail: the track-irregularity spectrum `track` in place of eq. (7).
    pub fn rail(track: TrackSpectrum) -> Self {
        Self {
            track: Some(track),
            ..Self::new(&Params::paper())
        }
    }

    /// The low-wavenumber asymptote `S_yy(β) ≈ C |β|^(−n0)` as `(C, n0)`: used for the
    /// closed-form core of the eq. (6) integral around zero road wavenumber.
    pub fn low_wavenumber_asymptote(&self) -> (f64, f64) {
        match self.track {
            None => (self.s_y0 * self.gamma0.powf(self.n), self.n),
            Some(t) => t.low_wavenumber_asymptote(),
        }
    }

    /// `S_yy(γ)` in m³/rad (= m²/(rad/m)), eq. (7); `γ` in rad/m, either sign.
    /// Infinite at `γ = 0` (the integrals of the engine never evaluate it there).
    ///
    /// ```
    /// use groundvib_engine::{Params, model::road::Road};
    /// let r = Road::new(&Params::paper());
    /// assert!((r.psd(1.0) - 0.318e-6).abs() < 1e-18);
    /// assert!((r.psd(-2.0) - 0.318e-6 / 4.0).abs() < 1e-18);
    /// ```
    #[inline]
    pub fn psd(&self, gamma: f64) -> f64 {
        if let Some(t) = &self.track {
            return t.psd(gamma);
        }
        let x = gamma.abs() / self.gamma0;
        if self.n == 2.0 {
            self.s_y0 / (x * x)
        } else {
            self.s_y0 * x.powf(-self.n)
        }
    }
}

/// Road classes of ISO 8608:1995 (Table 1), by their class-mean displacement PSD at the
/// reference spatial frequency `n0 = 0.1 cycle/m`, with waviness `w = 2`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IsoClass {
    /// Very good (`G_d(n0)` = 16e-6 m³).
    A,
    /// Good (64e-6 m³).
    B,
    /// Average (256e-6 m³).
    C,
    /// Poor (1024e-6 m³).
    D,
    /// Very poor (4096e-6 m³).
    E,
    /// 16 384e-6 m³.
    F,
    /// 65 536e-6 m³.
    G,
    /// 262 144e-6 m³.
    H,
}

/// ISO 8608 reference spatial frequency, cycle/m.
pub const ISO_N0: f64 = 0.1;

impl IsoClass {
    /// All classes, best first.
    pub const ALL: [IsoClass; 8] = [
        IsoClass::A,
        IsoClass::B,
        IsoClass::C,
        IsoClass::D,
        IsoClass::E,
        IsoClass::F,
        IsoClass::G,
        IsoClass::H,
    ];

    /// Parse `"A"`..`"H"` (either case).
    pub fn parse(s: &str) -> Option<Self> {
        let i = "ABCDEFGH".find(s.trim().to_ascii_uppercase().as_str())?;
        (s.trim().len() == 1).then(|| Self::ALL[i])
    }

    /// Letter of the class.
    pub fn letter(self) -> char {
        b"ABCDEFGH"[self as usize] as char
    }

    /// Class-mean `G_d(n0)`, m³ (one-sided per cycle/m): `16e-6 · 4^k` for the `k`-th class.
    pub fn gd_n0(self) -> f64 {
        16e-6 * 4f64.powi(self as i32)
    }

    /// The class mean as this model's eq. (7) level at `γ0 = 1 rad/m`, `n = 2`, m³/rad.
    ///
    /// ISO's `G_d(n)` is one-sided per cycle/m, the engine's `S_yy(γ)` two-sided per rad/m, so
    /// `G_d(n) = 4π S_yy(2πn)` (equal mean squares) and, with `G_d ∝ n^(−2)`,
    /// `S_y0 = G_d(n0) (2π n0)² / (4π)`.
    ///
    /// ```
    /// use groundvib_engine::model::road::IsoClass;
    /// assert!((IsoClass::A.s_y0() - 5.0265e-7).abs() < 1e-10);
    /// assert!((IsoClass::C.s_y0() / IsoClass::A.s_y0() - 16.0).abs() < 1e-12);
    /// ```
    pub fn s_y0(self) -> f64 {
        let k0 = core::f64::consts::TAU * ISO_N0;
        self.gd_n0() * k0 * k0 / (4.0 * core::f64::consts::PI)
    }

    /// The class whose band contains a given `G_d(n0)` (m³): class limits are the geometric
    /// means of neighbouring class means (A below 32e-6, B 32e-6–128e-6, ...).
    pub fn of_gd_n0(gd: f64) -> Option<Self> {
        if !(gd.is_finite() && gd > 0.0) {
            return None;
        }
        Some(
            Self::ALL
                .into_iter()
                .find(|c| gd < 2.0 * c.gd_n0())
                .unwrap_or(IsoClass::H),
        )
    }
}
