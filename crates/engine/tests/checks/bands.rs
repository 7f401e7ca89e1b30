//! One-third-octave bands, levels and criteria ([`groundvib_engine::assess::bands`],
//! [`groundvib_engine::assess::criteria`]) against hand-computed values.

use groundvib_engine::assess::bands::{
    curve_band_rms, model_band_rms, third_octave_bands, velocity_level_db, velocity_of_level, Band,
    V_REF_ISO_M_S, V_REF_VDB_M_S,
};
use groundvib_engine::assess::criteria::{Criterion, Shape, CRITERIA};
use groundvib_engine::{Convention, Curve, Model, Params, Quantity};

use crate::common::{rel, TAU};

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn band_centres_and_edges_by_hand() {
    // 10^(±1/20) = 1.122018454, exact centres 1000·10^(x/10).
    let b = Band::new(-30);
    assert_eq!(b.nominal_hz, 1.0);
    assert!(rel(b.centre_hz, 1.0) < 1e-15);
    assert!(rel(b.lower_hz, 0.891_250_938) < 1e-9 && rel(b.upper_hz, 1.122_018_454) < 1e-9);
    let b = Band::new(-15);
    assert_eq!(b.nominal_hz, 31.5);
    assert!(rel(b.centre_hz, 31.622_776_60) < 1e-9);
    assert!(rel(b.lower_hz, 28.183_829_31) < 1e-9 && rel(b.upper_hz, 35.481_338_92) < 1e-9);
    let b = Band::new(-32);
    assert_eq!(b.nominal_hz, 0.63);
    let nominal: Vec<f64> = third_octave_bands(1.0, 100.0)
        .unwrap()
        .iter()
        .map(|b| b.nominal_hz)
        .collect();
    assert_eq!(
        nominal,
        [
            1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5,
            40.0, 50.0, 63.0, 80.0, 100.0
        ]
    );
    // Contiguous: each upper edge is the next lower edge.
    let bands = third_octave_bands(0.5, 200.0).unwrap();
    for w in bands.windows(2) {
        assert!(rel(w[0].upper_hz, w[1].lower_hz) < 1e-14);
    }
    assert!(third_octave_bands(10.0, 1.0).is_err());
    assert!(third_octave_bands(0.0, 1.0).is_err());
    assert!(third_octave_bands(f64::NAN, 1.0).is_err());
}

