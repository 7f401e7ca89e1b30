//! One-third-octave bands and vibration levels.
//!
//! * Bands: IEC 61260-1:2014, base-10 system. Exact mid-band frequencies
//!   `f_m = 1000 · 10^(x/10)` Hz for integer `x`, band edges `f_m · 10^(∓1/20)`; the nominal
//!   mid-band frequencies are the preferred numbers of IEC 61260-1 Annex E / ISO 266
//!   (1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8 per decade).
//! * Levels: velocity level `L_v = 20 log10(v_rms/v_ref)` in dB re 1 nm/s (ISO 1683:2015
//!   reference velocity `1e-9 m/s`) or in VdB re 1 µin/s (`2.54e-8 m/s`, the US Federal Transit
//!   Administration's convention, *Transit Noise and Vibration Impact Assessment Manual*, 2018).

use serde::Serialize;

use crate::budget::{Budget, Meter};
use crate::error::Error;
use crate::spectrum::{Curve, Quantity, F_MAX_HZ, F_MIN_HZ};
use crate::Model;

/// Reference velocity of ISO 1683, m/s (levels in dB re 1 nm/s).
pub const V_REF_ISO_M_S: f64 = 1e-9;
/// Reference velocity of the FTA's VdB, 1 µin/s in m/s.
pub const V_REF_VDB_M_S: f64 = 2.54e-8;

/// Nominal mid-band frequencies of one decade, IEC 61260-1 Annex E (times a power of ten).
const NOMINAL_DECADE: [f64; 10] = [1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0];

/// One one-third-octave band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Band {
    /// Band number `x`: `f_m = 1000 · 10^(x/10)` Hz (`x = 0` is the 1 kHz band, `x = −20` the
    /// 10 Hz band).
    pub index: i32,
    /// Nominal mid-band frequency, Hz (as printed on instruments: 1.25, 3.15, 6.3, ...).
    pub nominal_hz: f64,
    /// Exact mid-band frequency, Hz.
    pub centre_hz: f64,
    /// Lower band edge, Hz.
    pub lower_hz: f64,
    /// Upper band edge, Hz.
    pub upper_hz: f64,
}

impl Band {
    /// The band with number `index`.
    ///
    /// ```
    /// use groundvib_engine::assess::bands::Band;
    /// let b = Band::new(-20); // the 10 Hz band
    /// assert_eq!(b.nominal_hz, 10.0);
    /// assert!((b.lower_hz - 8.9125).abs() < 1e-4 && (b.upper_hz - 11.2202).abs() < 1e-4);
    /// ```
    pub fn new(index: i32) -> Self {
        let centre_hz = 1000.0 * 10f64.powf(f64::from(index) / 10.0);
        let half = 10f64.powf(1.0 / 20.0);
        let decade = index.div_euclid(10);
        let within = index.rem_euclid(10) as usize;
        let nominal_hz = NOMINAL_DECADE[within] * 10f64.powi(decade + 3);
        // 10^k products carry rounding: keep three significant figures of the nominal value.
        let nominal_hz = round_sig(nominal_hz, 3);
        Self {
            index,
            nominal_hz,
            centre_hz,
            lower_hz: centre_hz / half,
            upper_hz: centre_hz * half,
        }
    }
}

fn round_sig(x: f64, digits: i32) -> f64 {
    let e = x.abs().log10().floor() as i32;
    let scale = 10f64.powi(digits - 1 - e);
    (x * scale).round() / scale
}

