//! The integrand panel: the eq. (6) wavenumber integrand at a picked frequency, with its
//! Rayleigh, vehicle and roughness features and the Doppler split of the vehicle modes.

use std::f64::consts::TAU;

use groundvib_chart::layout::PlacedText;
use groundvib_chart::palette;
use groundvib_chart::{Chart, Dash, Line, Marker};
use groundvib_engine::format::sig4;
use groundvib_engine::model::ground::FeatureKind;
use groundvib_engine::{Error, Model};
use groundvib_wasm_shared::canvas;
use groundvib_wasm_shared::convert::{self, canvas_error, to_js_error};
use groundvib_wasm_shared::limits::check_picked_hz;
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::OffscreenCanvas;

use crate::{AxesJs, Teach};

/// Wavenumbers of the integrand plot (plus points around each feature).
const INTEGRAND_POINTS: usize = 700;

#[derive(Serialize)]
struct MarkJs {
    kind: FeatureKind,
    gamma: f64,
    label: String,
}

#[derive(Serialize)]
struct DopplerJs {
    mode_hz: f64,
    toward_hz: f64,
    away_hz: f64,
}

#[derive(Serialize)]
struct IntegrandJs {
    frequency_hz: f64,
    rayleigh_rad_m: f64,
    marks: Vec<MarkJs>,
    doppler: Vec<DopplerJs>,
    ratio: f64,
    sentence: String,
    aria: String,
    /// `∫ integrand dγ` by the trapezoid rule on the plotted points, m²·s/rad (a rough
    /// check against the main curve; the engine's quadrature is the accurate value).
    trapezoid: f64,
    /// The marker labels as drawn: `[{text, x0, y0, x1, y1}]` in canvas pixels (filled in
    /// after drawing).
    label_boxes: Vec<PlacedText>,
    /// The axes as drawn (filled in after drawing).
    axes: Option<AxesJs>,
}

struct Integrand {
    js: IntegrandJs,
    points: Vec<(f64, f64)>,
    range: (f64, f64),
}

fn integrand(model: &Model, f_hz: f64) -> Result<Integrand, Error> {
    check_picked_hz(f_hz)?;
    let w = TAU * f_hz;
    let v = model.traffic().v;
    let v_r = model.halfspace().v_r;
    let (k, _alpha) = model.halfspace().wavenumber(w);
    let (_features, big_gamma) = model.features(w);
    let mut marks = vec![
        MarkJs {
            kind: FeatureKind::Rayleigh,
            gamma: -k,
            label: "−ω/v_R".into(),
        },
        MarkJs {
            kind: FeatureKind::Rayleigh,
            gamma: k,
            label: "+ω/v_R".into(),
        },
    ];
    for (i, m) in model.modes().damped.iter().enumerate() {
        for (sign, name) in [(1.0, "+"), (-1.0, "−")] {
            marks.push(MarkJs {
                kind: FeatureKind::Vehicle,
                gamma: (sign * m.damped_rad_s - w) / v,
                label: format!("({name}Ω{} − ω)/v", i + 1),
            });
        }
    }
    marks.push(MarkJs {
        kind: FeatureKind::Roughness,
        gamma: -w / v,
        label: "−ω/v".into(),
    });
    let reach = marks
        .iter()
        .map(|m| m.gamma.abs())
        .fold(k, f64::max)
        .max(1e-9);
    let half = (1.2 * reach).min(big_gamma.max(2.0 * k));
    let range = (-half, half);
    marks.retain(|m| m.gamma > range.0 && m.gamma < range.1);
    let mut gammas: Vec<f64> = (0..INTEGRAND_POINTS)
        .map(|i| range.0 + (range.1 - range.0) * i as f64 / (INTEGRAND_POINTS - 1) as f64)
        .collect();
    // Resolve the narrow peaks: points around each mark, on a geometric ladder of offsets.
    let step = (range.1 - range.0) / INTEGRAND_POINTS as f64;
    for m in &marks {
        for j in 0..24 {
            let d = step * 1.5f64.powi(-j);
            gammas.push(m.gamma - d);
            gammas.push(m.gamma + d);
        }
    }
    gammas.retain(|g| *g >= range.0 && *g <= range.1);
    gammas.sort_by(f64::total_cmp);
    gammas.dedup();
    let points: Vec<(f64, f64)> = gammas
        .iter()
        .map(|&g| (g, model.wavenumber_integrand(g, w)))
        .filter(|p| p.1.is_finite())
        .collect();
    let trapezoid = points
        .windows(2)
        .map(|p| 0.5 * (p[0].1 + p[1].1) * (p[1].0 - p[0].0))
        .sum();
    let ratio = v / v_r;
    let (doppler, sentence) = doppler(model, ratio);
    let aria = format!(
        "Wavenumber integrand against γ from {} to {} rad/m at f = {} Hz, log vertical axis; Rayleigh wavenumbers ±{} rad/m, {} vehicle-resonance lines and the roughness point at {} rad/m marked",
        sig4(range.0),
        sig4(range.1),
        sig4(f_hz),
        sig4(k),
        marks.iter().filter(|m| m.kind == FeatureKind::Vehicle).count(),
        sig4(-w / v)
    );
    Ok(Integrand {
        js: IntegrandJs {
            frequency_hz: f_hz,
            rayleigh_rad_m: k,
            marks,
            doppler,
            ratio,
            sentence,
            aria,
            trapezoid,
            label_boxes: Vec::new(),
            axes: None,
        },
        points,
        range,
    })
}

