//! The chain panel: the stages of eqs. 7, 9, 10, 13 and Fig. 2 on five canvases.

use std::f64::consts::TAU;

use groundvib_chart::palette;
use groundvib_chart::{Chart, Dash, Line, Marker};
use groundvib_engine::format::sig4;
use groundvib_engine::{FrequencyGrid, Model};
use groundvib_wasm_shared::canvas;
use groundvib_wasm_shared::convert::{self, canvas_error, to_js_error};
use groundvib_wasm_shared::stage::Stage;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::{AxesJs, Teach};

/// Frequencies of the chain's stage plots.
const CHAIN_POINTS: usize = 160;
/// Frequencies of the chain's stage plots in railway mode: enough to resolve the trains'
/// spectral lines (width about `v/L_train` Hz) on the mass and load stages.
const CHAIN_POINTS_RAIL: usize = 1200;

/// One stage plot as drawn.
#[derive(Serialize)]
struct StageJs {
    id: Stage,
    title: String,
    explanation: String,
    aria: String,
    axes: AxesJs,
}

#[derive(Serialize)]
struct ChainJs {
    stages: Vec<StageJs>,
    modes_hz: [f64; 2],
    picked_hz: f64,
}

fn range_text(points: &[(f64, f64)]) -> String {
    let ys: Vec<f64> = points
        .iter()
        .map(|p| p.1)
        .filter(|y| y.is_finite() && *y > 0.0)
        .collect();
    let lo = ys.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ys.iter().copied().fold(0.0, f64::max);
    if ys.is_empty() {
        "no positive values".into()
    } else {
        format!("from {} to {}", sig4(lo), sig4(hi))
    }
}

/// The stage's value at angular frequency `w`.
fn value(stage: Stage, model: &Model, w: f64) -> f64 {
    let beta = w / model.traffic().v;
    match stage {
        Stage::Road => model.road().psd(beta),
        Stage::Vehicle => model.vehicle().accel_gain_sq(w),
        Stage::Mass => model.mass_psd(beta),
        Stage::Load => model.load_psd(0.0, w),
        Stage::Halfspace => model
            .halfspace()
            .frf_literal(model.params().values().a, w)
            .norm_sqr(),
    }
}

/// The road wavelengths 100, 10, 1 and 0.1 m that a speed of `v` m/s turns into
/// frequencies `f = v/λ` inside `band` (Hz): `[(λ m, f Hz)]`, longest first (MODEL-NOTES:
/// speed turns wavelength into frequency, `ω = vγ`).
pub fn road_wavelengths(v: f64, band: (f64, f64)) -> Vec<(f64, f64)> {
    [100.0, 10.0, 1.0, 0.1]
        .into_iter()
        .map(|l: f64| (l, v / l))
        .filter(|&(_, fr)| fr >= band.0 && fr <= band.1)
        .collect()
}

