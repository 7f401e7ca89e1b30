//! The bounds every module checks: device pixel ratios, the picked frequency, the longest
//! record (the page reads them all from the core module's `limits()`).

use groundvib_engine::Error;

use crate::convert::option_error;

/// Smallest device pixel ratio a plot is drawn at.
pub const DPR_MIN: f64 = 0.25;
/// Largest device pixel ratio a plot is drawn at.
pub const DPR_MAX: f64 = 8.0;
/// The picked frequency of the chain panel when nothing else is asked for, Hz.
pub const PICK_DEFAULT_HZ: f64 = 8.0;
/// Highest picked frequency, Hz (`0 < f <= PICK_MAX_HZ`): the integrand and the link accept
/// the same range.
pub const PICK_MAX_HZ: f64 = 1000.0;
/// Longest synthesised record, samples (2^21: about 50 MB of CSV).
pub const MAX_RECORD_SAMPLES: usize = 1 << 21;

/// A device pixel ratio, checked.
///
/// # Errors
/// [`Error::InvalidOption`] with `key` unless `DPR_MIN <= dpr <= DPR_MAX`.
pub fn check_dpr(key: &str, dpr: f64) -> Result<f64, Error> {
    if dpr.is_finite() && (DPR_MIN..=DPR_MAX).contains(&dpr) {
        Ok(dpr)
    } else {
        Err(option_error(
            key,
            format!("dpr = {dpr} is outside {DPR_MIN} <= dpr <= {DPR_MAX}"),
        ))
    }
}

/// A device pixel ratio brought into range (1 when it is not a number): for the small plots
/// of the measured-data panel, whose ratio comes from the browser.
pub fn clamp_dpr(dpr: f64) -> f64 {
    if dpr.is_finite() {
        dpr.clamp(DPR_MIN, DPR_MAX)
    } else {
        1.0
    }
}

/// The picked frequency, checked.
///
/// # Errors
/// [`Error::InvalidOption`] (key `picked_hz`) unless `0 < f <= PICK_MAX_HZ`.
pub fn check_picked_hz(f_hz: f64) -> Result<(), Error> {
    if f_hz.is_finite() && f_hz > 0.0 && f_hz <= PICK_MAX_HZ {
        Ok(())
    } else {
        Err(option_error(
            "picked_hz",
            format!(
                "the picked frequency {f_hz} Hz must be a number of Hz with 0 < f <= {PICK_MAX_HZ}"
            ),
        ))
    }
}
