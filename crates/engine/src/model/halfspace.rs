//! The viscoelastic half-space: point-force response (eq. 13) and its spatial Fourier
//! transform along the road (eq. 5.1), in closed form and numerically.
//!
//! Eq. (13) (Hunt 1991, after Ewing, Jardetzky & Press 1957, light damping added):
//! `H(r,ω) = exp(−Dω²r/(2v_R)) · C(ω) · H0⁽²⁾(ωr/v_R)`, `C(ω) = −iωK²/(2ρv_R³)`, vertical
//! displacement per vertical force (m/N) at distance `r`.
//!
//! Writing the damping as a complex wavenumber `k* = (ω/v_R)(1 − iωD/2)` gives the kernel
//! `C(ω) H0⁽²⁾(k* r)`, whose far field is exactly the damped eq. (13), and whose transform has
//! the closed form (Sommerfeld-type integral, e.g. Gradshteyn & Ryzhik 6.677):
//! `∫ H0⁽²⁾(k*√(a²+x²)) e^{−iγx} dx = 2 e^{−iaκ}/κ`, `κ = √(k*² − γ²)`, `Im κ ≤ 0`.

use complex_bessel::hankel2;
use num_complex::Complex64;
use rustfft::Fft;

use crate::params::Params;

const PI: f64 = core::f64::consts::PI;

/// Half-space parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfSpace {
    /// Rayleigh wave speed `v_R`, m/s.
    pub v_r: f64,
    /// Density `ρ`, kg/m³.
    pub rho: f64,
    /// Constant `K` (function of Poisson's ratio).
    pub k: f64,
    /// Damping coefficient `D` of `E* = E(1 + iωD)`, s.
    pub damping: f64,
}

/// `H0⁽²⁾(z)`, with the small- and large-argument asymptotic forms as a fallback where the
/// Amos routine reports under/overflow or loss of precision (Abramowitz & Stegun 9.1.8, 9.2.4).
pub fn hankel0_2(z: Complex64) -> Complex64 {
    match hankel2(0.0, z) {
        Ok(h) => h,
        Err(_) => {
            if z.norm() < 1.0 {
                // J0 ≈ 1, Y0 ≈ (2/π)(ln(z/2) + γ_E)
                let y0 = (z * 0.5).ln() + 0.577_215_664_901_532_9;
                Complex64::new(1.0, 0.0) - Complex64::i() * y0 * (2.0 / PI)
            } else {
                (2.0 / (PI * z)).sqrt() * (-Complex64::i() * (z - PI / 4.0)).exp()
            }
        }
    }
}

/// Principal-branch helpers for `κ = √z` with `Im κ ≤ 0`: returns `(|κ|², Im κ)` without
/// trigonometry, stable for `Re z ≫ |Im z|`.
#[inline]
fn kappa_norm_im(re: f64, im: f64) -> (f64, f64) {
    let m = (re * re + im * im).sqrt();
    // |Im √z| = sqrt((|z| − Re z)/2)
    let d = if re > 0.0 { im * im / (m + re) } else { m - re };
    (m, -(0.5 * d).sqrt())
}

impl HalfSpace {
    /// From validated parameters.
    pub fn new(p: &Params) -> Self {
        let v = p.values();
        Self {
            v_r: v.v_r,
            rho: v.rho,
            k: v.k,
            damping: v.damping,
        }
    }

    /// `C(ω) = −iωK²/(2ρv_R³)` of eq. (13), m/N.
    #[inline]
    pub fn prefactor(&self, omega: f64) -> Complex64 {
        Complex64::new(
            0.0,
            -omega * self.k * self.k / (2.0 * self.rho * self.v_r.powi(3)),
        )
    }

    /// Rayleigh wavenumber `k = ω/v_R` (rad/m) and the damping decay `α = Dω²/(2v_R)` (1/m).
    #[inline]
    pub fn wavenumber(&self, omega: f64) -> (f64, f64) {
        (
            omega / self.v_r,
            self.damping * omega * omega / (2.0 * self.v_r),
        )
    }

    /// Complex wavenumber `k* = (ω/v_R)(1 − iωD/2) = k − iα`.
    #[inline]
    pub fn complex_wavenumber(&self, omega: f64) -> Complex64 {
        let (k, alpha) = self.wavenumber(omega);
        Complex64::new(k, -alpha)
    }

