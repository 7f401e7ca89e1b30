//! The tyre or wheel contact patch: an axle's load spread evenly over a length `w0` of road
//! (or rail), whose transform is the factor `sinc(κ w0/2)` of the axle-mass spectrum, eq. (9)
//! (Hunt 1991): `S_mm(κ) ∝ sinc²(κ w0/2)`. Shared by the road traffic ([`crate::model::traffic`]),
//! the trains ([`crate::model::train`]) and the simulation on a ring
//! ([`crate::model::simulation`]).

/// `sin(x)/x`, with the removable singularity filled in: with `x = κ w0/2`, the transform of a
/// unit load spread evenly over a patch of length `w0`, eq. (9).
#[inline]
pub fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}
