//! Time statistics from the PSD ([`groundvib_engine::assess::stats`]): the spectral moments of known
//! spectra in closed form and of the model against an independent quadrature; Rice's rates,
//! Vanmarcke's bandwidth and Davenport's maximum against their formulas worked by hand for a
//! band-limited white spectrum; and all of them against counts on long seeded records
//! synthesised from the spectrum, within the sampling error.

use groundvib_engine::assess::stats::{Moments, TimeStats, EULER_GAMMA};
use groundvib_engine::assess::synthesis::synthesize;
use groundvib_engine::spectrum::{Convention, Curve, Quantity};
use groundvib_engine::tolerances::{
    BAND_REL_TOL, TEST_DAVENPORT_MODEL_SIGMA, TEST_EXCEEDANCE_MODEL, TEST_MAXIMA_SD_REL,
    TEST_WELCH_SIGMAS,
};
use groundvib_engine::{Model, Params};

use crate::common::{rel, TAU};

fn curve(f: Vec<f64>, psd: Vec<f64>) -> Curve {
    Curve {
        frequency_hz: f,
        psd,
        unit: String::new(),
        quantity: Quantity::Velocity,
        convention: Convention::OneSidedHz,
        evaluations: Vec::new(),
        converged: true,
        cell_averaged: false,
    }
}

