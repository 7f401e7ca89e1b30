//! Binding tests in headless Chromium: a JS object in, a validated set or a named error out;
//! the explorer keeps its last good curve when an update is rejected.
#![cfg(target_arch = "wasm32")]

use groundvib_wasm::{defaults, validate, Explorer};
use js_sys::{Object, Reflect};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn obj(pairs: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in pairs {
        Reflect::set(&o, &JsValue::from_str(k), v).unwrap();
    }
    o.into()
}

fn get(o: &JsValue, k: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(k)).unwrap()
}

fn error_key(e: &JsValue) -> Option<String> {
    get(e, "key").as_string()
}

fn message(e: &JsValue) -> String {
    e.dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .unwrap_or_default()
}

fn canvas() -> web_sys::HtmlCanvasElement {
    let doc = web_sys::window().unwrap().document().unwrap();
    let c: web_sys::HtmlCanvasElement = doc.create_element("canvas").unwrap().dyn_into().unwrap();
    c.set_width(800);
    c.set_height(500);
    c
}

#[wasm_bindgen_test]
fn partial_object_is_completed_with_defaults() {
    let p = validate(obj(&[("v", 25.0.into())])).unwrap();
    assert_eq!(get(&p, "v").as_f64(), Some(25.0));
    assert_eq!(get(&p, "u0").as_f64(), Some(50.0));
    assert_eq!(get(&defaults(), "damping").as_f64(), Some(0.00146));
}

#[wasm_bindgen_test]
fn bad_keys_and_values_throw_errors_that_name_the_key() {
    for (k, v, want) in [
        ("speed", JsValue::from(3.0), "speed"),
        ("damping", JsValue::from(0.0), "damping"),
        ("v", JsValue::from_str("fast"), "v"),
        ("n", JsValue::from(5.0), "n"),
        ("a", JsValue::from(f64::NAN), "a"),
        ("rho", JsValue::NULL, "rho"),
    ] {
        let e = validate(obj(&[(k, v)])).unwrap_err();
        assert_eq!(error_key(&e).as_deref(), Some(want));
        assert!(message(&e).contains(want), "{}", message(&e));
    }
    assert!(validate(JsValue::from(3.0)).is_err());
}

#[wasm_bindgen_test]
fn explorer_draws_and_keeps_the_last_good_curve() {
    let mut ex = Explorer::new(canvas());
    let s = ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    let modes = js_sys::Array::from(&get(&s, "undamped_hz"));
    assert!((modes.get(0).as_f64().unwrap() - 1.594).abs() < 1e-3);
    let c0 = ex.curve();
    let psd0 = js_sys::Array::from(&get(&c0, "psd"));
    assert_eq!(psd0.length(), 512);
    // 2 Hz sample of the default axis is not on the grid; check a reference value instead
    let s2 = ex
        .update(
            obj(&[]),
            obj(&[
                ("fmin", 2.0.into()),
                ("fmax", 8.5.into()),
                ("points", 2.into()),
            ]),
        )
        .unwrap();
    assert!(get(&s2, "rms").as_f64().unwrap() > 0.0);
    let psd = js_sys::Array::from(&get(&ex.curve(), "psd"));
    assert!((psd.get(0).as_f64().unwrap() / 3.975666e-10 - 1.0).abs() < 1e-6);
    let before = js_sys::JSON::stringify(&ex.curve()).unwrap();
    let e = ex
        .update(obj(&[("xi2", (-1.0).into())]), JsValue::UNDEFINED)
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("xi2"));
    assert_eq!(js_sys::JSON::stringify(&ex.curve()).unwrap(), before);
    let e = ex
        .update(obj(&[]), obj(&[("quantity", "jerk".into())]))
        .unwrap_err();
    assert!(message(&e).contains("options"));
    // A misspelt option is refused, not ignored, and every error carries a key.
    let e = ex
        .update(obj(&[]), obj(&[("quantty", "velocity".into())]))
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("options"));
    assert!(message(&e).contains("quantty"), "{}", message(&e));
    let e = ex
        .update(obj(&[]), obj(&[("dpr", 9.0.into())]))
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("options.dpr"));
    // The bounds the page reads instead of repeating them.
    let l = groundvib_wasm::limits();
    assert_eq!(
        get(&l, "max_pins").as_f64(),
        Some(groundvib_wasm::MAX_PINS as f64)
    );
    assert_eq!(
        get(&get(&l, "dpr"), "max").as_f64(),
        Some(groundvib_wasm::DPR_MAX)
    );
    assert_eq!(get(&get(&l, "picked_hz"), "max").as_f64(), Some(1000.0));
    assert_eq!(get(&get(&l, "axis"), "points").as_f64(), Some(512.0));
    assert_eq!(get(&l, "welch_segment").as_f64(), Some(1024.0));
    assert_eq!(
        js_sys::Array::from(&get(&l, "chain_stages")).get(4),
        "halfspace"
    );
    // The crosshair finds the curve inside the plot area and nothing outside.
    ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    let p = ex.probe(400.0);
    assert!(get(&p, "frequency_hz").as_f64().unwrap() > 0.5);
    assert!(ex.probe(-10.0).is_null());
}

