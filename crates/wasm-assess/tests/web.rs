//! Binding tests of the decision and uncertainty module in headless Chromium: the time
//! statistics and the summary of a state as drawn, a criterion solved for, the
//! sensitivities, the percentile band and the traffic simulation; every bad request named by
//! its key, never a panic.
#![cfg(target_arch = "wasm32")]

#[path = "../../wasm/tests/page/mod.rs"]
mod page;
#[path = "../../wasm-shared/tests/support/mod.rs"]
mod support;
use page::Explorer;

use groundvib_wasm_assess::{
    sensitivities, simulate_batch, solve_criterion, uncertainty_band, Assess,
};
use support::*;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn velocity() -> JsValue {
    obj(&[("quantity", "velocity".into())])
}

/// Hand `ex` the state of the explorer's curve for `params` (velocity), as the page does.
fn drawn(ex: &mut Assess, params: &[(&str, JsValue)]) {
    let mut main = Explorer::new(canvas());
    main.update(obj(params), velocity()).unwrap();
    let c = main.curve();
    ex.set_state(
        obj(params),
        velocity(),
        f64s(&get(&c, "frequency_hz")),
        f64s(&get(&c, "psd")),
        JsValue::NULL,
    )
    .unwrap();
}

#[wasm_bindgen_test]
fn time_stats_name_a_bad_duration_and_never_panic() {
    let mut ex = Assess::new();
    // no state yet
    assert_eq!(
        error_key(&ex.time_stats(60.0, off()).unwrap_err()).as_deref(),
        Some("state")
    );
    // a state that is not one: named, and the view keeps none
    let e = ex
        .set_state(obj(&[]), velocity(), vec![1.0], vec![1.0], JsValue::NULL)
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("curve"));
    let e = ex
        .set_state(
            obj(&[("v", (-1.0).into())]),
            velocity(),
            vec![1.0, 2.0],
            vec![1.0, 1.0],
            JsValue::NULL,
        )
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("v"));
    drawn(&mut ex, &[]);
    let s = ex.time_stats(60.0, off()).unwrap();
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
        let e = ex.time_stats(bad, off()).unwrap_err();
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

