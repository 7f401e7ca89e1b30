//! Trains and railway mode: a train replaces the axle stream by its pattern, track spectra
//! scale the result by their level, and the presets and tracks are listed with their sources.

use crate::common::{f64s, input_error, json, psd_json, rel, TAU};

#[test]
fn trains_replace_the_axle_stream_by_their_pattern() {
    // One car (two bogies 19 m apart, axles 2.5 m apart) at headway H against eq. 9 with the
    // same axle mass and density (u0 = H/4): the ratio is |Σ e^{−iκx}|²/4 =
    // 4 cos²(κ La/2) cos²(κ Lb/2), κ = 2πf/v (the contact patch is the same in both).
    let (v, h) = (40.0, 400.0);
    let freqs = "0.7,1.3,2.9,4.1";
    let common = [
        "--set",
        "v=40",
        "--set",
        "sigma_m1=1e-9",
        "--set",
        "m1=16000",
        "--set",
        "w0=0.01",
    ];
    let mut a = vec![
        "--freqs",
        freqs,
        "--train",
        "1:26.4:19:2.5:16000",
        "--headway",
        "400",
    ];
    a.extend_from_slice(&common);
    let (f, train) = psd_json(&a);
    let u0 = format!("u0={}", h / 4.0);
    let mut b = vec!["--freqs", freqs, "--set", u0.as_str()];
    b.extend_from_slice(&common);
    let (_, road) = psd_json(&b);
    for ((fi, t), r) in f.iter().zip(&train).zip(&road) {
        let k = TAU * fi / v;
        let want = 4.0 * (k * 2.5 / 2.0).cos().powi(2) * (k * 19.0 / 2.0).cos().powi(2);
        assert!(rel(t / r, want) < 1e-9, "{fi} Hz: {} vs {want}", t / r);
    }
    let v = json(&[
        "psd",
        "--format",
        "json",
        "--train",
        "2:26:19:2.5:15000",
        "--freqs",
        "2",
    ]);
    assert_eq!(v["method"], "trains");
    input_error(&["psd", "--train", "2:26:19"], &["expected CARS:CAR_M"]);
    input_error(
        &["psd", "--train", "2:10:9:2:1000"],
        &["exceed the car length"],
    );
    input_error(
        &["psd", "--train", "2:26:19:2.5:1000", "--headway", "10"],
        &["headway"],
    );
    input_error(
        &["psd", "--train", "2:26:19:2.5:1000", "--method", "literal"],
        &["cannot be used with"],
    );
    input_error(&["psd", "--headway", "100"], &["--train"]);
}

#[test]
fn railway_mode_uses_the_track_spectrum_and_the_presets() {
    // The track spectrum enters eq. (6) linearly and FRA classes share Ωc, so two classes
    // differ by the ratio of their A_v at every frequency (Hamid & Yang 1981: 0.5376 and
    // 0.0339 cm²·rad/m); the German spectra likewise (1.080e-6 / 4.032e-7).
    let base = [
        "--preset",
        "coach",
        "--train",
        "8:25:19:2.56:8000",
        "--freqs",
        "2.3,7.7,19",
    ];
    let run_track = |track: &str| {
        let mut a = base.to_vec();
        a.extend_from_slice(&["--track", track]);
        psd_json(&a).1
    };
    for (hi, lo, want) in [
        ("fra4", "fra6", 0.5376 / 0.0339),
        ("german-high", "german-low", 1.080 / 0.4032),
    ] {
        for (a, b) in run_track(hi).iter().zip(run_track(lo)) {
            assert!(rel(a / b, want) < 1e-9, "{hi}/{lo}: {}", a / b);
        }
    }
    // The preset's rail vehicle: its coupled undamped modes by hand from the Manchester
    // coach per axle (body 8000 kg, bogie 1307.5 kg, 430 kN/m secondary, 2.4 MN/m primary).
    let m = json(&["modes", "--preset", "coach"]);
    let hz = f64s(&m["undamped_hz"]);
    assert!(
        rel(hz[0], 1.072_473_25) < 1e-7 && rel(hz[1], 7.418_699_85) < 1e-7,
        "{hz:?}"
    );
    // A log axis gives cell means, reported as the railway method.
    let mut a = vec!["psd", "--format", "json", "--points", "64"];
    a.extend_from_slice(&base[..4]);
    a.extend_from_slice(&["--track", "fra4"]);
    let v = json(&a);
    assert_eq!(v["method"], "railway");
    assert!(f64s(&v["psd"]).iter().all(|y| *y > 0.0));
    // The list of presets and tracks, with sources.
    let p = json(&["presets"]);
    let keys: Vec<&str> = p["presets"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["key"].as_str().unwrap())
        .collect();
    for k in [
        "truck",
        "car",
        "coach",
        "soft-clay",
        "sandy-clay",
        "dense-gravel",
    ] {
        assert!(keys.contains(&k), "{keys:?}");
    }
    assert!(p["presets"][2]["source"]
        .as_str()
        .unwrap()
        .contains("Iwnicki"));
    assert_eq!(p["tracks"].as_array().unwrap().len(), 8);
    // Bad input names the option and the allowed values.
    input_error(
        &["psd", "--train", "8:25:19:2.56:8000", "--track", "fra9"],
        &["--track `fra9`", "german-low"],
    );
    input_error(
        &[
            "psd",
            "--train",
            "8:25:19:2.56:8000",
            "--track",
            "fra4",
            "--wheelset-ratio",
            "-1",
        ],
        &["wheelset_ratio = -1"],
    );
    input_error(&["psd", "--track", "fra4"], &["--train"]);
    input_error(&["psd", "--preset", "bus"], &["preset `bus`", "coach"]);
}