/// The bands whose exact mid-band frequency lies in `[f_lo, f_hi]` Hz.
///
/// # Errors
/// [`Error::InvalidFrequencies`] if the range is not inside the engine's `[1e-3, 1e4]` Hz or
/// `f_lo > f_hi`.
///
/// ```
/// use groundvib_engine::assess::bands::third_octave_bands;
/// let b = third_octave_bands(1.0, 80.0).unwrap();
/// let nominal: Vec<f64> = b.iter().map(|b| b.nominal_hz).collect();
/// assert_eq!(nominal[..4], [1.0, 1.25, 1.6, 2.0]);
/// assert_eq!(*nominal.last().unwrap(), 80.0);
/// assert_eq!(b.len(), 20);
/// ```
pub fn third_octave_bands(f_lo: f64, f_hi: f64) -> Result<Vec<Band>, Error> {
    let ok = |f: f64| f.is_finite() && (F_MIN_HZ..=F_MAX_HZ).contains(&f);
    if !(ok(f_lo) && ok(f_hi) && f_lo <= f_hi) {
        return Err(Error::InvalidFrequencies {
            message: format!(
                "one-third-octave range {f_lo}..{f_hi} Hz must lie in {F_MIN_HZ}..={F_MAX_HZ} Hz with the lower end first"
            ),
        });
    }
    // A relative slack of 1e-9 so that a nominal end (80 Hz for 79.43 Hz exact) is not lost
    // to rounding when the caller passes the exact value.
    let x_of = |f: f64| 10.0 * (f / 1000.0).log10();
    let lo = (x_of(f_lo) - 1e-9).ceil() as i32;
    let hi = (x_of(f_hi) + 1e-9).floor() as i32;
    Ok((lo..=hi).map(Band::new).collect())
}

/// RMS of a band of a spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BandRms {
    /// The band.
    pub band: Band,
    /// RMS of the quantity in the band (m, m/s or m/s²).
    pub rms: f64,
}

/// One-third-octave band RMS of the model's `quantity` in the bands of `[f_lo, f_hi]`, each by
/// the accurate frequency quadrature of [`Model::band_rms`] over the band edges, within the
/// default work budget ([`band_levels`]).
///
/// # Errors
/// As [`third_octave_bands`]; bands whose edges fall outside the engine's range are dropped;
/// [`Error::OverBudget`] (key `fmax`) as [`band_levels`].
pub fn model_band_rms(
    model: &Model,
    quantity: Quantity,
    f_lo: f64,
    f_hi: f64,
) -> Result<Vec<BandRms>, Error> {
    let mut meter = Meter::new(&Budget::default());
    model_band_rms_metered(model, quantity, f_lo, f_hi, &mut meter)
}

/// [`model_band_rms`] on a work meter shared with other band integrals.
///
/// # Errors
/// As [`model_band_rms`]; [`Error::OverBudget`] when the meter runs out ([`over_bands`]).
pub fn model_band_rms_metered(
    model: &Model,
    quantity: Quantity,
    f_lo: f64,
    f_hi: f64,
    meter: &mut Meter,
) -> Result<Vec<BandRms>, Error> {
    let mut out = Vec::new();
    for band in third_octave_bands(f_lo, f_hi)? {
        if band.lower_hz < F_MIN_HZ || band.upper_hz > F_MAX_HZ {
            continue;
        }
        let Some(rms) = model.band_rms_metered(quantity, band.lower_hz, band.upper_hz, meter)?
        else {
            return Err(over_bands(meter, f_lo, f_hi));
        };
        out.push(BandRms { band, rms });
    }
    Ok(out)
}

/// The refusal of band levels over `[f_lo, f_hi]` Hz whose meter ran out: the upper end of
/// the range (`fmax`) drives the number of bands.
pub fn over_bands(meter: &Meter, f_lo: f64, f_hi: f64) -> Error {
    let what = format!(
        "the band levels of {} to {} Hz",
        crate::format::shortest(f_lo),
        crate::format::shortest(f_hi)
    );
    meter.refusal(&what, "fmax", f_hi)
}

/// The one-third-octave band RMS of the total of `models` (independent streams: per band
/// `√Σ rms²`) in the bands of `[f_lo, f_hi]` and the overall RMS over the range, all on one
/// work meter within `budget` (what `groundvib bands`, the report and the page's bands panel
/// compute).
///
/// # Errors
/// As [`model_band_rms`]; [`Error::OverBudget`] (key `fmax`) when the band integrals would
/// take more than the budget's integrand evaluations ([`Meter`]), after at most
/// [`Meter::bound`] of them.
pub fn band_levels(
    models: &[Model],
    quantity: Quantity,
    f_lo: f64,
    f_hi: f64,
    budget: &Budget,
) -> Result<(Vec<BandRms>, f64), Error> {
    let mut meter = Meter::new(budget);
    band_levels_metered(models, quantity, (f_lo, f_hi), &mut meter)
}

