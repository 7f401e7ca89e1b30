//! Binding tests of the core module in headless Chromium: a JS object in, a validated set or a
//! named error out; the last good drawing stays when a scene is rejected; the compute-only
//! surface of the workers (a block of a curve equals the same block of the whole curve;
//! plan + compute + draw draws what render draws). The binding is stateless over its scene:
//! `Explorer` below is the tests' own page, keeping a scene and the last layout as
//! web/core/backend.js does, so that each test reads as the page's calls.
#![cfg(target_arch = "wasm32")]

use groundvib_wasm::{compute_curve, defaults, validate};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

#[path = "../../wasm-shared/tests/support/mod.rs"]
mod support;
use support::*;

wasm_bindgen_test_configure!(run_in_browser);

#[path = "page/mod.rs"]
mod page;
use page::Explorer;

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
    // the simulation's settings: the engine's ring and realisations, the page's defaults
    let sim = get(&l, "simulation");
    assert_eq!(get(&get(&sim, "length_m"), "min").as_f64(), Some(64.0));
    assert_eq!(
        get(&get(&sim, "length_m"), "default").as_f64(),
        Some(1024.0)
    );
    assert_eq!(get(&get(&sim, "f_max_hz"), "default").as_f64(), Some(30.0));
    assert_eq!(
        get(&get(&sim, "realisations"), "max").as_f64(),
        Some(4096.0)
    );
    // The crosshair finds the curve inside the plot area and nothing outside.
    ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    let p = ex.probe(400.0);
    assert!(get(&p, "frequency_hz").as_f64().unwrap() > 0.5);
    assert!(ex.probe(-10.0).is_null());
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
fn criteria_and_road_classes_are_listed() {
    assert!(array_len(&groundvib_wasm::criteria()) >= 16);
    assert_eq!(array_len(&groundvib_wasm::road_classes()), 8);
    let d = groundvib_wasm::measured_defaults();
    assert_eq!(get(&get(&d, "analysis"), "overlap").as_f64(), Some(0.5));
    assert_eq!(
        get(&get(&d, "fit"), "spreading").as_string().as_deref(),
        Some("line")
    );
}

// ---- the compute-only surface of the workers ------------------------------------------------

fn u32s(v: &JsValue) -> Vec<u32> {
    v.dyn_ref::<js_sys::Uint32Array>().unwrap().to_vec()
}

/// The blocks `cuts` (ascending, from 0 to `points`) of a curve put side by side.
fn by_blocks(params: &JsValue, options: &JsValue, cuts: &[usize]) -> (Vec<f64>, Vec<u32>) {
    let (mut psd, mut evals) = (Vec::new(), Vec::new());
    for w in cuts.windows(2) {
        let b = compute_curve(params.clone(), options.clone(), w[0], w[1]).unwrap();
        assert_eq!(num(&b, "from") as usize, w[0]);
        assert_eq!(num(&b, "to") as usize, w[1]);
        psd.extend(f64s(&get(&b, "psd")));
        evals.extend(u32s(&get(&b, "evaluations")));
    }
    (psd, evals)
}