/// The moments of a flat one-sided PSD `g` on `[f1, f2]`: `m_k = g (2π)^k (f2^(k+1) −
/// f1^(k+1))/(k + 1)`.
fn flat_moments(g: f64, f1: f64, f2: f64) -> [f64; 4] {
    [0, 1, 2, 4]
        .map(|k: i32| g * TAU.powi(k) * (f2.powi(k + 1) - f1.powi(k + 1)) / f64::from(k + 1))
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn moments_of_known_spectra_in_closed_form() {
    // Flat: 3e-4 per Hz on 2..8 Hz, a curve of 7 samples (a straight line on log-log axes).
    let f: Vec<f64> = (0..7).map(|i| 2.0 + i as f64).collect();
    let m = Moments::from_curve(&curve(f.clone(), vec![3e-4; 7]), 2.0, 8.0);
    let want = flat_moments(3e-4, 2.0, 8.0);
    for (got, want) in [m.m0, m.m1, m.m2, m.m4].iter().zip(want) {
        assert!(rel(*got, want) < 1e-12, "{got} vs {want}");
    }
    // A power law G = f^-2 on 1..10 Hz, sampled at 4 points: m0 = 0.9, m1 = 2π ln 10,
    // m2 = (2π)² · 9, m4 = (2π)⁴ (10³ − 1)/3.
    let f = vec![1.0, 2.0, 5.0, 10.0];
    let g: Vec<f64> = f.iter().map(|x: &f64| x.powi(-2)).collect();
    let m = Moments::from_curve(&curve(f, g), 1.0, 10.0);
    assert!(rel(m.m0, 0.9) < 1e-12);
    assert!(rel(m.m1, TAU * 10f64.ln()) < 1e-12);
    assert!(rel(m.m2, TAU * TAU * 9.0) < 1e-12);
    assert!(rel(m.m4, TAU.powi(4) * 999.0 / 3.0) < 1e-12);
    // The band clips the curve, and two-sided per rad/s curves count as their one-sided form.
    let m = Moments::from_curve(&curve(vec![1.0, 10.0], vec![1.0, 1e-2]), 2.0, 5.0);
    assert!(
        rel(m.m0, 0.5 - 0.2) < 1e-12,
        "∫_2^5 f^-2 df = 0.3: {}",
        m.m0
    );
    let mut two = curve(vec![1.0, 10.0], vec![1.0 / (2.0 * TAU), 1e-2 / (2.0 * TAU)]);
    two.convention = Convention::TwoSidedRad;
    assert!(rel(Moments::from_curve(&two, 2.0, 5.0).m0, 0.3) < 1e-12);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn model_moments_match_an_independent_quadrature() {
    // The paper's acceleration PSD over 1..20 Hz (both Doppler-split bounce peaks and the
    // wheel-hop hump inside): composite Simpson in ln f on 6001 nodes against the engine's
    // adaptive quadrature with breaks at the modes.
    let m = Model::new(&Params::paper());
    let (lo, hi) = (1.0f64, 20.0f64);
    let got = m.moments(Quantity::Acceleration, lo, hi).unwrap();
    let n = 6000;
    let h = (hi / lo).ln() / n as f64;
    let mut sums = [0.0; 4];
    for i in 0..=n {
        let f = lo * (h * i as f64).exp();
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let g = m.psd_at(f, Quantity::Acceleration, Convention::OneSidedHz) * f;
        for (s, k) in sums.iter_mut().zip([0, 1, 2, 4]) {
            *s += w * g * (TAU * f).powi(k);
        }
    }
    let simpson = sums.map(|s| s * h / 3.0);
    for (g, s) in [got.m0, got.m1, got.m2, got.m4].iter().zip(simpson) {
        assert!(rel(*g, s) < 100.0 * BAND_REL_TOL, "{g} vs Simpson {s}");
    }
    // The curve's cheap moments on the default 512-point axis are close to the exact ones.
    let c = m.curve(
        &groundvib_engine::FrequencyGrid::default_axis(),
        Quantity::Acceleration,
        Convention::OneSidedHz,
        groundvib_engine::Method::ClosedForm,
    );
    let cheap = Moments::from_curve(&c, lo, hi);
    assert!(rel(cheap.m0, got.m0) < 1e-2 && rel(cheap.m4, got.m4) < 1e-2);
    // m0 is the band mean square.
    let rms = m.band_rms(Quantity::Acceleration, lo, hi).unwrap();
    assert!(rel(got.m0.sqrt(), rms) < 10.0 * BAND_REL_TOL);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn rates_and_davenport_follow_their_formulas() {
    // Band-limited white noise on [f1, f2], worked by hand from the moments' closed forms:
    // ν0² = (f1² + f1 f2 + f2²)/3, ν_max² = 3 (f2⁵ − f1⁵)/(5 (f2³ − f1³)),
    // q² = 1 − (3/4)(f1 + f2)²/(f1² + f1 f2 + f2²).
    let (g, f1, f2) = (3e-4, 2.0f64, 8.0f64);
    let [m0, m1, m2, m4] = flat_moments(g, f1, f2);
    let m = Moments {
        m0,
        m1,
        m2,
        m4,
        band_hz: (f1, f2),
    };
    let t = 60.0;
    let s = TimeStats::new(&m, t).unwrap();
    let nu0 = ((f1 * f1 + f1 * f2 + f2 * f2) / 3.0).sqrt();
    let numax = (3.0 * (f2.powi(5) - f1.powi(5)) / (5.0 * (f2.powi(3) - f1.powi(3)))).sqrt();
    let q = (1.0 - 0.75 * (f1 + f2).powi(2) / (f1 * f1 + f1 * f2 + f2 * f2)).sqrt();
    assert!(rel(s.zero_upcrossing_rate_hz, nu0) < 1e-12); // 5.2915 Hz
    assert!(rel(s.maxima_rate_hz, numax) < 1e-12);
    assert!(rel(s.irregularity_factor, nu0 / numax) < 1e-12);
    assert!(rel(s.bandwidth_vanmarcke, q) < 1e-12);
    assert!(rel(s.rms, (g * 6.0).sqrt()) < 1e-12);
    // Davenport: ν0T = 317.490, √(2 ln ν0T) = 3.39424, E[max]/σ = 3.39424 + 0.57722/3.39424
    // = 3.56430, sd/σ = (π/√6)/3.39424 = 0.377860.
    let r = (2.0 * (nu0 * t).ln()).sqrt();
    assert!(rel(s.peak_factor, r + EULER_GAMMA / r) < 1e-12);
    assert!((s.peak_factor - 3.56430).abs() < 1e-5, "{}", s.peak_factor);
    assert!((s.expected_max_sd / s.rms - 0.377860).abs() < 1e-6);
    assert!(s.davenport_reliable());
    // Up-crossings of a level: ν_x = ν0 e^{−x²/2σ²}; P(exceeded in T) = 1 − e^{−ν_x T}.
    let x = 3.0 * s.rms;
    assert!(rel(s.upcrossing_rate_hz(x), nu0 * (-4.5f64).exp()) < 1e-12);
    let p = s.exceedance_probability(x).unwrap();
    assert!(rel(p, 1.0 - (-nu0 * t * (-4.5f64).exp()).exp()) < 1e-12);
    assert!(s.exceedance_probability(0.0).unwrap() > 0.999_999);
    // Bad inputs are errors naming the value.
    assert_eq!(
        TimeStats::new(&m, 0.1).unwrap_err().key(),
        Some("duration_s"),
        "ν0T = 0.53 < 1"
    );
    assert!(TimeStats::new(&m, f64::NAN).is_err());
    assert_eq!(
        s.exceedance_probability(-1.0).unwrap_err().key(),
        Some("level")
    );
    let zero = Moments { m0: 0.0, ..m };
    assert!(TimeStats::new(&zero, t).is_err());
}

/// Count zero up-crossings (from below zero to at or above it) and local maxima of a record.
fn crossings_and_maxima(x: &[f64]) -> (usize, usize) {
    let up = x.windows(2).filter(|w| w[0] < 0.0 && w[1] >= 0.0).count();
    let max = x.windows(3).filter(|w| w[1] > w[0] && w[1] >= w[2]).count();
    (up, max)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn synthesised_records_cross_and_peak_as_predicted() {
    // Band-limited white noise on 2..8 Hz at 400 Hz (50 samples per cycle at 8 Hz, so that the
    // sampled record shows its maxima), 2^21 samples (5243 s) in 262 blocks of 20 s.
    let (g, f1, f2, fs, n) = (3e-4, 2.0, 8.0, 400.0, 1usize << 21);
    let psd = |f: f64| if (f1..=f2).contains(&f) { g } else { 0.0 };
    let df = fs / n as f64;
    // The record's own moments: the sum over its FFT lines (the rectangle rule of ∫).
    let mut m = [0.0f64; 4];
    for k in 1..n / 2 {
        let f = k as f64 * df;
        for (mk, j) in m.iter_mut().zip([0, 1, 2, 4]) {
            *mk += psd(f) * df * (TAU * f).powi(j);
        }
    }
    let moments = Moments {
        m0: m[0],
        m1: m[1],
        m2: m[2],
        m4: m[3],
        band_hz: (f1, f2),
    };
    let block_s = 20.0;
    let s = TimeStats::new(&moments, block_s).unwrap();
    let r = synthesize(psd, fs, n, 2024).unwrap();
    let x = r.samples();
    let duration = n as f64 / fs;
    let (up, maxima) = crossings_and_maxima(x);
    // Counts of a stationary Gaussian process: their variance is below the Poisson value
    // (crossings are more regular than a Poisson stream), so √(expected count) is a
    // conservative standard error.
    let want_up = s.zero_upcrossing_rate_hz * duration;
    let want_max = s.maxima_rate_hz * duration;
    assert!(
        (up as f64 - want_up).abs() < TEST_WELCH_SIGMAS * want_up.sqrt(),
        "zero up-crossings {up}, Rice {want_up:.0}"
    );
    assert!(
        (maxima as f64 - want_max).abs() < TEST_WELCH_SIGMAS * want_max.sqrt(),
        "maxima {maxima}, Rice {want_max:.0}"
    );
    // Block maxima against Davenport (ν0T = 106 per block): the mean within its sampling
    // error plus TEST_DAVENPORT_MODEL_SIGMA σ for the asymptotic form (Davenport's expansion drops O(1/ln²ν0T)
    // terms; the Poisson picture of the up-crossings is itself an approximation).
    let per = (block_s * fs) as usize;
    let blocks: Vec<f64> = x
        .chunks_exact(per)
        .map(|c| c.iter().copied().fold(f64::NEG_INFINITY, f64::max))
        .collect();
    let nb = blocks.len() as f64;
    let mean = blocks.iter().sum::<f64>() / nb;
    let sd = (blocks.iter().map(|b| (b - mean).powi(2)).sum::<f64>() / (nb - 1.0)).sqrt();
    let se = s.expected_max_sd / nb.sqrt();
    assert!(
        (mean - s.expected_max).abs() < TEST_WELCH_SIGMAS * se + TEST_DAVENPORT_MODEL_SIGMA * s.rms,
        "mean block maximum {mean}, Davenport {} ± {se}",
        s.expected_max
    );
    // The spread of the block maxima is Davenport's sd.
    assert!(
        rel(sd, s.expected_max_sd) < TEST_MAXIMA_SD_REL,
        "sd {sd} vs {}",
        s.expected_max_sd
    );
    // The largest magnitude (a PPV's statistic) against the block maxima of |x|.
    let abs_blocks: Vec<f64> = x
        .chunks_exact(per)
        .map(|c| c.iter().fold(0.0f64, |m, v| m.max(v.abs())))
        .collect();
    let abs_mean = abs_blocks.iter().sum::<f64>() / nb;
    let (peak, peak_sd) = s.expected_abs_max();
    assert!(
        (abs_mean - peak).abs()
            < TEST_WELCH_SIGMAS * peak_sd / nb.sqrt() + TEST_DAVENPORT_MODEL_SIGMA * s.rms,
        "mean block |max| {abs_mean}, Davenport with 2ν0 {peak}"
    );
    let pa = s.abs_exceedance_probability(peak).unwrap();
    let frac = abs_blocks.iter().filter(|b| **b > peak).count() as f64 / nb;
    assert!(
        (frac - pa).abs()
            < TEST_WELCH_SIGMAS * (pa * (1.0 - pa) / nb).sqrt() + TEST_EXCEEDANCE_MODEL,
        "|x| exceedance fraction {frac} vs {pa}"
    );
    // The exceedance probability of a level near the median maximum against the fraction of
    // blocks whose maximum passes it (binomial standard error, plus TEST_EXCEEDANCE_MODEL for
    // the Poisson model of the up-crossings).
    let level = s.expected_max;
    let p = s.exceedance_probability(level).unwrap();
    let frac = blocks.iter().filter(|b| **b > level).count() as f64 / nb;
    let se = (p * (1.0 - p) / nb).sqrt();
    assert!(
        (frac - p).abs() < TEST_WELCH_SIGMAS * se + TEST_EXCEEDANCE_MODEL,
        "fraction {frac} vs P {p} ± {se}"
    );
}

/// A vehicle mix's moments, band RMS and one-third-octave bands (sums over the independent
/// streams) equal the same integrals of the mix's total curve, sampled densely and integrated
/// apart (`Moments::from_curve`, `curve_band_rms`); its report is of that total.
#[test]
fn a_mix_adds_its_streams_moments_and_mean_squares() {
    use groundvib_engine::assess::bands::curve_band_rms;
    use groundvib_engine::assess::criteria::Criterion;
    use groundvib_engine::assess::report::Report;
    use groundvib_engine::model::mix::{Mix, StreamSpec};
    use groundvib_engine::spectrum::FrequencyGrid;
    use groundvib_engine::tolerances::TEST_MIX_SUM_REL;
    use groundvib_engine::Method;
    let p = Params::paper();
    let mix = Mix::new(
        &p,
        &[
            StreamSpec::of_preset("car", 1200.0, 2.0),
            StreamSpec::of_preset("truck", 150.0, 5.0),
        ],
    )
    .unwrap();
    let (lo, hi) = (0.5, 100.0);
    let grid = FrequencyGrid::log_spaced(lo, hi, 6000).unwrap();
    let (total, _) = mix.curves(
        &grid,
        Quantity::Velocity,
        Convention::OneSidedHz,
        Method::ClosedForm,
    );
    let m = mix.moments(Quantity::Velocity, lo, hi).unwrap();
    let want = Moments::from_curve(&total, lo, hi);
    for (got, want, k) in [
        (m.m0, want.m0, 0),
        (m.m1, want.m1, 1),
        (m.m2, want.m2, 2),
        (m.m4, want.m4, 4),
    ] {
        assert!(
            rel(got, want) < TEST_MIX_SUM_REL,
            "m{k}: {got} vs the total curve's {want}"
        );
    }
    let rms = mix.band_rms(Quantity::Velocity, lo, hi).unwrap();
    assert!(rel(rms, total.band_rms(lo, hi)) < TEST_MIX_SUM_REL);
    assert!(rel(rms * rms, m.m0) < 1e-9, "RMS² = m0");
    let bands = mix.third_octave_rms(Quantity::Velocity, lo, hi).unwrap();
    let sampled = curve_band_rms(&total);
    let mut compared = 0;
    for b in &bands {
        if let Some(s) = sampled.iter().find(|s| s.band.index == b.band.index) {
            assert!(
                rel(b.rms, s.rms) < TEST_MIX_SUM_REL,
                "{} Hz: {} vs {}",
                b.band.centre_hz,
                b.rms,
                s.rms
            );
            compared += 1;
        }
    }
    assert!(compared >= 20, "{compared} bands compared");
    let r = Report::build_mix(
        &mix,
        &p,
        &[Criterion::by_id("vc-e").unwrap()],
        (lo, hi),
        60.0,
    )
    .unwrap();
    assert!(rel(r.overall.velocity_rms, rms) < 1e-12);
    assert!(rel(r.time_statistics.rms, m.m0.sqrt()) < 1e-12);
    assert!(r
        .caveats
        .iter()
        .any(|c| c.contains("2 independent streams (car, truck)")));
    // more traffic, more vibration: the total exceeds each stream alone
    for s in mix.streams() {
        assert!(
            Model::new(&s.params)
                .band_rms(Quantity::Velocity, lo, hi)
                .unwrap()
                < rms
        );
    }
}
