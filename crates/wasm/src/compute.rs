//! The compute-only surface: what a Web Worker of the page's pool runs (no canvas). A curve
//! request is a parameter object and the curve's options (quantity, convention, frequency
//! axis, the railway, and optionally another receiver distance); a worker computes a
//! contiguous block `from..to` of the request's frequency grid, the page merges the blocks and
//! hands them to [`draw`](crate::draw), which draws without computing.
//!
//! A block equals the same block of the whole curve exactly (bit for bit): a road curve's
//! values are computed frequency by frequency, and a railway curve's value of a grid cell
//! also reads its two neighbours (the cell's edges and the power-law interpolation between
//! grid frequencies), so a block is computed with one neighbour more on each side and cut.

use groundvib_engine::model::railway::RailwayConfig;
use groundvib_engine::spectrum::F_MAX_HZ;
use groundvib_engine::{Curve, Error, FrequencyGrid, Method, Model, Params};
use groundvib_wasm_shared::convert::{
    self, option_error, options_from_js, params_from_js, to_js_error,
};
use groundvib_wasm_shared::Options;
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// A validated curve request: the model and the grid to compute it on.
pub(crate) struct Request {
    /// The railway of the model, `None` on the road.
    pub railway: Option<RailwayConfig>,
    /// The display options (quantity, convention, axis).
    pub options: Options,
    /// The model the curve is computed with.
    pub model: Model,
    /// The whole frequency grid.
    pub grid: FrequencyGrid,
}

/// The model of `p` in the mode of `railway`, at distance `a_m` when given (the receivers'
/// and stations' lines: the same mode with `a` changed, as `Model::with_params`).
///
/// # Errors
/// A parameter or railway field out of range, or a distance outside the range of `a`.
pub(crate) fn model_of(
    p: &Params,
    railway: Option<&RailwayConfig>,
    a_m: Option<f64>,
) -> Result<(Params, Model), Error> {
    let model = match railway {
        Some(r) => Model::railway(p, &r.build(p)?),
        None => Model::new(p),
    };
    match a_m {
        Some(a) => {
            let at = p.with("a", a)?;
            let m = model.with_params(&at);
            Ok((at, m))
        }
        None => Ok((*p, model)),
    }
}

/// The frequency grid of `options` (its top clipped to the engine's range).
///
/// # Errors
/// [`Error::InvalidFrequencies`] for a bad axis.
pub(crate) fn grid_of(o: &Options) -> Result<FrequencyGrid, Error> {
    FrequencyGrid::log_spaced(o.fmin, o.fmax.min(F_MAX_HZ), o.points)
}

impl Request {
    /// Read a request from JS: `params` (a parameter object; missing keys take the paper's
    /// values) and `options` (`{quantity, spectrum, fmin, fmax, points, railway, a_m}`; the
    /// display-only `db` and `dpr` are accepted and not used).
    ///
    /// # Errors
    /// A JS `Error` naming the bad key, as [`plan`](crate::plan) does.
    pub(crate) fn from_js(params: &JsValue, options: &JsValue) -> Result<Self, JsValue> {
        let p = params_from_js(params)?;
        let mut a_m = None;
        let options = if options.is_object() {
            let rest = js_sys::Object::assign(
                &js_sys::Object::new(),
                &js_sys::Object::from(options.clone()),
            );
            let key = JsValue::from_str("a_m");
            let a = js_sys::Reflect::get(&rest, &key).unwrap_or(JsValue::UNDEFINED);
            let _ = js_sys::Reflect::delete_property(&rest, &key);
            if !(a.is_undefined() || a.is_null()) {
                let x = a.as_f64().ok_or_else(|| {
                    to_js_error(option_error(
                        "options.a_m",
                        format!("expected a distance in m, found {a:?}"),
                    ))
                })?;
                a_m = Some(x);
            }
            rest.into()
        } else {
            options.clone()
        };
        let (options, railway) = options_from_js(&options).map_err(to_js_error)?;
        Self::new(&p, railway, options, a_m).map_err(to_js_error)
    }

    /// A request from validated parts.
    ///
    /// # Errors
    /// A railway that does not fit the parameters, a bad distance or a bad axis.
    pub(crate) fn new(
        p: &Params,
        railway: Option<RailwayConfig>,
        options: Options,
        a_m: Option<f64>,
    ) -> Result<Self, Error> {
        let (_, model) = model_of(p, railway.as_ref(), a_m)?;
        let grid = grid_of(&options)?;
        Ok(Self {
            railway,
            options,
            model,
            grid,
        })
    }