#[wasm_bindgen_test]
fn solve_criterion_takes_a_mix_and_says_what_it_held() {
    let stream = |preset: &str, flow: f64, axles: f64| -> JsValue {
        obj(&[
            ("preset", preset.into()),
            ("flow_per_hour", flow.into()),
            ("axles", axles.into()),
        ])
    };
    let mix: JsValue =
        js_sys::Array::of2(&stream("car", 1200.0, 2.0), &stream("truck", 150.0, 5.0)).into();
    let req = |variable: &str, mix: &JsValue| {
        obj(&[
            ("criterion", JsValue::from("vc-d")),
            ("variable", JsValue::from(variable)),
            ("band", js_sys::Array::of2(&1.0.into(), &80.0.into()).into()),
            ("mix", mix.clone()),
        ])
    };
    // ISO class D at 30 m (as `groundvib solve --mix … --road-class D --set a=30`)
    let road = || {
        obj(&[
            (
                "s_y0",
                groundvib_engine::model::road::IsoClass::parse("D")
                    .unwrap()
                    .s_y0()
                    .into(),
            ),
            ("n", 2.0.into()),
            ("gamma0", 1.0.into()),
            ("a", 30.0.into()),
        ])
    };
    let held = |r: &JsValue| -> Vec<String> {
        js_sys::Array::from(&get(r, "held"))
            .iter()
            .map(|x| x.as_string().unwrap())
            .collect()
    };
    let r = solve_criterion(road(), JsValue::NULL, req("flow", &mix)).unwrap();
    assert_eq!(get(&r, "status").as_string().as_deref(), Some("solved"));
    assert_eq!(held(&r), ["v", "a", "streams[].share"]);
    let factor = get(&get(&r, "sets"), "flow_factor").as_f64().unwrap();
    assert!((factor * 1350.0 / get(&r, "value").as_f64().unwrap() - 1.0).abs() < 1e-12);
    assert!(get(&r, "margin_db").as_f64().unwrap() <= 0.0);
    let r = solve_criterion(road(), JsValue::NULL, req("speed", &mix)).unwrap();
    assert_eq!(held(&r), ["streams[].flow_per_hour", "a"]);
    assert_eq!(get(&r, "flow_per_hour").as_f64(), Some(1350.0));
    // one stream: the speed keeps its flow, so u0 follows it
    let r = solve_criterion(road(), JsValue::NULL, req("speed", &JsValue::NULL)).unwrap();
    assert_eq!(held(&r), ["flow_per_hour", "axles", "a"]);
    let sets = get(&r, "sets");
    let (v, u0) = (
        get(&sets, "v").as_f64().unwrap(),
        get(&sets, "u0").as_f64().unwrap(),
    );
    assert!((v * 3600.0 / (u0 * 2.0) - 1080.0).abs() < 1e-9);
    // a bad stream names itself
    let bad: JsValue = js_sys::Array::of1(&stream("car", -5.0, 2.0)).into();
    let e = solve_criterion(road(), JsValue::NULL, req("flow", &bad)).unwrap_err();
    assert!(
        error_key(&e).unwrap().starts_with("streams[0]"),
        "{}",
        message(&e)
    );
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
    // the band RMS, the VdB and the criteria margins' percentiles: those of the engine for the
    // same request; an unknown criterion is named
    {
        use groundvib_engine::assess::criteria::Criterion;
        use groundvib_engine::assess::uncertainty::{percentile_band, Vary};
        use groundvib_engine::{Convention, FrequencyGrid, Params, Quantity};
        let req = band_request(
            obj(&[
                ("key", "damping".into()),
                ("lo", 0.03.into()),
                ("hi", 0.08.into()),
            ]),
            8.0,
        );
        js_sys::Reflect::set(
            &req,
            &"criteria".into(),
            &js_sys::Array::of1(&"vc-e".into()),
        )
        .unwrap();
        let b = uncertainty_band(obj(&[]), JsValue::NULL, req.clone()).unwrap();
        let grid = FrequencyGrid::log_spaced(0.5, 100.0, 12).unwrap();
        let want = percentile_band(
            &Params::paper(),
            None,
            &[Vary::parse("damping=0.03..0.08").unwrap()],
            8,
            3,
            &grid,
            Quantity::Velocity,
            Convention::OneSidedHz,
            &[Criterion::by_id("vc-e").unwrap()],
        )
        .unwrap();
        let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-12;
        for (k, p) in [("rms", want.rms), ("vdb", want.vdb)] {
            let got = get(&b, k);
            assert!(
                close(num(&got, "p10"), p.p10)
                    && close(num(&got, "p50"), p.p50)
                    && close(num(&got, "p90"), p.p90),
                "{k}"
            );
        }
        let margins = js_sys::Array::from(&get(&b, "margins"));
        assert_eq!(margins.length(), 1);
        let m = margins.get(0);
        assert_eq!(get(&m, "id").as_string().as_deref(), Some("vc-e"));
        assert!(get(&m, "label").as_string().unwrap().starts_with("VC-E"));
        let p = want.margins[0].1;
        assert!(
            close(num(&m, "p50"), p.p50)
                && num(&m, "p10") <= num(&m, "p50")
                && num(&m, "p50") <= num(&m, "p90")
        );
        js_sys::Reflect::set(
            &req,
            &"criteria".into(),
            &js_sys::Array::of1(&"nope".into()),
        )
        .unwrap();
        let e = uncertainty_band(obj(&[]), JsValue::NULL, req).unwrap_err();
        assert_eq!(error_key(&e).as_deref(), Some("criteria"));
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
    // Over the work budget (a 7.4 TB field at v_R = 1e-6 m/s): a message naming the
    // parameter and a value that fits, before anything is allocated (issue 26).
    let e = simulate_batch(obj(&[("v_r", 1e-6.into())]), JsValue::NULL, sim(&[])).unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("v_r"), "{}", message(&e));
    // In the page's words: what to change on the page, not a budget it cannot raise.
    let m = message(&e);
    assert!(
        m.starts_with("Too much work for the page at once: v_r = 1e-6:")
            && m.contains("On the page, set Rayleigh wave velocity (v_R) to ")
            && !m.contains("raise")
            && !m.contains("--budget"),
        "{m}"
    );
}

