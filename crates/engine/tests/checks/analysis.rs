//! Site investigation from records ([`groundvib_engine::measured::analysis`]), checked on synthetic
//! records whose answers are known: seeded white noise (Welch level and its confidence band),
//! a fractionally delayed and attenuated copy of a band-limited signal (delay and velocity), a
//! known FIR filter (H1 and coherence), RMS values made with a known attenuation, the paper's
//! shear modulus, and bad inputs (errors, never panics).

use groundvib_engine::measured::analysis::{
    attenuation_coefficient, cross_correlation, cross_spectrum, damping_from_attenuation,
    loss_factor, peak_lag, rms, shear_modulus, wave_velocity, welch, Record, WelchOptions, Window,
};
use groundvib_engine::tolerances::{
    TEST_ATTENUATION_REL, TEST_COHERENCE_MIN, TEST_G0_PA, TEST_H1_REL, TEST_LAG_SAMPLES,
    TEST_VELOCITY_REL, TEST_WELCH_PARSEVAL_REL, TEST_WELCH_SIGMAS,
};
use groundvib_engine::Error;
use num_complex::Complex64;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use realfft::RealFftPlanner;

const TAU: f64 = std::f64::consts::TAU;

/// `n` independent standard normal values (Box–Muller) from a seeded ChaCha8 stream.
fn normals(seed: u64, n: usize) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::with_capacity(n + 1);
    while out.len() < n {
        let u1: f64 = 1.0 - rng.random::<f64>(); // (0, 1]
        let u2: f64 = rng.random::<f64>();
        let r = (-2.0 * u1.ln()).sqrt();
        out.push(r * (TAU * u2).cos());
        out.push(r * (TAU * u2).sin());
    }
    out.truncate(n);
    out
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn white_noise_level_is_within_the_welch_confidence_band() {
    let (n, fs, sigma) = (65_536, 500.0, 2.0);
    let x: Vec<f64> = normals(0x5eed_0001, n).iter().map(|v| sigma * v).collect();
    let rec = Record::new(x, fs).unwrap();
    let opts = WelchOptions::default();
    let s = welch(&rec, &opts).unwrap();
    assert_eq!(s.segment, 1024);
    let expected = 2.0 * sigma * sigma / fs;

    // Relative variance of one bin (Welch 1967, overlapped segments).
    let w = Window::Hann.weights(s.segment);
    let var_bin = crate::common::welch_bin_rel_variance(&w, s.segment / 2, s.averages);
    assert_eq!(s.averages, 127);

    // Every interior bin within the band.
    let bins = &s.psd[1..s.psd.len() - 1];
    let band = TEST_WELCH_SIGMAS * var_bin.sqrt();
    for (i, g) in bins.iter().enumerate() {
        let r = g / expected;
        assert!(
            (r - 1.0).abs() < band,
            "bin {}: G/G0 = {r}, band ±{band}",
            i + 1
        );
    }
    // The mean over interior bins: Hann makes the periodogram values of neighbouring bins
    // correlated, with |X| correlation coefficients −2/3 (lag 1) and 1/6 (lag 2) from the
    // window's DFT (−1/4, 1/2, −1/4), so |X|² correlations 4/9 and 1/36.
    let m = bins.len() as f64;
    let var_mean = var_bin * (1.0 + 2.0 * (4.0 / 9.0 + 1.0 / 36.0)) / m;
    let mean = bins.iter().sum::<f64>() / m / expected;
    let band_mean = TEST_WELCH_SIGMAS * var_mean.sqrt();
    assert!(
        (mean - 1.0).abs() < band_mean,
        "mean G/G0 = {mean}, band ±{band_mean}"
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn rectangular_welch_is_parseval_exact() {
    let (n, fs) = (4096, 100.0);
    let x = normals(0x5eed_0002, n);
    let rec = Record::new(x.clone(), fs).unwrap();
    let opts = WelchOptions {
        segment: Some(256),
        overlap: 0.0,
        window: Window::Rectangular,
    };
    let s = welch(&rec, &opts).unwrap();
    let df = fs / 256.0;
    let total: f64 = s.psd.iter().sum::<f64>() * df;
    let mut var = 0.0;
    for seg in x.chunks(256) {
        let m = seg.iter().sum::<f64>() / 256.0;
        var += seg.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / 256.0;
    }
    var /= 16.0;
    assert_eq!(s.averages, 16);
    assert!(
        (total / var - 1.0).abs() < TEST_WELCH_PARSEVAL_REL,
        "{total} vs {var}"
    );
}

/// Band-limited (0 < f < 0.1 fs) Gaussian signal and a copy delayed by `delay` samples (FFT
/// phase shift, exact for this periodic band-limited signal) and scaled by `gain`.
fn delayed_pair(seed: u64, n: usize, delay: f64, gain: f64) -> (Vec<f64>, Vec<f64>) {
    let mut planner = RealFftPlanner::<f64>::new();
    let fwd = planner.plan_fft_forward(n);
    let inv = planner.plan_fft_inverse(n);
    let mut input = normals(seed, n);
    let mut spec = fwd.make_output_vec();
    fwd.process(&mut input, &mut spec).unwrap();
    let cut = n / 10;
    for (k, c) in spec.iter_mut().enumerate() {
        if k == 0 || k > cut {
            *c = Complex64::new(0.0, 0.0);
        }
    }
    let mut shifted: Vec<Complex64> = spec
        .iter()
        .enumerate()
        .map(|(k, c)| gain * c * Complex64::from_polar(1.0, -TAU * k as f64 * delay / n as f64))
        .collect();
    let mut x = inv.make_output_vec();
    let mut y = inv.make_output_vec();
    inv.process(&mut spec, &mut x).unwrap();
    inv.process(&mut shifted, &mut y).unwrap();
    (x, y)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn fractional_delay_and_velocity_are_recovered() {
    let (n, fs, delay, distance) = (8192, 1000.0, 12.37, 10.0);
    let (x, y) = delayed_pair(0x5eed_0003, n, delay, 0.3);
    let (x, y) = (Record::new(x, fs).unwrap(), Record::new(y, fs).unwrap());
    let lag = peak_lag(&x, &y, 0.05).unwrap();
    let err = (lag * fs - delay).abs();
    assert!(
        err < TEST_LAG_SAMPLES,
        "lag {} samples, error {err}",
        lag * fs
    );
    // The reverse pair lags the other way.
    let back = peak_lag(&y, &x, 0.05).unwrap();
    assert!(
        (back * fs + delay).abs() < TEST_LAG_SAMPLES,
        "{}",
        back * fs
    );
    let v = wave_velocity(distance, lag).unwrap();
    let v_true = distance / (delay / fs);
    assert!(
        (v / v_true - 1.0).abs() < TEST_VELOCITY_REL,
        "{v} vs {v_true}"
    );
    // The correlation coefficient is normalised: close to 1 at the peak for a scaled copy.
    let c = cross_correlation(&x, &y).unwrap();
    let peak = c.coefficient.iter().cloned().fold(f64::MIN, f64::max);
    assert!(peak > 0.9 && peak <= 1.0, "peak coefficient {peak}");
    assert_eq!(c.lag_s.len(), 2 * n - 1);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn h1_and_coherence_of_a_known_fir_filter() {
    let (n, fs) = (32_768, 200.0);
    let h = [0.25, 0.5, 0.25];
    let x = normals(0x5eed_0004, n);
    let y: Vec<f64> = (0..n)
        .map(|i| {
            h.iter()
                .enumerate()
                .filter(|(k, _)| i >= *k)
                .map(|(k, hk)| hk * x[i - k])
                .sum()
        })
        .collect();
    let (xr, yr) = (Record::new(x, fs).unwrap(), Record::new(y, fs).unwrap());
    let cs = cross_spectrum(&xr, &yr, &WelchOptions::default()).unwrap();
    let h1 = cs.h1();
    let coh = cs.coherence();
    let mut worst_h: f64 = 0.0;
    let mut worst_c: f64 = 1.0;
    for (i, f) in cs.frequency_hz.iter().enumerate() {
        // Passband: |H| = cos²(π f/fs) >= 1/2 for f <= fs/4; skip DC (means removed).
        if *f == 0.0 || *f > fs / 4.0 {
            continue;
        }
        let exact: Complex64 = h
            .iter()
            .enumerate()
            .map(|(k, hk)| hk * Complex64::from_polar(1.0, -TAU * f * k as f64 / fs))
            .sum();
        worst_h = worst_h.max((h1[i] - exact).norm() / exact.norm());
        worst_c = worst_c.min(coh[i]);
    }
    assert!(worst_h < TEST_H1_REL, "H1 relative error {worst_h}");
    assert!(worst_c > TEST_COHERENCE_MIN, "coherence {worst_c}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn attenuation_coefficient_from_synthetic_rms() {
    let (n, fs) = (16_384, 500.0);
    let (d, l0, ly, sigma0): (f64, f64, f64, f64) = (0.04, 5.0, 30.0, 1e-3);
    let sigma_y = sigma0 * (l0 / ly).sqrt() * (-d * (ly - l0)).exp();
    let near: Vec<f64> = normals(0x5eed_0005, n).iter().map(|v| sigma0 * v).collect();
    let far: Vec<f64> = normals(0x5eed_0006, n)
        .iter()
        .map(|v| sigma_y * v)
        .collect();
    let (s0, sy) = (
        rms(&Record::new(near, fs).unwrap()),
        rms(&Record::new(far, fs).unwrap()),
    );
    let est = attenuation_coefficient(s0, l0, sy, ly).unwrap();
    assert!((est / d - 1.0).abs() < TEST_ATTENUATION_REL, "d = {est}");
    // Exact amplitudes give d back to rounding.
    let exact = attenuation_coefficient(sigma0, l0, sigma_y, ly).unwrap();
    assert!((exact / d - 1.0).abs() < 1e-12);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn paper_shear_modulus_loss_factor_and_damping() {
    // Benčat (1993): v_R = 180.38 m/s, ρ = 1982 kg/m³, F_RE = 1.0695012 → G0 = 68.9 MPa.
    let g0 = shear_modulus(180.38, 1982.0, 1.0695012).unwrap();
    assert!((g0 - 68.9e6).abs() < TEST_G0_PA, "G0 = {g0} Pa");
    // Loss factor σ = d λ_R/π: d = 0.04 1/m over λ_R = 20 m → 0.8/π.
    let sigma = loss_factor(0.04, 20.0).unwrap();
    assert!((sigma - 0.8 / std::f64::consts::PI).abs() < 1e-15);
    // Amplitude decays by e^{−πσ} per wavelength.
    assert!(((-std::f64::consts::PI * sigma).exp() - (-0.04f64 * 20.0).exp()).abs() < 1e-15);
    // D from d: the engine's factor e^{−Dω²r/(2v_R)} then decays as e^{−d r}.
    let (d, v_r, lambda) = (0.04, 180.38, 20.0);
    let big_d = damping_from_attenuation(d, v_r, lambda).unwrap();
    let omega = TAU * v_r / lambda;
    assert!((big_d * omega * omega / (2.0 * v_r) / d - 1.0).abs() < 1e-12);
}

fn message(e: Error) -> String {
    assert!(e.key().is_none());
    e.to_string()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn bad_inputs_are_errors_not_panics() {
    let mut nan = vec![0.0; 32];
    nan[7] = f64::NAN;
    assert!(message(Record::new(nan, 10.0).unwrap_err()).contains("samples[7]"));
    assert!(message(Record::new(vec![0.0; 15], 10.0).unwrap_err()).contains("samples"));
    for fs in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(message(Record::new(vec![0.0; 32], fs).unwrap_err()).contains("sample_rate_hz"));
    }
    let rec = Record::new(normals(1, 64), 10.0).unwrap();
    let long = WelchOptions {
        segment: Some(65),
        ..WelchOptions::default()
    };
    assert!(message(welch(&rec, &long).unwrap_err()).contains("segment"));
    let short = WelchOptions {
        segment: Some(7),
        ..WelchOptions::default()
    };
    assert!(message(welch(&rec, &short).unwrap_err()).contains("segment"));
    for overlap in [-0.1, 0.96, f64::NAN] {
        let o = WelchOptions {
            overlap,
            ..WelchOptions::default()
        };
        assert!(message(welch(&rec, &o).unwrap_err()).contains("overlap"));
    }
    // Default segment is clamped to a short record.
    assert_eq!(welch(&rec, &WelchOptions::default()).unwrap().segment, 64);
    // Mismatched records.
    let other_rate = Record::new(normals(2, 64), 20.0).unwrap();
    let other_len = Record::new(normals(3, 65), 10.0).unwrap();
    for other in [&other_rate, &other_len] {
        assert!(cross_spectrum(&rec, other, &WelchOptions::default()).is_err());
        assert!(cross_correlation(&rec, other).is_err());
        assert!(peak_lag(&rec, other, 1.0).is_err());
    }
    let constant = Record::new(vec![1.0; 64], 10.0).unwrap();
    assert!(cross_correlation(&rec, &constant).is_err());
    assert!(message(peak_lag(&rec, &rec, 0.01).unwrap_err()).contains("max_lag_s"));
    assert!(message(peak_lag(&rec, &rec, f64::NAN).unwrap_err()).contains("max_lag_s"));
    assert!(message(wave_velocity(0.0, 1.0).unwrap_err()).contains("distance_m"));
    assert!(message(wave_velocity(1.0, -1.0).unwrap_err()).contains("lag_s"));
    assert!(
        message(attenuation_coefficient(f64::NAN, 1.0, 1.0, 2.0).unwrap_err()).contains("sigma0")
    );
    assert!(message(attenuation_coefficient(1.0, 0.0, 1.0, 2.0).unwrap_err()).contains("l0"));
    assert!(message(attenuation_coefficient(1.0, 1.0, -1.0, 2.0).unwrap_err()).contains("sigma_y"));
    assert!(
        message(attenuation_coefficient(1.0, 1.0, 1.0, f64::INFINITY).unwrap_err()).contains("ly")
    );
    assert!(attenuation_coefficient(1.0, 2.0, 1.0, 2.0).is_err());
    assert!(message(shear_modulus(0.0, 1.0, 1.0).unwrap_err()).contains("v_r"));
    assert!(message(shear_modulus(1.0, -1.0, 1.0).unwrap_err()).contains("rho"));
    assert!(message(shear_modulus(1.0, 1.0, f64::NAN).unwrap_err()).contains("f_re"));
    assert!(message(loss_factor(-1.0, 1.0).unwrap_err()).contains("d ="));
    assert!(message(loss_factor(1.0, 0.0).unwrap_err()).contains("lambda_r"));
    assert!(
        message(damping_from_attenuation(1.0, 1.0, f64::NAN).unwrap_err()).contains("lambda_r")
    );
    assert!(message(damping_from_attenuation(1.0, 0.0, 1.0).unwrap_err()).contains("v_r"));
}

/// The Rayleigh equation `x³ − 8x² + (24 − 16κ)x − 16(1 − κ) = 0`, `x = (v_R/v_S)²`,
/// `κ = (v_S/v_P)² = (1 − 2ν)/(2(1 − ν))` (Viktorov 1967): the root in (0, 1) by bisection.
fn rayleigh_ratio_sq(nu: f64) -> f64 {
    let k = (1.0 - 2.0 * nu) / (2.0 * (1.0 - nu));
    let p = |x: f64| x * x * x - 8.0 * x * x + (24.0 - 16.0 * k) * x - 16.0 * (1.0 - k);
    let (mut lo, mut hi) = (1e-6, 1.0 - 1e-12);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if p(lo) * p(mid) <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn paper_f_re_is_not_the_elastic_rayleigh_ratio() {
    // Known values: v_R/v_S = 0.9194 at ν = 1/4 (Rayleigh 1885: x = 2 − 2/√3), 0.9553 at ν = 1/2.
    assert!((rayleigh_ratio_sq(0.25).sqrt() - 0.919_402).abs() < 1e-6);
    assert!((rayleigh_ratio_sq(0.25) - (2.0 - 2.0 / 3f64.sqrt())).abs() < 1e-12);
    assert!((rayleigh_ratio_sq(0.5).sqrt() - 0.955_313).abs() < 1e-6);
    let elastic = 1.0 / rayleigh_ratio_sq(0.38);
    assert!((elastic - 1.1332).abs() < 1e-4, "{elastic}");
    // The paper's F_RE lies below the incompressible limit 1/x(ν = 1/2) = 1.0957: no ν gives it.
    assert!(groundvib_engine::measured::site::PAPER_F_RE < 1.0 / rayleigh_ratio_sq(0.5));
}
