//! The state of the main plot as drawn, handed to a worker module (the teaching panels, the
//! decision panels): the parameters and options the page drew and the curve it computed. A
//! worker rebuilds the model from them instead of asking the page's explorer, so that calls
//! may come in any order and nothing is computed twice.

use groundvib_engine::model::railway::RailwayConfig;
use groundvib_engine::{Curve, Model};
use wasm_bindgen::JsValue;

use crate::convert::{option_error, options_from_js, params_from_js, to_js_error};
use crate::Options;

/// The main plot's state as drawn: the model of its parameters (road or railway), the
/// railway's configuration (`None`: road), the display options and the curve.
pub struct Drawn {
    /// The model of the drawn parameters.
    pub model: Model,
    /// Railway mode's configuration (`None`: road).
    pub railway: Option<RailwayConfig>,
    /// The display options (quantity, convention, grid, dpr).
    pub options: Options,
    /// The main curve as computed, in the options' quantity and convention.
    pub curve: Curve,
}

impl Drawn {
    /// The state from `params` and `options` as drawn on the main plot (as for
    /// the scene's `options`: `{quantity, spectrum, dpr, railway, ...}`) and the main curve as
    /// computed (`frequency_hz`, `psd` in the options' quantity and convention).
    ///
    /// # Errors
    /// A JS `Error` naming the bad key, or (key `curve`) for a curve of fewer than two
    /// frequencies or arrays of different lengths.
    pub fn from_js(
        params: &JsValue,
        options: &JsValue,
        frequency_hz: Vec<f64>,
        psd: Vec<f64>,
    ) -> Result<Self, JsValue> {
        let p = params_from_js(params)?;
        let (options, railway) = options_from_js(options).map_err(to_js_error)?;
        if frequency_hz.len() < 2 || frequency_hz.len() != psd.len() {
            return Err(to_js_error(option_error(
                "curve",
                format!(
                    "{} frequencies and {} PSD values: at least two of each, as many",
                    frequency_hz.len(),
                    psd.len()
                ),
            )));
        }
        let model = match &railway {
            Some(r) => Model::railway(&p, &r.build(&p).map_err(to_js_error)?),
            None => Model::new(&p),
        };
        let n = frequency_hz.len();
        let curve = Curve {
            frequency_hz,
            psd,
            unit: options.spectrum.unit(options.quantity),
            quantity: options.quantity,
            convention: options.spectrum,
            evaluations: vec![0; n],
            converged: true,
            cell_averaged: railway.is_some(),
        };
        Ok(Self {
            model,
            railway,
            options,
            curve,
        })
    }
}
