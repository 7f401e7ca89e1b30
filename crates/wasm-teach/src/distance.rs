//! The distance panel: the band RMS of the shown quantity against distance from the road.

use groundvib_chart::palette;
use groundvib_chart::{Chart, Dash, Line, Marker};
use groundvib_engine::format::sig4;
use groundvib_engine::spectrum::rms_vs_distance;
use groundvib_wasm_shared::canvas;
use groundvib_wasm_shared::convert::{self, canvas_error, to_js_error};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::OffscreenCanvas;

use crate::{AxesJs, Teach, DISTANCE_FREQS, DISTANCE_POINTS};

/// The length of the straight road of the "geometric spreading only" reference, m.
///
/// An infinite road has no undamped limit: each point of the line spreads as a Rayleigh wave
/// whose energy falls as `1/r`, and `∫ dx/r` over an infinite line of uncorrelated sources
/// diverges logarithmically (docs/model.md, "Distance"; MODEL-NOTES, checks). The reference is
/// therefore the undamped road of this finite length, centred on the receiver's foot point.
pub const SPREADING_ROAD_M: f64 = 1000.0;

/// Geometric spreading alone for a finite road: the mean-square sum over a straight road of
/// length `road_m`, centred on the receiver's foot point, of uncorrelated point sources
/// whose Rayleigh-wave energy falls as `1/r`, at distance `a_m` from the road:
/// `∫_{−L/2}^{L/2} dx / √(a² + x²) = 2 asinh(L / 2a)` (the factor 2 dropped: only ratios
/// are used). The band RMS of such a road goes as the square root of this, at every
/// frequency alike.
pub fn spreading_only(a_m: f64, road_m: f64) -> f64 {
    (road_m / (2.0 * a_m)).asinh()
}