/// [`band_levels`] on a given meter (for the tests, which read its count afterwards).
///
/// # Errors
/// As [`band_levels`].
pub fn band_levels_metered(
    models: &[Model],
    quantity: Quantity,
    (f_lo, f_hi): (f64, f64),
    meter: &mut Meter,
) -> Result<(Vec<BandRms>, f64), Error> {
    let mut bands: Vec<BandRms> = Vec::new();
    let mut ms = 0.0;
    for (i, m) in models.iter().enumerate() {
        let b = model_band_rms_metered(m, quantity, f_lo, f_hi, meter)?;
        if i == 0 {
            bands = b;
        } else {
            for (a, x) in bands.iter_mut().zip(&b) {
                a.rms = a.rms.hypot(x.rms);
            }
        }
        let Some(rms) = m.band_rms_metered(quantity, f_lo, f_hi, meter)? else {
            return Err(over_bands(meter, f_lo, f_hi));
        };
        ms += rms * rms;
    }
    Ok((bands, ms.sqrt()))
}

/// One-third-octave band RMS from a sampled curve ([`Curve::band_rms`]: power law between
/// samples; cheap, for live displays). Bands not fully covered by the curve are dropped.
pub fn curve_band_rms(curve: &Curve) -> Vec<BandRms> {
    let f = &curve.frequency_hz;
    let (Some(&first), Some(&last)) = (f.first(), f.last()) else {
        return Vec::new();
    };
    let Ok(bands) = third_octave_bands(first.max(F_MIN_HZ), last.min(F_MAX_HZ)) else {
        return Vec::new();
    };
    bands
        .into_iter()
        .filter(|b| b.lower_hz >= first && b.upper_hz <= last)
        .map(|band| BandRms {
            band,
            rms: curve.band_rms(band.lower_hz, band.upper_hz),
        })
        .collect()
}

/// Velocity level `20 log10(v_rms/v_ref)`, dB; `−∞` for zero.
///
/// ```
/// use groundvib_engine::assess::bands::{velocity_level_db, V_REF_ISO_M_S, V_REF_VDB_M_S};
/// assert!((velocity_level_db(1e-6, V_REF_ISO_M_S) - 60.0).abs() < 1e-12);
/// // 72 VdB, the FTA's residential criterion for frequent events, is about 0.1 mm/s.
/// assert!((velocity_level_db(1.01119e-4, V_REF_VDB_M_S) - 72.0).abs() < 1e-3);
/// ```
pub fn velocity_level_db(v_rms: f64, v_ref: f64) -> f64 {
    20.0 * (v_rms / v_ref).log10()
}

/// Why a level of the RMS `v_rms` is not a finite number of dB (`None` when it is): an RMS of
/// 0 is the motion underflowing double precision (below about 1e-300, far beyond any measurable
/// motion) at this distance and damping, and its level would be `−∞`.
///
/// ```
/// use groundvib_engine::assess::bands::level_why;
/// assert!(level_why(1e-9).is_none());
/// assert!(level_why(0.0).unwrap().contains("underflows"));
/// ```
pub fn level_why(v_rms: f64) -> Option<&'static str> {
    if v_rms > 0.0 && v_rms.is_finite() {
        None
    } else if v_rms == 0.0 {
        Some(UNDERFLOW_WHY)
    } else {
        Some("the RMS is not a finite number")
    }
}

/// The words for a value that underflows to 0 ([`level_why`]): written in place of a level or a
/// ratio that would be infinite.
pub const UNDERFLOW_WHY: &str = "the motion underflows to 0 at this distance and damping (below the floor of about 1e-300 of double precision), so it has no level in dB";

/// Why a criterion's margin in dB is not a finite number (`None` when it is): `−∞` when every
/// band's level underflows ([`level_why`]; the criterion is met by any margin), NaN when no
/// band of the criterion lies in the range assessed.
pub fn margin_why(margin_db: f64) -> Option<&'static str> {
    if margin_db.is_finite() {
        None
    } else if margin_db == f64::NEG_INFINITY {
        Some("the level in every band of the criterion underflows to 0 at this distance and damping (below about 1e-300): the criterion is met by any margin")
    } else if margin_db.is_nan() {
        Some("no band of the criterion lies in the range assessed")
    } else {
        Some("the motion is not a finite number")
    }
}

/// The RMS velocity of a level `l_db` re `v_ref`, m/s.
pub fn velocity_of_level(l_db: f64, v_ref: f64) -> f64 {
    v_ref * 10f64.powf(l_db / 20.0)
}
