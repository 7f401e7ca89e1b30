//! Binding tests of the teaching panels' module in headless Chromium, drawing on
//! OffscreenCanvases as in its worker: the chain, the integrand, the bands and the distance
//! plot from the state of a drawing of the core explorer; the random record, its CSV, and its
//! WAV file written by the page (web/share/wav.js) byte for byte as the engine writes it.
#![cfg(target_arch = "wasm32")]

use groundvib_engine::assess::synthesis::to_wav;
use groundvib_engine::measured::analysis::Record;
use groundvib_wasm_teach::Teach;
use wasm_bindgen::prelude::*;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

#[path = "../../wasm/tests/page/mod.rs"]
mod page;
#[path = "../../wasm-shared/tests/support/mod.rs"]
mod support;
use page::Explorer;
use support::*;

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen(module = "/../../web/share/wav.js")]
extern "C" {
    #[wasm_bindgen(js_name = encodeWav, catch)]
    fn encode_wav(samples: &[f64], sample_rate_hz: f64) -> Result<JsValue, JsValue>;
}

/// The teaching panels' drawer with the state of a drawing of the explorer: `params` and
/// `options` drawn by `ex`, and its curve (as the page hands it to the worker).
fn teach_after(ex: &mut Explorer, params: JsValue, options: JsValue) -> Teach {
    ex.update(params.clone(), options.clone()).unwrap();
    let c = ex.curve();
    let mut t = Teach::new();
    t.set_state(
        params,
        options,
        f64s(&get(&c, "frequency_hz")),
        f64s(&get(&c, "psd")),
        JsValue::NULL,
    )
    .unwrap();
    t
}

#[wasm_bindgen_test]
fn bands_add_up_and_criteria_are_compared() {
    let mut ex = Explorer::new(canvas());
    let t = teach_after(
        &mut ex,
        obj(&[]),
        obj(&[("spectrum", "two-sided-rad".into())]),
    );
    let ids = js_sys::Array::of2(&"fta-cat1".into(), &"vc-a".into());
    let b = t.draw_bands(off(), off(), ids).unwrap();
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
}

#[wasm_bindgen_test]
fn chain_and_integrand_draw_and_reject_bad_frequencies() {
    assert!(
        Teach::new().draw_integrand(off(), 8.0).is_err(),
        "no curve yet"
    );
    let mut ex = Explorer::new(canvas());
    let t = teach_after(&mut ex, obj(&[]), JsValue::UNDEFINED);
    let list = js_sys::Array::new();
    for _ in 0..5 {
        list.push(&off());
    }
    let c = t.draw_chain(list, 8.0).unwrap();
    assert_eq!(array_len(&get(&c, "stages")), 5);
    assert!(t.draw_chain(js_sys::Array::new(), 8.0).is_err());
    let r = t.draw_integrand(off(), 8.0).unwrap();
    assert!(get(&r, "aria").as_string().unwrap().contains("f = 8 Hz"));
    assert!(get(&r, "sentence")
        .as_string()
        .unwrap()
        .contains("Ω/(1 ± v/v_R)"));
    for bad in [0.0, -1.0, f64::NAN, 1e9] {
        assert!(t.draw_integrand(off(), bad).is_err(), "{bad}");
    }
}

