//! The settings of the measured-data analysis and fit as the page gives them: the
//! measured-data module reads them, the core module tells the page their defaults.

use groundvib_engine::measured::analysis::Window;
use groundvib_engine::measured::fit::{FitOptions, Spreading};
use groundvib_engine::measured::site::SiteOptions;
use serde::{Deserialize, Serialize};

/// Settings of `Measured.analyze` (JS object; missing fields take the defaults).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct AnalyzeOptions {
    /// Welch segment length, samples (`null`: 1024, clamped to the record).
    pub segment: Option<usize>,
    /// Welch overlap fraction.
    pub overlap: f64,
    /// `"hann" | "rectangular"`.
    pub window: Window,
    /// Band of the mean coherence and the dominant frequency, Hz.
    pub band_lo_hz: f64,
    /// Band, Hz.
    pub band_hi_hz: f64,
    /// Soil density for `G0`, kg/m³.
    pub rho: f64,
    /// `F_RE = (v_S/v_R)²` for `G0`.
    pub f_re: f64,
    /// Largest lag searched, s (`null`: separation / 30 m/s).
    pub max_lag_s: Option<f64>,
}

impl Default for AnalyzeOptions {
    fn default() -> Self {
        let d = SiteOptions::default();
        Self {
            segment: None,
            overlap: d.welch.overlap,
            window: d.welch.window,
            band_lo_hz: d.band_hz.0,
            band_hi_hz: d.band_hz.1,
            rho: d.rho,
            f_re: d.f_re,
            max_lag_s: None,
        }
    }
}

/// Settings of `Measured.fit`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct FitOptionsJs {
    /// `"line" | "point"`.
    pub spreading: Spreading,
    /// Compare absolute levels.
    pub absolute: bool,
    /// Keys to vary (`null`: `v_r` and `damping`).
    pub vary: Option<Vec<String>>,
    /// Fit band, Hz.
    pub f_lo_hz: f64,
    /// Fit band, Hz.
    pub f_hi_hz: f64,
    /// Log-spaced bins.
    pub max_bins: usize,
}

impl Default for FitOptionsJs {
    fn default() -> Self {
        let d = FitOptions::default();
        Self {
            spreading: d.spreading,
            absolute: d.absolute,
            vary: None,
            f_lo_hz: d.f_lo_hz,
            f_hi_hz: d.f_hi_hz,
            max_bins: d.max_bins,
        }
    }
}

/// The defaults of both: `{analysis: {...}, fit: {...}}`.
#[derive(Serialize, Default)]
pub struct MeasuredDefaults {
    /// The analysis settings.
    pub analysis: AnalyzeOptions,
    /// The fit settings.
    pub fit: FitOptionsJs,
}