// ---- measured data --------------------------------------------------------------------------

use groundvib_engine::{Convention, Model, Params, Quantity};
use groundvib_wasm::{Measured, MeasuredReader};

const SPECTRA: &[u8] = include_bytes!("../../../tests/data/records/site_spectra.csv");

fn read(bytes: &[u8], chunk: usize) -> Result<Measured, JsValue> {
    let mut r = MeasuredReader::new();
    for c in bytes.chunks(chunk) {
        r.push(c)?;
    }
    r.finish()
}

fn num(o: &JsValue, k: &str) -> f64 {
    get(o, k).as_f64().unwrap_or(f64::NAN)
}

/// Three stations 20 m apart: noise, and copies delayed by 10 and 20 samples at 200 Hz.
fn records_csv() -> String {
    let n = 4096;
    let mut seed: u64 = 7;
    let x: Vec<f64> = (0..n)
        .map(|_| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect();
    let at = |i: usize, k: usize| x[(i + n - k) % n];
    let mut s = String::from("# synthetic\ntime (s),near 10m,mid 30m,far 50m\n");
    for i in 0..n {
        s += &format!(
            "{},{},{},{}\n",
            i as f64 / 200.0,
            at(i, 0),
            0.5 * at(i, 10),
            0.25 * at(i, 20)
        );
    }
    s
}

#[wasm_bindgen_test]
fn measured_records_are_read_in_any_chunks_and_analysed() {
    let csv = records_csv();
    let mut m = read(csv.as_bytes(), 777).unwrap();
    assert_eq!(m.guessed_kind(), "records");
    assert!(get(&m.info(), "kind").is_undefined());
    let info = m.set_kind("auto").unwrap();
    assert_eq!(get(&info, "kind").as_string().as_deref(), Some("records"));
    assert_eq!(num(&info, "sample_rate_hz"), 200.0);
    let suggested = get(&info, "suggested_distances");
    assert_eq!(
        js_sys::JSON::stringify(&suggested).unwrap(),
        "[10,30,50]".to_string()
    );
    // No distances yet: nothing to analyse.
    assert!(m.analyze(JsValue::UNDEFINED).is_err());
    m.set_distances(suggested).unwrap();
    let a = m
        .analyze(obj(&[("segment", 512.into()), ("overlap", 0.5.into())]))
        .unwrap();
    assert_eq!(num(&a, "segment"), 512.0);
    let pairs = js_sys::Array::from(&get(&a, "pairs"));
    assert_eq!(pairs.length(), 2);
    for p in pairs.iter() {
        let v = num(&p, "velocity_m_s");
        assert!((v / 400.0 - 1.0).abs() < 1e-3, "velocity {v}");
    }
    // Bad settings and distances name themselves and keep the handle usable.
    let e = m.analyze(obj(&[("segment", 4.into())])).unwrap_err();
    assert!(message(&e).contains("segment"), "{}", message(&e));
    let e = m.analyze(obj(&[("windw", "hann".into())])).unwrap_err();
    assert!(message(&e).contains("windw"), "{}", message(&e));
    let bad = js_sys::JSON::parse("[10, -3, 50]").unwrap();
    let e = m.set_distances(bad).unwrap_err();
    assert!(message(&e).contains("mid 30m"), "{}", message(&e));
    m.set_distances(js_sys::JSON::parse("[10, null, 50]").unwrap())
        .unwrap();
    let a = m.analyze(JsValue::UNDEFINED).unwrap();
    assert_eq!(js_sys::Array::from(&get(&a, "pairs")).length(), 1);
    m.draw_records(&canvas(), 1.0).unwrap();
    m.draw_correlation(&canvas(), 2.0).unwrap();
    m.draw_coherence(&canvas(), 1.0).unwrap();
    // The overlay adds the stations and the model at their distances to the legend.
    let mut ex = Explorer::new(canvas());
    assert_eq!(ex.set_measured(&m), 2);
    let s = ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    let legend = js_sys::Array::from(&get(&s, "legend"));
    assert_eq!(legend.length(), 5, "model + 2 × (measured, prediction)");
    ex.clear_measured();
    let s = ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert_eq!(js_sys::Array::from(&get(&s, "legend")).length(), 0);
}

#[wasm_bindgen_test]
fn measured_spectra_fit_v_r_and_damping() {
    let mut m = read(SPECTRA, 100).unwrap();
    assert_eq!(m.guessed_kind(), "spectra");
    let info = m.set_kind("spectra").unwrap();
    m.set_distances(get(&info, "suggested_distances")).unwrap();
    assert!(
        m.analyze(JsValue::UNDEFINED).is_err(),
        "no analysis of spectra"
    );
    let start = obj(&[("v_r", 240.0.into()), ("damping", 0.003.into())]);
    let r = m.fit(start, obj(&[("spreading", "line".into())])).unwrap();
    let est = js_sys::Array::from(&get(&r, "estimates"));
    let value = |i: u32| num(&est.get(i), "value");
    assert!((value(0) / 180.38 - 1.0).abs() < 2e-3, "v_r {}", value(0));
    assert!(
        (value(1) / 0.00146 - 1.0).abs() < 2e-3,
        "damping {}",
        value(1)
    );
    // Overlaid in another quantity and convention, the measured spectra (the model's own
    // values at 18 and 118 m) lie on the model at their distances.
    let mut ex = Explorer::new(canvas());
    assert_eq!(ex.set_measured(&m), 2);
    ex.update(
        obj(&[]),
        obj(&[
            ("quantity", "velocity".into()),
            ("spectrum", "two-sided-rad".into()),
        ]),
    )
    .unwrap();
    let curves = js_sys::Array::from(&ex.overlay_curves());
    assert_eq!(curves.length(), 4);
    let mut checked = 0;
    for c in curves.iter() {
        if get(&c, "role").as_string().as_deref() != Some("measured") {
            continue;
        }
        let d = num(&c, "distance_m");
        let model = Model::new(&Params::paper().with("a", d).unwrap());
        let f = js_sys::Array::from(&get(&c, "frequency_hz"));
        let g = js_sys::Array::from(&get(&c, "psd"));
        assert_eq!(f.length(), 40);
        for (x, y) in f.iter().zip(g.iter()) {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            let want = model.psd_at(x, Quantity::Velocity, Convention::TwoSidedRad);
            assert!(
                (y / want - 1.0).abs() < 1e-9,
                "{d} m, {x} Hz: {y} vs {want}"
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 80);
    let e = m
        .fit(JsValue::UNDEFINED, obj(&[("spreading", "plane".into())]))
        .unwrap_err();
    assert!(message(&e).contains("plane"));
    let e = m
        .fit(obj(&[("v_r", (-1.0).into())]), JsValue::UNDEFINED)
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("v_r"));
    // Read as records, the same file fails at a named line and column, and can be re-read.
    let e = m.set_kind("records").unwrap_err();
    assert!(num(&e, "line") > 0.0 && num(&e, "column") >= 1.0);
    m.set_kind("spectra").unwrap();
}

#[wasm_bindgen_test]
fn bad_files_throw_errors_with_line_and_column() {
    let e = read(b"# c\ntime,a\n0,1\n0.01,x2\n", 5).err().unwrap();
    assert_eq!(num(&e, "line"), 4.0);
    assert_eq!(num(&e, "column"), 2.0);
    assert!(
        message(&e).starts_with("line 4, column 2: "),
        "{}",
        message(&e)
    );
    let e = read(b"", 5).err().unwrap();
    assert_eq!(num(&e, "column"), 0.0);
    // The reader refuses to be used after finishing.
    let mut r = MeasuredReader::new();
    r.push(b"t,a\n0,1\n").unwrap();
    assert!(r.finish().is_ok());
    assert!(r.push(b"1,2\n").is_err());
    assert!(r.finish().is_err());
}

fn array_len(v: &JsValue) -> u32 {
    js_sys::Array::from(v).length()
}

#[wasm_bindgen_test]
fn pins_are_limited_named_by_difference_and_cleared() {
    let mut ex = Explorer::new(canvas());
    assert!(ex.pin().is_err(), "nothing to pin before the first curve");
    ex.update(obj(&[("v", 30.0.into())]), JsValue::UNDEFINED)
        .unwrap();
    assert_eq!(ex.pin().unwrap(), 1);
    let s = ex
        .update(
            obj(&[("v", 20.0.into()), ("damping", 0.003.into())]),
            JsValue::UNDEFINED,
        )
        .unwrap();
    let legend = js_sys::Array::from(&get(&s, "legend"));
    assert_eq!(legend.length(), 2);
    let pin = legend.get(1);
    assert_eq!(get(&pin, "role").as_string().unwrap(), "pin");
    assert_eq!(
        get(&pin, "label").as_string().unwrap(),
        "pin 1: v = 30 m/s, D = 0.00146 s"
    );
    assert_eq!(get(&pin, "style").as_string().unwrap(), "dashed");
    // switching the quantity recomputes the pin in the new unit
    let s = ex
        .update(obj(&[]), obj(&[("quantity", "velocity".into())]))
        .unwrap();
    assert_eq!(array_len(&get(&s, "legend")), 2);
    for _ in 1..groundvib_wasm::MAX_PINS {
        ex.pin().unwrap();
    }
    let e = ex.pin().unwrap_err();
    assert!(message(&e).contains("at most 6"), "{}", message(&e));
    ex.clear_pins();
    assert_eq!(ex.pin_count(), 0);
    let s = ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert_eq!(array_len(&get(&s, "legend")), 0);
}

#[wasm_bindgen_test]
fn bands_add_up_and_criteria_are_compared() {
    let mut ex = Explorer::new(canvas());
    ex.update(obj(&[]), obj(&[("spectrum", "two-sided-rad".into())]))
        .unwrap();
    let ids = js_sys::Array::of2(&"fta-cat1".into(), &"vc-a".into());
    let b = ex.draw_bands(canvas(), canvas(), ids).unwrap();
    let rows = js_sys::Array::from(&get(&b, "rows"));
    assert!(rows.length() >= 15);
    let sum: f64 = rows
        .iter()
        .map(|r| get(&r, "acceleration_rms").as_f64().unwrap().powi(2))
        .sum();
    let total = get(&b, "covered_acceleration_rms").as_f64().unwrap();
    assert!((sum.sqrt() / total - 1.0).abs() < 1e-9);
    let crit = js_sys::Array::from(&get(&b, "criteria"));
    assert_eq!(crit.length(), 2);
    let overall = get(&b, "overall_vdb").as_f64().unwrap();
    let cat1 = crit.get(0);
    assert!((get(&cat1, "margin_db").as_f64().unwrap() - (overall - 65.0)).abs() < 1e-9);
    assert!(get(&crit.get(1), "at_hz").as_f64().is_some());
    assert!(array_len(&groundvib_wasm::criteria()) >= 16);
    let classes = groundvib_wasm::road_classes();
    assert_eq!(array_len(&classes), 8);
}

#[wasm_bindgen_test]
fn chain_and_integrand_draw_and_reject_bad_frequencies() {
    let mut ex = Explorer::new(canvas());
    assert!(ex.draw_integrand(canvas(), 8.0).is_err(), "no curve yet");
    ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    let list = js_sys::Array::new();
    for _ in 0..5 {
        list.push(&canvas());
    }
    let c = ex.draw_chain(list, 8.0).unwrap();
    assert_eq!(array_len(&get(&c, "stages")), 5);
    assert!(ex.draw_chain(js_sys::Array::new(), 8.0).is_err());
    let r = ex.draw_integrand(canvas(), 8.0).unwrap();
    assert!(get(&r, "aria").as_string().unwrap().contains("f = 8 Hz"));
    assert!(get(&r, "sentence")
        .as_string()
        .unwrap()
        .contains("Ω/(1 ± v/v_R)"));
    for bad in [0.0, -1.0, f64::NAN, 1e9] {
        assert!(ex.draw_integrand(canvas(), bad).is_err(), "{bad}");
    }
}

#[wasm_bindgen_test]
fn records_are_synthesised_and_exported() {
    let mut ex = Explorer::new(canvas());
    ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert!(ex.record_csv().is_none());
    let r = ex.synthesize(3.0, 10.0, 128.0, canvas()).unwrap();
    assert_eq!(get(&r, "samples").as_f64(), Some(1280.0));
    assert_eq!(
        get(&r, "cut").as_bool(),
        Some(true),
        "100 Hz curve above 64 Hz Nyquist"
    );
    let csv = ex.record_csv().unwrap();
    assert_eq!(csv.lines().count(), 1281);
    assert!(csv.starts_with("time_s,acceleration [m/s^2]\n"));
    let w = ex.record_wav().unwrap();
    let bytes = js_sys::Uint8Array::new(&get(&w, "bytes")).to_vec();
    assert_eq!(&bytes[..4], b"RIFF");
    assert!(get(&w, "scale").as_f64().unwrap() > 0.0);
    // the Welch PSD joins the plot's legend; hidden on request
    let s = ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert_eq!(array_len(&get(&s, "legend")), 2);
    ex.set_record_overlay(false);
    let s = ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert_eq!(array_len(&get(&s, "legend")), 0);
    // odd sample counts are rounded up to even; bad inputs are errors
    let r = ex.synthesize(1.0, 1.0, 33.0, canvas()).unwrap();
    assert_eq!(get(&r, "samples").as_f64(), Some(34.0));
    for (seed, d, fs) in [
        (-1.0, 1.0, 64.0),
        (1.5, 1.0, 64.0),
        (1.0, 0.0, 64.0),
        (1.0, 1e6, 1e4),
    ] {
        assert!(
            ex.synthesize(seed, d, fs, canvas()).is_err(),
            "{seed} {d} {fs}"
        );
    }
}

#[wasm_bindgen_test]
fn pins_from_parameters_round_trip_and_draw_on_another_canvas() {
    let mut ex = Explorer::new(canvas());
    // drawing elsewhere needs a curve first
    assert!(ex.draw_on(&canvas(), 1.0).is_err());
    ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert_eq!(
        ex.pin_params(obj(&[("v", 20.0.into())]), JsValue::UNDEFINED)
            .unwrap(),
        1
    );
    assert_eq!(
        ex.pin_params(
            obj(&[("a", 40.0.into()), ("v", 12.0.into())]),
            JsValue::UNDEFINED
        )
        .unwrap(),
        2
    );
    let e = ex
        .pin_params(obj(&[("speed", 3.0.into())]), JsValue::UNDEFINED)
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("speed"));
    let pins = js_sys::Array::from(&ex.pinned_params());
    assert_eq!(pins.length(), 2);
    assert_eq!(get(&pins.get(0), "v").as_f64(), Some(20.0));
    assert_eq!(get(&pins.get(1), "a").as_f64(), Some(40.0));
    assert_eq!(get(&pins.get(1), "u0").as_f64(), Some(50.0));
    let s = ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert_eq!(array_len(&get(&s, "legend")), 3);
    // a 2× copy of the plot on another canvas
    let big = canvas();
    big.set_width(1600);
    big.set_height(1000);
    ex.draw_on(&big, 2.0).unwrap();
    assert!(ex.draw_on(&big, 0.0).is_err());
    assert!(ex.draw_on(&big, f64::NAN).is_err());
    while ex.pin_count() < groundvib_wasm::MAX_PINS {
        ex.pin_params(obj(&[]), JsValue::UNDEFINED).unwrap();
    }
    assert!(
        ex.pin_params(obj(&[]), JsValue::UNDEFINED).is_err(),
        "at most MAX_PINS"
    );
}

// ---- railway mode -----------------------------------------------------------------------------

fn rail(pairs: &[(&str, JsValue)]) -> JsValue {
    obj(&[("railway", obj(pairs))])
}

#[wasm_bindgen_test]
fn railway_mode_draws_train_lines_and_names_bad_fields() {
    let mut ex = Explorer::new(canvas());
    let road = ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert_eq!(get(&road, "mode").as_string().as_deref(), Some("road"));
    assert!(get(&road, "track_label").is_undefined());
    let road_curve = js_sys::JSON::stringify(&ex.curve()).unwrap();
    let s = ex
        .update(obj(&[]), rail(&[("track", "fra4".into())]))
        .unwrap();
    assert_eq!(get(&s, "mode").as_string().as_deref(), Some("rail"));
    assert!(get(&s, "track_label")
        .as_string()
        .unwrap()
        .contains("FRA class 4"));
    // v = 30 m/s, 25 m cars: lines every 1.2 Hz
    assert!((get(&s, "line_spacing_hz").as_f64().unwrap() - 1.2).abs() < 1e-12);
    // the default railway: 8 cars of 25 m
    assert_eq!(get(&s, "train_length_m").as_f64(), Some(200.0));
    let rail_curve = js_sys::JSON::stringify(&ex.curve()).unwrap();
    assert_ne!(rail_curve, road_curve);
    // too many trains per hour for the speed and the train length: named, curve kept
    let e = ex
        .update(
            obj(&[]),
            rail(&[("cars", 100.0.into()), ("trains_per_hour", 60.0.into())]),
        )
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("railway.trains_per_hour"));
    assert!(
        message(&e).contains("too many trains per hour"),
        "{}",
        message(&e)
    );
    assert_eq!(js_sys::JSON::stringify(&ex.curve()).unwrap(), rail_curve);
    for (field, value, key) in [
        ("track", JsValue::from("fra9"), "railway.track"),
        ("cars", 2.5.into(), "railway.cars"),
        ("car_m", "long".into(), "railway.car_m"),
        ("wheelset_ratio", (-1.0).into(), "railway.wheelset_ratio"),
        ("bogie_m", 24.0.into(), "railway.bogie_m"),
        ("speed", 1.0.into(), "railway"),
    ] {
        let e = ex.update(obj(&[]), rail(&[(field, value)])).unwrap_err();
        assert_eq!(error_key(&e).as_deref(), Some(key), "{}", message(&e));
        assert!(message(&e).contains("railway."), "{}", message(&e));
    }
    // pins keep their mode: a road pin drawn beside the railway curve
    ex.pin_params(obj(&[]), JsValue::UNDEFINED).unwrap();
    let s = ex.update(obj(&[]), rail(&[])).unwrap();
    let legend = js_sys::Array::from(&get(&s, "legend"));
    let label = get(&legend.get(1), "label").as_string().unwrap();
    assert!(label.contains("road"), "{label}");
    let railways = js_sys::Array::from(&ex.pinned_railways());
    assert!(railways.get(0).is_null());
    // the presets
    let p = groundvib_wasm::presets();
    let list = js_sys::Array::from(&get(&p, "presets"));
    assert!(list.length() >= 6);
    let classes = js_sys::Array::from(&get(&p, "track_classes"));
    assert_eq!(classes.length(), 8);
    assert_eq!(get(&get(&p, "manchester"), "car_m").as_f64(), Some(25.0));
}