    /// Eq. (13) as printed: `exp(−Dω²r/2v_R) C(ω) H0⁽²⁾(ωr/v_R)`, m/N.
    ///
    /// ```
    /// use groundvib_engine::{Params, model::halfspace::HalfSpace};
    /// let h = HalfSpace::new(&Params::paper());
    /// let w = 2.0 * std::f64::consts::PI * 5.0;
    /// // Far field: |H| ≈ |C| sqrt(2/(πkr)) e^{-αr}
    /// let r = 500.0;
    /// let (k, alpha) = h.wavenumber(w);
    /// let far = h.prefactor(w).norm() * (2.0 / (std::f64::consts::PI * k * r)).sqrt() * (-alpha * r).exp();
    /// assert!((h.frf_literal(r, w).norm() / far - 1.0).abs() < 1e-3);
    /// ```
    pub fn frf_literal(&self, r: f64, omega: f64) -> Complex64 {
        let (k, alpha) = self.wavenumber(omega);
        self.prefactor(omega) * hankel0_2(Complex64::new(k * r, 0.0)) * (-alpha * r).exp()
    }

    /// The complex-wavenumber kernel `C(ω) H0⁽²⁾(k* r)`, m/N, whose transform is closed form.
    pub fn frf_complex_k(&self, r: f64, omega: f64) -> Complex64 {
        self.prefactor(omega) * hankel0_2(self.complex_wavenumber(omega) * r)
    }

    /// Spatial transform, eq. (5.1), of the complex-wavenumber kernel in closed form:
    /// `G(a,γ,ω) = (1/2π) ∫ C H0⁽²⁾(k*√(a²+x²)) e^{−iγx} dx = C e^{−iaκ}/(πκ)`, m²/N.
    pub fn transform_closed(&self, a: f64, gamma: f64, omega: f64) -> Complex64 {
        let ks = self.complex_wavenumber(omega);
        let mut kappa = (ks * ks - gamma * gamma).sqrt();
        if kappa.im > 0.0 {
            kappa = -kappa;
        }
        self.prefactor(omega) * (-Complex64::i() * a * kappa).exp() / (PI * kappa)
    }

    /// `|G(a,γ,ω)|²` of [`HalfSpace::transform_closed`] without complex transcendental
    /// functions: `|C|² e^{2a Im κ}/(π²|κ|²)` (hot path of eq. 6).
    #[inline]
    pub fn transform_closed_sq(&self, a: f64, gamma: f64, omega: f64) -> f64 {
        let (k, alpha) = self.wavenumber(omega);
        let (m, im) = kappa_norm_im(k * k - alpha * alpha - gamma * gamma, -2.0 * k * alpha);
        self.prefactor(omega).norm_sqr() * (2.0 * a * im).exp() / (PI * PI * m)
    }
}

/// Per-frequency constants of `|G|²` for the hot path of eq. (6).
#[derive(Debug, Clone, Copy)]
pub(crate) struct ClosedSq {
    c_sq_over_pi2: f64,
    z_re0: f64,
    z_im: f64,
    two_a: f64,
}

impl ClosedSq {
    pub(crate) fn new(hs: &HalfSpace, a: f64, omega: f64) -> Self {
        let (k, alpha) = hs.wavenumber(omega);
        Self {
            c_sq_over_pi2: hs.prefactor(omega).norm_sqr() / (PI * PI),
            z_re0: k * k - alpha * alpha,
            z_im: -2.0 * k * alpha,
            two_a: 2.0 * a,
        }
    }

    #[inline]
    pub(crate) fn eval(&self, gamma: f64) -> f64 {
        let (n, d) = self.parts(gamma);
        n / d
    }

    /// `|G|² = n/d`, the division left to the caller.
    #[inline]
    pub(crate) fn parts(&self, gamma: f64) -> (f64, f64) {
        let (m, im) = kappa_norm_im(self.z_re0 - gamma * gamma, self.z_im);
        (self.c_sq_over_pi2 * (self.two_a * im).exp(), m)
    }
}