    /// The curve on frequencies `from..to` of the grid (see the module docs).
    ///
    /// # Errors
    /// [`Error::InvalidOption`] (key `range`) unless `from < to <= points`.
    pub(crate) fn block(&self, from: usize, to: usize) -> Result<Curve, Error> {
        let f = self.grid.hz();
        let n = f.len();
        if !(from < to && to <= n) {
            return Err(option_error(
                "range",
                format!("the block {from}..{to} is not inside the grid of {n} frequencies"),
            ));
        }
        if from == 0 && to == n {
            return Ok(self.curve_on(&self.grid));
        }
        // A railway cell reads its neighbours: compute one more on each side, then cut.
        let (lo, hi) = if self.railway.is_some() {
            (from.saturating_sub(1), (to + 1).min(n))
        } else {
            (from, to)
        };
        let sub = FrequencyGrid::from_hz(f[lo..hi].to_vec())?;
        let mut c = self.curve_on(&sub);
        let (a, b) = (from - lo, to - lo);
        c.frequency_hz = c.frequency_hz[a..b].to_vec();
        c.psd = c.psd[a..b].to_vec();
        c.evaluations = c.evaluations[a..b].to_vec();
        Ok(c)
    }

    fn curve_on(&self, grid: &FrequencyGrid) -> Curve {
        self.model.curve(
            grid,
            self.options.quantity,
            self.options.spectrum,
            Method::ClosedForm,
        )
    }

    /// The whole curve.
    pub(crate) fn curve(&self) -> Curve {
        self.curve_on(&self.grid)
    }

    /// A curve of this request from computed blocks: the values in grid order.
    pub(crate) fn assemble(
        &self,
        psd: Vec<f64>,
        evaluations: Vec<usize>,
        converged: bool,
    ) -> Curve {
        Curve {
            frequency_hz: self.grid.hz().to_vec(),
            psd,
            unit: self.options.spectrum.unit(self.options.quantity),
            quantity: self.options.quantity,
            convention: self.options.spectrum,
            evaluations,
            converged,
            cell_averaged: self.railway.is_some(),
        }
    }
}

/// The computed block of a curve as JS: `{psd: Float64Array, evaluations: Uint32Array,
/// converged, from, to}`.
fn block_to_js(c: &Curve, from: usize, to: usize) -> JsValue {
    let o = js_sys::Object::new();
    let set = |k: &str, v: &JsValue| {
        let _ = js_sys::Reflect::set(&o, &JsValue::from_str(k), v);
    };
    set("psd", &js_sys::Float64Array::from(c.psd.as_slice()).into());
    let evals: Vec<u32> = c
        .evaluations
        .iter()
        .map(|&e| u32::try_from(e).unwrap_or(u32::MAX))
        .collect();
    set(
        "evaluations",
        &js_sys::Uint32Array::from(evals.as_slice()).into(),
    );
    set("converged", &JsValue::from_bool(c.converged));
    set("from", &JsValue::from(from as f64));
    set("to", &JsValue::from(to as f64));
    o.into()
}

/// Compute frequencies `from..to` (0-based, `to` excluded) of the curve of `params` with
/// `options` (`{quantity, spectrum, fmin, fmax, points, railway, a_m}`: the display options
/// of a scene and its railway, and `a_m`, a receiver distance in m that replaces
/// `a` keeping the mode, as for the receivers' lines). Returns `{psd: Float64Array,
/// evaluations: Uint32Array, converged, from, to}`: the PSD values in the curve's unit and
/// the integrand evaluations per frequency. The blocks of a grid, put side by side, are the
/// whole curve exactly. Draws nothing: a Web Worker's surface.
///
/// # Errors
/// A JS `Error` naming the bad key (as [`plan`](crate::plan)), or key `range` unless
/// `from < to <= points`.
#[wasm_bindgen]
pub fn compute_curve(
    params: JsValue,
    options: JsValue,
    from: usize,
    to: usize,
) -> Result<JsValue, JsValue> {
    let r = Request::from_js(&params, &options)?;
    let c = r.block(from, to).map_err(to_js_error)?;
    Ok(block_to_js(&c, from, to))
}