// ---- legible plots --------------------------------------------------------------------------

fn strings(v: &JsValue) -> Vec<String> {
    js_sys::Array::from(v)
        .iter()
        .filter_map(|x| x.as_string())
        .collect()
}

/// The axes of a drawn plot have at least two numbered ticks each, written without `e`
/// notation, and every text box inside the canvas and apart from the others.
fn assert_legible(axes: &JsValue, what: &str) {
    let (x, y) = (
        strings(&get(axes, "x_ticks")),
        strings(&get(axes, "y_ticks")),
    );
    assert!(x.len() >= 2 && y.len() >= 2, "{what}: {x:?} {y:?}");
    for t in x.iter().chain(&y) {
        assert!(!t.contains('e'), "{what}: tick {t}");
    }
    assert_eq!(get(axes, "legible").as_bool(), Some(true), "{what}");
}

#[wasm_bindgen_test]
fn integrand_labels_do_not_overlap_and_every_axis_is_numbered() {
    let mut ex = Explorer::new(canvas());
    ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    for f in [1.9, 8.0, 20.0] {
        let r = ex.draw_integrand(canvas(), f).unwrap();
        assert_legible(&get(&r, "axes"), &format!("integrand at {f} Hz"));
        let boxes: Vec<[f64; 4]> = js_sys::Array::from(&get(&r, "label_boxes"))
            .iter()
            .map(|b| ["x0", "y0", "x1", "y1"].map(|k| num(&b, k)))
            .collect();
        // at 1.9 Hz the (+Ω1 − ω)/v line meets the +ω/v_R peak: both labels drawn, apart
        let texts: Vec<String> = js_sys::Array::from(&get(&r, "label_boxes"))
            .iter()
            .filter_map(|b| get(&b, "text").as_string())
            .collect();
        if f == 1.9 {
            assert!(texts.iter().any(|t| t == "(+Ω1 − ω)/v"), "{texts:?}");
            assert!(texts.iter().any(|t| t == "+ω/v_R"), "{texts:?}");
        }
        assert!(boxes.len() >= 3, "{f} Hz: {texts:?}");
        for (i, a) in boxes.iter().enumerate() {
            assert!(
                a[0] >= 0.0 && a[1] >= 0.0 && a[2] <= 800.0 && a[3] <= 500.0,
                "{f} Hz: {a:?}"
            );
            for b in &boxes[i + 1..] {
                let apart = a[2] <= b[0] || b[2] <= a[0] || a[3] <= b[1] || b[3] <= a[1];
                assert!(apart, "{f} Hz: {a:?} meets {b:?}");
            }
        }
    }
}

