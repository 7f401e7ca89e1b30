//! What-if lines on the main plot: pinned curves (parameters kept, curves recomputed only when
//! the quantity, convention or frequency band changes) and the Welch PSD of a random record
//! (synthesised by the teaching module in its worker, handed over as data).

use groundvib_chart::palette;
use groundvib_chart::Dash;
use groundvib_engine::format::sig4;
use groundvib_engine::model::railway::RailwayConfig;
use groundvib_engine::params::{spec, KEYS};
use groundvib_engine::spectrum::convert_psd;
use groundvib_engine::{Convention, Curve, Params, Quantity};
use groundvib_wasm_shared::convert::{self, option_error, to_js_error};
use groundvib_wasm_shared::psd_plot::{self, Role, Series};
use groundvib_wasm_shared::Options;
use wasm_bindgen::prelude::*;

use crate::compute::{Item, Part};
use crate::scene::{absent, field, railway_of, Scene};

/// Most curves kept by "Pin this curve".
pub const MAX_PINS: usize = 6;
/// Frequencies of a pinned curve (at most; the plot's own count when smaller).
const PIN_POINTS: usize = 256;

/// Colours and dash patterns of pins, in pin order (the current curve is blue).
const PIN_STYLE: [(plotters::style::RGBColor, Dash); MAX_PINS] = palette::LINE_STYLES;

/// A pinned parameter set of the scene.
pub(crate) struct Pin {
    pub params: Params,
    pub railway: Option<RailwayConfig>,
}

impl Pin {
    /// The plan's item of pin `i`'s curve for the options `o` ([`PIN_POINTS`] frequencies at
    /// most).
    pub(crate) fn item(&self, i: usize, o: &Options) -> Item {
        let points = PIN_POINTS.min(o.points.max(2));
        Item::new(Part::Pin, i, &self.params, self.railway, o, points, None)
    }
}

/// The Welch PSD of a random record, as handed over by the page (one-sided per Hz, in the
/// record's quantity).
pub(crate) struct RecordLine {
    frequency_hz: Vec<f64>,
    psd: Vec<f64>,
    quantity: Quantity,
    seed: u64,
    show: bool,
    /// The estimate's χ² band about the theory, `[lo, hi]` ratios, with its equivalent
    /// degrees of freedom and the estimate's resolution (Hz): drawn as the main curve times
    /// `lo` and `hi` from the resolution up.
    band: Option<RecordBand>,
}

/// A Welch estimate's 95 % χ² band (web/panels/teach: engine `welch_dof`,
/// `chi2_ratio_band`).
pub(crate) struct RecordBand {
    lo: f64,
    hi: f64,
    dof: f64,
    resolution_hz: f64,
}

/// The legend text of a pin: what differs from the current parameters and mode.
fn pin_label(pin: &Pin, current: &Params, current_rail: Option<&RailwayConfig>) -> String {
    let params = difference_label(&pin.params, current);
    let same = params == "same as the current parameters";
    let mode = match (&pin.railway, current_rail) {
        (None, None) => None,
        (None, Some(_)) => Some("road".to_owned()),
        (Some(r), None) => Some(format!("railway, {}", r.track.label())),
        (Some(a), Some(b)) => {
            let d = a.difference(b);
            (!d.is_empty()).then(|| d.join(", "))
        }
    };
    match (mode, same) {
        (None, _) => params,
        (Some(m), true) => m,
        (Some(m), false) => format!("{m}; {params}"),
    }
}

/// `"v = 20 m/s, D = 0.003 s"`: the parameters of `pin` that differ from `current`.
/// A parameter's symbol and unit as a plot's legend writes them: Greek letters and Unicode
/// sub- and superscripts where the engine's symbols are ASCII (`xi1` → `ξ₁`, `m^3/rad` →
/// `m³/rad`), as the page's captions write them with HTML.
fn shown(symbol: &'static str, unit: &'static str) -> (&'static str, String) {
    let symbol = match symbol {
        "u0" => "u₀",
        "m1" => "m₁",
        "sigma_m1" => "σ_m₁",
        "w0" => "w₀",
        "mu" => "μ",
        "omega1" => "ω₁",
        "omega2" => "ω₂",
        "xi1" => "ξ₁",
        "xi2" => "ξ₂",
        "s_y0" => "S_y₀",
        "gamma0" => "γ₀",
        "rho" => "ρ",
        other => other,
    };
    (symbol, unit.replace("^3", "³").replace("^2", "²"))
}

