//! The two-degree-of-freedom vehicle of Fig. 2 (quarter car): body `m1` on a suspension
//! `(k1, c1)` over a wheel `m2` on a tyre `(k2, c2)`, driven by the road displacement `y`.
//!
//! With `ω1² = k1/m1`, `ω2² = k2/m2`, `ξ1 = c1/(2 m1 ω1)`, `ξ2 = c2/(2 m2 ω2)` and `μ = m2/m1`,
//! the equations of motion divided by `m1`, for a time factor `e^{iωt}`, are
//!
//! ```text
//! (A − ω²) X1 − A X2 = 0
//! −A X1 + (A + B − μω²) X2 = B Y,     A = ω1² + 2iξ1ω1ω,  B = μ(ω2² + 2iξ2ω2ω)
//! ```
//!
//! The output is the weighted acceleration `z̈ = ẍ1 + μ ẍ2`, so the dynamic tyre force is
//! `F = m1 z̈` (Benčat 1993 after Hunt 1991); `H_z̈y(ω) = −ω² (X1 + μ X2)/Y`.
//!
//! Railway mode reads the same model as a rail vehicle per axle: `m1` is the car body's share
//! (secondary suspension `k1, c1`), `m2` the bogie frame's share (primary suspension `k2, c2`
//! in the place of the tyre), and the wheelset, which follows the rail, adds a rigid mass
//! `m_w = μ_w m1` to the force: `z̈ = ẍ1 + μ ẍ2 + μ_w ÿ`, `H_z̈y = −ω² (X1 + μ X2 + μ_w)`.
//! Roads have `μ_w = 0`.

use num_complex::Complex64;
use serde::Serialize;

use crate::params::Params;
use crate::tolerances::MODE_ROOT_REL_TOL;

/// Vehicle dynamics parameters (uncoupled definitions).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vehicle {
    /// `μ = m2/m1`.
    pub mu: f64,
    /// `ω1`, rad/s.
    pub omega1: f64,
    /// `ω2`, rad/s.
    pub omega2: f64,
    /// `ξ1`.
    pub xi1: f64,
    /// `ξ2`.
    pub xi2: f64,
    /// `μ_w = m_w/m1`: rigid mass that follows the road or rail (a railway wheelset; 0 for
    /// road vehicles, whose wheel is `m2`).
    pub mu_w: f64,
}

/// One damped mode of the vehicle (a complex-conjugate pole pair `s = −ζΩ ± iΩ√(1−ζ²)`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DampedMode {
    /// Undamped-equivalent natural frequency `Ω = |s|`, rad/s.
    pub natural_rad_s: f64,
    /// Damped frequency `Im s`, rad/s.
    pub damped_rad_s: f64,
    /// Modal damping ratio `ζ = −Re s / |s|`.
    pub damping_ratio: f64,
}

impl DampedMode {
    /// Natural frequency in Hz.
    pub fn natural_hz(&self) -> f64 {
        self.natural_rad_s / core::f64::consts::TAU
    }
}

/// Coupled natural frequencies and damped modes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VehicleModes {
    /// Undamped coupled natural frequencies (eigenvalues of `M⁻¹K`), rad/s, ascending.
    pub undamped_rad_s: [f64; 2],
    /// Undamped coupled natural frequencies in Hz.
    pub undamped_hz: [f64; 2],
    /// Damped (under-damped) modes from the roots of `det(s²M + sC + K) = 0`, ascending.
    /// Over-damped roots have no resonance and are not listed.
    pub damped: Vec<DampedMode>,
}

impl Vehicle {
    /// From validated parameters.
    pub fn new(p: &Params) -> Self {
        let v = p.values();
        Self {
            mu: v.mu,
            omega1: v.omega1,
            omega2: v.omega2,
            xi1: v.xi1,
            xi2: v.xi2,
            mu_w: 0.0,
        }
    }

    /// Complex FRF `H_z̈y(ω)` (1/s²) from road displacement to weighted acceleration (Fig. 2).
    ///
    /// ```
    /// use groundvib_engine::{Params, model::vehicle::Vehicle};
    /// let veh = Vehicle::new(&Params::paper());
    /// // Quasi-static limit: the whole vehicle follows the road, H → −ω²(1 + μ).
    /// let w = 1e-3;
    /// let h = veh.accel_frf(w);
    /// assert!((h.re / (-w * w * 1.15) - 1.0).abs() < 1e-4);
    /// ```
    #[inline]
    pub fn accel_frf(&self, omega: f64) -> Complex64 {
        let (x1, x2) = self.displacement_frf(omega);
        -omega * omega * (x1 + self.mu * x2 + self.mu_w)
    }

