//! A vehicle mix on the main plot (issue 14): several independent Poisson streams at the
//! common speed, each with its own vehicle, flow and axles (engine [`Mix`]). Each stream is a
//! curve of the plan (computed in the page's workers like any other line); the plotted model
//! line is their sum, and each stream is drawn dashed in its own colour under it.

use groundvib_chart::palette::station_color;
use groundvib_chart::Dash;
use groundvib_engine::format::sig4;
use groundvib_engine::model::mix::{Mix, StreamSpec};
use groundvib_engine::{Curve, Params};
use groundvib_wasm_shared::convert::{self, params_from_js, to_js_error};
use groundvib_wasm_shared::mix::specs_from_js;
use groundvib_wasm_shared::psd_plot::{self, Role, Series};
use groundvib_wasm_shared::Options;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::compute::{Item, Part};

/// A validated stream for the page: its label, axle spacing and complete parameters.
#[derive(Serialize)]
struct StreamOut<'a> {
    label: &'a str,
    u0: f64,
    flow_per_hour: f64,
    axles: f64,
    params: &'a groundvib_engine::RawParams,
}

/// Validate a vehicle mix `streams` (`[{preset, flow_per_hour, axles, label?, values?}]`,
/// as in a `groundvib psd --mix` file) on the parameters `params` (the common road, soil,
/// speed and receiver). Returns `[{label, u0, flow_per_hour, axles, params}]`, one per
/// stream (`u0 = v·3600/(flow·axles)`).
///
/// # Errors
/// A JS `Error` whose `key` names the stream and the field (`streams[1].flow_per_hour`,
/// `streams[0].preset`, `streams[2].u0`, …; `streams` for an empty or too long list), its
/// message the value and the allowed range: the engine's own checks of a mix.
#[wasm_bindgen]
pub fn validate_mix(params: JsValue, streams: JsValue) -> Result<JsValue, JsValue> {
    let p = params_from_js(&params)?;
    let specs = specs_from_js(&streams)?;
    let mix = Mix::new(&p, &specs).map_err(to_js_error)?;
    let out: Vec<StreamOut<'_>> = mix
        .streams()
        .iter()
        .zip(&specs)
        .map(|(s, spec)| StreamOut {
            label: &s.label,
            u0: s.params.values().u0,
            flow_per_hour: spec.flow_per_hour,
            axles: spec.axles,
            params: s.params.values(),
        })
        .collect();
    Ok(convert::to_js(&out))
}

/// The legend text of stream `i`.
fn stream_label(i: usize, spec: &StreamSpec, p: &Params) -> String {
    let name = spec
        .label
        .clone()
        .or_else(|| spec.preset.clone())
        .unwrap_or_else(|| "custom".into());
    format!(
        "stream {}: {name}, {} veh/h × {} axles (u0 = {} m)",
        i + 1,
        sig4(spec.flow_per_hour),
        sig4(spec.axles),
        sig4(p.values().u0)
    )
}

/// The legend text of the total of a mix.
pub(crate) fn total_label(streams: usize, a: f64) -> String {
    format!("total of {streams} streams at a = {} m", sig4(a))
}

/// The plan's items of a mix: one per stream, on the main curve's grid.
pub(crate) fn stream_items(mix: &Mix, o: &Options) -> Vec<Item> {
    mix.streams()
        .iter()
        .enumerate()
        .map(|(i, s)| Item::new(Part::Stream, i, &s.params, None, o, o.points, None))
        .collect()
}

/// The streams' dashed lines (each in its colour), from their computed curves; `specs`: the
/// streams as given.
pub(crate) fn stream_lines(mix: &Mix, specs: &[StreamSpec], parts: &[Curve]) -> Vec<Series> {
    mix.streams()
        .iter()
        .zip(parts)
        .enumerate()
        .map(|(i, (s, c))| Series {
            label: stream_label(i, &specs[i], &s.params),
            color: station_color(i),
            dash: Dash::Dashed,
            role: Role::Stream,
            distance_m: s.params.values().a,
            points: psd_plot::positive_points(c),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use groundvib_engine::{Convention, FrequencyGrid, Method, Quantity};

    /// The page's total (each stream a plan item, computed as a worker does, then summed)
    /// equals the engine's own mix function to 1e-9.
    #[test]
    fn the_total_of_the_plan_items_is_the_engines_mix() {
        let p = Params::paper().with("a", 40.0).unwrap();
        let specs = [
            StreamSpec::of_preset("car", 1200.0, 2.0),
            StreamSpec::of_preset("truck", 150.0, 5.0),
        ];
        let mix = Mix::new(&p, &specs).unwrap();
        let o = Options {
            points: 96,
            ..Options::default()
        };
        let parts: Vec<Curve> = stream_items(&mix, &o)
            .iter()
            .map(|it| it.request().unwrap().curve())
            .collect();
        let total = groundvib_engine::model::mix::total(&parts).unwrap();
        let grid = FrequencyGrid::log_spaced(o.fmin, o.fmax, o.points).unwrap();
        let (want, alone) = mix.curves(
            &grid,
            Quantity::Acceleration,
            Convention::OneSidedHz,
            Method::ClosedForm,
        );
        assert_eq!(total.psd.len(), 96);
        for (i, (a, b)) in total.psd.iter().zip(&want.psd).enumerate() {
            assert!((a - b).abs() <= 1e-9 * b.abs(), "at {i}: {a} vs {b}");
            let sum = alone[0].psd[i] + alone[1].psd[i];
            assert!((a - sum).abs() <= 1e-9 * sum.abs());
        }
        assert!(groundvib_engine::model::mix::total(&[]).is_none());
        assert_eq!(
            stream_label(1, &specs[1], &mix.streams()[1].params),
            "stream 2: truck, 150 veh/h × 5 axles (u0 = 144 m)"
        );
    }
}
