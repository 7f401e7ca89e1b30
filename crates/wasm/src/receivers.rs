//! Several receivers at once: the model at extra distances from the road, drawn on the main
//! plot beside the current curve (issue 5). Each receiver is the current parameters with `a`
//! changed, so the lines follow the sliders; 128 frequencies each, computed with the other curves
//! of a drawing (in the page's workers).

use groundvib_chart::palette;
use groundvib_chart::Dash;
use groundvib_engine::format::sig4;
use groundvib_engine::model::railway::RailwayConfig;
use groundvib_engine::params;
use groundvib_engine::{Curve, Params};
use groundvib_wasm_shared::convert::{option_error, to_js_error};
use groundvib_wasm_shared::psd_plot::{self, Role, Series};
use groundvib_wasm_shared::Options;
use wasm_bindgen::prelude::*;

use crate::compute::{Item, Part};
use crate::scene::absent;

/// Most extra receivers.
pub const MAX_RECEIVERS: usize = 4;
/// Frequencies of each receiver's curve.
const RECEIVER_POINTS: usize = 128;
/// Receiver colours (Okabe–Ito), solid thin lines (pins are dashed).
const RECEIVER_COLORS: [plotters::style::RGBColor; MAX_RECEIVERS] = [
    palette::ORANGE,
    palette::SKY,
    palette::GREEN,
    palette::PURPLE,
];

/// The extra receivers of a scene (distances from the road, m; `undefined`, `null`: none).
///
/// # Errors
/// A JS `Error` (with `key = "a"`) naming the distance outside the range of `a`, or (key
/// `receivers`) for a value that is not a list of numbers or for more than
/// [`MAX_RECEIVERS`].
pub(crate) fn receivers_from_js(v: &JsValue) -> Result<Vec<f64>, JsValue> {
    if absent(v) {
        return Ok(Vec::new());
    }
    let distances_m: Vec<f64> = serde_wasm_bindgen::from_value(v.clone()).map_err(|e| {
        to_js_error(option_error(
            "receivers",
            format!("expected a list of distances in m: {e}"),
        ))
    })?;
    check_receivers(&distances_m)?;
    Ok(distances_m)
}

/// The receivers' count and distances in range.
///
/// # Errors
/// As [`receivers_from_js`].
pub(crate) fn check_receivers(distances_m: &[f64]) -> Result<(), JsValue> {
    if distances_m.len() > MAX_RECEIVERS {
        return Err(to_js_error(option_error(
            "receivers",
            format!(
                "{} receivers given; at most {MAX_RECEIVERS}",
                distances_m.len()
            ),
        )));
    }
    let spec = params::spec("a").map_err(to_js_error)?;
    for &d in distances_m {
        if !spec.accepts(d) {
            let e = groundvib_engine::Error::OutOfRange {
                key: "a",
                value: d,
                allowed: spec.allowed,
                reason: "a receiver's distance from the road",
            };
            return Err(to_js_error(e));
        }
    }
    Ok(())
}

/// The plan's items of the receivers: the current parameters with `a` changed.
pub(crate) fn receiver_items(
    receivers: &[f64],
    p: &Params,
    railway: Option<RailwayConfig>,
    o: &Options,
    items: &mut Vec<Item>,
) {
    let points = RECEIVER_POINTS.min(o.points.max(2));
    for (i, &d) in receivers.iter().enumerate() {
        if p.with("a", d).is_ok() {
            items.push(Item::new(Part::Receiver, i, p, railway, o, points, Some(d)));
        }
    }
}

/// Extra lines of the receivers from their computed curves.
pub(crate) fn receiver_lines(computed: &[(Item, Curve)], extra: &mut Vec<Series>) {
    for (item, c) in computed.iter().filter(|(i, _)| i.part == Part::Receiver) {
        let d = item.options.a_m.unwrap_or(f64::NAN);
        let color = RECEIVER_COLORS[item.id % MAX_RECEIVERS];
        extra.push(Series {
            label: format!("receiver at {} m", sig4(d)),
            color,
            dash: Dash::Solid,
            role: Role::Receiver,
            distance_m: d,
            points: psd_plot::positive_points(c),
        });
    }
}
