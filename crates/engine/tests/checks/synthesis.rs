//! Synthesis of random records from a PSD ([`groundvib_engine::assess::synthesis`]): the sample
//! variance against `∫ G df`, and the Welch estimate of a record synthesised from the paper's
//! predicted ground PSD against the prediction, within the estimator's confidence band.

use groundvib_engine::assess::synthesis::synthesize;
use groundvib_engine::measured::analysis::{welch, WelchOptions, Window};
use groundvib_engine::tolerances::TEST_WELCH_SIGMAS;
use groundvib_engine::{Convention, FrequencyGrid, Method, Model, Params, Quantity};

use crate::common::welch_bin_rel_variance;

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn variance_is_the_integral_of_the_psd_within_sampling_error() {
    // Band-limited spectrum: G = 1e-2 per Hz on 5..15 Hz at fs = 100 Hz, ∫G df = 0.1.
    let (fs, n) = (100.0, 1 << 16);
    let g = |f: f64| if (5.0..15.0).contains(&f) { 1e-2 } else { 0.0 };
    let df = fs / n as f64;
    let lines = (1..n / 2).filter(|&k| g(k as f64 * df) > 0.0).count();
    let integral = lines as f64 * 1e-2 * df;
    for seed in 0..4 {
        let r = synthesize(g, fs, n, seed).unwrap();
        let var = r.samples().iter().map(|x| x * x).sum::<f64>() / n as f64;
        // Var(x̄²) for 2·lines independent equal Gaussian amplitudes: relative sd = 1/√lines.
        let sd = integral / (lines as f64).sqrt();
        assert!(
            (var - integral).abs() < TEST_WELCH_SIGMAS * sd,
            "seed {seed}: variance {var}, ∫G df = {integral} ± {sd}"
        );
        assert!(r.mean().abs() < 1e-12, "no DC term");
    }
    // Same seed, same record.
    assert_eq!(
        synthesize(g, fs, 1024, 9).unwrap(),
        synthesize(g, fs, 1024, 9).unwrap()
    );
    assert!(synthesize(g, fs, 1023, 9).is_err());
    assert!(synthesize(g, 0.0, 1024, 9).is_err());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn welch_of_a_record_from_the_model_psd_matches_the_model() {
    let model = Model::new(&Params::paper());
    let grid = FrequencyGrid::log_spaced(0.2, 40.0, 300).unwrap();
    let curve = model.curve(
        &grid,
        Quantity::Acceleration,
        Convention::OneSidedHz,
        Method::ClosedForm,
    );
    // The model between grid points, log-log (the same function feeds both sides).
    let g = |f: f64| -> f64 {
        let x = &curve.frequency_hz;
        if !(f >= x[0] && f <= x[x.len() - 1]) {
            return 0.0;
        }
        let j = x.partition_point(|&v| v < f).max(1);
        let t = (f / x[j - 1]).ln() / (x[j] / x[j - 1]).ln();
        curve.psd[j - 1] * (curve.psd[j] / curve.psd[j - 1]).powf(t)
    };
    let (fs, n) = (80.0, 1 << 18);
    let rec = synthesize(g, fs, n, 0x9e37).unwrap();
    let opts = WelchOptions {
        segment: Some(2048),
        overlap: 0.5,
        window: Window::Hann,
    };
    let s = welch(&rec, &opts).unwrap();
    let w = Window::Hann.weights(2048);
    let band = TEST_WELCH_SIGMAS * welch_bin_rel_variance(&w, 1024, s.averages).sqrt();
    let mut checked = 0;
    let mut outside = 0;
    for (&f, &est) in s.frequency_hz.iter().zip(&s.psd) {
        if !(1.0..=30.0).contains(&f) {
            continue;
        }
        checked += 1;
        if (est / g(f) - 1.0).abs() > band {
            outside += 1;
        }
    }
    assert!(checked > 700, "{checked}");
    // At 5σ a Gaussian estimator leaves essentially none outside; allow leakage at a handful
    // of bins next to the steepest slopes.
    assert!(
        outside * 200 < checked,
        "{outside} of {checked} bins outside ±{band}"
    );
}