#[wasm_bindgen_test]
fn with_a_mix_the_statistics_and_the_summary_are_of_the_total() {
    use groundvib_engine::model::mix::{Mix, StreamSpec};
    use groundvib_engine::{Params, Quantity};
    let mut main = Explorer::new(canvas());
    let streams: JsValue =
        js_sys::Array::of2(&stream("car", 1200.0, 2.0), &stream("truck", 150.0, 5.0)).into();
    main.set_mix(streams.clone()).unwrap();
    main.update(obj(&[]), velocity()).unwrap();
    let c = main.curve();
    let mut ex = Assess::new();
    ex.set_state(
        obj(&[]),
        velocity(),
        f64s(&get(&c, "frequency_hz")),
        f64s(&get(&c, "psd")),
        streams.clone(),
    )
    .unwrap();
    let s = ex.time_stats(60.0, off()).unwrap();
    // the engine's mix, built apart: its moments are the sums of the streams'
    let mix = Mix::new(
        &Params::paper(),
        &[
            StreamSpec::of_preset("car", 1200.0, 2.0),
            StreamSpec::of_preset("truck", 150.0, 5.0),
        ],
    )
    .unwrap();
    let f = f64s(&get(&c, "frequency_hz"));
    let m0: f64 = mix
        .models()
        .iter()
        .map(|m| {
            m.moments(Quantity::Velocity, f[0], f[f.len() - 1])
                .unwrap()
                .m0
        })
        .sum();
    let rms = num(&s, "rms");
    assert!(
        (rms / m0.sqrt() - 1.0).abs() < 1e-12,
        "{rms} vs √Σm0 {}",
        m0.sqrt()
    );
    let r = ex.report(js_sys::Array::of1(&"vc-e".into()), 60.0).unwrap();
    let caveats: Vec<String> = js_sys::Array::from(&get(&r, "caveats"))
        .iter()
        .filter_map(|c| c.as_string())
        .collect();
    assert!(
        caveats
            .iter()
            .any(|c| c.contains("2 independent streams (car, truck)")),
        "{caveats:?}"
    );
    // without the mix: the sliders' one stream (the paper's), another value
    drawn(&mut ex, &[]);
    let single = num(&ex.time_stats(60.0, off()).unwrap(), "rms");
    let paper = Params::paper();
    let want = groundvib_engine::Model::new(&paper)
        .moments(Quantity::Velocity, f[0], f[f.len() - 1])
        .unwrap()
        .m0
        .sqrt();
    assert!(
        (single / want - 1.0).abs() < 1e-12 && (single / rms - 1.0).abs() > 1e-3,
        "{single} {want} {rms}"
    );
    // a bad stream is named
    let bad: JsValue = js_sys::Array::of1(&stream("car", -3.0, 2.0)).into();
    let e = ex
        .set_state(obj(&[]), velocity(), f, f64s(&get(&c, "psd")), bad)
        .unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("streams[0].flow_per_hour"));
}

