//! Method (ii) of Benčat (1993): prediction from a measured source spectrum, eq. (11),
//! `S_ww(r,ω) = |H(r,ω)|² S̃(ω)`, with `H` the half-space response of eq. (13).
//!
//! The paper calls `S̃` a "pavement average acceleration response spectrum" (its Fig. 4, not
//! recoverable from the text), yet multiplies it by `|H|²`, a displacement-per-force squared.
//! The dimensions only close if `S̃` is a force spectrum. Two readings are offered:
//!
//! * [`SourceKind::Force`]: eq. (11) literally, `S̃` is the PSD of an equivalent point force at
//!   the road (N² per Hz or per rad/s). Needs `K` and `ρ`.
//! * [`SourceKind::Response`]: `S̃` is a ground-response PSD measured at a reference distance
//!   `r0` (e.g. at the pavement edge), carried to `r` by the ratio of eq. (13),
//!   `S(r,ω) = |H(r,ω)/H(r0,ω)|² S̃(r0,ω)`. `K` and `ρ` cancel; only `v_R` and `D` matter.
//!   This is the reading that matches "acceleration response spectrum".
//!
//! The table is interpolated log-log (a power law between neighbouring points, exact for
//! straight lines on log-log axes); where a neighbour is zero the interpolation is linear.
//! Frequencies outside the table are not extrapolated.

use crate::error::Error;
use crate::model::halfspace::HalfSpace;
use crate::spectrum::{Convention, Curve, FrequencyGrid, Quantity};

const TAU: f64 = core::f64::consts::TAU;

/// What the source table holds (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SourceKind {
    /// PSD of an equivalent point force, N² per Hz (one-sided) or per rad/s (two-sided).
    Force,
    /// PSD of the ground response of `quantity` measured at `distance_m` from the road.
    Response {
        /// Reference distance `r0`, m (finite, > 0).
        distance_m: f64,
        /// Quantity of the table's PSD.
        quantity: Quantity,
    },
}

/// A validated source spectrum table.
#[derive(Debug, Clone, PartialEq)]
pub struct SourceSpectrum {
    f_hz: Vec<f64>,
    psd: Vec<f64>,
    convention: Convention,
    kind: SourceKind,
}

/// A bad table row or reference distance.
fn invalid(message: String) -> Error {
    Error::InvalidSpectrum { message }
}

/// A grid frequency or distance the table cannot serve.
fn unserved(message: String) -> Error {
    Error::InvalidFrequencies { message }
}

impl SourceSpectrum {
    /// Validate a table: at least two rows, frequencies finite, `> 0` and strictly increasing,
    /// PSD values finite and `>= 0`, in `convention`; for [`SourceKind::Response`] a finite
    /// positive reference distance.
    ///
    /// # Errors
    /// [`Error::InvalidSpectrum`] naming the row (0-based) and the offending value.
    ///
    /// ```
    /// use groundvib_engine::measured::source::{SourceKind, SourceSpectrum};
    /// use groundvib_engine::Convention;
    /// let s = SourceSpectrum::new(vec![1.0, 10.0], vec![1.0, 100.0], Convention::OneSidedHz, SourceKind::Force).unwrap();
    /// // A straight line on log-log axes: G ∝ f².
    /// assert!((s.interpolate(3.0).unwrap() - 9.0).abs() < 1e-12);
    /// assert!(s.interpolate(20.0).is_none());
    /// assert!(SourceSpectrum::new(vec![1.0, 1.0], vec![1.0, 1.0], Convention::OneSidedHz, SourceKind::Force).is_err());
    /// ```
    pub fn new(
        f_hz: Vec<f64>,
        psd: Vec<f64>,
        convention: Convention,
        kind: SourceKind,
    ) -> Result<Self, Error> {
        if f_hz.len() != psd.len() {
            return Err(invalid(format!(
                "source spectrum: {} frequencies but {} PSD values",
                f_hz.len(),
                psd.len()
            )));
        }
        if f_hz.len() < 2 {
            return Err(invalid(format!(
                "source spectrum: {} rows, expected at least 2",
                f_hz.len()
            )));
        }
        for (i, (&f, &g)) in f_hz.iter().zip(&psd).enumerate() {
            if !(f.is_finite() && f > 0.0) {
                return Err(invalid(format!(
                    "source spectrum row {i}: frequency {f} Hz must be finite and > 0"
                )));
            }
            if i > 0 && f <= f_hz[i - 1] {
                return Err(invalid(format!(
                    "source spectrum row {i}: frequency {f} Hz is not above the previous {} Hz",
                    f_hz[i - 1]
                )));
            }
            if !(g.is_finite() && g >= 0.0) {
                return Err(invalid(format!(
                    "source spectrum row {i}: PSD {g} must be finite and >= 0"
                )));
            }
        }
        if let SourceKind::Response { distance_m, .. } = kind {
            if !(distance_m.is_finite() && distance_m > 0.0) {
                return Err(invalid(format!(
                    "source spectrum: reference distance {distance_m} m must be finite and > 0"
                )));
            }
        }
        Ok(Self {
            f_hz,
            psd,
            convention,
            kind,
        })
    }