#[wasm_bindgen_test]
fn chain_stages_have_numbered_axes_and_cut_curves_below_the_axis() {
    let mut ex = Explorer::new(canvas());
    // a = 40 m: the half-space response falls below the plotted range at high frequency
    ex.update(obj(&[("a", 40.0.into())]), JsValue::UNDEFINED)
        .unwrap();
    let list = js_sys::Array::new();
    for _ in 0..5 {
        list.push(&canvas());
    }
    let c = ex.draw_chain(list, 8.0).unwrap();
    let stages = js_sys::Array::from(&get(&c, "stages"));
    for st in stages.iter() {
        let id = get(&st, "id").as_string().unwrap();
        assert_legible(&get(&st, "axes"), &id);
    }
    let half = get(&stages.get(4), "axes");
    let clipped = get(&half, "clipped").as_string().unwrap_or_default();
    assert!(clipped.starts_with("below 10⁻"), "{clipped}");
    // the road stage is a straight line well inside its axis: nothing cut
    let road = get(&stages.get(0), "axes");
    assert!(
        get(&road, "clipped").as_string().is_none(),
        "{:?} {:?}",
        get(&road, "clipped"),
        get(&road, "y_range")
    );
}

#[wasm_bindgen_test]
fn the_crosshair_reads_db_in_db_mode() {
    let mut ex = Explorer::new(canvas());
    ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    let p = ex.probe(400.0);
    assert_eq!(get(&p, "db").as_bool(), Some(false));
    assert_eq!(num(&p, "shown"), num(&p, "psd"));
    ex.update(obj(&[]), obj(&[("db", true.into())])).unwrap();
    let p = ex.probe(400.0);
    assert_eq!(get(&p, "db").as_bool(), Some(true));
    let (psd, shown) = (num(&p, "psd"), num(&p, "shown"));
    assert!(psd > 0.0);
    assert!(
        (shown - 10.0 * psd.log10()).abs() < 1e-9,
        "{shown} vs {psd}"
    );
    assert!(shown < -50.0, "{shown} dB re 1 (m/s²)²/Hz");
}

