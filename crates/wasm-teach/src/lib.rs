//! # groundvib-wasm-teach
//!
//! The teaching panels of the explorer, a wasm module of its own, loaded when a panel is
//! first opened and run in a Web Worker: the stages of the chain (eqs. 7, 9, 10, 13 and
//! Fig. 2), the wavenumber integrand of eq. (6) at a picked frequency with its Rayleigh,
//! vehicle and roughness features, one-third-octave bands with criteria, the band RMS against
//! distance, and a random record synthesised from the curve (its Welch PSD, CSV). Each plot is
//! drawn on an `OffscreenCanvas` (the worker hands the page an `ImageBitmap`) from the state
//! the page sets ([`Teach::set_state`]: the parameters, the options and the main curve as
//! computed): no main-curve integral is evaluated here.
//!
//! One module per panel (`chain`, `integrand`, `bands`, `distance`, `record`, `peaks`), each
//! with its `Teach` methods; this file keeps the [`Teach`] type and what the panels share.
//!
//! ```js
//! const t = new Teach();
//! t.set_state(params, { quantity, spectrum, dpr, railway }, curve.frequency_hz, curve.psd, mix);
//! const info = t.draw_chain([c0, c1, c2, c3, c4], 8); // OffscreenCanvases
//! ```

#![forbid(unsafe_code)]

mod bands;
mod chain;
mod distance;
mod integrand;
mod peaks;
mod record;

use groundvib_chart::Layout;
use groundvib_engine::assess::peaks::SampledRates;
use groundvib_engine::assess::stats::Moments;
use groundvib_engine::measured::analysis::Record;
use groundvib_engine::Quantity;
use groundvib_wasm_shared::convert::{option_error, state_error, to_js_error};
use groundvib_wasm_shared::drawn::Drawn;
use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::OffscreenCanvas;

/// The numbered ticks of a plot as drawn, for checking what a reader sees.
#[derive(Serialize)]
struct AxesJs {
    /// Tick labels of the x axis, left to right.
    x_ticks: Vec<String>,
    /// Tick labels of the y axis, bottom to top.
    y_ticks: Vec<String>,
    /// The y range of the axis.
    y_range: [f64; 2],
    /// Where a curve leaves the y range ("below 10⁻¹⁶"), if it does.
    clipped: Option<String>,
    /// Whether every text box (ticks, axis titles, marker labels) lies inside the canvas and
    /// none meets another.
    legible: bool,
    /// Whether the plot has no legend or one outside the plot area (covering no line).
    legend_outside: bool,
}

impl AxesJs {
    fn of(p: &Layout) -> Self {
        let (x_ticks, y_ticks) = p.tick_texts();
        let boxes = p.text_boxes();
        let legible = boxes
            .iter()
            .enumerate()
            .all(|(i, a)| a.within(&p.canvas) && boxes[i + 1..].iter().all(|b| !a.intersects(b)));
        Self {
            x_ticks,
            y_ticks,
            y_range: [p.y.lo, p.y.hi],
            clipped: p.clip_text.as_ref().map(|t| t.text.clone()),
            legible,
            legend_outside: p
                .legend
                .as_ref()
                .is_none_or(|l| !l.inside && !l.frame.intersects(&p.plot)),
        }
    }
}

fn canvases(list: &js_sys::Array, n: usize) -> Result<Vec<OffscreenCanvas>, JsValue> {
    let out: Vec<OffscreenCanvas> = list
        .iter()
        .filter_map(|c| c.dyn_into::<OffscreenCanvas>().ok())
        .collect();
    if out.len() == n {
        Ok(out)
    } else {
        Err(to_js_error(option_error(
            "canvases",
            format!("expected {n} canvases, got {}", out.len()),
        )))
    }
}

/// Distances of the distance plot.
pub const DISTANCE_POINTS: usize = 14;
/// Frequencies of the curve behind each point of the distance plot.
pub const DISTANCE_FREQS: usize = 48;

/// What the panels draw from: the last state the page set.
/// The main plot's state as drawn.
type State = Drawn;

/// A synthesised record and its Welch PSD (one-sided per Hz, in the record's quantity).
struct Synth {
    record: Record,
    quantity: Quantity,
    seed: u64,
    welch_hz: Vec<f64>,
    welch_psd: Vec<f64>,
    /// The Welch estimate's 95 % χ² band, for the main plot.
    band: record::RecordBandJs,
    /// The moments of the record's own spectral lines and the rates expected in its samples.
    lines: (Moments, SampledRates),
}

