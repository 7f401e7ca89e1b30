//! Site investigation of a multi-station record ([`groundvib_engine::measured::site`]) on synthetic
//! stations with a known delay (wave velocity) and a known eq. (12) attenuation.

use groundvib_engine::assess::synthesis::synthesize;
use groundvib_engine::measured::analysis::{Record, WelchOptions};
use groundvib_engine::measured::site::{analyze, SiteOptions, StationRecord, PAPER_F_RE};
use groundvib_engine::tolerances::{TEST_ATTENUATION_REL, TEST_VELOCITY_REL};
use num_complex::Complex64;
use realfft::RealFftPlanner;

use crate::common::{rel, TAU};

/// `x(t − tau)` for a periodic record, by a phase shift of every Fourier line.
fn delayed(x: &Record, tau: f64, gain: f64) -> Record {
    let n = x.len();
    let fs = x.sample_rate_hz();
    let mut planner = RealFftPlanner::<f64>::new();
    let fwd = planner.plan_fft_forward(n);
    let inv = planner.plan_fft_inverse(n);
    let mut input = x.samples().to_vec();
    let mut spec = fwd.make_output_vec();
    fwd.process(&mut input, &mut spec).unwrap();
    for (k, c) in spec.iter_mut().enumerate() {
        let f = k as f64 * fs / n as f64;
        *c *= Complex64::from_polar(gain / n as f64, -TAU * f * tau);
    }
    spec[0].im = 0.0;
    spec[n / 2].im = 0.0;
    let mut out = inv.make_output_vec();
    inv.process(&mut spec, &mut out).unwrap();
    Record::new(out, fs).unwrap()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn three_stations_give_velocity_attenuation_and_soil_values() {
    let (fs, n) = (256.0, 1 << 15);
    // Band-limited 4–24 Hz source.
    let src = synthesize(
        |f| if (4.0..24.0).contains(&f) { 1e-4 } else { 0.0 },
        fs,
        n,
        11,
    )
    .unwrap();
    let (v, d) = (150.0, 0.02);
    let at = |l0: f64, ly: f64| (l0 / ly).sqrt() * (-d * (ly - l0)).exp();
    let r10 = src.clone();
    let r30 = delayed(&src, 20.0 / v, at(10.0, 30.0));
    let r70 = delayed(&src, 60.0 / v, at(10.0, 70.0));
    // Given out of order: the analysis sorts by distance.
    let stations = [
        StationRecord {
            name: "far",
            distance_m: 70.0,
            record: &r70,
        },
        StationRecord {
            name: "near",
            distance_m: 10.0,
            record: &r10,
        },
        StationRecord {
            name: "mid",
            distance_m: 30.0,
            record: &r30,
        },
    ];
    let opts = SiteOptions {
        welch: WelchOptions {
            segment: Some(1024),
            ..WelchOptions::default()
        },
        band_hz: (5.0, 23.0),
        ..SiteOptions::default()
    };
    let a = analyze(&stations, &opts).unwrap();
    assert_eq!(a.sample_rate_hz, fs);
    let names: Vec<&str> = a.channels.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["near", "mid", "far"]);
    assert_eq!(a.pairs.len(), 2);
    assert_eq!(a.curves.len(), 2);
    for (p, sep) in a.pairs.iter().zip([20.0, 40.0]) {
        assert_eq!(p.separation_m, sep);
        assert!(rel(p.lag_s, sep / v) * sep / v * fs < 0.1, "{p:?}");
        let vel = p.velocity_m_s.unwrap();
        assert!(rel(vel, v) < TEST_VELOCITY_REL, "{p:?}");
        assert!(rel(p.attenuation_per_m, d) < TEST_ATTENUATION_REL, "{p:?}");
        assert!(p.coherence_mean > 0.99, "{p:?}");
        assert!(p.peak_correlation > 0.99, "{p:?}");
        // The derived values follow their formulas.
        assert!(rel(p.shear_modulus_pa.unwrap(), vel * vel * 1982.0 * PAPER_F_RE) < 1e-12);
        let lambda = p.wavelength_m.unwrap();
        assert!(rel(lambda, vel / p.dominant_hz) < 1e-12);
        assert!((4.0..=24.0).contains(&p.dominant_hz), "{p:?}");
        assert!(
            rel(
                p.loss_factor.unwrap(),
                p.attenuation_per_m * lambda / std::f64::consts::PI
            ) < 1e-12
        );
        let w = TAU * vel / lambda;
        assert!(
            rel(
                p.damping_s.unwrap(),
                2.0 * vel * p.attenuation_per_m / (w * w)
            ) < 1e-12
        );
    }
    assert!(a.warnings.is_empty(), "{:?}", a.warnings);
    // The correlation curve peaks at the reported lag.
    let c = &a.curves[0];
    let i = (0..c.correlation.len())
        .max_by(|&i, &j| c.correlation[i].total_cmp(&c.correlation[j]))
        .unwrap();
    assert!((c.lag_s[i] - a.pairs[0].lag_s).abs() <= 1.0 / fs);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn site_analysis_reports_bad_setups() {
    let r = synthesize(|_| 1e-3, 100.0, 256, 1).unwrap();
    let o = SiteOptions::default();
    assert!(analyze(&[], &o)
        .unwrap_err()
        .to_string()
        .contains("no station"));
    let same = [
        StationRecord {
            name: "a",
            distance_m: 5.0,
            record: &r,
        },
        StationRecord {
            name: "b",
            distance_m: 5.0,
            record: &r,
        },
    ];
    assert!(analyze(&same, &o)
        .unwrap_err()
        .to_string()
        .contains("both at 5 m"));
    let bad = [StationRecord {
        name: "a",
        distance_m: -1.0,
        record: &r,
    }];
    assert!(analyze(&bad, &o)
        .unwrap_err()
        .to_string()
        .contains("station `a`"));
    let long = SiteOptions {
        welch: WelchOptions {
            segment: Some(4096),
            ..WelchOptions::default()
        },
        ..SiteOptions::default()
    };
    let one = [StationRecord {
        name: "a",
        distance_m: 5.0,
        record: &r,
    }];
    let e = analyze(&one, &long).unwrap_err().to_string();
    assert!(e.contains("station `a`") && e.contains("4096"), "{e}");
    // A reversed pair (the further station leads and is stronger): no velocity, no loss
    // factor, with warnings rather than errors.
    let early = delayed(&r, -0.05, 3.0);
    let rev = [
        StationRecord {
            name: "a",
            distance_m: 5.0,
            record: &r,
        },
        StationRecord {
            name: "b",
            distance_m: 15.0,
            record: &early,
        },
    ];
    let a = analyze(&rev, &o).unwrap();
    assert!(a.pairs[0].velocity_m_s.is_none());
    assert!(a.pairs[0].loss_factor.is_none());
    assert!(a.warnings.len() >= 2, "{:?}", a.warnings);
    // Simultaneous records (a delay far under one sample): no velocity, a warning.
    let twin = delayed(&r, 1e-4, 0.5);
    let st = [
        StationRecord {
            name: "a",
            distance_m: 5.0,
            record: &r,
        },
        StationRecord {
            name: "b",
            distance_m: 15.0,
            record: &twin,
        },
    ];
    let a = analyze(&st, &o).unwrap();
    assert!(a.pairs[0].velocity_m_s.is_none(), "{:?}", a.pairs[0]);
    assert!(
        a.warnings.iter().any(|w| w.contains("under 1 sample")),
        "{:?}",
        a.warnings
    );
}
