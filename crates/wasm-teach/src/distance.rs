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

#[wasm_bindgen]
impl Teach {
    /// Band RMS of the shown quantity over the plotted band against distance from the road
    /// (log-log), [`DISTANCE_POINTS`] distances from 5 to 500 m, each from a curve of
    /// [`DISTANCE_FREQS`] frequencies; the validity limit `a >= u0` and the current `a` are
    /// marked. Returns `{points: [[distance_m, rms]], unit, band_hz, u0_m, a_m, aria, axes}`.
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
        let aria = format!(
            "Band RMS {} against distance, {}–{} Hz: {} {unit} at {} m, {} {unit} at {} m; {validity}.",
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
            unit: &'a str,
            band_hz: [f64; 2],
            u0_m: f64,
            a_m: f64,
            aria: String,
            axes: AxesJs,
        }
        Ok(convert::to_js(&Out {
            points: points.iter().map(|x| [x.0, x.1]).collect(),
            unit,
            band_hz: [band.0, band.1],
            u0_m: v.u0,
            a_m: v.a,
            aria,
            axes: AxesJs::of(&drawn),
        }))
    }
}
