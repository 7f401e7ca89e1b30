//! `groundvib stats`: the documented JSON keys in order, values equal to the engine's time
//! statistics of the model's exact moments, the exceedance probability with `--level`, and
//! bad durations, levels and bands named.

use groundvib_engine::assess::stats::TimeStats;
use groundvib_engine::{Model, Params, Quantity, RawParams};

use crate::common::{input_error, json, ok, rel};

const KEYS: [&str; 14] = [
    "rms",
    "m0",
    "m1",
    "m2",
    "m4",
    "zero_upcrossing_rate_hz",
    "maxima_rate_hz",
    "irregularity_factor",
    "bandwidth_vanmarcke",
    "duration_s",
    "expected_max",
    "expected_max_sd",
    "peak_factor",
    "units",
];

#[test]
fn stats_json_has_exactly_the_documented_keys_and_the_engine_s_values() {
    let args = [
        "stats",
        "--quantity",
        "velocity",
        "--set",
        "a=60",
        "--fmin",
        "1",
        "--fmax",
        "40",
        "--duration",
        "30",
    ];
    let (stdout, stderr) = ok(&args);
    assert!(stderr.is_empty(), "{stderr}");
    // The keys in their documented order: the thirteen numbers, then the units object last.
    let (numbers, units) = stdout.split_once(",\"units\":{").expect("a units object");
    let keys: Vec<&str> = numbers
        .trim_start_matches('{')
        .split(',')
        .map(|f| f.split(':').next().unwrap().trim_matches('"'))
        .collect();
    assert_eq!(keys, KEYS[..13], "{stdout}");
    assert!(
        units.trim_end().ends_with("}}"),
        "units close the object: {stdout}"
    );
    let v = json(&args);
    assert_eq!(v.as_object().unwrap().len(), KEYS.len());
    // The same numbers as the engine's statistics of the model's moments.
    let raw = RawParams {
        a: 60.0,
        ..Default::default()
    };
    let m = Model::new(&Params::new(raw).unwrap());
    let mo = m.moments(Quantity::Velocity, 1.0, 40.0).unwrap();
    let s = TimeStats::new(&mo, 30.0).unwrap();
    for (key, want) in [
        ("rms", s.rms),
        ("m0", mo.m0),
        ("m1", mo.m1),
        ("m2", mo.m2),
        ("m4", mo.m4),
        ("zero_upcrossing_rate_hz", s.zero_upcrossing_rate_hz),
        ("maxima_rate_hz", s.maxima_rate_hz),
        ("irregularity_factor", s.irregularity_factor),
        ("bandwidth_vanmarcke", s.bandwidth_vanmarcke),
        ("duration_s", 30.0),
        ("expected_max", s.expected_max),
        ("expected_max_sd", s.expected_max_sd),
        ("peak_factor", s.peak_factor),
    ] {
        assert_eq!(v[key].as_f64(), Some(want), "{key}");
    }
    // Rice and Davenport by hand from the printed moments.
    let g = |k: &str| v[k].as_f64().unwrap();
    let nu0 = (g("m2") / g("m0")).sqrt() / std::f64::consts::TAU;
    assert!(rel(g("zero_upcrossing_rate_hz"), nu0) < 1e-12);
    let r = (2.0 * (nu0 * 30.0).ln()).sqrt();
    assert!(rel(g("expected_max"), g("rms") * (r + 0.577_215_664_9 / r)) < 1e-9);
    assert_eq!(v["units"]["rms"], "m/s");
    assert_eq!(v["units"]["m2"], "(m/s)^2*(rad/s)^2");
    assert_eq!(v["units"]["zero_upcrossing_rate_hz"], "Hz");
    // --level adds the exceedance probability 1 − exp(−ν0 T exp(−x²/2σ²)).
    let x = 3.0 * s.rms;
    let level = format!("{x}");
    let mut with_level = args.to_vec();
    with_level.extend(["--level", level.as_str()]);
    let w = json(&with_level);
    let p = 1.0 - (-nu0 * 30.0 * (-4.5f64).exp()).exp();
    assert!(rel(w["exceedance_probability"].as_f64().unwrap(), p) < 1e-9);
    // Near the road the a < u0 note comes on stderr, as for psd.
    let (_, stderr) = ok(&["stats"]);
    assert!(stderr.contains("u0"), "{stderr}");
}

#[test]
fn stats_in_railway_mode_integrates_the_lines() {
    let v = json(&[
        "stats",
        "--preset",
        "coach",
        "--railway",
        "--fmin",
        "1",
        "--fmax",
        "80",
    ]);
    assert!(v["rms"].as_f64().unwrap() > 0.0);
    assert!(v["zero_upcrossing_rate_hz"].as_f64().unwrap() > 1.0);
}

#[test]
fn bad_stats_requests_are_named() {
    input_error(
        &["stats", "--duration", "0.01"],
        &["--duration", "expected zero up-crossings", "use at least"],
    );
    input_error(&["stats", "--duration", "-3"], &["--duration", "-3"]);
    input_error(&["stats", "--level", "-1"], &["--level", "-1", ">= 0"]);
    input_error(&["stats", "--fmin", "50", "--fmax", "5"], &["fmin"]);
    input_error(&["stats", "--quantity", "jerk"], &["jerk"]);
}