    /// `|H_z̈y(ω)|²` (1/s⁴), the hot-path form of [`Vehicle::accel_frf`].
    #[inline]
    pub fn accel_gain_sq(&self, omega: f64) -> f64 {
        let (num, den) = self.gain_sq_parts(omega);
        num / den
    }

    /// `|H_z̈y(ω)|² = num/den` as two real polynomials in `x = ω²`, from
    /// `A = a0 + i a1 ω`, `B = b0 + i b1 ω`:
    /// `det = AB − x((1+μ)A + B) + μx²` and `N = B((1+μ)A − μx) + μ_w det`, so that
    /// `|H|² = x² |N|² / |det|²` without complex arithmetic (with `μ_w = 0`,
    /// `|N|² = |B|² |(1+μ)A − μx|²`).
    #[inline]
    pub fn gain_sq_parts(&self, omega: f64) -> (f64, f64) {
        GainPoly::new(self).parts(omega * omega)
    }

    /// Displacements `(X1/Y, X2/Y)` of body and wheel (for checks and teaching).
    pub fn displacement_frf(&self, omega: f64) -> (Complex64, Complex64) {
        let w2 = omega * omega;
        let a = Complex64::new(
            self.omega1 * self.omega1,
            2.0 * self.xi1 * self.omega1 * omega,
        );
        let b = Complex64::new(
            self.mu * self.omega2 * self.omega2,
            2.0 * self.mu * self.xi2 * self.omega2 * omega,
        );
        let det = (a - w2) * (a + b - self.mu * w2) - a * a;
        (a * b / det, (a - w2) * b / det)
    }

    /// Coupled modes: undamped frequencies (closed form of the 2×2 eigenproblem) and damped
    /// poles (roots of the quartic `det(s²M + sC + K)`, Durand–Kerner iteration).
    ///
    /// ```
    /// use groundvib_engine::{Params, model::vehicle::Vehicle};
    /// let m = Vehicle::new(&Params::paper()).modes();
    /// assert!((m.undamped_hz[0] - 1.594).abs() < 1e-3);
    /// assert!((m.undamped_hz[1] - 8.559).abs() < 1e-3);
    /// ```
    pub fn modes(&self) -> VehicleModes {
        let k1 = self.omega1 * self.omega1;
        let k2 = self.mu * self.omega2 * self.omega2;
        let c1 = 2.0 * self.xi1 * self.omega1;
        let c2 = 2.0 * self.mu * self.xi2 * self.omega2;
        let mu = self.mu;
        // Undamped: λ² − (ω1² + ω1²/μ + ω2²) λ + ω1² ω2² = 0, λ = Ω².
        let tr = k1 + k1 / mu + self.omega2 * self.omega2;
        let det = k1 * self.omega2 * self.omega2;
        let disc = (tr * tr - 4.0 * det).max(0.0).sqrt();
        let hi = 0.5 * (tr + disc);
        let lo = det / hi; // avoids cancellation
        let undamped_rad_s = [lo.sqrt(), hi.sqrt()];
        let undamped_hz = undamped_rad_s.map(|w| w / core::f64::consts::TAU);
        // det(s²M + sC + K) with M = diag(1, μ), C, K divided by m1.
        let coeffs = [
            k1 * k2,
            k1 * c2 + c1 * k2,
            k1 * mu + c1 * c2 + k1 + k2,
            c1 * mu + c1 + c2,
            mu,
        ];
        let mut damped: Vec<DampedMode> = quartic_roots(coeffs)
            .into_iter()
            .filter(|s| s.im > 1e-9 * s.norm())
            .map(|s| DampedMode {
                natural_rad_s: s.norm(),
                damped_rad_s: s.im,
                damping_ratio: -s.re / s.norm(),
            })
            .collect();
        damped.sort_by(|a, b| a.natural_rad_s.total_cmp(&b.natural_rad_s));
        VehicleModes {
            undamped_rad_s,
            undamped_hz,
            damped,
        }
    }
}

/// The coefficients of [`Vehicle::gain_sq_parts`] (`|H_z̈y|² = num/den` as real polynomials in
/// `x = ω²`, Fig. 2), computed once so that the eq. (6) integrand evaluates only the
/// polynomials.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct GainPoly {
    mu: f64,
    mu_w: f64,
    /// `a0 = ω1²`.
    a0: f64,
    /// `b0 = μ ω2²`.
    b0: f64,
    /// `b1 = 2 μ ξ2 ω2`.
    b1: f64,
    /// `m1 a1 = (1 + μ) 2 ξ1 ω1`.
    m1a1: f64,
    /// `a0 b0`, `a1 b1 + m1 a0 + b0`, `a0 b1 + a1 b0`, `m1 a1 + b1`, `m1 a0`: the determinant's
    /// coefficients.
    a0b0: f64,
    det_x: f64,
    det_im0: f64,
    det_im1: f64,
    m1a0: f64,
    /// `b0²`, `b1²`, `m1² a1²`: the numerator's.
    b0_sq: f64,
    b1_sq: f64,
    m1a1_sq: f64,
}

