//! The paper's chain, one module per link: road (or track) roughness, vehicle, traffic
//! (acceleration field, axle masses, moving load), trains and the railway, the viscoelastic
//! half-space and the ground PSD (eq. 6) with its [`ground::Model`].
//!
//! | link | module | equation |
//! |---|---|---|
//! | road roughness `S_yy(γ)` | [`road`] | eq. 7 |
//! | track irregularity in its place: FRA, German classes | [`track`] | — |
//! | two-DOF vehicle `H_z̈y(ω)` (road or rail) | [`vehicle`] | Fig. 2 |
//! | acceleration field, axle masses, load | [`traffic`] | eqs. 8–10 (corrected) |
//! | the contact patch's `sinc(κ w0/2)` | [`patch`] | eq. 9 |
//! | trains: axle patterns and their stream | [`train`] | eq. 9 for trains |
//! | the railway's configuration and validated form | [`railway`] | — |
//! | a mix of vehicle streams (their PSDs add) | [`mix`] | eqs. 6, 9 |
//! | half-space `H(r,ω)`, transform `G(a,γ,ω)` | [`halfspace`] | eqs. 13, 5.1 |
//! | ground PSD `S_ww(a,ω)` | [`ground`] | eq. 6 |
//! | the random process itself, simulated on a ring | [`simulation`] | eqs. 6–10 |

pub mod ground;
pub mod halfspace;
pub mod mix;
pub mod patch;
pub mod railway;
pub mod road;
pub mod simulation;
pub mod track;
pub mod traffic;
pub mod train;
pub mod vehicle;
