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

use crate::Explorer;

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

#[wasm_bindgen]
impl Explorer {
    /// Shade a percentile band behind the curve: `band`, the result of `uncertainty_band`
    /// (`{frequency_hz, p10, p50, p90, unit, samples, ...}`; `null` removes it). It is drawn
    /// (fresh) on the curves of its unit, until [`Explorer::set_band_stale`]. Redraws the
    /// plot; returns the legend of the drawing with the band (as the summary's `legend`).
    ///
    /// # Errors
    /// A JS `Error` (key `band`) for a value not of that shape or of unequal lengths.
    pub fn set_band(&mut self, band: JsValue) -> Result<JsValue, JsValue> {
        if band.is_null() || band.is_undefined() {
            self.band = None;
        } else {
            let b: BandLine = serde_wasm_bindgen::from_value(band)
                .map_err(|e| to_js_error(option_error("band", format!("not a band: {e}"))))?;
            let n = b.frequency_hz.len();
            if b.p10.len() != n || b.p50.len() != n || b.p90.len() != n {
                return Err(to_js_error(option_error(
                    "band",
                    format!("{n} frequencies and percentiles of other lengths"),
                )));
            }
            self.band = Some(b);
        }
        self.relegend();
        self.redraw()?;
        Ok(self.legend())
    }

    /// Mark the band as belonging to an earlier state (drawn faded, "updating" in its legend
    /// entry) or as current again; from the next drawing. Returns whether there is a band.
    pub fn set_band_stale(&mut self, stale: bool) -> bool {
        if let Some(b) = self.band.as_mut() {
            b.stale = stale;
        }
        self.relegend();
        self.band.is_some()
    }

    /// The legend of the last drawing (`[{label, color, style, role, distance_m}]`, empty
    /// with the curve alone), as the summary's `legend`.
    pub fn legend(&self) -> JsValue {
        match &self.state {
            Some(s) => convert::to_js(&s.legend),
            None => convert::to_js(&Vec::<LegendEntry>::new()),
        }
    }

    /// The band under canvas column `x` (device pixels): `{frequency_hz, y_p10, y_p50,
    /// y_p90, stale}` (the pixel rows of the percentiles), or `null` without a drawn band
    /// or outside the plot.
    pub fn band_at(&self, x: f64) -> JsValue {
        let (Some(s), Some(b)) = (&self.state, &self.band) else {
            return JsValue::NULL;
        };
        let (Some(frame), Some(drawn)) = (&s.frame, b.for_curve(&s.curve)) else {
            return JsValue::NULL;
        };
        let Some(f) = frame.frequency_at(x) else {
            return JsValue::NULL;
        };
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
            stale: b.stale,
        })
    }
}

impl Explorer {
    /// The band to draw on the last curve, if any.
    pub(crate) fn drawn_band(&self, curve: &Curve) -> Option<psd_plot::Band> {
        self.band.as_ref().and_then(|b| b.for_curve(curve))
    }

    /// The last drawing's legend again (the band came, went or went stale).
    fn relegend(&mut self) {
        let Some(s) = &self.state else { return };
        let band = self.drawn_band(&s.curve);
        let a = s.model.params().values().a;
        let head = s.legend.first().cloned();
        let keep: Vec<LegendEntry> = s
            .legend
            .iter()
            .skip(1)
            .filter(|e| !matches!(e.role, Role::Band | Role::Median))
            .cloned()
            .collect();
        let mut legend = Vec::new();
        if !keep.is_empty() || band.is_some() {
            legend.push(head.unwrap_or_else(|| crate::current_entry(s.model.params())));
            legend.extend(keep);
            if let Some(b) = &band {
                legend.extend(band_entries(b, a));
            }
        }
        let label = legend.first().map(|e| e.label.clone());
        if let Some(s) = self.state.as_mut() {
            if let Some(l) = label {
                s.main_label = l;
            }
            s.legend = legend;
        }
    }
}
