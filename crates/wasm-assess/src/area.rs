//! The area under the PSD (issue 27, a lecture's view): the drawn curve in its one-sided
//! per-hertz form on linear axes, a band shaded, and the band's mean square `m₀ = ∫ G df`,
//! which is the area shaded (the time statistics panel's m₀ over the whole band).

use groundvib_chart::palette;
use groundvib_chart::{Chart, Dash, Fill, Legend, Line};
use groundvib_engine::format::sig4;
use groundvib_engine::spectrum::convert_psd;
use groundvib_engine::Convention;
use groundvib_wasm_shared::canvas;
use groundvib_wasm_shared::convert::{self, canvas_error, option_error, state_error, to_js_error};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::OffscreenCanvas;

use crate::Assess;

/// What [`Assess::draw_area`] returns.
#[derive(Serialize)]
struct AreaJs {
    /// The band, Hz.
    band_hz: [f64; 2],
    /// Its mean square `∫ G df` (one-sided per Hz), unit².
    m0: f64,
    /// `√m0`, the band RMS.
    rms: f64,
    /// The whole plotted band's mean square.
    m0_total: f64,
    /// `m0 / m0_total`.
    share: f64,
    /// The quantity's unit (`m/s`, …).
    unit: &'static str,
    aria: String,
}

/// The curve `(f, g)` at `x` as the band integral reads it between its samples: a power law
/// (a straight line where a value is not positive).
fn power_law_at(f: &[f64], g: &[f64], x: f64) -> f64 {
    let i = f.partition_point(|&v| v < x).clamp(1, f.len() - 1);
    let (fa, fb, ga, gb) = (f[i - 1], f[i], g[i - 1], g[i]);
    let t = ((x / fa).ln() / (fb / fa).ln()).clamp(0.0, 1.0);
    if ga > 0.0 && gb > 0.0 {
        (ga.ln() + t * (gb / ga).ln()).exp()
    } else {
        ga + t * (gb - ga)
    }
}

#[wasm_bindgen]
impl Assess {
    /// Draw the state's curve as a one-sided PSD per Hz on linear axes over its plotted band,
    /// with the band `f_lo_hz`–`f_hi_hz` shaded under it, on `canvas`: the shaded area is the
    /// band's mean square `m₀ = ∫ G df` (engine `Curve::weighted_integral`, exact for the
    /// drawn curve, as the time statistics). Returns `{band_hz, m0, rms, m0_total, share,
    /// unit, aria}`.
    ///
    /// # Errors
    /// A JS `Error` without a state, `area.band` unless `f_lo < f_hi` inside the plotted
    /// band, or if the canvas cannot be drawn on.
    pub fn draw_area(
        &self,
        f_lo_hz: f64,
        f_hi_hz: f64,
        canvas: OffscreenCanvas,
    ) -> Result<JsValue, JsValue> {
        let s = self
            .state
            .as_ref()
            .ok_or_else(|| state_error("no state yet: call set_state first"))?;
        let c = &s.curve;
        let f = &c.frequency_hz;
        let (f0, f1) = (f[0], f[f.len() - 1]);
        if !(f_lo_hz.is_finite()
            && f_hi_hz.is_finite()
            && f0 <= f_lo_hz
            && f_lo_hz < f_hi_hz
            && f_hi_hz <= f1)
        {
            return Err(to_js_error(option_error(
                "area.band",
                format!(
                    "the band {} to {} Hz must have its lower edge below its upper one, both within the plotted {}–{} Hz",
                    sig4(f_lo_hz),
                    sig4(f_hi_hz),
                    sig4(f0),
                    sig4(f1)
                ),
            )));
        }
        let q = c.quantity;
        let one_sided =
            |x: f64, g: f64| convert_psd(x, g, (q, c.convention), (q, Convention::OneSidedHz));
        let points: Vec<(f64, f64)> = f
            .iter()
            .zip(&c.psd)
            .map(|(&x, &g)| (x, one_sided(x, g)))
            .collect();
        let m0 = c.weighted_integral(0, f_lo_hz, f_hi_hz).max(0.0);
        let m0_total = c.weighted_integral(0, f0, f1).max(0.0);
        let unit = q.unit();
        let u2 = format!("({})²", unit.replace("^2", "²"));
        // the shaded band: the curve between the edges, the edges interpolated as drawn
        let at = |x: f64| one_sided(x, power_law_at(&c.frequency_hz, &c.psd, x));
        let mut hi = vec![(f_lo_hz, at(f_lo_hz))];
        hi.extend(
            points
                .iter()
                .copied()
                .filter(|(x, _)| *x > f_lo_hz && *x < f_hi_hz),
        );
        hi.push((f_hi_hz, at(f_hi_hz)));
        let lo = hi.iter().map(|(x, _)| (*x, 0.0)).collect();
        let top = points.iter().map(|p| p.1).fold(0.0, f64::max);
        let mut p = Chart::new(
            &format!(
                "The area under G(f): m_{{0}} from {} to {} Hz",
                sig4(f_lo_hz),
                sig4(f_hi_hz)
            ),
            "Frequency (Hz), linear",
            &format!("G(f), one-sided ({u2}/Hz), linear"),
            (f0, f1),
        );
        p.x_log = false;
        p.y_log = false;
        p.y_fixed = Some((0.0, if top > 0.0 { top * 1.08 } else { 1.0 }));
        p.dpr = s.options.dpr;
        p.legend = Legend::Inside;
        p.fill = Some(Fill {
            label: format!(
                "area = m₀ = {} {u2}, RMS {} {unit}",
                sig4(m0),
                sig4(m0.sqrt()),
                unit = unit.replace("^2", "²")
            ),
            color: palette::ORANGE,
            alpha: 0.45,
            lo,
            hi,
        });
        p.lines.push(Line {
            label: "G(f) of the plot".into(),
            color: palette::BLUE,
            dash: Dash::Solid,
            width: 1.8,
            points,
        });
        canvas::draw(&canvas, &p).map_err(canvas_error)?;
        let share = if m0_total > 0.0 { m0 / m0_total } else { 0.0 };
        let aria = format!(
            "The one-sided PSD on linear axes, {}–{} Hz, with {}–{} Hz shaded: its area m0 = {} {u2}, band RMS {} {unit}, {} % of the mean square over the plotted band",
            sig4(f0),
            sig4(f1),
            sig4(f_lo_hz),
            sig4(f_hi_hz),
            sig4(m0),
            sig4(m0.sqrt()),
            sig4(100.0 * share)
        );
        Ok(convert::to_js(&AreaJs {
            band_hz: [f_lo_hz, f_hi_hz],
            m0,
            rms: m0.sqrt(),
            m0_total,
            share,
            unit,
            aria,
        }))
    }
}