#[wasm_bindgen_test]
fn records_are_synthesised_and_exported() {
    let mut ex = Explorer::new(canvas());
    let mut t = teach_after(&mut ex, obj(&[]), JsValue::UNDEFINED);
    assert!(t.record_csv().is_none());
    assert!(t.record_samples().is_null());
    let r = t.synthesize(3.0, 10.0, 128.0, 0.0, off()).unwrap();
    assert_eq!(get(&r, "samples").as_f64(), Some(1280.0));
    assert_eq!(
        get(&r, "cut").as_bool(),
        Some(true),
        "100 Hz curve above 64 Hz Nyquist"
    );
    // a chosen Welch segment: its degrees of freedom and 95 % band are the engine's
    let r = t.synthesize(3.0, 10.0, 128.0, 256.0, off()).unwrap();
    assert_eq!(num(&r, "welch_segment"), 256.0);
    assert_eq!(num(&r, "welch_averages"), 9.0);
    let dof = groundvib_engine::measured::analysis::welch_dof(
        256,
        128,
        9,
        groundvib_engine::measured::analysis::Window::Hann,
    );
    assert_eq!(num(&r, "welch_dof"), dof);
    let (lo, hi) = groundvib_engine::model::simulation::chi2_ratio_band(dof, 0.95);
    let band = js_sys::Array::from(&get(&r, "welch_band"));
    assert_eq!(
        (band.get(0).as_f64(), band.get(1).as_f64()),
        (Some(lo), Some(hi))
    );
    assert_eq!(num(&r, "resolution_hz"), 0.5);
    let w = t.record_welch();
    assert_eq!(num(&get(&w, "band"), "dof"), dof);
    for bad in [4.0, 1281.0, 100.5, -1.0, f64::NAN] {
        let e = t.synthesize(3.0, 10.0, 128.0, bad, off()).unwrap_err();
        assert_eq!(error_key(&e).as_deref(), Some("synth.segment"), "{bad}");
    }
    t.synthesize(3.0, 10.0, 128.0, 0.0, off()).unwrap();
    let csv = t.record_csv().unwrap();
    assert_eq!(csv.lines().count(), 1281);
    assert!(csv.starts_with("time_s,acceleration [m/s^2]\n"));
    // the WAV file the page writes is the engine's, byte for byte
    let rec = t.record_samples();
    let samples = get(&rec, "samples")
        .dyn_into::<js_sys::Float64Array>()
        .unwrap()
        .to_vec();
    let rate = num(&rec, "sample_rate_hz");
    assert_eq!(samples.len(), 1280);
    let (want, scale) = to_wav(&Record::new(samples.clone(), rate).unwrap()).unwrap();
    let w = encode_wav(&samples, rate).unwrap();
    let bytes = js_sys::Uint8Array::new(&get(&w, "bytes")).to_vec();
    assert_eq!(&bytes[..4], b"RIFF");
    assert_eq!(bytes, want);
    assert_eq!(num(&w, "scale"), scale);
    let mut wobbly: Vec<f64> = (0..40).map(|i| (f64::from(i) * 0.7).sin() * 1e-7).collect();
    wobbly[7] = -3.5e-6; // the peak, negative
    for (x, fs) in [
        (vec![0.0; 16], 44100.4),
        (wobbly, 1.0),
        (vec![2.5; 16], 1.5),
    ] {
        let (want, scale) = to_wav(&Record::new(x.clone(), fs).unwrap()).unwrap();
        let w = encode_wav(&x, fs).unwrap();
        assert_eq!(
            js_sys::Uint8Array::new(&get(&w, "bytes")).to_vec(),
            want,
            "{x:?} at {fs} Hz"
        );
        assert_eq!(num(&w, "scale"), scale);
    }
    assert!(encode_wav(&[1.0], 0.4).is_err(), "a rate below 1 Hz");
    // the Welch PSD joins the plot's legend; hidden on request
    let welch = t.record_welch();
    ex.set_record(
        f64s(&get(&welch, "frequency_hz")),
        f64s(&get(&welch, "psd")),
        &get(&welch, "quantity").as_string().unwrap(),
        num(&welch, "seed"),
    )
    .unwrap();
    let s = ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert_eq!(array_len(&get(&s, "legend")), 2);
    ex.set_record_overlay(false);
    let s = ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert_eq!(array_len(&get(&s, "legend")), 0);
    assert!(ex
        .set_record(vec![1.0], vec![], "acceleration", 1.0)
        .is_err());
    assert!(ex.set_record(vec![1.0], vec![1.0], "jerk", 1.0).is_err());
    // odd sample counts are rounded up to even; bad inputs are errors
    let r = t.synthesize(1.0, 1.0, 33.0, 0.0, off()).unwrap();
    assert_eq!(get(&r, "samples").as_f64(), Some(34.0));
    for (seed, d, fs) in [
        (-1.0, 1.0, 64.0),
        (1.5, 1.0, 64.0),
        (1.0, 0.0, 64.0),
        (1.0, 1e6, 1e4),
    ] {
        assert!(
            t.synthesize(seed, d, fs, 0.0, off()).is_err(),
            "{seed} {d} {fs}"
        );
    }
}

