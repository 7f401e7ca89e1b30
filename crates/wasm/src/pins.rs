//! What-if lines on the main plot: pinned curves (parameters kept, curves recomputed only when
//! the quantity, convention or frequency band changes) and the Welch PSD of a random record
//! (synthesised by the teaching module in its worker, handed over as data).

use groundvib_chart::palette::{self, LINE_STYLES};
use groundvib_chart::Dash;
use groundvib_engine::format::sig4;
use groundvib_engine::params::{spec, KEYS};
use groundvib_engine::railway::RailwayConfig;
use groundvib_engine::spectrum::convert_psd;
use groundvib_engine::{Convention, Curve, Params, Quantity};
use groundvib_wasm_shared::convert::{self, option_error, state_error, to_js_error};
use groundvib_wasm_shared::psd_plot::{self, Role, Series};
use groundvib_wasm_shared::Options;
use wasm_bindgen::prelude::*;

use crate::compute::{Item, Part};
use crate::Explorer;

/// Most curves kept by "Pin this curve".
pub const MAX_PINS: usize = 6;
/// Frequencies of a pinned curve (at most; the plot's own count when smaller).
const PIN_POINTS: usize = 256;

/// Colours and dash patterns of pins, in pin order (the current curve is blue).
const PIN_STYLE: [(plotters::style::RGBColor, Dash); MAX_PINS] = LINE_STYLES;

/// What a pinned curve was computed for.
#[derive(Debug, Clone, Copy, PartialEq)]
struct CurveKey {
    quantity: Quantity,
    convention: Convention,
    fmin: f64,
    fmax: f64,
    points: usize,
}

impl CurveKey {
    fn of(item: &Item) -> Self {
        Self {
            quantity: item.options.quantity,
            convention: item.options.spectrum,
            fmin: item.options.fmin,
            fmax: item.options.fmax,
            points: item.options.points,
        }
    }
}

/// A pinned parameter set and its curve for the last display options.
pub(crate) struct Pin {
    /// Unique among the explorer's pins (a plan's item names its pin by it).
    id: usize,
    params: Params,
    railway: Option<RailwayConfig>,
    cache: Option<(CurveKey, Curve)>,
}

