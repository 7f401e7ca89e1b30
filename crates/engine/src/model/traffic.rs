//! The traffic as a random moving line load: axle-mass spectrum (eq. 9), the road-frame
//! acceleration field (eq. 8, corrected) and the two-dimensional load spectrum (eq. 10,
//! corrected).
//!
//! Conventions: two-sided spectra per rad/m and per rad/s (Newland 1984), time factor `e^{iωt}`.

use crate::error::Error;
use crate::model::road::Road;
use crate::model::vehicle::Vehicle;
use crate::params::Params;

// At its old path too (`groundvib_engine::model::traffic::sinc`).
pub use crate::model::patch::sinc;

/// The stream of axles: speed, spacing and mass statistics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Traffic {
    /// Speed `v`, m/s.
    pub v: f64,
    /// Mean spacing `u0`, m.
    pub u0: f64,
    /// Mean axle mass `m̄1`, kg.
    pub m1: f64,
    /// Standard deviation of the axle mass `σ_m1`, kg.
    pub sigma_m1: f64,
    /// Tyre contact patch length `w0`, m.
    pub w0: f64,
}

/// Axles per vehicle of a traffic count when none are given (a two-axle car; `groundvib
/// --axles`, the page's axles box).
pub const DEFAULT_AXLES_PER_VEHICLE: f64 = 2.0;

/// Most axles per vehicle in a traffic count.
pub const MAX_AXLES_PER_VEHICLE: f64 = 100.0;

/// The mean axle spacing of a counted traffic stream: `u0 = v · 3600 / (flow · axles)` m, for
/// speed `v` (m/s), `flow` vehicles per hour and `axles` axles per vehicle (a Poisson stream of
/// vehicles is a Poisson stream of axles of `axles` times its density, eq. 9's `1/u0`).
///
/// # Errors
/// [`Error::InvalidOption`] with key `flow_per_hour` unless the flow is finite and positive,
/// or `axles` unless it is a whole number from 1 to [`MAX_AXLES_PER_VEHICLE`].
///
/// ```
/// use groundvib_engine::model::traffic::axle_spacing_from_flow;
/// // 1200 two-axle vehicles an hour at 72 km/h (20 m/s): one axle every 30 m.
/// assert_eq!(axle_spacing_from_flow(20.0, 1200.0, 2.0).unwrap(), 30.0);
/// ```
pub fn axle_spacing_from_flow(v: f64, flow_per_hour: f64, axles: f64) -> Result<f64, Error> {
    if !(flow_per_hour.is_finite() && flow_per_hour > 0.0) {
        return Err(Error::InvalidOption {
            key: "flow_per_hour".into(),
            message: format!(
                "a flow of {flow_per_hour} vehicles per hour must be a finite number above 0"
            ),
        });
    }
    if !(axles.is_finite()
        && axles.fract() == 0.0
        && (1.0..=MAX_AXLES_PER_VEHICLE).contains(&axles))
    {
        return Err(Error::InvalidOption {
            key: "axles".into(),
            message: format!(
                "{axles} axles per vehicle: expected a whole number from 1 to {MAX_AXLES_PER_VEHICLE}"
            ),
        });
    }
    Ok(v * 3600.0 / (flow_per_hour * axles))
}

/// The flow (vehicles per hour) of a stream of mean axle spacing `u0` (m) at speed `v` (m/s)
/// with `axles` axles per vehicle: the inverse of [`axle_spacing_from_flow`].
pub fn flow_from_axle_spacing(v: f64, u0: f64, axles: f64) -> f64 {
    v * 3600.0 / (u0 * axles)
}

impl Traffic {
    /// From validated parameters.
    pub fn new(p: &Params) -> Self {
        let v = p.values();
        Self {
            v: v.v,
            u0: v.u0,
            m1: v.m1,
            sigma_m1: v.sigma_m1,
            w0: v.w0,
        }
    }

    /// Spectrum of the mass per unit length of road, eq. (9) (Hunt 1991):
    /// `S_mm(κ) = (m̄1² + σ²_m1)/(2π u0) · sinc²(κ w0/2)`, in (kg/m)² per rad/m, i.e. kg²/m.
    ///
    /// Independent random masses at Poisson positions (mean spacing `u0`), each spread evenly
    /// over the contact patch `w0`. The zero-wavenumber delta of the mean (static) load is left
    /// out: it produces no vibration.
    ///
    /// ```
    /// use groundvib_engine::{Params, model::traffic::Traffic};
    /// let t = Traffic::new(&Params::paper());
    /// let s0 = (8000f64.powi(2) + 2000f64.powi(2)) / (2.0 * std::f64::consts::PI * 50.0);
    /// assert!((t.mass_psd(0.0) / s0 - 1.0).abs() < 1e-15);
    /// ```
    #[inline]
    pub fn mass_psd(&self, kappa: f64) -> f64 {
        let s = sinc(0.5 * kappa * self.w0);
        (self.m1 * self.m1 + self.sigma_m1 * self.sigma_m1) / (core::f64::consts::TAU * self.u0)
            * s
            * s
    }
}

/// Road-frame acceleration field `z̈(x)` of a vehicle at speed `v`: eq. (8) as corrected,
/// `S_z̈z̈(β) = |H_z̈y(vβ)|² S_yy(β)`, per rad/m, in (m/s²)²·m/rad.
///
/// The paper prints an extra factor `v`, which is dimensionally wrong: a vehicle at position `x`
/// responds to the road behind `x` only, so `z̈(x)` is a stationary field in `x` and the spatial
/// spectra transform with the frequency mapping `ω = vβ` alone.
#[inline]
pub fn accel_field_psd(road: &Road, vehicle: &Vehicle, v: f64, beta: f64) -> f64 {
    vehicle.accel_gain_sq(v * beta) * road.psd(beta)
}

/// Two-dimensional spectrum of the moving line load `p(x,t) = m(x − vt) z̈(x)`: eq. (10) as
/// corrected, `S_pp(γ,ω) = (1/v) S_mm(ω/v) S_z̈z̈(γ + ω/v)`, in N²·s/m.
///
/// The mass spectrum is taken at `ω/v`, not at `γ` as printed: at a fixed road point only the
/// passing mass pattern makes the force vary in time.
#[inline]
pub fn load_psd(road: &Road, vehicle: &Vehicle, traffic: &Traffic, gamma: f64, omega: f64) -> f64 {
    let v = traffic.v;
    traffic.mass_psd(omega / v) / v * accel_field_psd(road, vehicle, v, gamma + omega / v)
}

/// Eq. (10) exactly as printed in Benčat (1993), with `S_mm(γ)`: kept only to show, in the
/// Monte Carlo check, that it disagrees with the simulated load when `w0` is large.
pub fn load_psd_as_printed(
    road: &Road,
    vehicle: &Vehicle,
    traffic: &Traffic,
    gamma: f64,
    omega: f64,
) -> f64 {
    let v = traffic.v;
    traffic.mass_psd(gamma) / v * accel_field_psd(road, vehicle, v, gamma + omega / v)
}