#[wasm_bindgen_test]
fn a_block_of_the_curve_equals_the_same_block_of_the_whole_curve() {
    let road = obj(&[("points", 97.into()), ("quantity", "velocity".into())]);
    let railway = obj(&[
        ("points", 97.into()),
        ("railway", obj(&[("track", "fra4".into())])),
    ]);
    let receiver = obj(&[("points", 40.into()), ("a_m", 80.0.into())]);
    for (what, options) in [("road", road), ("railway", railway), ("receiver", receiver)] {
        let params = obj(&[("v", 27.0.into())]);
        let n = num(&options, "points") as usize;
        let whole = compute_curve(params.clone(), options.clone(), 0, n).unwrap();
        let (psd, evals) = (f64s(&get(&whole, "psd")), u32s(&get(&whole, "evaluations")));
        assert_eq!(psd.len(), n);
        assert!(psd.iter().all(|y| *y > 0.0), "{what}");
        assert!(evals.iter().all(|e| *e > 0), "{what}");
        for cuts in [
            vec![0, n / 2, n],
            vec![0, 1, 2, n - 1, n],
            vec![0, 13, 14, n - 10, n - 9, n],
            (0..=n).collect::<Vec<_>>(),
        ] {
            let (p, e) = by_blocks(&params, &options, &cuts);
            // bit for bit: the same arithmetic at every frequency (a railway cell reads its
            // neighbours, which each block computes too)
            assert_eq!(p, psd, "{what} {cuts:?}");
            assert_eq!(e, evals, "{what} {cuts:?}");
        }
    }
    // the whole curve is the explorer's, at the explorer's axis
    let mut ex = Explorer::new(canvas());
    ex.update(
        obj(&[("v", 27.0.into())]),
        obj(&[("quantity", "velocity".into())]),
    )
    .unwrap();
    let whole = compute_curve(
        obj(&[("v", 27.0.into())]),
        obj(&[("quantity", "velocity".into())]),
        0,
        512,
    )
    .unwrap();
    assert_eq!(f64s(&get(&whole, "psd")), f64s(&get(&ex.curve(), "psd")));
    // a block outside the grid, or empty, names the range; bad input names its key
    for (from, to) in [(0, 0), (10, 5), (0, 513)] {
        let e = compute_curve(obj(&[]), JsValue::UNDEFINED, from, to).unwrap_err();
        assert_eq!(error_key(&e).as_deref(), Some("range"), "{from}..{to}");
    }
    let e = compute_curve(obj(&[("v", (-1.0).into())]), JsValue::UNDEFINED, 0, 10).unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("v"));
    let e = compute_curve(obj(&[]), obj(&[("a_m", "far".into())]), 0, 10).unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("options.a_m"));
    let e = compute_curve(
        obj(&[]),
        obj(&[("railway", obj(&[("cars", 2.5.into())]))]),
        0,
        10,
    )
    .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("railway.cars"));
}

/// Compute a plan's items in blocks (as the pool does, two workers) and return the results.
fn compute_plan(plan: &JsValue) -> js_sys::Array {
    let out = js_sys::Array::new();
    for it in js_sys::Array::from(plan).iter() {
        let (params, options) = (get(&it, "params"), get(&it, "options"));
        let n = num(&options, "points") as usize;
        let (psd, evals) = by_blocks(&params, &options, &[0, n / 3, n]);
        let r = obj(&[
            ("part", get(&it, "part")),
            ("id", get(&it, "id")),
            ("psd", js_sys::Float64Array::from(psd.as_slice()).into()),
            (
                "evaluations",
                js_sys::Uint32Array::from(evals.as_slice()).into(),
            ),
            ("converged", true.into()),
        ]);
        out.push(&r);
    }
    out
}

#[wasm_bindgen_test]
fn plan_compute_and_show_draw_what_update_draws() {
    let options = obj(&[("quantity", "velocity".into())]);
    let params = obj(&[("v", 22.0.into())]);
    // the same pins and receivers on both explorers
    let setup = |ex: &mut Explorer| {
        ex.pin_params(obj(&[("v", 35.0.into())]), JsValue::UNDEFINED)
            .unwrap();
        ex.set_receivers(vec![60.0, 120.0]).unwrap();
    };
    let mut a = Explorer::new(canvas());
    setup(&mut a);
    let sa = a.update(params.clone(), options.clone()).unwrap();
    let mut b = Explorer::new(canvas());
    setup(&mut b);
    let plan = b.plan(params.clone(), options.clone()).unwrap();
    let parts: Vec<String> = js_sys::Array::from(&plan)
        .iter()
        .map(|it| get(&it, "part").as_string().unwrap())
        .collect();
    assert_eq!(parts, ["main", "receiver", "receiver", "pin"]);
    let sb = b
        .show(params.clone(), options.clone(), compute_plan(&plan))
        .unwrap();
    assert_eq!(
        js_sys::JSON::stringify(&sa).unwrap(),
        js_sys::JSON::stringify(&sb).unwrap()
    );
    assert_eq!(
        js_sys::JSON::stringify(&a.curve()).unwrap(),
        js_sys::JSON::stringify(&b.curve()).unwrap()
    );
    assert_eq!(
        js_sys::JSON::stringify(&a.overlay_curves()).unwrap(),
        js_sys::JSON::stringify(&b.overlay_curves()).unwrap()
    );
    // the pin's curve is kept: the next plan for the same options leaves it out, and a
    // drawing without its result still draws it
    let plan = b.plan(obj(&[("v", 23.0.into())]), options.clone()).unwrap();
    assert_eq!(array_len(&plan), 3);
    let s = b
        .show(
            obj(&[("v", 23.0.into())]),
            options.clone(),
            compute_plan(&plan),
        )
        .unwrap();
    assert_eq!(
        array_len(&get(&s, "legend")),
        4,
        "model, 2 receivers, the pin"
    );
    // results of items that are gone are left out; without the main curve, an error
    b.set_receivers(vec![]).unwrap();
    let s = b
        .show(
            obj(&[("v", 23.0.into())]),
            options.clone(),
            compute_plan(&plan),
        )
        .unwrap();
    assert_eq!(array_len(&get(&s, "legend")), 2, "model, the pin");
    let e = b
        .show(obj(&[]), options.clone(), js_sys::Array::new())
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("results"));
    // a result of the wrong length is refused
    let short = obj(&[
        ("part", "main".into()),
        ("id", 0.into()),
        ("psd", js_sys::Float64Array::new_with_length(3).into()),
    ]);
    let e = b
        .show(obj(&[]), options, js_sys::Array::of1(&short))
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("results"));
}