#[wasm_bindgen_test]
fn criteria_carry_a_group_and_fta_curves_are_not_called_iso() {
    let list = js_sys::Array::from(&groundvib_wasm::criteria());
    let mut groups: Vec<String> = Vec::new();
    for c in list.iter() {
        let group = get(&c, "group").as_string().unwrap();
        let label = get(&c, "label").as_string().unwrap();
        let source = get(&c, "source").as_string().unwrap();
        assert!(!group.is_empty());
        if source.contains("Table 6-8") {
            assert!(!label.contains("ISO"), "{label}");
        }
        if groups.last() != Some(&group) {
            assert!(!groups.contains(&group), "group {group} is split");
            groups.push(group);
        }
    }
    assert_eq!(groups.len(), 3, "{groups:?}");
    let w = list
        .iter()
        .find(|c| get(c, "id").as_string().as_deref() == Some("fta-workshop"))
        .unwrap();
    assert_eq!(
        get(&w, "label").as_string().unwrap(),
        "Workshop (FTA 2018 Table 6-8), 90 VdB"
    );
}

#[wasm_bindgen_test]
fn band_legend_stands_outside_the_plot_and_distance_axes_are_numbered() {
    let mut ex = Explorer::new(canvas());
    ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    let ids = js_sys::Array::new();
    for id in [
        "iso-perception",
        "fta-workshop",
        "fta-residential-night",
        "vc-a",
    ] {
        ids.push(&id.into());
    }
    let b = ex.draw_bands(canvas(), canvas(), ids).unwrap();
    for k in ["axes_acceleration", "axes_velocity"] {
        let axes = get(&b, k);
        assert_legible(&axes, k);
        assert_eq!(get(&axes, "legend_outside").as_bool(), Some(true), "{k}");
    }
    let d = ex.draw_distance(canvas()).unwrap();
    assert_legible(&get(&d, "axes"), "distance");
}