impl GainPoly {
    /// From `A = a0 + i a1 ω`, `B = b0 + i b1 ω` of the equations of motion (module docs).
    pub(crate) fn new(v: &Vehicle) -> Self {
        let mu = v.mu;
        let a0 = v.omega1 * v.omega1;
        let a1 = 2.0 * v.xi1 * v.omega1;
        let b0 = mu * v.omega2 * v.omega2;
        let b1 = 2.0 * mu * v.xi2 * v.omega2;
        let m1 = 1.0 + mu;
        Self {
            mu,
            mu_w: v.mu_w,
            a0,
            b0,
            b1,
            m1a1: m1 * a1,
            a0b0: a0 * b0,
            det_x: a1 * b1 + m1 * a0 + b0,
            det_im0: a0 * b1 + a1 * b0,
            det_im1: m1 * a1 + b1,
            m1a0: m1 * a0,
            b0_sq: b0 * b0,
            b1_sq: b1 * b1,
            m1a1_sq: m1 * m1 * a1 * a1,
        }
    }

    /// Whether there is no wheelset (`μ_w = 0`, every road vehicle): then
    /// [`GainPoly::parts_road`] applies.
    pub(crate) fn is_road(&self) -> bool {
        self.mu_w == 0.0
    }

    /// [`GainPoly::parts`] for `μ_w = 0`: `|N|² = |B|² |(1+μ)A − μx|²`.
    #[inline]
    pub(crate) fn parts_road(&self, x: f64) -> (f64, f64) {
        let det_re = (self.mu * x - self.det_x) * x + self.a0b0;
        let det_im = self.det_im0 - x * self.det_im1;
        let t = self.m1a0 - self.mu * x;
        let den = det_re * det_re + x * det_im * det_im;
        let num = x * x * (self.b0_sq + self.b1_sq * x) * (t * t + self.m1a1_sq * x);
        (num, den)
    }

    /// `(num, den)` at `x = ω²`: `det = AB − x((1+μ)A + B) + μx²` and
    /// `N = B((1+μ)A − μx) + μ_w det`, so that `|H|² = x² |N|² / |det|²` (with `μ_w = 0`,
    /// `|N|² = |B|² |(1+μ)A − μx|²`).
    #[inline]
    pub(crate) fn parts(&self, x: f64) -> (f64, f64) {
        if self.mu_w == 0.0 {
            return self.parts_road(x);
        }
        let det_re = (self.mu * x - self.det_x) * x + self.a0b0;
        let det_im = self.det_im0 - x * self.det_im1;
        let t = self.m1a0 - self.mu * x;
        let den = det_re * det_re + x * det_im * det_im;
        // N = B T + μ_w det with B = b0 + i b1 ω, T = t + i m1 a1 ω, det = det_re + i ω det_im.
        let n_re = self.b0 * t - self.b1 * self.m1a1 * x + self.mu_w * det_re;
        let n_im = self.b1 * t + self.b0 * self.m1a1 + self.mu_w * det_im;
        (x * x * (n_re * n_re + x * n_im * n_im), den)
    }
}

