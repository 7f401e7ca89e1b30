//! Uncertainty ([`groundvib_engine::assess::uncertainty`]): elasticities that are known exactly (the
//! band RMS is ∝ √S_y0, ∝ 1/√u0, ∝ √(m̄1² + σ²), ∝ 1/ρ, ∝ K²) and the others against a
//! central difference of the sampled curve; percentile bands that are the point curve for a
//! fixed range, ordered, and for S_y0 (to which the PSD is proportional) its own sampled
//! quantiles times the unit curve, within the Latin hypercube's stratum.

use groundvib_engine::assess::uncertainty::{
    elasticities, latin_hypercube, percentile_band, Percentiles, Vary,
};
use groundvib_engine::{Convention, FrequencyGrid, Method, Model, Params, Quantity, RawParams};

use crate::common::rel;

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn elasticities_known_exactly_and_by_central_differences() {
    let p = Params::new(RawParams {
        a: 40.0,
        ..RawParams::default()
    })
    .unwrap();
    let (lo, hi) = (1.0, 30.0);
    let e = elasticities(&p, None, Quantity::Velocity, lo, hi).unwrap();
    let get = |k: &str| e.iter().find(|x| x.0 == k).unwrap().1.unwrap();
    // Power laws in p: the central difference in ln p is exact (to the quadrature's noise).
    for (key, want) in [("s_y0", 0.5), ("u0", -0.5), ("rho", -1.0), ("k", 2.0)] {
        assert!(
            (get(key) - want).abs() < 1e-6,
            "{key}: {} vs {want}",
            get(key)
        );
    }
    // √(m̄1² + σ²) is not a power law: the difference's O(h²) truncation (h = 0.01) remains.
    let (m, s) = (8000.0f64, 2000.0f64);
    for (key, want) in [
        ("m1", m * m / (m * m + s * s)),
        ("sigma_m1", s * s / (m * m + s * s)),
    ] {
        assert!(
            (get(key) - want).abs() < 1e-4,
            "{key}: {} vs {want}",
            get(key)
        );
    }
    // Sorted by magnitude, every key present.
    assert_eq!(e.len(), 18);
    assert!(e
        .windows(2)
        .all(|w| w[0].1.map_or(0.0, f64::abs) >= w[1].1.map_or(0.0, f64::abs)));
    // The others against the band RMS of a dense sampled curve, differenced by hand with
    // another step (2 % in p).
    let grid = FrequencyGrid::log_spaced(lo, hi, 4000).unwrap();
    let rms = |p: &Params| {
        Model::new(p)
            .curve(
                &grid,
                Quantity::Velocity,
                Convention::OneSidedHz,
                Method::ClosedForm,
            )
            .band_rms(lo, hi)
    };
    for key in ["v", "damping", "a", "xi1", "omega1", "v_r"] {
        let x = p.values().get(key).unwrap();
        let h = 0.02f64;
        let up = rms(&p.with(key, x * h.exp()).unwrap());
        let down = rms(&p.with(key, x * (-h).exp()).unwrap());
        let by_hand = (up.ln() - down.ln()) / (2.0 * h);
        assert!(
            (get(key) - by_hand).abs() < 0.02 * by_hand.abs().max(0.1),
            "{key}: {} vs {by_hand}",
            get(key)
        );
    }
    // A parameter at zero has no elasticity.
    let zero = Params::new(RawParams {
        sigma_m1: 0.0,
        ..RawParams::default()
    })
    .unwrap();
    let e0 = elasticities(&zero, None, Quantity::Velocity, lo, hi).unwrap();
    assert_eq!(e0.iter().find(|x| x.0 == "sigma_m1").unwrap().1, None);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn percentile_bands_are_ordered_exact_for_fixed_ranges_and_scale_with_s_y0() {
    let p = Params::paper();
    let grid = FrequencyGrid::log_spaced(1.0, 30.0, 40).unwrap();
    let (q, c) = (Quantity::Acceleration, Convention::OneSidedHz);
    let point = Model::new(&p).curve(&grid, q, c, Method::ClosedForm);
    // LO = HI: the point curve exactly.
    let fixed = [Vary::parse("damping=0.00146..0.00146").unwrap()];
    let b = percentile_band(&p, None, &fixed, 5, 3, &grid, q, c, &[]).unwrap();
    for (i, x) in b.psd.iter().enumerate() {
        assert_eq!([x.p10, x.p50, x.p90], [point.psd[i]; 3]);
    }
    // Ordered, with two parameters varied.
    let two = [
        Vary::parse("damping=0.0007..0.003:log").unwrap(),
        Vary::parse("v=20..40").unwrap(),
    ];
    let crit = groundvib_engine::assess::criteria::Criterion::by_id("fta-cat1").unwrap();
    let b = percentile_band(&p, None, &two, 40, 9, &grid, q, c, &[crit]).unwrap();
    assert!(b.psd.iter().all(|x| x.p10 <= x.p50 && x.p50 <= x.p90));
    assert!(b.rms.p10 < b.rms.p90 && b.margins[0].1.p10 <= b.margins[0].1.p90);
    assert_eq!(b.samples.len(), 40);
    // Deterministic for a seed.
    assert_eq!(
        b,
        percentile_band(&p, None, &two, 40, 9, &grid, q, c, &[crit]).unwrap()
    );
    // S_y0 from 1e-7 to 1e-6: every curve is S_y0 times the unit curve, so the PSD's
    // percentiles are the sampled S_y0's own percentiles times it (to rounding), and those lie
    // within a stratum of the distribution's quantiles 1e-7 + (0.1, 0.5, 0.9)·9e-7.
    let n = 50;
    let s = [Vary::parse("s_y0=1e-7..1e-6").unwrap()];
    let b = percentile_band(&p, None, &s, n, 4, &grid, q, c, &[]).unwrap();
    let drawn: Vec<f64> = b.samples.iter().map(|x| x.values().s_y0).collect();
    let own = Percentiles::of(&drawn);
    let unit: Vec<f64> = point.psd.iter().map(|y| y / p.values().s_y0).collect();
    for (x, u) in b.psd.iter().zip(&unit) {
        assert!(rel(x.p10, own.p10 * u) < 1e-9 && rel(x.p90, own.p90 * u) < 1e-9);
        assert!(rel(x.mean, own.mean * u) < 1e-9);
    }
    let w = 9e-7;
    for (got, prob) in [(own.p10, 0.1), (own.p50, 0.5), (own.p90, 0.9)] {
        assert!(
            (got - (1e-7 + prob * w)).abs() < 2.0 * w / n as f64,
            "{prob}: {got}"
        );
    }
    // The hypercube puts one sample in each stratum.
    let mut strata: Vec<usize> = drawn
        .iter()
        .map(|x| ((x - 1e-7) / w * n as f64) as usize)
        .collect();
    strata.sort_unstable();
    assert_eq!(strata, (0..n).collect::<Vec<_>>());
    // Bad requests name the key.
    for (text, key) in [
        ("v=30..20", "vary.v"),
        ("speed=1..2", "speed"),
        ("v=-1..2", "vary.v"),
        ("n=1..6", "vary.n"),
        ("damping=0..1:log", "vary.damping"),
        ("v=1to2", "vary.v"),
    ] {
        assert_eq!(Vary::parse(text).unwrap_err().key(), Some(key), "{text}");
    }
    assert_eq!(
        latin_hypercube(&p, &s, 1, 0).unwrap_err().key(),
        Some("samples")
    );
}