#[wasm_bindgen_test]
fn time_stats_name_a_bad_duration_and_never_panic() {
    let mut ex = Explorer::new(canvas());
    // no curve yet
    assert_eq!(
        error_key(&ex.time_stats(60.0, canvas()).unwrap_err()).as_deref(),
        Some("state")
    );
    ex.update(obj(&[]), obj(&[("quantity", "velocity".into())]))
        .unwrap();
    let s = ex.time_stats(60.0, canvas()).unwrap();
    let (m0, rms) = (
        get(&get(&s, "moments"), "m0").as_f64().unwrap(),
        get(&s, "rms").as_f64().unwrap(),
    );
    assert!((m0.sqrt() / rms - 1.0).abs() < 1e-12);
    assert!(
        get(&s, "expected_abs_max").as_f64().unwrap() > get(&s, "expected_max").as_f64().unwrap()
    );
    let ppv = get(&s, "ppv");
    assert_eq!(array_len(&get(&ppv, "lines")), 3);
    for bad in [f64::NAN, -1.0, 0.0, f64::INFINITY, 1e-6] {
        let e = ex.time_stats(bad, canvas()).unwrap_err();
        assert_eq!(
            error_key(&e).as_deref(),
            Some("duration_s"),
            "{bad}: {}",
            message(&e)
        );
        assert!(message(&e).contains("duration"), "{}", message(&e));
    }
    // the summary's content, and a bad criterion named
    let r = ex
        .report(js_sys::Array::of1(&"fta-cat1".into()), 60.0)
        .unwrap();
    assert_eq!(array_len(&get(&r, "criteria")), 1);
    let e = ex
        .report(js_sys::Array::of1(&"nope".into()), 60.0)
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("criteria"));
    let e = ex.report(js_sys::Array::new(), f64::NAN).unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("duration_s"));
}