#[test]
fn railway_config_is_the_train_shorthand_with_the_page_s_fields() {
    // `--railway` reads the page's railway object: 8 Manchester cars (25 m, bogies 19 m,
    // axles 2.56 m) of m1 = 8000 kg axles at 10 trains an hour on FRA 4. At v = 30 m/s the
    // headway is 30 · 3600 / 10 = 10 800 m: the same trains as the shorthand.
    let freqs = ["--freqs", "1.2,2.4,7.3,16"];
    let (f, config) = psd_json(&[&freqs[..], &["--railway"]].concat());
    let (_, shorthand) = psd_json(
        &[
            &freqs[..],
            &[
                "--train",
                "8:25:19:2.56:8000",
                "--headway",
                "10800",
                "--track",
                "fra4",
            ],
        ]
        .concat(),
    );
    assert_eq!(f.len(), 4);
    for (a, b) in config.iter().zip(&shorthand) {
        assert!(rel(*a, *b) < 1e-12, "{a} vs {b}");
    }
    // A field changes the trains: twice the trains an hour give twice the mean load spectrum
    // (Campbell: S_mm ∝ 1/headway).
    let (_, twice) = psd_json(&[&freqs[..], &["--railway", "trains_per_hour=20"]].concat());
    for (a, b) in config.iter().zip(&twice) {
        assert!(rel(b / a, 2.0) < 1e-9, "{a} vs {b}");
    }
    let v = json(&[
        "psd",
        "--format",
        "json",
        "--railway",
        "track=german-low",
        "--freqs",
        "3",
    ]);
    assert_eq!(v["method"], "railway");
    assert!(v["warnings"][0]
        .as_str()
        .unwrap()
        .contains("German, low irregularity"));
}

#[test]
fn bad_railway_fields_are_named_with_their_range() {
    input_error(
        &["psd", "--railway", "track=fra9"],
        &[
            "railway.track = \"fra9\" is not a track class",
            "german-high",
        ],
    );
    input_error(
        &["psd", "--railway", "cars=2.5"],
        &[
            "railway.cars = 2.5 is not a whole number",
            "1 <= cars <= 100",
        ],
    );
    input_error(
        &["psd", "--railway", "car_m=long"],
        &[
            "railway.car_m = \"long\" is not a number",
            "5 <= car_m <= 50",
        ],
    );
    input_error(
        &["psd", "--railway", "bogie_m=24"],
        &["the bogies must fit inside a car"],
    );
    input_error(
        &["psd", "--railway", "speed=3"],
        &["railway.speed is not a known field", "trains_per_hour"],
    );
    input_error(
        &["psd", "--railway", "cars"],
        &["--railway `cars`", "KEY=VALUE"],
    );
    input_error(
        &["psd", "--railway", "cars=100,trains_per_hour=60"],
        &["too many trains per hour", "at most 43.2"],
    );
    input_error(
        &["psd", "--railway", "--train", "8:25:19:2.56:8000"],
        &["--railway", "--train"],
    );
}

#[test]
fn a_parameter_file_with_the_page_s_view_keeps_its_railway() {
    // The page's JSON: the parameters at the top level, its view under "view". The CLI reads
    // the mode, the railway and the quantity from the view; the display choices (scale,
    // picked frequency, pins, receivers) are checked and not used.
    let file = crate::common::TempFile::new(
        "view.json",
        r#"{"v": 25, "a": 40,
            "view": {"mode": "rail", "railway": {"track": "german-high", "trains_per_hour": 12},
                     "quantity": "velocity", "scale": "db", "picked_hz": 12, "pins": [], "receivers": [60]}}"#,
    );
    let freqs = ["--freqs", "2,5,13"];
    let (_, from_file) = psd_json(&[&freqs[..], &["--params", file.path()]].concat());
    let (_, by_option) = psd_json(
        &[
            &freqs[..],
            &[
                "--set",
                "v=25",
                "--set",
                "a=40",
                "--railway",
                "track=german-high,trains_per_hour=12",
                "--quantity",
                "velocity",
            ],
        ]
        .concat(),
    );
    assert_eq!(from_file, by_option);
    // --railway on the command line wins over the file's.
    let (_, override_) = psd_json(&[&freqs[..], &["--params", file.path(), "--railway"]].concat());
    let (_, plain) = psd_json(
        &[
            &freqs[..],
            &[
                "--set",
                "v=25",
                "--set",
                "a=40",
                "--railway",
                "--quantity",
                "velocity",
            ],
        ]
        .concat(),
    );
    assert_eq!(override_, plain);
    // A road view is the road.
    let road = crate::common::TempFile::new("road.json", r#"{"v": 25, "view": {"mode": "road"}}"#);
    let (_, a) = psd_json(&[&freqs[..], &["--params", road.path()]].concat());
    let (_, b) = psd_json(&[&freqs[..], &["--set", "v=25"]].concat());
    assert_eq!(a, b);
    // Bad views are named with the file.
    for (text, words) in [
        (
            r#"{"view": 3}"#,
            &["view.json", "`view` must be an object"][..],
        ),
        (
            r#"{"view": {"mode": "boat"}}"#,
            &["view.mode = \"boat\""][..],
        ),
        (
            r#"{"view": {"mode": "rail", "railway": {"cars": 2.5}}}"#,
            &["view", "railway.cars = 2.5"][..],
        ),
        (
            r#"{"view": {"mode": "rail", "railway": {"speed": 3}}}"#,
            &["railway.speed is not a known field"][..],
        ),
    ] {
        let f = crate::common::TempFile::new("view.json", text);
        input_error(&["psd", "--params", f.path()], words);
    }
}
