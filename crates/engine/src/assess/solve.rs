//! Criteria solved for: the verdict of a published criterion on a prediction (its margin in
//! dB), and the largest speed, the smallest distance or the largest traffic flow at which the
//! prediction just meets it.
//!
//! * The margin of a band criterion is the predicted one-third-octave band velocity level
//!   minus the criterion's limit in the worst band, over the bands where the criterion is
//!   defined; of an overall criterion, the overall velocity level over the band minus its
//!   level ([`criterion_margin`]). Positive: exceeded.
//! * [`solve`] finds where the margin crosses 0 dB as one variable moves over a bracket: the
//!   speed `v` (the margin is not monotone in `v`, because the Doppler-shifted vehicle modes
//!   sweep through the bands), the distance `a` (the margin falls with distance) or the flow
//!   (vehicles per hour; the load spectrum grows with the flow). It scans the bracket on a
//!   logarithmic grid, takes the crossing nearest the safe side (low speed, far distance, low
//!   flow), refines it by bisection and says when the margin was not monotone over the scan.
//!   The scan's margins come from a sampled curve (cheap); the reported margin is recomputed
//!   with the accurate band quadrature ([`Model::band_rms`]).

use serde::Serialize;

use crate::assess::bands::{
    curve_band_rms, model_band_rms, velocity_level_db, BandRms, V_REF_VDB_M_S,
};
use crate::assess::criteria::{Criterion, Shape};
use crate::error::Error;
use crate::model::ground::{Method, Model};
use crate::model::railway::Railway;
use crate::model::traffic::axle_spacing_from_flow;
use crate::params::Params;
use crate::spectrum::{Convention, FrequencyGrid, Quantity};
use crate::tolerances::{SOLVE_CURVE_POINTS_PER_DECADE, SOLVE_REL_TOL, SOLVE_SCAN_POINTS};

/// The margin of a criterion on a prediction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Margin {
    /// Predicted level minus the criterion's, dB (positive: exceeded).
    pub margin_db: f64,
    /// The worst band's nominal mid-band frequency (band criteria), Hz.
    pub worst_band_hz: Option<f64>,
}

impl Margin {
    /// Whether the criterion is exceeded (`margin_db > 0`).
    pub fn exceeded(&self) -> bool {
        self.margin_db > 0.0
    }
}

/// The margin of criterion `c` given the one-third-octave band RMS velocities `bands` (m/s)
/// and the overall RMS velocity over the assessed band (m/s). A band criterion with no band
/// inside its frequency range has an undefined margin (`NaN`, no worst band).
///
/// ```
/// use groundvib_engine::assess::bands::{third_octave_bands, BandRms};
/// use groundvib_engine::assess::criteria::Criterion;
/// use groundvib_engine::assess::solve::criterion_margin;
/// // 0.2 mm/s in every band from 8 to 80 Hz against 72 VdB (0.101 mm/s): 5.9 dB over.
/// let bands: Vec<BandRms> = third_octave_bands(8.0, 80.0).unwrap().into_iter()
///     .map(|band| BandRms { band, rms: 2e-4 }).collect();
/// let c = Criterion::by_id("fta-residential-night").unwrap();
/// let m = criterion_margin(c, &bands, 1e-3);
/// assert!((m.margin_db - 20.0 * (2e-4f64 / 1.01119e-4).log10()).abs() < 1e-3);
/// assert!(m.exceeded());
/// ```
pub fn criterion_margin(c: &Criterion, bands: &[BandRms], overall_velocity_rms: f64) -> Margin {
    if c.shape == Shape::Overall {
        return Margin {
            margin_db: velocity_level_db(overall_velocity_rms, V_REF_VDB_M_S) - c.vdb,
            worst_band_hz: None,
        };
    }
    let worst = bands
        .iter()
        .filter_map(|b| {
            c.band_velocity_m_s(b.band.centre_hz)
                .map(|limit| (20.0 * (b.rms / limit).log10(), b.band.nominal_hz))
        })
        .max_by(|x, y| x.0.total_cmp(&y.0));
    match worst {
        Some((m, f)) => Margin {
            margin_db: m,
            worst_band_hz: Some(f),
        },
        None => Margin {
            margin_db: f64::NAN,
            worst_band_hz: None,
        },
    }
}

/// One-third-octave velocity bands over `[f_lo, f_hi]` by the accurate band quadrature, the
/// overall velocity RMS over the same range, and the margin of `c`.
///
/// # Errors
/// [`Error::InvalidFrequencies`] for a bad band.
pub fn assess(
    model: &Model,
    c: &Criterion,
    f_lo: f64,
    f_hi: f64,
) -> Result<(Vec<BandRms>, f64, Margin), Error> {
    let bands = model_band_rms(model, Quantity::Velocity, f_lo, f_hi)?;
    let overall = model.band_rms(Quantity::Velocity, f_lo, f_hi)?;
    let margin = criterion_margin(c, &bands, overall);
    Ok((bands, overall, margin))
}

/// What [`solve`] moves.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "variable")]
pub enum Variable {
    /// The speed `v`, m/s (the axle spacing `u0` stays; with a counted flow see
    /// [`Variable::Flow`]).
    Speed,
    /// The distance `a`, m.
    Distance,
    /// The flow of vehicles per hour with `axles` axles each: `u0 = v·3600/(flow·axles)`.
    Flow {
        /// Axles per vehicle.
        axles: f64,
    },
}