    /// Frequency range covered by the table, Hz.
    pub fn range_hz(&self) -> (f64, f64) {
        (self.f_hz[0], self.f_hz[self.f_hz.len() - 1])
    }

    /// The table's frequencies, Hz.
    pub fn frequency_hz(&self) -> &[f64] {
        &self.f_hz
    }

    /// What the table holds.
    pub fn kind(&self) -> SourceKind {
        self.kind
    }

    /// The table's PSD at `f_hz`, in its own convention, interpolated log-log; `None` outside
    /// the table's range.
    pub fn interpolate(&self, f_hz: f64) -> Option<f64> {
        let f = &self.f_hz;
        let (lo, hi) = self.range_hz();
        if !(f_hz >= lo && f_hz <= hi) {
            return None;
        }
        // First index with f[j] >= f_hz; j >= 1 unless f_hz == lo.
        let j = f.partition_point(|&x| x < f_hz);
        if j == 0 {
            return Some(self.psd[0]);
        }
        let (f1, f2, g1, g2) = (f[j - 1], f[j], self.psd[j - 1], self.psd[j]);
        if f_hz == f2 {
            return Some(g2);
        }
        Some(if g1 > 0.0 && g2 > 0.0 {
            let t = (f_hz / f1).ln() / (f2 / f1).ln();
            g1 * (g2 / g1).powf(t)
        } else {
            g1 + (g2 - g1) * (f_hz - f1) / (f2 - f1)
        })
    }

    /// Eq. (11): the ground PSD of `quantity` in `convention` at distance `r_m` and frequency
    /// `f_hz`, from the literal eq. (13) response of `hs`; `None` outside the table's range.
    pub fn ground_psd_at(
        &self,
        hs: &HalfSpace,
        r_m: f64,
        f_hz: f64,
        quantity: Quantity,
        convention: Convention,
    ) -> Option<f64> {
        let w = TAU * f_hz;
        // The table in the engine's internal form (two-sided per rad/s).
        let s_table = self.interpolate(f_hz)? / self.convention.factor();
        let displacement = match self.kind {
            SourceKind::Force => hs.frf_literal(r_m, w).norm_sqr() * s_table,
            SourceKind::Response {
                distance_m,
                quantity: q0,
            } => {
                let ratio =
                    hs.frf_literal(r_m, w).norm_sqr() / hs.frf_literal(distance_m, w).norm_sqr();
                ratio * s_table / q0.factor(w)
            }
        };
        let v = displacement * quantity.factor(w) * convention.factor();
        Some(if v.is_finite() && v > 0.0 { v } else { 0.0 })
    }

    /// Eq. (11) over a frequency grid.
    ///
    /// # Errors
    /// [`Error::InvalidFrequencies`] if a grid frequency lies outside the table's range (the
    /// table is not extrapolated), or `r_m` is not finite and positive.
    pub fn curve(
        &self,
        hs: &HalfSpace,
        r_m: f64,
        grid: &FrequencyGrid,
        quantity: Quantity,
        convention: Convention,
    ) -> Result<Curve, Error> {
        if !(r_m.is_finite() && r_m > 0.0) {
            return Err(unserved(format!(
                "method (ii): distance {r_m} m must be finite and > 0"
            )));
        }
        let (lo, hi) = self.range_hz();
        let mut psd = Vec::with_capacity(grid.hz().len());
        for &f in grid.hz() {
            match self.ground_psd_at(hs, r_m, f, quantity, convention) {
                Some(v) => psd.push(v),
                None => {
                    return Err(unserved(format!(
                        "frequency {f} Hz is outside the source spectrum's range {lo}..={hi} Hz (no extrapolation)"
                    )))
                }
            }
        }
        Ok(Curve {
            frequency_hz: grid.hz().to_vec(),
            psd,
            unit: convention.unit(quantity),
            quantity,
            convention,
            evaluations: vec![1; grid.hz().len()],
            converged: true,
            cell_averaged: false,
        })
    }
}