/// What a line of the plan is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum Part {
    /// The current curve.
    Main,
    /// A pinned curve (`id`: the pin's).
    Pin,
    /// The model at a measured station's distance (`id`: the station's index).
    Station,
    /// An extra receiver (`id`: its index).
    Receiver,
    /// A stream of a vehicle mix (`id`: its index); the main curve is then their sum.
    Stream,
}

impl Part {
    /// The name in JS.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Part::Main => "main",
            Part::Pin => "pin",
            Part::Station => "station",
            Part::Receiver => "receiver",
            Part::Stream => "stream",
        }
    }
}

/// The options of a plan item as JS (the `options` of [`compute_curve`]).
#[derive(Debug, Clone, Serialize)]
pub(crate) struct ItemOptions {
    pub quantity: groundvib_engine::Quantity,
    pub spectrum: groundvib_engine::Convention,
    pub fmin: f64,
    pub fmax: f64,
    pub points: usize,
    pub railway: Option<RailwayConfig>,
    pub a_m: Option<f64>,
}

/// A curve to compute for a drawing.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct Item {
    pub part: Part,
    pub id: usize,
    /// The same text for the same request (parameters and options): a curve computed for
    /// one drawing can be drawn again in another with an item of the same key.
    pub key: String,
    pub params: groundvib_engine::RawParams,
    pub options: ItemOptions,
}

impl Item {
    /// The item of a curve of `p` (with the railway) on the axis `fmin..fmax` of `points`.
    pub(crate) fn new(
        part: Part,
        id: usize,
        p: &Params,
        railway: Option<RailwayConfig>,
        o: &Options,
        points: usize,
        a_m: Option<f64>,
    ) -> Self {
        let params = *p.values();
        let options = ItemOptions {
            quantity: o.quantity,
            spectrum: o.spectrum,
            fmin: o.fmin,
            fmax: o.fmax.min(F_MAX_HZ),
            points,
            railway,
            a_m,
        };
        // Debug prints every f64 so that it reads back exactly: equal texts, equal requests.
        let key = format!("{params:?}|{options:?}");
        Self {
            part,
            id,
            key,
            params,
            options,
        }
    }

    /// The item as a request (validated again: the same reading a worker does).
    pub(crate) fn request(&self) -> Result<Request, Error> {
        let p = Params::new(self.params)?;
        let options = Options {
            quantity: self.options.quantity,
            spectrum: self.options.spectrum,
            fmin: self.options.fmin,
            fmax: self.options.fmax,
            points: self.options.points,
            ..Options::default()
        };
        Request::new(&p, self.options.railway, options, self.options.a_m)
    }
}

/// Read the computed blocks of one item from JS (`{psd, evaluations, converged}`, the whole
/// grid merged): the PSD values, the evaluation counts and the flag.
///
/// # Errors
/// A JS `Error` (key `results`) for a missing or short array.
pub(crate) fn read_result(
    v: &JsValue,
    points: usize,
) -> Result<(Vec<f64>, Vec<usize>, bool), JsValue> {
    let bad = |m: String| to_js_error(option_error("results", m));
    let get =
        |k: &str| js_sys::Reflect::get(v, &JsValue::from_str(k)).unwrap_or(JsValue::UNDEFINED);
    let psd = get("psd");
    if !psd.is_instance_of::<js_sys::Float64Array>() {
        return Err(bad("a result needs `psd`, a Float64Array".into()));
    }
    let psd = js_sys::Float64Array::from(psd).to_vec();
    let evals = get("evaluations");
    let evaluations: Vec<usize> = if evals.is_instance_of::<js_sys::Uint32Array>() {
        js_sys::Uint32Array::from(evals)
            .to_vec()
            .into_iter()
            .map(|e| e as usize)
            .collect()
    } else {
        vec![0; psd.len()]
    };
    if psd.len() != points || evaluations.len() != points {
        return Err(bad(format!(
            "a result of {} values for a curve of {points} frequencies",
            psd.len()
        )));
    }
    let converged = get("converged").as_bool().unwrap_or(true);
    Ok((psd, evaluations, converged))
}

/// The plan as JS (an array of `{part, id, key, params, options}`).
pub(crate) fn plan_to_js(items: &[Item]) -> JsValue {
    convert::to_js(items)
}