fn curve(f: Vec<f64>, psd: Vec<f64>) -> Curve {
    Curve {
        unit: Convention::OneSidedHz.unit(Quantity::Velocity),
        evaluations: vec![1; f.len()],
        frequency_hz: f,
        psd,
        quantity: Quantity::Velocity,
        convention: Convention::OneSidedHz,
        converged: true,
        cell_averaged: false,
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn band_rms_of_known_spectra() {
    // Flat G = g0: rms² = g0 (f_hi − f_lo).
    let g0 = 3e-9;
    let f: Vec<f64> = (0..200).map(|i| 0.5 * 1.03f64.powi(i)).collect();
    let flat = curve(f.clone(), vec![g0; f.len()]);
    let bands = curve_band_rms(&flat);
    assert!(!bands.is_empty());
    for b in &bands {
        let want = (g0 * (b.band.upper_hz - b.band.lower_hz)).sqrt();
        assert!(rel(b.rms, want) < 1e-12, "{b:?}");
    }
    // G = c f⁻²: rms² = c (1/f_lo − 1/f_hi), the same for every band up to the band width
    // ratio: (10^(1/20) − 10^(−1/20)) / f_m.
    let c = 2e-6;
    let pl = curve(f.clone(), f.iter().map(|x| c / (x * x)).collect());
    for b in curve_band_rms(&pl) {
        let want = (c * (1.0 / b.band.lower_hz - 1.0 / b.band.upper_hz)).sqrt();
        assert!(rel(b.rms, want) < 1e-12, "{b:?}");
    }
    // The model: band mean squares add up to the mean square over the union.
    let m = Model::new(&Params::paper());
    let bands = model_band_rms(&m, Quantity::Acceleration, 1.0, 20.0).unwrap();
    assert_eq!(bands.len(), 14);
    let sum: f64 = bands.iter().map(|b| b.rms * b.rms).sum();
    let whole = m
        .band_rms(
            Quantity::Acceleration,
            bands[0].band.lower_hz,
            bands[13].band.upper_hz,
        )
        .unwrap();
    assert!(rel(sum.sqrt(), whole) < 1e-6, "{} vs {whole}", sum.sqrt());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn level_conversions() {
    assert!((velocity_level_db(1e-6, V_REF_ISO_M_S) - 60.0).abs() < 1e-12);
    assert!((velocity_level_db(1e-3, V_REF_ISO_M_S) - 120.0).abs() < 1e-12);
    // 1 µin/s = 25.4 nm/s: VdB = dB re 1 nm/s − 20 log10(25.4) = − 28.0967 dB.
    let v = 3.7e-5;
    let d = velocity_level_db(v, V_REF_ISO_M_S) - velocity_level_db(v, V_REF_VDB_M_S);
    assert!((d - 28.096_7).abs() < 1e-4, "{d}");
    assert!(
        rel(
            velocity_of_level(velocity_level_db(v, V_REF_VDB_M_S), V_REF_VDB_M_S),
            v
        ) < 1e-14
    );
    assert_eq!(velocity_level_db(0.0, V_REF_ISO_M_S), f64::NEG_INFINITY);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn criteria_curves_follow_their_sources() {
    let mut ids: Vec<&str> = CRITERIA.iter().map(|c| c.id).collect();
    ids.sort_unstable();
    ids.dedup();
    assert_eq!(ids.len(), CRITERIA.len(), "unique ids");
    for c in &CRITERIA {
        assert!(!c.source.is_empty() && !c.label.is_empty());
        match c.shape {
            Shape::Overall => assert!(c.band_velocity_m_s(10.0).is_none()),
            Shape::Flat => {
                assert!(c.band_velocity_m_s(6.3).is_none());
                assert_eq!(c.band_velocity_m_s(8.0), c.band_velocity_m_s(80.0));
            }
            Shape::Iso2631 => {
                // Continuous at 4 and 8 Hz.
                for f in [4.0, 8.0] {
                    let (a, b) = (
                        c.band_velocity_m_s(f * (1.0 - 1e-9)).unwrap(),
                        c.band_velocity_m_s(f).unwrap(),
                    );
                    assert!(rel(a, b) < 1e-8, "{} at {f}", c.id);
                }
            }
        }
    }
    // The perception threshold is the ISO 2631-2 vertical base curve in acceleration:
    // a = 0.01 f^(−1/2) m/s² (1–4 Hz), 0.005 (4–8 Hz), 0.005 f/8 (8–80 Hz); v = a/(2πf).
    let p = Criterion::by_id("iso-perception").unwrap();
    for f in [1.0, 2.0, 3.15, 4.0, 5.0, 8.0, 16.0, 63.0, 80.0] {
        let a: f64 = if f < 4.0 {
            0.01 / f64::sqrt(f)
        } else if f < 8.0 {
            0.005
        } else {
            0.005 * f / 8.0
        };
        let want = a / (TAU * f);
        let got = p.band_velocity_m_s(f).unwrap();
        assert!(rel(got, want) < 1e-3, "{f} Hz: {got} vs {want}");
    }
    // FTA residential night = 72 VdB ≈ 0.1 mm/s, VC-C 54 VdB ≈ 12.7 µm/s (Gordon: 12.5 µm/s).
    let vc = Criterion::by_id("vc-c")
        .unwrap()
        .band_velocity_m_s(20.0)
        .unwrap();
    assert!(rel(vc, 12.5e-6) < 0.02, "{vc}");
    assert!(Criterion::by_id("nope").is_none());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn iso_8608_classes_convert_with_equal_mean_squares() {
    use groundvib_engine::model::road::{IsoClass, Road, ISO_N0};
    // Class means 16e-6 · 4^k m³ (ISO 8608:1995, Table 1).
    let means: Vec<f64> = IsoClass::ALL.iter().map(|c| c.gd_n0()).collect();
    assert!(rel(means[0], 16e-6) < 1e-15 && rel(means[7], 262_144e-6) < 1e-15);
    for class in IsoClass::ALL {
        let p = Params::paper()
            .with("s_y0", class.s_y0())
            .unwrap()
            .with("gamma0", 1.0)
            .unwrap()
            .with("n", 2.0)
            .unwrap();
        let road = Road::new(&p);
        // Mean square over wavelengths 1–100 m from both forms: ISO one-sided ∫ G_d dn over
        // n ∈ [0.01, 1] cycle/m; the engine's two-sided ∫ S_yy dγ over ±[2π·0.01, 2π].
        let (n1, n2) = (0.01, 1.0);
        let iso = class.gd_n0() * ISO_N0 * ISO_N0 * (1.0 / n1 - 1.0 / n2);
        let (g1, g2) = (TAU * n1, TAU * n2);
        // ∫ S_y0 γ^-2 dγ over [g1, g2], twice; checked by a 2000-panel Simpson rule.
        let m = 2000;
        let h = (g2 - g1) / m as f64;
        let simpson: f64 = (0..=m)
            .map(|i| {
                let w = if i == 0 || i == m {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * road.psd(g1 + i as f64 * h)
            })
            .sum::<f64>()
            * h
            / 3.0;
        assert!(
            rel(2.0 * simpson, iso) < 1e-6,
            "{}: {} vs {iso}",
            class.letter(),
            2.0 * simpson
        );
        assert_eq!(IsoClass::of_gd_n0(class.gd_n0()), Some(class));
    }
    // The paper's "good" road, S_y0 = 0.318e-6 m³/rad, is ISO class A.
    let gd = 0.318e-6 * 4.0 * std::f64::consts::PI / (TAU * ISO_N0).powi(2);
    assert_eq!(IsoClass::of_gd_n0(gd), Some(IsoClass::A));
    assert_eq!(IsoClass::parse("c"), Some(IsoClass::C));
    assert_eq!(IsoClass::parse("CC"), None);
    assert_eq!(IsoClass::parse("Z"), None);
    assert_eq!(IsoClass::parse(""), None);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn rms_against_distance_matches_the_accurate_band_rms() {
    use groundvib_engine::spectrum::rms_vs_distance;
    let p = Params::paper();
    let d = [5.0, 18.0, 50.0, 118.0, 300.0];
    let r = rms_vs_distance(&Model::new(&p), Quantity::Velocity, 1.0, 30.0, &d, 96).unwrap();
    for (i, (di, rms)) in r.iter().enumerate() {
        assert_eq!(*di, d[i]);
        let exact = Model::new(&p.with("a", *di).unwrap())
            .band_rms(Quantity::Velocity, 1.0, 30.0)
            .unwrap();
        assert!(rel(*rms, exact) < 0.02, "{di} m: {rms} vs {exact}");
        if i > 0 {
            assert!(*rms < r[i - 1].1, "decays with distance");
        }
    }
    assert!(
        rms_vs_distance(&Model::new(&p), Quantity::Velocity, 1.0, 30.0, &[-1.0], 96)
            .unwrap_err()
            .to_string()
            .contains("`a`")
    );
    assert!(rms_vs_distance(&Model::new(&p), Quantity::Velocity, 30.0, 1.0, &d, 96).is_err());
}