/// Numerical spatial transform of the literal eq. (13), at one distance and frequency.
///
/// Method: asymptote subtraction. `H_lit(r) = ρ∞ H_k*(r) + R(r)` with `H_k*` the
/// complex-wavenumber kernel (closed-form transform) and `ρ∞ = √(k*/k)` the large-`r` limit of
/// `H_lit/H_k*`; the remainder `R` decays like `r^{-3/2}` and has no sharp wavenumber features,
/// so its cosine transform is taken by FFT on a uniform grid `x_j = j Δx` with a cosine taper
/// over the last quarter of the window, and interpolated linearly in `γ`.
#[derive(Debug, Clone)]
pub struct LiteralTransform {
    hs: HalfSpace,
    a: f64,
    omega: f64,
    rho_inf: Complex64,
    table: Vec<Complex64>,
    dgamma: f64,
}

/// Largest FFT length (points on the half-line) of the literal transform.
pub const LITERAL_MAX_POINTS: usize = 1 << 16;

impl LiteralTransform {
    /// Grid for the remainder transform: `(Δx, number of points on x ≥ 0)`.
    pub fn grid(hs: &HalfSpace, a: f64, omega: f64) -> (f64, usize) {
        let (k, _) = hs.wavenumber(omega);
        let lambda = 2.0 * PI / k;
        let dx = (a * PI / 30.0).min(lambda / 16.0);
        let span = (20.0 * lambda).max(30.0 * a);
        let n = ((span / dx).ceil() as usize).clamp(1024, LITERAL_MAX_POINTS);
        (dx, n.next_power_of_two().min(LITERAL_MAX_POINTS))
    }

    /// Build the transform with an FFT plan of length `2n` from `planner`.
    pub fn new(hs: &HalfSpace, a: f64, omega: f64, planner: &mut rustfft::FftPlanner<f64>) -> Self {
        let (dx, n) = Self::grid(hs, a, omega);
        let (k, _) = hs.wavenumber(omega);
        let ks = hs.complex_wavenumber(omega);
        let rho_inf = (ks / k).sqrt();
        let fft: std::sync::Arc<dyn Fft<f64>> = planner.plan_fft_forward(2 * n);
        let mut buf = vec![Complex64::new(0.0, 0.0); 2 * n];
        let taper_start = (3 * n) / 4;
        for j in 0..n {
            let x = j as f64 * dx;
            let r = (a * a + x * x).sqrt();
            let rem = hs.frf_literal(r, omega) - rho_inf * hs.frf_complex_k(r, omega);
            let w = if j < taper_start {
                1.0
            } else {
                let s = (j - taper_start) as f64 / (n - taper_start) as f64;
                0.5 * (1.0 + (PI * s).cos())
            };
            let v = if rem.is_finite() {
                rem * w
            } else {
                Complex64::new(0.0, 0.0)
            };
            buf[j] = v;
            if j > 0 {
                buf[2 * n - j] = v;
            }
        }
        fft.process(&mut buf);
        let scale = dx / (2.0 * PI);
        let table: Vec<Complex64> = buf[..=n].iter().map(|c| c * scale).collect();
        Self {
            hs: *hs,
            a,
            omega,
            rho_inf,
            table,
            dgamma: PI / (n as f64 * dx),
        }
    }

    /// The remainder's transform `G_R(γ)` (even in γ; zero beyond the grid's Nyquist limit).
    pub fn remainder(&self, gamma: f64) -> Complex64 {
        let u = gamma.abs() / self.dgamma;
        let i = u.floor() as usize;
        if i + 1 >= self.table.len() {
            return Complex64::new(0.0, 0.0);
        }
        let f = u - i as f64;
        self.table[i] * (1.0 - f) + self.table[i + 1] * f
    }

    /// `G_lit(a,γ,ω) = ρ∞ G_k*(γ) + G_R(γ)`, m²/N.
    pub fn eval(&self, gamma: f64) -> Complex64 {
        self.rho_inf * self.hs.transform_closed(self.a, gamma, self.omega) + self.remainder(gamma)
    }

    /// The far-field ratio `ρ∞ = √(k*/k)`.
    pub fn rho_inf(&self) -> Complex64 {
        self.rho_inf
    }
}
