//! Binding tests of the measured-data module in headless Chromium: files read in any chunks,
//! analysed and fitted, drawn on OffscreenCanvases as in its worker; the stations it hands
//! the page overlaid by the core explorer.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

#[path = "../../wasm/tests/page/mod.rs"]
mod page;
#[path = "../../wasm-shared/tests/support/mod.rs"]
mod support;
use page::Explorer;
use support::*;

wasm_bindgen_test_configure!(run_in_browser);

use groundvib_engine::tolerances::TEST_STORED_CURVE_REL;
use groundvib_engine::{Convention, Model, Params, Quantity};
use groundvib_wasm_measured::{Measured, MeasuredReader};

const SPECTRA: &[u8] = include_bytes!("../../../tests/data/records/site_spectra.csv");

fn read(bytes: &[u8], chunk: usize) -> Result<Measured, JsValue> {
    let mut r = MeasuredReader::new();
    for c in bytes.chunks(chunk) {
        r.push(c)?;
    }
    r.finish()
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
    m.draw_records(&off(), 1.0).unwrap();
    m.draw_correlation(&off(), 2.0).unwrap();
    m.draw_coherence(&off(), 1.0).unwrap();
    // The overlay adds the stations and the model at their distances to the legend.
    let mut ex = Explorer::new(canvas());
    assert_eq!(ex.set_measured(m.overlay_stations()).unwrap(), 2);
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
    assert_eq!(ex.set_measured(m.overlay_stations()).unwrap(), 2);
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
                (y / want - 1.0).abs() < TEST_STORED_CURVE_REL,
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