/// The teaching panels' drawer: the state of the last drawing of the main plot, and the last
/// random record.
#[wasm_bindgen]
pub struct Teach {
    state: Option<State>,
    /// The drawn state's vehicle mix (road mode with streams), for the bands.
    mix: Option<groundvib_engine::model::mix::Mix>,
    synth: Option<Synth>,
    /// The main plot's road pins, drawn beside the chain's stages and the distance curve.
    pins: Vec<groundvib_engine::Model>,
}

/// The most pins the panels draw (the page's and the link's bound).
pub const MAX_PINS: usize = groundvib_engine::link::MAX_PINS;

impl Default for Teach {
    fn default() -> Self {
        Self::new()
    }
}

#[wasm_bindgen]
impl Teach {
    /// A drawer without a state.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Teach {
        console_error_panic_hook::set_once();
        Teach {
            state: None,
            mix: None,
            synth: None,
            pins: Vec::new(),
        }
    }

    /// The main plot's road pins (`[params]`, at most [`MAX_PINS`]; `null`/`undefined`:
    /// none), drawn on the chain's stages and the distance plot in the main plot's pin
    /// colours. Railway pins are not passed: the chain's stages and the distance curve of a
    /// pin are those of a road.
    ///
    /// # Errors
    /// A JS `Error` keyed `pins` for more than [`MAX_PINS`] or a list that is not one, or
    /// naming a pin's bad key.
    pub fn set_pins(&mut self, pins: JsValue) -> Result<(), JsValue> {
        use groundvib_wasm_shared::convert::{option_error, params_from_js, to_js_error};
        if pins.is_null() || pins.is_undefined() {
            self.pins.clear();
            return Ok(());
        }
        if !js_sys::Array::is_array(&pins) {
            return Err(to_js_error(option_error(
                "pins",
                "expected a list of parameter sets".into(),
            )));
        }
        let list = js_sys::Array::from(&pins);
        if list.length() as usize > MAX_PINS {
            return Err(to_js_error(option_error(
                "pins",
                format!("{} pins: at most {MAX_PINS}", list.length()),
            )));
        }
        let mut models = Vec::with_capacity(list.length() as usize);
        for p in list.iter() {
            models.push(groundvib_engine::Model::new(&params_from_js(&p)?));
        }
        self.pins = models;
        Ok(())
    }

    /// The state the panels draw: `params` and `options` as drawn on the main plot (as for
    /// the scene's `options`: `{quantity, spectrum, dpr, railway, ...}`) and the main curve as
    /// computed (`frequency_hz`, `psd` in the options' quantity and convention), with the
    /// vehicle mix's streams `mix` (`null`/`undefined`: none; a railway has none).
    ///
    /// # Errors
    /// A JS `Error` naming the bad key (`streams[i].<key>` for a stream), or (key `curve`) for
    /// a curve of fewer than two frequencies or arrays of different lengths.
    pub fn set_state(
        &mut self,
        params: JsValue,
        options: JsValue,
        frequency_hz: Vec<f64>,
        psd: Vec<f64>,
        mix: JsValue,
    ) -> Result<(), JsValue> {
        let drawn = Drawn::from_js(&params, &options, frequency_hz, psd)?;
        self.mix = if drawn.railway.is_some() {
            None
        } else {
            groundvib_wasm_shared::mix::mix_from_js(drawn.model.params(), &mix)?
        };
        self.state = Some(drawn);
        Ok(())
    }
}

impl Teach {
    /// The state the page set, or a JS `Error` before the first.
    fn state(&self) -> Result<&State, JsValue> {
        self.state
            .as_ref()
            .ok_or_else(|| state_error("no curve yet"))
    }
}

/// The model and its curve on the grid the panels' tests use (the paper's parameters).
#[cfg(test)]
fn paper_curve(
    q: Quantity,
    c: groundvib_engine::Convention,
) -> (groundvib_engine::Model, groundvib_engine::Curve) {
    use groundvib_engine::{FrequencyGrid, Method, Model, Params};
    let m = Model::new(&Params::paper());
    let g = FrequencyGrid::log_spaced(0.5, 100.0, 256).unwrap();
    let curve = m.curve(&g, q, c, Method::ClosedForm);
    (m, curve)
}