#[wasm_bindgen]
impl Teach {
    /// Band RMS of the shown quantity over the plotted band against distance from the road
    /// (log-log), [`DISTANCE_POINTS`] distances from 5 to 500 m, each from a curve of
    /// [`DISTANCE_FREQS`] frequencies; the validity limit `a >= u0` and the current `a` are
    /// marked. Beside it, the "geometric spreading only" reference ([`spreading_only`]: an
    /// undamped road [`SPREADING_ROAD_M`] long) through the curve's first point, so that what
    /// material damping adds is seen; the road pins' curves too ([`Teach::set_pins`], each
    /// costing as much as the main one). Returns `{points: [[distance_m, rms]], spreading:
    /// [[distance_m, rms]], spreading_road_m, unit, band_hz, u0_m, a_m, aria, axes}`.
    ///
    /// # Errors
    /// A JS `Error` without a curve, or if the canvas cannot be drawn on.
    pub fn draw_distance(&self, canvas: OffscreenCanvas) -> Result<JsValue, JsValue> {
        let s = self.state()?;
        let f = &s.curve.frequency_hz;
        let band = (f[0], f[f.len() - 1]);
        let q = s.options.quantity;
        let (d0, d1) = (5.0f64, 500.0f64);
        let distances: Vec<f64> = (0..DISTANCE_POINTS)
            .map(|i| d0 * (d1 / d0).powf(i as f64 / (DISTANCE_POINTS - 1) as f64))
            .collect();
        let params = s.model.params();
        let points = rms_vs_distance(&s.model, q, band.0, band.1, &distances, DISTANCE_FREQS)
            .map_err(to_js_error)?;
        let v = params.values();
        let unit = q.unit();
        let mut p = Chart::new(
            &format!(
                "Band RMS {} ({}–{} Hz) against distance",
                q.name(),
                sig4(band.0),
                sig4(band.1)
            ),
            "Distance from the road a (m)",
            &format!("RMS ({})", unit.replace("^2", "²")),
            (d0, d1),
        );
        p.dpr = s.options.dpr;
        p.y_floor = 1e-6;
        p.lines.push(Line {
            label: "band RMS".into(),
            color: palette::BLUE,
            dash: Dash::Solid,
            width: 1.8,
            points: points.clone(),
        });
        if s.railway.is_none() {
            for (i, pin) in self.pins.iter().enumerate() {
                let (color, dash) = palette::LINE_STYLES[i % palette::LINE_STYLES.len()];
                let pts = rms_vs_distance(pin, q, band.0, band.1, &distances, DISTANCE_FREQS)
                    .map_err(to_js_error)?;
                p.lines.push(Line {
                    label: format!("pin {}", i + 1),
                    color,
                    dash,
                    width: 1.4,
                    points: pts,
                });
            }
        }
        let spreading: Vec<(f64, f64)> = match points.first() {
            Some(&(a0, r0)) if r0 > 0.0 => points
                .iter()
                .map(|&(a, _)| {
                    let ratio =
                        spreading_only(a, SPREADING_ROAD_M) / spreading_only(a0, SPREADING_ROAD_M);
                    (a, r0 * ratio.sqrt())
                })
                .collect(),
            _ => Vec::new(),
        };
        if !spreading.is_empty() {
            p.lines.push(Line {
                label: format!(
                    "geometric spreading only (an undamped road {} m long), through the curve at {} m",
                    sig4(SPREADING_ROAD_M),
                    sig4(d0)
                ),
                color: palette::ORANGE,
                dash: Dash::Dashed,
                width: 1.6,
                points: spreading.clone(),
            });
        }
        let rail = s.railway.is_some();
        if !rail && v.u0 > d0 && v.u0 < d1 {
            p.markers.push(Marker {
                x: v.u0,
                label: format!("a = u0 = {} m: valid beyond", sig4(v.u0)),
                color: palette::VERMILLION,
                dash: Dash::Dashed,
            });
        }
        if v.a > d0 && v.a < d1 {
            p.markers.push(Marker {
                x: v.a,
                label: format!("a = {} m", sig4(v.a)),
                color: palette::GREEN,
                dash: Dash::Dotted,
            });
        }
        let drawn = canvas::draw(&canvas, &p).map_err(canvas_error)?;
        // The computed point nearest to a distance (on a log scale).
        let near = |d: f64| {
            points
                .iter()
                .copied()
                .min_by(|x, y| (x.0 / d).ln().abs().total_cmp(&(y.0 / d).ln().abs()))
                .unwrap_or((f64::NAN, f64::NAN))
        };
        let (n10, n100) = (near(10.0), near(100.0));
        let validity = if rail {
            "railway mode".to_owned()
        } else {
            format!("the model holds for a at least u0 = {} m", sig4(v.u0))
        };
        let spread100 = spreading
            .iter()
            .copied()
            .min_by(|x, y| (x.0 / 100.0).ln().abs().total_cmp(&(y.0 / 100.0).ln().abs()))
            .map_or(String::new(), |(_, r)| {
                let (a0, r0) = points[0];
                format!(
                    "; geometric spreading alone (an undamped road {} m long), from {} {unit} at {} m, would give {} {unit} at {} m",
                    sig4(SPREADING_ROAD_M),
                    sig4(r0),
                    sig4(a0),
                    sig4(r),
                    sig4(n100.0)
                )
            });
        let pinned = match (rail, self.pins.len()) {
            (false, n) if n > 0 => format!(
                "; {n} pinned curve{} beside it",
                if n == 1 { "" } else { "s" }
            ),
            _ => String::new(),
        };
        let aria = format!(
            "Band RMS {} against distance, {}–{} Hz: {} {unit} at {} m, {} {unit} at {} m{spread100}; {validity}{pinned}.",
            q.name(),
            sig4(band.0),
            sig4(band.1),
            sig4(n10.1),
            sig4(n10.0),
            sig4(n100.1),
            sig4(n100.0),
        );
        #[derive(Serialize)]
        struct Out<'a> {
            points: Vec<[f64; 2]>,
            spreading: Vec<[f64; 2]>,
            spreading_road_m: f64,
            unit: &'a str,
            band_hz: [f64; 2],
            u0_m: f64,
            a_m: f64,
            aria: String,
            axes: AxesJs,
        }
        Ok(convert::to_js(&Out {
            points: points.iter().map(|x| [x.0, x.1]).collect(),
            spreading: spreading.iter().map(|x| [x.0, x.1]).collect(),
            spreading_road_m: SPREADING_ROAD_M,
            unit,
            band_hz: [band.0, band.1],
            u0_m: v.u0,
            a_m: v.a,
            aria,
            axes: AxesJs::of(&drawn),
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::spreading_only;

    /// The closed form against the integral summed by the midpoint rule, and the known
    /// values asinh(100) = 5.298342365610589 and asinh(1) = 0.881373587019543.
    #[test]
    fn spreading_only_is_the_integral_of_one_over_r_along_the_road() {
        for (a, l) in [(5.0, 1000.0), (50.0, 1000.0), (500.0, 1000.0), (20.0, 60.0)] {
            let n = 200_000;
            let h = l / n as f64;
            let sum: f64 = (0..n)
                .map(|i| {
                    let x = -l / 2.0 + (i as f64 + 0.5) * h;
                    h / (a * a + x * x).sqrt()
                })
                .sum();
            let closed = 2.0 * spreading_only(a, l);
            assert!(
                (sum / closed - 1.0).abs() < 1e-6,
                "a {a} L {l}: {sum} against {closed}"
            );
        }
        assert!((spreading_only(5.0, 1000.0) - 5.298342365610589).abs() < 1e-12);
        assert!((spreading_only(500.0, 1000.0) - 0.881373587019543).abs() < 1e-12);
    }
}