impl Pin {
    /// The plan's item of this pin's curve for the options `o` ([`PIN_POINTS`] frequencies at
    /// most): what is computed, and the key of its cached curve.
    fn item(&self, o: &Options) -> Item {
        let points = PIN_POINTS.min(o.points.max(2));
        Item::new(
            Part::Pin,
            self.id,
            &self.params,
            self.railway,
            o,
            points,
            None,
        )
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
pub(crate) fn difference_label(pin: &Params, current: &Params) -> String {
    let mut parts = Vec::new();
    for key in KEYS {
        let (Ok(a), Ok(b)) = (pin.values().get(key), current.values().get(key)) else {
            continue;
        };
        if (a - b).abs() > 1e-12 * a.abs().max(b.abs()) {
            let (symbol, unit) = spec(key).map_or((*key, ""), |s| (s.symbol, s.unit));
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

/// Room for one more pin.
///
/// # Errors
/// A JS `Error` (key `pins`) when [`MAX_PINS`] curves are pinned already.
fn check_pin_room(pins: usize) -> Result<(), JsValue> {
    if pins < MAX_PINS {
        Ok(())
    } else {
        Err(to_js_error(option_error(
            "pins",
            format!("at most {MAX_PINS} curves can be pinned: clear the pins first"),
        )))
    }
}

impl Explorer {
    fn next_pin_id(&mut self) -> usize {
        self.pin_ids += 1;
        self.pin_ids
    }

    /// The plan's items of the pins whose curve is not cached for these options.
    pub(crate) fn pin_items(&self, o: &Options, items: &mut Vec<Item>) {
        for pin in &self.pins {
            let item = pin.item(o);
            let fresh = matches!(&pin.cache, Some((k, _)) if *k == CurveKey::of(&item));
            if !fresh {
                items.push(item);
            }
        }
    }

    /// The plan's items of every pin.
    pub(crate) fn every_pin_item(&self, o: &Options, items: &mut Vec<Item>) {
        items.extend(self.pins.iter().map(|pin| pin.item(o)));
    }

    /// Keep a computed pin curve (if the pin is still there).
    pub(crate) fn keep_pin_curve(&mut self, item: &Item, curve: Curve) {
        if let Some(pin) = self.pins.iter_mut().find(|p| p.id == item.id) {
            pin.cache = Some((CurveKey::of(item), curve));
        }
    }

    /// Extra lines of the pins (with a curve for the options `o`) and of the record's Welch
    /// PSD for the plot of `curve` with `p`.
    pub(crate) fn what_if_lines(
        &self,
        p: &Params,
        rail: Option<&RailwayConfig>,
        curve: &Curve,
        o: &Options,
        extra: &mut Vec<Series>,
    ) {
        let f = &curve.frequency_hz;
        if f.len() < 2 {
            return;
        }
        let (f0, f1) = (f[0], f[f.len() - 1]);
        for (i, pin) in self.pins.iter().enumerate() {
            let key = CurveKey::of(&pin.item(o));
            let Some((k, c)) = &pin.cache else { continue };
            if *k != key {
                continue;
            }
            let (color, dash) = PIN_STYLE[i % MAX_PINS];
            extra.push(Series {
                label: format!("pin {}: {}", i + 1, pin_label(pin, p, rail)),
                color,
                dash,
                role: Role::Pin,
                distance_m: pin.params.values().a,
                points: psd_plot::positive_points(c),
            });
        }
        if let Some(s) = self.record.as_ref().filter(|s| s.show) {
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
        }
    }
}

#[wasm_bindgen]
impl Explorer {
    /// Pin the last drawn parameters: from the next `update` their curve is drawn too
    /// (dashed, in its own colour and pattern, named in the legend by what differs from the
    /// current parameters). Returns the number of pins.
    ///
    /// # Errors
    /// A JS `Error` without a curve yet, or when [`MAX_PINS`] curves are pinned already.
    pub fn pin(&mut self) -> Result<usize, JsValue> {
        let s = self
            .state
            .as_ref()
            .ok_or_else(|| state_error("no curve to pin yet"))?;
        check_pin_room(self.pins.len())?;
        let (params, railway) = (*s.model.params(), s.railway);
        let id = self.next_pin_id();
        self.pins.push(Pin {
            id,
            params,
            railway,
            cache: None,
        });
        Ok(self.pins.len())
    }

    /// Pin a given parameter object (missing keys take the paper's values), as "Pin this
    /// curve" does for the current ones: used to restore pins from a shared link. Returns the
    /// number of pins. `options.railway` (optional, as in [`Explorer::update`]) pins a
    /// railway curve.
    ///
    /// # Errors
    /// A JS `Error` naming the bad key, or when [`MAX_PINS`] curves are pinned already.
    pub fn pin_params(&mut self, params: JsValue, options: JsValue) -> Result<usize, JsValue> {
        let p = convert::params_from_js(&params)?;
        let (_, railway) = convert::options_from_js(&options).map_err(to_js_error)?;
        check_pin_room(self.pins.len())?;
        if let Some(r) = &railway {
            r.build(&p).map_err(to_js_error)?;
        }
        let id = self.next_pin_id();
        self.pins.push(Pin {
            id,
            params: p,
            railway,
            cache: None,
        });
        Ok(self.pins.len())
    }

    /// The pinned parameter sets, in pin order: `[{v: 30, u0: 50, ...}, ...]`.
    pub fn pinned_params(&self) -> JsValue {
        let list: Vec<_> = self.pins.iter().map(|p| p.params.values()).collect();
        convert::to_js(&list)
    }

    /// The pinned railway options, in pin order (`null` for a road pin).
    pub fn pinned_railways(&self) -> JsValue {
        let list = js_sys::Array::new();
        for p in &self.pins {
            list.push(&p.railway.as_ref().map_or(JsValue::NULL, convert::to_js));
        }
        list.into()
    }

    /// Remove every pin (from the next `update`).
    pub fn clear_pins(&mut self) {
        self.pins.clear();
    }

    /// Number of pinned curves.
    pub fn pin_count(&self) -> usize {
        self.pins.len()
    }

    /// Overlay a random record's Welch PSD on the plot from the next drawing: `frequency_hz`
    /// and `psd` (one-sided per Hz, in `quantity`, the record's), and the record's seed for
    /// the legend. `show` as [`Explorer::set_record_overlay`] left it (initially shown).
    ///
    /// # Errors
    /// A JS `Error` for an unknown quantity, arrays of different lengths or a seed that is not
    /// a whole number in `0..=2^53`.
    pub fn set_record(
        &mut self,
        frequency_hz: Vec<f64>,
        psd: Vec<f64>,
        quantity: &str,
        seed: f64,
    ) -> Result<(), JsValue> {
        let q = Quantity::parse(quantity).ok_or_else(|| {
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
        if !(seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed <= 2f64.powi(53)) {
            return Err(to_js_error(option_error(
                "record.seed",
                format!("seed {seed} must be a whole number from 0 to 2^53"),
            )));
        }
        let show = self.record.as_ref().is_none_or(|r| r.show);
        self.record = Some(RecordLine {
            frequency_hz,
            psd,
            quantity: q,
            seed: seed as u64,
            show,
        });
        Ok(())
    }

    /// Show (or hide) the record's Welch PSD on the main plot from the next drawing.
    pub fn set_record_overlay(&mut self, show: bool) {
        if let Some(s) = self.record.as_mut() {
            s.show = show;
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
        assert_eq!(difference_label(&r, &p), "xi1 = 0.1");
    }
}