#[wasm_bindgen_test]
fn a_mix_plans_its_streams_and_draws_their_total_and_a_band_shades_behind() {
    let streams: js_sys::Array = [stream("car", 1200.0, 2.0), stream("truck", 150.0, 5.0)]
        .into_iter()
        .collect();
    let params = obj(&[("a", 40.0.into())]);
    let options = obj(&[("points", 64.0.into())]);
    // validate_mix: the streams' axle spacings; a bad flow named by stream and field
    let v = groundvib_wasm::validate_mix(params.clone(), streams.clone().into()).unwrap();
    let list = js_sys::Array::from(&v);
    assert_eq!(num(&list.get(0), "u0"), 45.0);
    assert_eq!(num(&list.get(1), "u0"), 144.0);
    let bad: js_sys::Array = [stream("car", 1200.0, 2.0), stream("truck", -3.0, 5.0)]
        .into_iter()
        .collect();
    let e = groundvib_wasm::validate_mix(params.clone(), bad.into()).unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("streams[1].flow_per_hour"));
    assert!(message(&e).contains("-3"), "{}", message(&e));

    let mut ex = Explorer::new(canvas());
    assert_eq!(ex.set_mix(streams.into()).unwrap(), 2);
    let plan = ex.plan(params.clone(), options.clone()).unwrap();
    let parts: Vec<String> = js_sys::Array::from(&plan)
        .iter()
        .map(|it| get(&it, "part").as_string().unwrap())
        .collect();
    assert_eq!(parts, ["stream", "stream"]);
    let results = compute_plan(&plan);
    let s = ex
        .show(params.clone(), options.clone(), results.clone())
        .unwrap();
    let total = f64s(&get(&ex.curve(), "psd"));
    let (p0, p1) = (
        f64s(&get(&results.get(0), "psd")),
        f64s(&get(&results.get(1), "psd")),
    );
    for i in 0..total.len() {
        let sum = p0[i] + p1[i];
        assert!((total[i] / sum - 1.0).abs() <= 1e-12, "at {i}");
    }
    let legend = js_sys::Array::from(&get(&s, "legend"));
    assert_eq!(legend.length(), 3);
    assert_eq!(
        get(&legend.get(0), "label").as_string().unwrap(),
        "total of 2 streams at a = 40 m"
    );
    assert_eq!(get(&legend.get(2), "role").as_string().unwrap(), "stream");
    // no mix: the plain curve again
    ex.set_mix(JsValue::NULL).unwrap();
    let plan = ex.plan(params.clone(), options.clone()).unwrap();
    assert_eq!(array_len(&plan), 1);
    ex.show(params.clone(), options.clone(), compute_plan(&plan))
        .unwrap();

    // a band: legend entries, pixel rows at a column, stale and removed
    let c = ex.curve();
    let psd = f64s(&get(&c, "psd"));
    let f = get(&c, "frequency_hz");
    let scaled = |k: f64| -> JsValue {
        js_sys::Float64Array::from(psd.iter().map(|y| y * k).collect::<Vec<_>>().as_slice()).into()
    };
    let band = obj(&[
        ("frequency_hz", f),
        ("p10", scaled(0.5)),
        ("p50", scaled(1.0)),
        ("p90", scaled(2.0)),
        ("unit", get(&c, "unit")),
        ("samples", 16.0.into()),
    ]);
    let legend = js_sys::Array::from(&ex.set_band(band).unwrap());
    let labels: Vec<String> = legend
        .iter()
        .map(|e| get(&e, "label").as_string().unwrap())
        .collect();
    assert_eq!(
        labels,
        [
            "current: model at a = 40 m",
            "p10–p90 band (16 samples)",
            "p50 (16 samples)"
        ]
    );
    let at = ex.band_at(400.0);
    assert!(num(&at, "y_p90") < num(&at, "y_p50") && num(&at, "y_p50") < num(&at, "y_p10"));
    assert!((num(&at, "y_p50") - num(&ex.probe(400.0), "y")).abs() < 1.0);
    assert!(ex.set_band_stale(true));
    assert_eq!(get(&at, "stale").as_bool(), Some(false));
    assert_eq!(get(&ex.band_at(400.0), "stale").as_bool(), Some(true));
    ex.set_band(JsValue::NULL).unwrap();
    assert!(ex.band_at(400.0).is_null());
    assert_eq!(array_len(&ex.legend()), 0);
}