impl Variable {
    /// The unit of the variable.
    pub fn unit(self) -> &'static str {
        match self {
            Variable::Speed => "m/s",
            Variable::Distance => "m",
            Variable::Flow { .. } => "1/h",
        }
    }

    /// Whether the safe side of a bracket is its upper end (far away) rather than its lower
    /// end (slow, light traffic).
    fn safe_high(self) -> bool {
        matches!(self, Variable::Distance)
    }

    /// The parameters with the variable set to `x`.
    fn apply(self, base: &Params, x: f64) -> Result<Params, Error> {
        match self {
            Variable::Speed => base.with("v", x),
            Variable::Distance => base.with("a", x),
            Variable::Flow { axles } => {
                base.with("u0", axle_spacing_from_flow(base.values().v, x, axles)?)
            }
        }
    }
}

/// A solved criterion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Solution {
    /// The value of the variable at which the margin is 0 dB.
    pub value: f64,
    /// The margin there, by the accurate band quadrature, dB (0 within the solver's
    /// tolerance).
    pub margin_db: f64,
    /// The worst band there, Hz (band criteria).
    pub worst_band_hz: Option<f64>,
    /// The bracket searched.
    pub bracket: (f64, f64),
    /// Whether the margin was monotone over the scan (false: the crossing nearest the safe
    /// side was taken).
    pub monotone: bool,
}

/// Why a criterion could not be solved over the bracket.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Unsolved {
    /// Met at every scanned value: no limit inside the bracket.
    MetEverywhere,
    /// Exceeded at every scanned value.
    ExceededEverywhere,
}

/// The value of `variable` in `bracket` at which criterion `c` is just met (margin 0 dB) for
/// the model of `base` (road, or `railway`), assessed over `[f_lo, f_hi]` Hz (see the
/// [module docs](self)).
///
/// # Errors
/// `Err(Ok(Unsolved))` when the criterion is met, or exceeded, over the whole bracket;
/// `Err(Err(Error))` for a bad bracket or band (the bracket must be positive, increasing and
/// give valid parameters at both ends).
pub fn solve(
    base: &Params,
    railway: Option<&Railway>,
    c: &Criterion,
    variable: Variable,
    bracket: (f64, f64),
    band: (f64, f64),
) -> Result<Solution, Result<Unsolved, Error>> {
    let (lo, hi) = bracket;
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo) {
        return Err(Err(Error::InvalidOption {
            key: "bracket".into(),
            message: format!("bracket {lo}..{hi} must be finite, positive and increasing"),
        }));
    }
    variable.apply(base, lo).map_err(Err)?;
    variable.apply(base, hi).map_err(Err)?;
    let decades = (band.1 / band.0).log10();
    let points = ((SOLVE_CURVE_POINTS_PER_DECADE * decades).ceil() as usize).max(16);
    let grid = FrequencyGrid::log_spaced(band.0, band.1, points).map_err(Err)?;
    let model_at = |x: f64| -> Result<Model, Error> {
        let p = variable.apply(base, x)?;
        Ok(match railway {
            Some(r) => Model::railway(&p, r),
            None => Model::new(&p),
        })
    };
    // The quick margin: bands from a sampled velocity curve.
    let quick = |x: f64| -> Result<f64, Error> {
        let m = model_at(x)?;
        let curve = m.curve(
            &grid,
            Quantity::Velocity,
            Convention::OneSidedHz,
            Method::ClosedForm,
        );
        let bands = curve_band_rms(&curve);
        Ok(criterion_margin(c, &bands, curve.band_rms(band.0, band.1)).margin_db)
    };
    // Scan from the safe side.
    let mut xs: Vec<f64> = (0..SOLVE_SCAN_POINTS)
        .map(|i| lo * (hi / lo).powf(i as f64 / (SOLVE_SCAN_POINTS - 1) as f64))
        .collect();
    if variable.safe_high() {
        xs.reverse();
    }
    let mut margins = Vec::with_capacity(xs.len());
    for &x in &xs {
        margins.push(quick(x).map_err(Err)?);
    }
    if margins.iter().any(|m| m.is_nan()) {
        return Err(Err(Error::InvalidFrequencies {
            message: format!(
                "criterion {} has no band inside {}..{} Hz",
                c.id, band.0, band.1
            ),
        }));
    }
    let crossings: Vec<usize> = (1..xs.len())
        .filter(|&i| (margins[i - 1] > 0.0) != (margins[i] > 0.0))
        .collect();
    let Some(&k) = crossings.first() else {
        return Err(Ok(if margins[0] > 0.0 {
            Unsolved::ExceededEverywhere
        } else {
            Unsolved::MetEverywhere
        }));
    };
    let monotone = crossings.len() == 1 && margins[0] <= 0.0;
    // Bisection between the two scanned values around the crossing.
    let (mut a, mut b) = (xs[k - 1], xs[k]);
    let side_a = margins[k - 1] > 0.0;
    while (a - b).abs() > SOLVE_REL_TOL * a.abs().max(b.abs()) {
        let mid = (a * b).sqrt();
        if (quick(mid).map_err(Err)? > 0.0) == side_a {
            a = mid;
        } else {
            b = mid;
        }
    }
    let value = (a * b).sqrt();
    let m = model_at(value).map_err(Err)?;
    let (_, _, margin) = assess(&m, c, band.0, band.1).map_err(Err)?;
    Ok(Solution {
        value,
        margin_db: margin.margin_db,
        worst_band_hz: margin.worst_band_hz,
        bracket,
        monotone,
    })
}