/// Roots of `c0 + c1 s + c2 s² + c3 s³ + c4 s⁴` (c4 ≠ 0, c0 ≠ 0) by Durand–Kerner iteration on
/// the polynomial rescaled to unit root magnitude, then Newton polishing.
fn quartic_roots(c: [f64; 5]) -> [Complex64; 4] {
    let scale = (c[0] / c[4]).abs().sqrt().sqrt();
    // Monic polynomial in σ = s/scale: σ⁴ + d3 σ³ + d2 σ² + d1 σ + d0.
    let d: [f64; 4] =
        core::array::from_fn(|i| c[i] * scale.powi(i as i32) / (c[4] * scale.powi(4)));
    let p = |z: Complex64| (((z + d[3]) * z + d[2]) * z + d[1]) * z + d[0];
    let dp = |z: Complex64| ((z * 4.0 + 3.0 * d[3]) * z + 2.0 * d[2]) * z + d[1];
    let seed = Complex64::new(0.4, 0.9);
    let mut z: [Complex64; 4] = core::array::from_fn(|i| seed.powu(i as u32 + 1));
    for _ in 0..2000 {
        let mut change = 0.0f64;
        for i in 0..4 {
            let mut den = Complex64::new(1.0, 0.0);
            for j in 0..4 {
                if i != j {
                    den *= z[i] - z[j];
                }
            }
            if den.norm() == 0.0 {
                den = Complex64::new(1e-300, 0.0);
            }
            let delta = p(z[i]) / den;
            if delta.is_finite() {
                z[i] -= delta;
                change = change.max(delta.norm() / z[i].norm().max(1e-300));
            }
        }
        if change < MODE_ROOT_REL_TOL {
            break;
        }
    }
    for zi in z.iter_mut() {
        for _ in 0..3 {
            let step = p(*zi) / dp(*zi);
            if step.is_finite() {
                *zi -= step;
            }
        }
    }
    z.map(|zi| zi * scale)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> Vehicle {
        Vehicle::new(&Params::paper())
    }

    #[test]
    fn tyre_force_balance() {
        // m1 z̈ = m1 ẍ1 + m2 ẍ2 must equal the tyre force k2(y − x2) + c2(ẏ − ẋ2).
        let v = paper();
        for w in [0.5, 5.0, 10.0, 53.0, 200.0] {
            let (x1, x2) = v.displacement_frf(w);
            let zdd = -w * w * (x1 + v.mu * x2);
            let b = Complex64::new(
                v.mu * v.omega2 * v.omega2,
                2.0 * v.mu * v.xi2 * v.omega2 * w,
            );
            let tyre = b * (1.0 - x2);
            assert!((zdd - tyre).norm() / tyre.norm() < 1e-12);
            assert!((v.accel_frf(w) - zdd).norm() / zdd.norm() < 1e-12);
            assert!((v.accel_gain_sq(w) - zdd.norm_sqr()).abs() / zdd.norm_sqr() < 1e-12);
        }
    }

    #[test]
    fn wheelset_mass_adds_its_inertia_force() {
        // Railway reading: force on the rail = m1 ẍ1 + m2 ẍ2 + m_w ÿ, so H gains −ω² μ_w, and
        // the real polynomial form must equal |H|² of the complex form.
        let mut v = paper();
        v.mu_w = 0.2;
        for w in [1e-3, 0.5, 5.0, 10.0, 53.0, 200.0] {
            let (x1, x2) = v.displacement_frf(w);
            let h = -w * w * (x1 + v.mu * x2) - w * w * 0.2;
            assert!((v.accel_frf(w) - h).norm() <= 1e-12 * h.norm());
            let rel = v.accel_gain_sq(w) / h.norm_sqr() - 1.0;
            assert!(rel.abs() < 1e-10, "w = {w}: {rel}");
        }
        // Quasi-static: everything follows the rail, H → −ω²(1 + μ + μ_w).
        let w = 1e-3;
        assert!((v.accel_frf(w).re / (-w * w * 1.35) - 1.0).abs() < 1e-4);
        // High frequency: only the wheelset is left, |H| → ω² μ_w.
        let w = 1e4;
        assert!((v.accel_gain_sq(w).sqrt() / (w * w * 0.2) - 1.0).abs() < 1e-3);
    }

    #[test]
    fn damped_poles_are_roots_and_near_undamped() {
        let v = paper();
        let m = v.modes();
        assert_eq!(m.damped.len(), 2);
        for (d, u) in m.damped.iter().zip(m.undamped_rad_s) {
            assert!((d.natural_rad_s / u - 1.0).abs() < 0.05, "{d:?} vs {u}");
            assert!(d.damping_ratio > 0.0 && d.damping_ratio < 0.2);
        }
        // The FRF is large at the bounce pole and the modes are the undamped ones as ξ → 0.
        let mut light = v;
        light.xi1 = 1e-6;
        light.xi2 = 1e-6;
        let ml = light.modes();
        for (d, u) in ml.damped.iter().zip(ml.undamped_rad_s) {
            assert!((d.natural_rad_s / u - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn quartic_roots_of_known_polynomial() {
        // (s² + 2s + 5)(s² + 0.2s + 100.01): roots −1 ± 2i, −0.1 ± 10i.
        let a = [5.0, 2.0, 1.0];
        let b = [100.01, 0.2, 1.0];
        let c = [
            a[0] * b[0],
            a[0] * b[1] + a[1] * b[0],
            a[0] * b[2] + a[1] * b[1] + a[2] * b[0],
            a[1] * b[2] + a[2] * b[1],
            a[2] * b[2],
        ];
        let mut r = quartic_roots(c).to_vec();
        r.sort_by(|x, y| x.im.total_cmp(&y.im));
        let want = [(-0.1, -10.0), (-1.0, -2.0), (-1.0, 2.0), (-0.1, 10.0)];
        for (z, (re, im)) in r.iter().zip(want) {
            assert!((z - Complex64::new(re, im)).norm() < 1e-10, "{z}");
        }
    }
}
