//! The uncertainty band on the main plot (issue 15): the p10–p90 band of a parameter range,
//! computed by the uncertainty worker (`uncertainty_band`) and handed over as data, shaded
//! behind the current curve with its p50 as a thin line. The page marks it stale when the
//! state changes (it is then drawn faded until the new band arrives).

use groundvib_chart::palette::hex;
use groundvib_engine::Curve;
use groundvib_wasm_shared::convert::{self, option_error, to_js_error};
use groundvib_wasm_shared::psd_plot::{self, LegendEntry, Role, SwatchStyle};
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use crate::scene::{absent, field};

/// A band as handed over: the fields of `uncertainty_band`'s result that the plot uses.
#[derive(Debug, Clone, Deserialize)]
pub(crate) struct BandLine {
    frequency_hz: Vec<f64>,
    p10: Vec<f64>,
    p50: Vec<f64>,
    p90: Vec<f64>,
    /// The PSD's unit (the band is drawn only on a curve of the same unit).
    unit: String,
    samples: usize,
    #[serde(skip)]
    stale: bool,
}

/// The pixel rows of the band at a canvas column, for the tests and the console.
#[derive(Serialize)]
struct BandAt {
    frequency_hz: f64,
    y_p10: f64,
    y_p50: f64,
    y_p90: f64,
    stale: bool,
}

impl BandLine {
    fn label(&self) -> String {
        let stale = if self.stale { ", updating" } else { "" };
        format!("p10–p90 band ({} samples{stale})", self.samples)
    }

    /// The band for the plot of `curve`: `None` for another unit or no overlap.
    pub(crate) fn for_curve(&self, curve: &Curve) -> Option<psd_plot::Band> {
        if self.unit != curve.unit {
            return None;
        }
        let points: Vec<(f64, f64, f64, f64)> = (0..self.frequency_hz.len())
            .map(|i| (self.frequency_hz[i], self.p10[i], self.p50[i], self.p90[i]))
            .filter(|p| p.0 > 0.0 && p.1 > 0.0 && p.2 > 0.0 && p.3 > 0.0)
            .filter(|p| p.1.is_finite() && p.3.is_finite())
            .collect();
        (points.len() >= 2).then(|| psd_plot::Band {
            label: self.label(),
            p50_label: format!("p50 ({} samples)", self.samples),
            stale: self.stale,
            points,
        })
    }
}

/// The legend entries of a band drawn on the plot.
pub(crate) fn band_entries(b: &psd_plot::Band, a: f64) -> [LegendEntry; 2] {
    let color = hex(psd_plot::BAND);
    [
        LegendEntry {
            label: b.label.clone(),
            color: color.clone(),
            style: SwatchStyle::Solid,
            role: Role::Band,
            distance_m: a,
        },
        LegendEntry {
            label: b.p50_label.clone(),
            color,
            style: SwatchStyle::Solid,
            role: Role::Median,
            distance_m: a,
        },
    ]
}

/// The band of a scene (`{frequency_hz, p10, p50, p90, unit, samples, stale}` as
/// `uncertainty_band` gives it, with `stale` (default false) set by the page when the state
/// changed since; `undefined`, `null`: none).
///
/// # Errors
/// A JS `Error` (key `band`) for a value not of that shape or of unequal lengths.
pub(crate) fn band_from_js(v: &JsValue) -> Result<Option<BandLine>, JsValue> {
    if absent(v) {
        return Ok(None);
    }
    let mut b: BandLine = serde_wasm_bindgen::from_value(v.clone())
        .map_err(|e| to_js_error(option_error("band", format!("not a band: {e}"))))?;
    let n = b.frequency_hz.len();
    if b.p10.len() != n || b.p50.len() != n || b.p90.len() != n {
        return Err(to_js_error(option_error(
            "band",
            format!("{n} frequencies and percentiles of other lengths"),
        )));
    }
    b.stale = field(v, "stale").as_bool().unwrap_or(false);
    Ok(Some(b))
}

/// The band as drawn, in a drawing's layout: `{points: [[f, p10, p50, p90]], stale}`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub(crate) struct BandDrawn {
    points: Vec<(f64, f64, f64, f64)>,
    stale: bool,
}

impl BandDrawn {
    /// The drawn form of a band.
    pub(crate) fn of(b: &psd_plot::Band) -> Self {
        Self {
            points: b.points.clone(),
            stale: b.stale,
        }
    }
}

/// The band under canvas column `x` (device pixels) of a drawing laid out in `frame`:
/// `{frequency_hz, y_p10, y_p50, y_p90, stale}` (the pixel rows of the percentiles), or
/// `null` outside the plot or without enough points.
pub(crate) fn band_at(frame: &psd_plot::Frame, drawn: &BandDrawn, x: f64) -> JsValue {
    let Some(f) = frame.frequency_at(x) else {
        return JsValue::NULL;
    };
    if drawn.points.len() < 2 {
        return JsValue::NULL;
    }
    let i = drawn
        .points
        .partition_point(|p| p.0 < f)
        .clamp(1, drawn.points.len() - 1);
    let (lo, hi) = (drawn.points[i - 1], drawn.points[i]);
    let t = ((f / lo.0).ln() / (hi.0 / lo.0).ln()).clamp(0.0, 1.0);
    let at = |a: f64, b: f64| frame.y_px((a.ln() + t * (b / a).ln()).exp());
    convert::to_js(&BandAt {
        frequency_hz: f,
        y_p10: at(lo.1, hi.1),
        y_p50: at(lo.2, hi.2),
        y_p90: at(lo.3, hi.3),
        stale: drawn.stale,
    })
}