/// The Doppler split of the coupled vehicle modes at speed ratio `ratio = v/v_R`, and the
/// sentence that explains it.
fn doppler(model: &Model, ratio: f64) -> (Vec<DopplerJs>, String) {
    let doppler: Vec<DopplerJs> = model
        .modes()
        .undamped_hz
        .iter()
        .map(|&f| DopplerJs {
            mode_hz: f,
            toward_hz: f / (1.0 + ratio),
            away_hz: f / (1.0 - ratio).abs().max(1e-12),
        })
        .collect();
    let split: Vec<String> = doppler
        .iter()
        .map(|d| {
            format!(
                "the {} Hz mode at {} Hz and {} Hz",
                sig4(d.mode_hz),
                sig4(d.toward_hz),
                sig4(d.away_hz)
            )
        })
        .collect();
    let supersonic = if ratio >= 1.0 {
        " (here v ≥ v_R: the vehicles outrun the Rayleigh wave and the 1 − v/v_R branch is taken in magnitude)"
    } else {
        ""
    };
    let sentence = format!(
        "A vehicle mode Ω rides with the load: in the integrand it sits at γ = (±Ω − ω)/v, and it reaches the ground strongly where that line meets a Rayleigh peak γ = ±ω/v_R, i.e. at the Doppler-split frequencies ω = Ω/(1 ± v/v_R). Here v/v_R = {}{supersonic}: {}.",
        sig4(ratio),
        split.join("; ")
    );
    (doppler, sentence)
}

#[wasm_bindgen]
impl Teach {
    /// Draw the eq. (6) wavenumber integrand `(2π)² |G(a,γ,ω)|² S_pp(γ,ω)` against `γ` at
    /// `f_hz` on `canvas`, with the Rayleigh wavenumbers `±ω/v_R`, the Doppler-shifted vehicle
    /// resonances `γ = (±Ω_i − ω)/v` and the roughness point `γ = −ω/v` marked. Returns
    /// `{frequency_hz, rayleigh_rad_m, marks: [{kind, gamma, label}], doppler: [{mode_hz,
    /// toward_hz, away_hz}], ratio, sentence, aria, trapezoid, label_boxes: [{text, x0, y0,
    /// x1, y1}], axes}` (the marker labels' boxes in canvas pixels, laid out in rows above
    /// the plot so that no two meet).
    ///
    /// # Errors
    /// A JS `Error` without a curve, for a frequency that is not finite and positive (or
    /// above the engine's range), or if the canvas cannot be drawn on.
    pub fn draw_integrand(&self, canvas: OffscreenCanvas, f_hz: f64) -> Result<JsValue, JsValue> {
        let s = self.state()?;
        let r = integrand(&s.model, f_hz).map_err(to_js_error)?;
        let mut p = Chart::new(
            &format!(
                "Wavenumber integrand (2π)²|G(a,γ,ω)|² S_pp(γ,ω) at f = {} Hz (eq. 6)",
                sig4(f_hz)
            ),
            "Wavenumber γ along the road (rad/m)",
            "Integrand (m³·s/rad), log scale",
            r.range,
        );
        p.x_log = false;
        p.y_floor = 1e-9;
        p.dpr = s.options.dpr;
        p.lines.push(Line {
            label: "integrand".into(),
            color: palette::BLUE,
            dash: Dash::Solid,
            width: 1.6,
            points: r.points,
        });
        for m in &r.js.marks {
            let (color, dash) = match m.kind {
                FeatureKind::Rayleigh => (palette::VERMILLION, Dash::Dashed),
                FeatureKind::Vehicle => (palette::GREEN, Dash::Dotted),
                FeatureKind::Roughness => (palette::PURPLE, Dash::Long),
            };
            p.markers.push(Marker {
                x: m.gamma,
                label: m.label.clone(),
                color,
                dash,
            });
        }
        let drawn = canvas::draw(&canvas, &p).map_err(canvas_error)?;
        let mut js = r.js;
        js.label_boxes = drawn.marker_labels.iter().flatten().cloned().collect();
        js.axes = Some(AxesJs::of(&drawn));
        Ok(convert::to_js(&js))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper_curve;
    use groundvib_engine::{Convention, Quantity};

    #[test]
    fn integrand_marks_the_rayleigh_and_doppler_features() {
        let (m, _) = paper_curve(Quantity::Acceleration, Convention::OneSidedHz);
        let r = integrand(&m, 8.0).unwrap();
        let k = TAU * 8.0 / 180.38;
        assert!((r.js.rayleigh_rad_m - k).abs() < 1e-12);
        assert!(r.js.marks.iter().any(|x| x.kind == FeatureKind::Roughness));
        assert_eq!(
            r.js.marks
                .iter()
                .filter(|x| x.kind == FeatureKind::Rayleigh)
                .count(),
            2
        );
        let d = &r.js.doppler[0];
        assert!((d.toward_hz * (1.0 + 30.0 / 180.38) - d.mode_hz).abs() < 1e-9);
        assert!(r.points.len() > INTEGRAND_POINTS && r.js.trapezoid > 0.0);
        // the integral of the integrand is the two-sided displacement PSD (roughly, by trapezoids)
        let s = m.ground_displacement_psd(TAU * 8.0).value;
        assert!(
            (r.js.trapezoid / s - 1.0).abs() < 0.3,
            "{} vs {s}",
            r.js.trapezoid
        );
        assert!(integrand(&m, 0.0).is_err() && integrand(&m, f64::NAN).is_err());
    }
}
