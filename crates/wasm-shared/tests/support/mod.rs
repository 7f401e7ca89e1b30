//! Helpers shared by the browser modules' wasm-bindgen tests (included with `#[path]` from
//! each crate's `tests/web.rs`): JS objects in, properties and error keys out, canvases.
#![allow(dead_code)]

use js_sys::{Object, Reflect};
use wasm_bindgen::{JsCast, JsValue};

/// A JS object of `pairs`.
pub fn obj(pairs: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in pairs {
        Reflect::set(&o, &JsValue::from_str(k), v).unwrap();
    }
    o.into()
}

/// Property `k` of `o`.
pub fn get(o: &JsValue, k: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(k)).unwrap()
}

/// The `key` of a binding's error.
pub fn error_key(e: &JsValue) -> Option<String> {
    get(e, "key").as_string()
}

/// The message of a JS `Error`.
pub fn message(e: &JsValue) -> String {
    e.dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .unwrap_or_default()
}

/// Property `k` of `o` as a number (NaN when it is not one).
pub fn num(o: &JsValue, k: &str) -> f64 {
    get(o, k).as_f64().unwrap_or(f64::NAN)
}

/// The length of a JS array.
pub fn array_len(v: &JsValue) -> u32 {
    js_sys::Array::from(v).length()
}

/// The numbers of a JS array or `Float64Array`.
pub fn f64s(v: &JsValue) -> Vec<f64> {
    if let Some(a) = v.dyn_ref::<js_sys::Float64Array>() {
        return a.to_vec();
    }
    js_sys::Array::from(v)
        .iter()
        .map(|x| x.as_f64().unwrap_or(f64::NAN))
        .collect()
}

/// An 800 × 500 page canvas.
pub fn canvas() -> web_sys::HtmlCanvasElement {
    let doc = web_sys::window().unwrap().document().unwrap();
    let c: web_sys::HtmlCanvasElement = doc.create_element("canvas").unwrap().dyn_into().unwrap();
    c.set_width(800);
    c.set_height(500);
    c
}

/// An 800 × 500 offscreen canvas (a worker's).
pub fn off() -> web_sys::OffscreenCanvas {
    web_sys::OffscreenCanvas::new(800, 500).unwrap()
}

/// A stream of a vehicle mix `{preset, flow_per_hour, axles}`.
pub fn stream(preset: &str, flow: f64, axles: f64) -> JsValue {
    obj(&[
        ("preset", preset.into()),
        ("flow_per_hour", flow.into()),
        ("axles", axles.into()),
    ])
}