/// The pixels of `ctx` (`w` × `h`) with any paint on them (alpha above 0).
fn painted(ctx: &web_sys::CanvasRenderingContext2d, w: u32, h: u32) -> usize {
    let data = ctx
        .get_image_data(0.0, 0.0, f64::from(w), f64::from(h))
        .unwrap()
        .data();
    data.chunks(4).filter(|p| p[3] > 0).count()
}

fn context_of(c: &JsValue) -> web_sys::CanvasRenderingContext2d {
    let get = js_sys::Reflect::get(c, &"getContext".into()).unwrap();
    let f: js_sys::Function = get.dyn_into().unwrap();
    f.call1(c, &"2d".into()).unwrap().unchecked_into()
}

#[wasm_bindgen_test]
fn an_offscreen_canvas_and_a_page_canvas_paint_the_same_plot_with_the_same_layout() {
    // the plot worker draws on an OffscreenCanvas: the plot is painted (a white background
    // first: every pixel)
    let off = off();
    let mut worker = Explorer::offscreen(off.clone());
    let a = worker.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert_eq!(
        painted(&context_of(&off.clone().into()), 800, 500),
        800 * 500
    );
    // the page draws the same scene on its canvas: painted too ...
    let page = canvas();
    let mut own = Explorer::new(page.clone());
    let b = own.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert_eq!(
        painted(&context_of(&page.clone().into()), 800, 500),
        800 * 500
    );
    // ... with the same layout: the same summary, and the same curve point under every pixel
    let json = |v: &JsValue| js_sys::JSON::stringify(v).unwrap().as_string().unwrap();
    assert_eq!(json(&a), json(&b));
    assert_eq!(
        json(&get(&worker.layout(), "frame")),
        json(&get(&own.layout(), "frame"))
    );
    for x in (0..800).step_by(50) {
        let x = f64::from(x);
        assert_eq!(
            json(&worker.probe(x)),
            json(&own.probe(x)),
            "probe at x = {x}"
        );
    }
    assert!(
        !own.probe(400.0).is_null(),
        "the middle of the plot is in the plot area"
    );
    // the layout says where it drew without a canvas to ask: a layout that is not one
    // probes as nothing
    assert!(groundvib_wasm::probe(JsValue::NULL, 400.0).is_null());
    assert!(groundvib_wasm::probe(obj(&[("frame", 3.into())]), 400.0).is_null());
    // draw paints the plot on the canvas it is given (the PNG export)
    let png = canvas();
    own.draw_on(&png, 1.0).unwrap();
    assert_eq!(
        painted(&context_of(&png.clone().into()), 800, 500),
        800 * 500
    );
    // a scene with an unknown field is refused by name; nothing but a canvas is drawn on
    let e = groundvib_wasm::plan(obj(&[
        ("params", obj(&[])),
        ("pinz", js_sys::Array::new().into()),
    ]))
    .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("scene"));
    assert!(message(&e).contains("pinz"), "{}", message(&e));
    let e = groundvib_wasm::render(obj(&[]), obj(&[("params", obj(&[]))])).unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("canvas"));
}