/// The lesson player's binding: a shipped lesson reads, a broken one is named by step and
/// field, and a number question's answer is the engine's, bit for bit, as `groundvib lesson
/// answers` computes it.
#[wasm_bindgen_test]
fn lessons_read_and_answers_are_the_engines() {
    use groundvib_engine::{assess::quantity, lesson, link};
    use groundvib_wasm_assess::{judge_answer, lesson_answer, parse_lesson, read_link};
    let text = include_str!("../../../web/lessons/psd-basics.json");
    let l = parse_lesson(text).unwrap();
    assert_eq!(get(&l, "id").as_string().as_deref(), Some("psd-basics"));
    let steps = js_sys::Array::from(&get(&l, "steps"));
    assert_eq!(
        steps.length() as usize,
        lesson::parse(text).unwrap().steps.len()
    );
    let bad = text.replacen("\"highlight\": \"rms\"", "\"highlight\": \"nose\"", 1);
    let e = parse_lesson(&bad).unwrap_err();
    assert_eq!(error_key(&e).as_deref(), Some("lesson"));
    assert!(message(&e).contains("step 2: highlight"), "{}", message(&e));
    // The answer of every number question of the lesson is the engine's key.
    let parsed = lesson::parse(text).unwrap();
    let key = lesson::answers(&parsed).unwrap();
    for k in &key {
        let s = &parsed.steps[k.step - 1];
        let q = js_sys::Reflect::get(&steps.get((k.step - 1) as u32), &"question".into()).unwrap();
        let a = lesson_answer(&s.state, q).unwrap();
        assert_eq!(get(&a, "value").as_f64(), Some(k.value), "step {}", k.step);
        assert_eq!(get(&a, "unit").as_string(), Some(k.unit.clone()));
    }
    // {quantity, args} alone, against the engine called directly.
    let q =
        js_sys::JSON::parse(r#"{"quantity": "band_rms", "args": {"band_hz": [1, 3]}}"#).unwrap();
    let a = lesson_answer("#quantity=velocity", q).unwrap();
    let want = quantity::answer(
        &link::parse("quantity=velocity").unwrap(),
        quantity::Kind::BandRms,
        &quantity::Args {
            band_hz: Some([1.0, 3.0]),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(get(&a, "value").as_f64(), Some(want.value));
    for (fragment, question, key) in [
        ("v=fast", r#"{"quantity": "rms"}"#, "link.v"),
        ("", r#"{"quantity": "rmss"}"#, "quantity"),
        ("", r#"{"quantity": "psd_at"}"#, "args.f_hz"),
        ("", r#"{"quantity": "rms", "colour": 1}"#, "question"),
    ] {
        let e = lesson_answer(fragment, js_sys::JSON::parse(question).unwrap()).unwrap_err();
        assert_eq!(
            error_key(&e).as_deref(),
            Some(key),
            "{fragment} {question}: {}",
            message(&e)
        );
    }
    // Against the native CLI's `groundvib lesson answers` (the page and the CLI agree to
    // 1e-9 relative), for web/lessons/time-statistics.json and uncertainty-decision.json.
    let native = [
        (
            "quantity=velocity",
            r#"{"quantity": "zero_upcrossing_rate_hz"}"#,
            10.444888249587624,
        ),
        (
            "quantity=velocity",
            r#"{"quantity": "irregularity_factor"}"#,
            0.6846885487662556,
        ),
        (
            "quantity=velocity&duration=600",
            r#"{"quantity": "expected_max"}"#,
            1.2109585670257907e-5,
        ),
        (
            "quantity=velocity&s_y0=1.288e-4&u0=25&criteria=vc-b",
            r#"{"quantity": "margin_db"}"#,
            3.8112138796814117,
        ),
        (
            "quantity=velocity&s_y0=1.288e-4&u0=25&criteria=vc-b",
            r#"{"quantity": "solve_a"}"#,
            36.6098734903245,
        ),
    ];
    for (fragment, question, want) in native {
        let a = lesson_answer(fragment, js_sys::JSON::parse(question).unwrap()).unwrap();
        let got = get(&a, "value").as_f64().unwrap();
        assert!(
            (got / want - 1.0).abs() < 1e-9,
            "{fragment} {question}: {got} against {want}"
        );
    }
    assert!(judge_answer("1,52", 1.5, 0.05));
    assert!(!judge_answer("3", 1.5, 0.05));
    assert!(!judge_answer("", 1.5, 0.05));
    let v = read_link("open=chain,timestats&duration=600&rseed=3&reveal=0").unwrap();
    assert_eq!(js_sys::Array::from(&get(&v, "open")).length(), 2);
    assert_eq!(get(&v, "duration_s").as_f64(), Some(600.0));
    assert_eq!(get(&v, "reveal").as_bool(), Some(false));
    assert_eq!(
        error_key(&read_link("open=kitchen").unwrap_err()).as_deref(),
        Some("link.open")
    );
}

/// The area under the PSD: the shaded band's m0 is the drawn curve's mean square over it (the
/// engine's accurate band RMS to the curve's 1 %), a part of the whole band's, and a band
/// outside the plotted one is named.
#[wasm_bindgen_test]
fn the_shaded_area_is_the_bands_mean_square() {
    let mut ex = Assess::new();
    assert_eq!(
        error_key(&ex.draw_area(1.0, 3.0, off()).unwrap_err()).as_deref(),
        Some("state")
    );
    drawn(&mut ex, &[]);
    let a = ex.draw_area(1.0, 3.0, off()).unwrap();
    let (m0, rms, total, share) = (
        get(&a, "m0").as_f64().unwrap(),
        get(&a, "rms").as_f64().unwrap(),
        get(&a, "m0_total").as_f64().unwrap(),
        get(&a, "share").as_f64().unwrap(),
    );
    assert_eq!(rms, m0.sqrt());
    assert!(m0 > 0.0 && m0 < total && (share - m0 / total).abs() < 1e-15);
    let exact = groundvib_engine::Model::new(&groundvib_engine::Params::paper())
        .band_rms(groundvib_engine::Quantity::Velocity, 1.0, 3.0)
        .unwrap();
    assert!((rms / exact - 1.0).abs() < 1e-2, "{rms} against {exact}");
    for (lo, hi) in [(3.0, 1.0), (0.1, 3.0), (1.0, 1e4), (f64::NAN, 2.0)] {
        let e = ex.draw_area(lo, hi, off()).unwrap_err();
        assert_eq!(error_key(&e).as_deref(), Some("area.band"), "{lo} {hi}");
    }
}