pub(crate) fn difference_label(pin: &Params, current: &Params) -> String {
    let mut parts = Vec::new();
    for key in KEYS {
        let (Ok(a), Ok(b)) = (pin.values().get(key), current.values().get(key)) else {
            continue;
        };
        if (a - b).abs() > 1e-12 * a.abs().max(b.abs()) {
            let (symbol, unit) =
                spec(key).map_or((*key, String::new()), |s| shown(s.symbol, s.unit));
            let unit = if unit == "-" {
                String::new()
            } else {
                format!(" {unit}")
            };
            parts.push(format!("{symbol} = {}{unit}", sig4(a)));
        }
    }
    if parts.is_empty() {
        "same as the current parameters".into()
    } else {
        parts.join(", ")
    }
}

/// The pins of a scene (`[{params, railway}]`; `undefined`, `null`: none).
///
/// # Errors
/// A JS `Error` naming the bad key of a pin's parameters or railway, or key `pins` for a
/// value that is not a list or for more than [`MAX_PINS`].
pub(crate) fn pins_from_js(v: &JsValue) -> Result<Vec<Pin>, JsValue> {
    if absent(v) {
        return Ok(Vec::new());
    }
    if !js_sys::Array::is_array(v) {
        return Err(to_js_error(option_error(
            "pins",
            format!("expected a list of pins {{params, railway}}, found {v:?}"),
        )));
    }
    let list = js_sys::Array::from(v);
    if list.length() as usize > MAX_PINS {
        return Err(to_js_error(option_error(
            "pins",
            format!("at most {MAX_PINS} curves can be pinned: clear the pins first"),
        )));
    }
    list.iter()
        .map(|pin| {
            let params = convert::params_from_js(&field(&pin, "params"))?;
            let railway = railway_of(&field(&pin, "railway"))?;
            if let Some(r) = &railway {
                r.build(&params).map_err(to_js_error)?;
            }
            Ok(Pin { params, railway })
        })
        .collect()
}

/// The record of a scene (`{frequency_hz, psd, quantity, seed, show}`; `undefined`, `null`:
/// none; `show` defaults to true).
///
/// # Errors
/// A JS `Error` for an unknown quantity (`record.quantity`), arrays of different lengths
/// (`record.psd`) or a seed that is not a whole number in `0..=2^53` (`record.seed`).
pub(crate) fn record_from_js(v: &JsValue) -> Result<Option<RecordLine>, JsValue> {
    if absent(v) {
        return Ok(None);
    }
    let numbers = |k: &str| -> Result<Vec<f64>, JsValue> {
        serde_wasm_bindgen::from_value(field(v, k)).map_err(|e| {
            to_js_error(option_error(
                &format!("record.{k}"),
                format!("expected a list of numbers: {e}"),
            ))
        })
    };
    let frequency_hz = numbers("frequency_hz")?;
    let psd = numbers("psd")?;
    let quantity = field(v, "quantity").as_string().unwrap_or_default();
    let q = Quantity::parse(&quantity).ok_or_else(|| {
        to_js_error(option_error(
            "record.quantity",
            format!("unknown quantity `{quantity}`"),
        ))
    })?;
    if frequency_hz.len() != psd.len() {
        return Err(to_js_error(option_error(
            "record.psd",
            format!(
                "{} frequencies and {} PSD values",
                frequency_hz.len(),
                psd.len()
            ),
        )));
    }
    let seed = field(v, "seed").as_f64().unwrap_or(f64::NAN);
    if !(seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed <= 2f64.powi(53)) {
        return Err(to_js_error(option_error(
            "record.seed",
            format!("seed {seed} must be a whole number from 0 to 2^53"),
        )));
    }
    let show = field(v, "show").as_bool().unwrap_or(true);
    Ok(Some(RecordLine {
        frequency_hz,
        psd,
        quantity: q,
        seed: seed as u64,
        show,
        band: record_band(&field(v, "band"))?,
    }))
}