#[wasm_bindgen_test]
fn solve_criterion_answers_and_names_bad_requests() {
    use groundvib_wasm::solve_criterion;
    let req = |pairs: &[(&str, JsValue)]| {
        let mut all = vec![
            ("criterion", JsValue::from("vc-e")),
            ("variable", JsValue::from("distance")),
            (
                "band",
                js_sys::Array::of2(&0.5.into(), &100.0.into()).into(),
            ),
        ];
        all.extend(pairs.iter().cloned());
        obj(&all)
    };
    // dense traffic (u0 = 5 m) against VC-E: about 31 m (as `groundvib solve`)
    let r = solve_criterion(obj(&[("u0", 5.0.into())]), JsValue::NULL, req(&[])).unwrap();
    assert_eq!(get(&r, "status").as_string().as_deref(), Some("solved"));
    assert!((get(&r, "value").as_f64().unwrap() / 30.917 - 1.0).abs() < 1e-3);
    let r = solve_criterion(obj(&[]), JsValue::NULL, req(&[])).unwrap();
    assert_eq!(
        get(&r, "status").as_string().as_deref(),
        Some("met_everywhere")
    );
    let r = solve_criterion(obj(&[("u0", 5.0.into())]), JsValue::NULL, req(&[])).unwrap();
    assert_eq!(get(&r, "key").as_string().as_deref(), Some("a"));
    assert!(get(&r, "margin_db").as_f64().unwrap().abs() < 0.05);
    for (pairs, key) in [
        (vec![("criterion", JsValue::from("nope"))], "criterion"),
        (vec![("variable", JsValue::from("mass"))], "variable"),
        (
            vec![("band", js_sys::Array::of2(&10.0.into(), &1.0.into()).into())],
            "band",
        ),
        (
            vec![
                ("variable", JsValue::from("flow")),
                ("axles", JsValue::from(0.5)),
            ],
            "axles",
        ),
        (
            vec![(
                "bracket",
                js_sys::Array::of2(&(-1.0).into(), &5.0.into()).into(),
            )],
            "bracket",
        ),
    ] {
        let e = solve_criterion(obj(&[]), JsValue::NULL, req(&pairs)).unwrap_err();
        assert_eq!(error_key(&e).as_deref(), Some(key), "{}", message(&e));
    }
    let e = solve_criterion(obj(&[("v", (-3.0).into())]), JsValue::NULL, req(&[])).unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("v"));
    let e = solve_criterion(obj(&[]), JsValue::NULL, JsValue::from(3)).unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("request"));
}