#[wasm_bindgen_test]
fn a_record_counts_its_maxima_beside_the_predictions() {
    let mut ex = Explorer::new(canvas());
    let mut t = teach_after(&mut ex, obj(&[]), JsValue::UNDEFINED);
    assert!(t.draw_peaks(off()).is_err(), "no record yet");
    t.synthesize(5.0, 120.0, 256.0, 0.0, off()).unwrap();
    let p = t.draw_peaks(off()).unwrap();
    let (c, q) = (get(&p, "counted"), get(&p, "predicted"));
    let duration = num(&p, "duration_s");
    assert!((duration - 120.0).abs() < 1e-9);
    // counts within 4 Poisson standard errors of the rates expected in the samples
    for (counted, expected) in [
        ("upcrossing_rate_hz", "sampled_upcrossing_rate_hz"),
        ("maxima_rate_hz", "sampled_maxima_rate_hz"),
    ] {
        let n = num(&q, expected) * duration;
        let k = (num(&c, counted) * duration - n).abs() / n.sqrt();
        assert!(
            k < groundvib_engine::tolerances::TEST_COUNT_STANDARD_ERRORS,
            "{counted}: {k} standard errors"
        );
    }
    assert!(num(&q, "irregularity_factor") > 0.0 && num(&q, "irregularity_factor") <= 1.0);
    assert!(num(&q, "expected_max") > num(&q, "rms"));
    // the histogram is a density: its area is 1
    let bins = js_sys::Array::from(&get(&p, "bins"));
    let area: f64 = bins
        .iter()
        .map(|b| {
            let v = f64s(&b);
            (v[1] - v[0]) * v[2]
        })
        .sum();
    assert!((area - 1.0).abs() < 1e-9, "area {area}");
    assert!(get(&p, "aria").as_string().unwrap().contains("Histogram"));
}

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
    let t = teach_after(&mut ex, obj(&[]), JsValue::UNDEFINED);
    for f in [1.9, 8.0, 20.0] {
        let r = t.draw_integrand(off(), f).unwrap();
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
    let t = teach_after(&mut ex, obj(&[("a", 40.0.into())]), JsValue::UNDEFINED);
    let list = js_sys::Array::new();
    for _ in 0..5 {
        list.push(&off());
    }
    let c = t.draw_chain(list, 8.0).unwrap();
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
fn band_legend_stands_outside_the_plot_and_distance_axes_are_numbered() {
    let mut ex = Explorer::new(canvas());
    let t = teach_after(&mut ex, obj(&[]), JsValue::UNDEFINED);
    let ids = js_sys::Array::new();
    for id in [
        "iso-perception",
        "fta-workshop",
        "fta-residential-night",
        "vc-a",
    ] {
        ids.push(&id.into());
    }
    let b = t.draw_bands(off(), off(), ids).unwrap();
    for k in ["axes_acceleration", "axes_velocity"] {
        let axes = get(&b, k);
        assert_legible(&axes, k);
        assert_eq!(get(&axes, "legend_outside").as_bool(), Some(true), "{k}");
    }
    let d = t.draw_distance(off()).unwrap();
    assert_legible(&get(&d, "axes"), "distance");
}

#[wasm_bindgen_test]
fn the_panels_draw_on_a_page_canvas_too() {
    // the same plots on an HtmlCanvasElement (the shared backend takes either)
    let mut ex = Explorer::new(canvas());
    ex.update(obj(&[]), JsValue::UNDEFINED).unwrap();
    assert!(ex.draw_on(&canvas(), 1.0).is_ok());
    let mut t = Teach::new();
    let e = t
        .set_state(
            obj(&[]),
            JsValue::UNDEFINED,
            vec![1.0],
            vec![1.0],
            JsValue::NULL,
        )
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("curve"));
    let e = t
        .set_state(
            obj(&[("v", (-2.0).into())]),
            JsValue::UNDEFINED,
            vec![1.0, 2.0],
            vec![1.0, 2.0],
            JsValue::NULL,
        )
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("v"));
}