/// `record.band`: `{lo, hi, dof, resolution_hz}` with `0 < lo <= 1 <= hi`, `dof >= 1` and a
/// positive resolution, or absent.
fn record_band(v: &JsValue) -> Result<Option<RecordBand>, JsValue> {
    if absent(v) {
        return Ok(None);
    }
    let num = |k: &str| field(v, k).as_f64().unwrap_or(f64::NAN);
    let (lo, hi, dof, resolution_hz) = (num("lo"), num("hi"), num("dof"), num("resolution_hz"));
    let fine =
        lo > 0.0 && lo <= 1.0 && hi >= 1.0 && hi.is_finite() && dof >= 1.0 && dof.is_finite();
    if !(fine && resolution_hz > 0.0 && resolution_hz.is_finite()) {
        return Err(to_js_error(option_error(
            "record.band",
            format!("expected {{lo, hi, dof, resolution_hz}} with 0 < lo <= 1 <= hi, dof >= 1 and a positive resolution; got lo {lo}, hi {hi}, dof {dof}, resolution {resolution_hz} Hz"),
        )));
    }
    Ok(Some(RecordBand {
        lo,
        hi,
        dof,
        resolution_hz,
    }))
}

/// Extra lines of the pins (`pin_curves`: each pin's computed curve by index) and of the
/// record's Welch PSD, for the plot of `curve` in `scene`.
pub(crate) fn what_if_lines(
    scene: &Scene,
    curve: &Curve,
    pin_curves: &[(usize, Curve)],
    extra: &mut Vec<Series>,
) {
    let (p, rail, o) = (&scene.p, scene.railway.as_ref(), &scene.options);
    let f = &curve.frequency_hz;
    if f.len() < 2 {
        return;
    }
    let (f0, f1) = (f[0], f[f.len() - 1]);
    // With a vehicle mix the pins come after the streams' colours, and a pin (one stream of
    // its parameters' vehicle) says that it is not the mix.
    let streams = scene.mix.as_ref().map_or(0, |m| m.streams().len());
    for (i, pin) in scene.pins.iter().enumerate() {
        let Some((_, c)) = pin_curves.iter().find(|(id, _)| *id == i) else {
            continue;
        };
        let (color, dash) = PIN_STYLE[(i + streams) % MAX_PINS];
        let what = pin_label(pin, p, rail);
        let label = if streams > 0 {
            format!(
                "pin {}: one stream of the sliders' vehicle ({what}), not the mix",
                i + 1
            )
        } else {
            format!("pin {}: {what}", i + 1)
        };
        extra.push(Series {
            label,
            color,
            dash,
            role: Role::Pin,
            distance_m: pin.params.values().a,
            points: psd_plot::positive_points(c),
        });
    }
    if let Some(s) = scene.record.as_ref().filter(|s| s.show) {
        extra.push(Series {
            label: format!("random record (seed {}): Welch PSD", s.seed),
            color: palette::BLACK_OI,
            dash: Dash::Solid,
            role: Role::Record,
            distance_m: p.values().a,
            points: s
                .frequency_hz
                .iter()
                .zip(&s.psd)
                .filter(|(x, _)| **x >= f0 && **x <= f1 && **x > 0.0)
                .map(|(x, g)| {
                    let y = convert_psd(
                        *x,
                        *g,
                        (s.quantity, Convention::OneSidedHz),
                        (o.quantity, o.spectrum),
                    );
                    (*x, y)
                })
                .filter(|(_, y)| y.is_finite() && *y > 0.0)
                .collect(),
        });
        if let Some(b) = &s.band {
            // the model's curve times the χ² ratios: where 95 % of the estimate's bins fall
            for (ratio, side) in [(b.hi, "upper"), (b.lo, "lower")] {
                extra.push(Series {
                    label: format!(
                        "Welch estimate's 95 % χ² band, {side} edge (ν = {:.1})",
                        b.dof
                    ),
                    color: palette::BLACK_OI,
                    dash: Dash::Dotted,
                    role: Role::Record,
                    distance_m: p.values().a,
                    points: psd_plot::positive_points(curve)
                        .into_iter()
                        .filter(|(x, _)| *x >= b.resolution_hz)
                        .map(|(x, y)| (x, y * ratio))
                        .collect(),
                });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_label_names_what_differs() {
        let p = Params::paper();
        let q = p.with("v", 20.0).unwrap().with("damping", 0.003).unwrap();
        assert_eq!(difference_label(&q, &p), "v = 20 m/s, D = 0.003 s");
        assert_eq!(difference_label(&p, &p), "same as the current parameters");
        let r = p.with("xi1", 0.1).unwrap();
        assert_eq!(difference_label(&r, &p), "ξ₁ = 0.1");
        let t = p.with("s_y0", 1e-6).unwrap().with("rho", 1800.0).unwrap();
        assert_eq!(
            difference_label(&t, &p),
            "S_y₀ = 1.000e-6 m³/rad, ρ = 1800 kg/m³"
        );
    }
}