/// A band request with one range `vary`.
fn band_request(vary: JsValue, samples: f64) -> JsValue {
    obj(&[
        ("vary", js_sys::Array::of1(&vary).into()),
        ("samples", samples.into()),
        ("seed", 3.0.into()),
        ("quantity", "velocity".into()),
        (
            "band",
            js_sys::Array::of2(&0.5.into(), &100.0.into()).into(),
        ),
        ("points", 12.0.into()),
    ])
}

#[wasm_bindgen_test]
fn uncertainty_binding_answers_and_names_bad_ranges() {
    use groundvib_wasm::{sensitivities, simulate_batch, uncertainty_band};
    // the elasticities: S_y0's is 0.5
    let req = obj(&[
        ("quantity", "velocity".into()),
        (
            "band",
            js_sys::Array::of2(&0.5.into(), &100.0.into()).into(),
        ),
    ]);
    let r = sensitivities(obj(&[]), JsValue::NULL, req).unwrap();
    let list: js_sys::Array = get(&r, "elasticities").into();
    let s_y0 = list
        .iter()
        .find(|e| get(e, "key").as_string().as_deref() == Some("s_y0"))
        .unwrap();
    assert!((get(&s_y0, "value").as_f64().unwrap() - 0.5).abs() < 1e-9);
    // LO = HI = the drawn value (the paper's damping): the band is the curve
    let fixed = obj(&[
        ("key", "damping".into()),
        ("lo", 0.00146.into()),
        ("hi", 0.00146.into()),
    ]);
    let b = uncertainty_band(obj(&[]), JsValue::NULL, band_request(fixed, 4.0)).unwrap();
    let p50: js_sys::Array = get(&b, "p50").into();
    let curve: js_sys::Array = get(&b, "curve").into();
    for (x, c) in p50.iter().zip(curve.iter()) {
        assert!((x.as_f64().unwrap() / c.as_f64().unwrap() - 1.0).abs() < 1e-12);
    }
    // bad ranges name the key, never panic
    for (vary, key) in [
        (
            obj(&[
                ("key", "nope".into()),
                ("lo", 1.0.into()),
                ("hi", 2.0.into()),
            ]),
            "vary.nope",
        ),
        (
            obj(&[
                ("key", "v".into()),
                ("lo", 30.0.into()),
                ("hi", 20.0.into()),
            ]),
            "vary.v",
        ),
        (
            obj(&[
                ("key", "damping".into()),
                ("lo", (-1.0).into()),
                ("hi", 0.1.into()),
            ]),
            "vary.damping",
        ),
        (
            obj(&[
                ("key", "v".into()),
                ("lo", f64::NAN.into()),
                ("hi", 20.0.into()),
            ]),
            "vary.v",
        ),
    ] {
        let e = uncertainty_band(obj(&[]), JsValue::NULL, band_request(vary, 4.0)).unwrap_err();
        assert_eq!(error_key(&e).as_deref(), Some(key), "{}", message(&e));
    }
    let ok = obj(&[
        ("key", "v".into()),
        ("lo", 20.0.into()),
        ("hi", 30.0.into()),
    ]);
    let e = uncertainty_band(obj(&[]), JsValue::NULL, band_request(ok, 1.0)).unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("samples"));
    let e = uncertainty_band(obj(&[]), JsValue::NULL, JsValue::from(3)).unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("request"));
    // the simulation: a batch, and its bad inputs
    let sim = |pairs: &[(&str, JsValue)]| {
        let mut all = vec![("first", JsValue::from(0.0)), ("count", JsValue::from(1.0))];
        all.extend(pairs.iter().cloned());
        obj(&all)
    };
    let r = simulate_batch(obj(&[]), JsValue::NULL, sim(&[("length_m", 256.0.into())])).unwrap();
    assert_eq!(get(&r, "count").as_f64(), Some(1.0));
    for (pairs, key) in [
        (vec![("length_m", JsValue::from(1.0))], "length_m"),
        (vec![("count", JsValue::from(0.0))], "realisations"),
    ] {
        let e = simulate_batch(obj(&[]), JsValue::NULL, sim(&pairs)).unwrap_err();
        assert_eq!(error_key(&e).as_deref(), Some(key), "{}", message(&e));
    }
    let e = simulate_batch(obj(&[]), obj(&[]), sim(&[])).unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("railway"));
}