#[wasm_bindgen]
impl Teach {
    /// Draw the chain's stages on five canvases (road, vehicle, mass, load, half-space), on
    /// the last update's frequency band, with the coupled vehicle modes, the road wavelengths
    /// ([`road_wavelengths`], road stage) and `picked_hz` marked. Returns `{stages: [{id, title, explanation, aria, axes}], modes_hz,
    /// picked_hz}`; `axes` (here and in the other panels' results) is the plot as drawn:
    /// `{x_ticks, y_ticks, y_range, clipped, legible, legend_outside}` (tick labels left to
    /// right and bottom to top; `clipped`, e.g. `"below 10⁻¹⁶"`, where a curve leaves the y
    /// range, else `null`; `legible`: every text box inside the canvas and apart;
    /// `legend_outside`: no legend over the plot area).
    ///
    /// # Errors
    /// A JS `Error` without a curve, with fewer than five canvases, or if a canvas cannot be
    /// drawn on.
    pub fn draw_chain(&self, canvases: js_sys::Array, picked_hz: f64) -> Result<JsValue, JsValue> {
        let s = self.state()?;
        let canvases = crate::canvases(&canvases, Stage::ALL.len())?;
        let f = &s.curve.frequency_hz;
        let (f0, f1) = (f[0], f[f.len() - 1]);
        let rail = s.railway.as_ref();
        // Smooth stages on CHAIN_POINTS; in railway mode the mass and load stages on
        // CHAIN_POINTS_RAIL, which resolve the lines.
        let coarse = FrequencyGrid::log_spaced(f0, f1, CHAIN_POINTS).map_err(to_js_error)?;
        let fine = FrequencyGrid::log_spaced(f0, f1, CHAIN_POINTS_RAIL).map_err(to_js_error)?;
        let series: [Vec<(f64, f64)>; 5] = core::array::from_fn(|k| {
            let stage = Stage::ALL[k];
            let grid = if rail.is_some() && stage.has_lines() {
                &fine
            } else {
                &coarse
            };
            grid.hz()
                .iter()
                .map(|&fr| (fr, value(stage, &s.model, TAU * fr)))
                .collect()
        });
        let mut series = series;
        let modes_hz = s.model.modes().undamped_hz;
        let mut stages = Vec::new();
        for (k, id) in Stage::ALL.into_iter().enumerate() {
            let (title, y_desc, explanation) = id.texts();
            let (title, explanation) = match (rail, id) {
                (Some(r), Stage::Road) => (
                    format!(
                        "Track irregularity S_{{yy}}(β), β = ω/v ({})",
                        r.track.label()
                    ),
                    "The rail's vertical irregularity spectrum (the published one-sided level halved to two-sided), read at β = ω/v; short-wavelength rail roughness is not included.".to_owned(),
                ),
                (Some(r), Stage::Mass) => (
                    format!(
                        "Train mass spectrum S_{{mm}}(β), β = ω/v: lines every v/car = {} Hz",
                        sig4(s.model.traffic().v / r.car_m)
                    ),
                    format!(
                        "Identical trains of {} cars ({} m) at random headways: the mass along the track repeats every car, so the spectrum has lines at multiples of v/{} m, shaped by the bogie and axle spacings.",
                        r.cars,
                        sig4(r.car_m),
                        sig4(r.car_m)
                    ),
                ),
                _ => (title.to_owned(), explanation.to_owned()),
            };
            // the chart draws the title's subscripts (`S_{yy}`); the page and the text alternative
            // read it as plain words (`S_yy`)
            let mut p = Chart::new(&title, "Frequency (Hz)", y_desc, (f0, f1));
            let title = groundvib_chart::rich::plain(&title);
            let title = title.as_str();
            p.dpr = s.options.dpr;
            p.y_floor = 1e-10;
            p.lines.push(Line {
                label: format!("{id:?}").to_lowercase(),
                color: palette::BLUE,
                dash: Dash::Solid,
                width: 1.8,
                points: std::mem::take(&mut series[k]),
            });
            // the pins' stages (road pins on a road), in the main plot's pin colours
            if rail.is_none() {
                for (i, pin) in self.pins.iter().enumerate() {
                    let (color, dash) = palette::LINE_STYLES[i % palette::LINE_STYLES.len()];
                    p.lines.push(Line {
                        label: format!("pin {}", i + 1),
                        color,
                        dash,
                        width: 1.4,
                        points: coarse
                            .hz()
                            .iter()
                            .map(|&fr| (fr, value(id, pin, TAU * fr)))
                            .collect(),
                    });
                }
            }
            if id == Stage::Vehicle {
                for (i, m) in modes_hz.iter().enumerate() {
                    p.markers.push(Marker {
                        x: *m,
                        label: format!("f{} = {} Hz", i + 1, sig4(*m)),
                        color: palette::GREEN,
                        dash: Dash::Dotted,
                    });
                }
            }
            // f = v/λ: the road's wavelengths a decade apart, where the speed puts them
            let wavelengths = if id == Stage::Road {
                road_wavelengths(s.model.traffic().v, (f0, f1))
            } else {
                Vec::new()
            };
            for &(lambda, fr) in &wavelengths {
                p.markers.push(Marker {
                    x: fr,
                    label: format!("λ = {} m", sig4(lambda)),
                    color: palette::PURPLE,
                    dash: Dash::Dotted,
                });
            }
            if picked_hz.is_finite() && picked_hz > 0.0 {
                p.markers.push(Marker {
                    x: picked_hz,
                    label: String::new(),
                    color: palette::VERMILLION,
                    dash: Dash::Dashed,
                });
            }
            let drawn = canvas::draw(&canvases[k], &p).map_err(canvas_error)?;
            let extra = if id == Stage::Vehicle {
                format!(
                    "; coupled modes at {} Hz and {} Hz marked",
                    sig4(modes_hz[0]),
                    sig4(modes_hz[1])
                )
            } else if !wavelengths.is_empty() {
                let marks: Vec<String> = wavelengths
                    .iter()
                    .map(|(l, fr)| format!("λ = {} m at {} Hz", sig4(*l), sig4(*fr)))
                    .collect();
                format!("; road wavelengths marked at f = v/λ: {}", marks.join(", "))
            } else {
                String::new()
            };
            let extra = match (rail, self.pins.len()) {
                (None, n) if n > 0 => format!(
                    "{extra}; {n} pinned curve{} beside it",
                    if n == 1 { "" } else { "s" }
                ),
                _ => extra,
            };
            stages.push(StageJs {
                id,
                title: title.into(),
                explanation,
                aria: format!(
                    "{title} against frequency {}–{} Hz, log-log axes; values {}{extra}; picked frequency {} Hz dashed",
                    sig4(f0),
                    sig4(f1),
                    range_text(&p.lines[0].points),
                    sig4(picked_hz)
                ),
                axes: AxesJs::of(&drawn),
            });
        }
        Ok(convert::to_js(&ChainJs {
            stages,
            modes_hz,
            picked_hz,
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::road_wavelengths;

    #[test]
    fn wavelengths_become_frequencies_through_the_speed() {
        // 25 m/s: 10 m at 2.5 Hz, 1 m at 25 Hz; 100 m (0.25 Hz) and 0.1 m (250 Hz) fall outside
        assert_eq!(
            road_wavelengths(25.0, (0.5, 100.0)),
            vec![(10.0, 2.5), (1.0, 25.0)]
        );
        // doubling the speed doubles each frequency
        assert_eq!(
            road_wavelengths(50.0, (0.5, 100.0)),
            vec![(100.0, 0.5), (10.0, 5.0), (1.0, 50.0)]
        );
    }
}
