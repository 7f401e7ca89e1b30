//! Method (ii), eq. (11): a source spectrum times `|H(r,ω)|²` ([`groundvib_engine::measured::source`]).
//!
//! Reference values are independent of the engine's Bessel routine: `J0(1)` and `Y0(1)` from
//! Abramowitz & Stegun, Table 9.1, and the far-field form `|H0⁽²⁾(x)|² → 2/(πx)` (A&S 9.2.3).

use groundvib_engine::measured::source::{SourceKind, SourceSpectrum};
use groundvib_engine::model::halfspace::HalfSpace;
use groundvib_engine::{Convention, FrequencyGrid, Params, Quantity};

use crate::common::{rel, TAU};

/// A&S Table 9.1.
const J0_1: f64 = 0.765_197_686_6;
const Y0_1: f64 = 0.088_256_964_2;

fn flat(g: f64, convention: Convention, kind: SourceKind) -> SourceSpectrum {
    SourceSpectrum::new(vec![0.5, 100.0], vec![g, g], convention, kind).unwrap()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn force_source_times_eq13_at_unit_argument() {
    let p = Params::paper();
    let v = p.values();
    let hs = HalfSpace::new(&p);
    let f = 5.0;
    let w = TAU * f;
    let r = v.v_r / w; // ωr/v_R = 1
    let g_force = 3.0e6; // N²/Hz, one-sided
    let src = flat(g_force, Convention::OneSidedHz, SourceKind::Force);
    let got = src
        .ground_psd_at(&hs, r, f, Quantity::Displacement, Convention::OneSidedHz)
        .unwrap();
    let c = w * v.k * v.k / (2.0 * v.rho * v.v_r.powi(3));
    let alpha = v.damping * w * w / (2.0 * v.v_r);
    let h_sq = c * c * (J0_1 * J0_1 + Y0_1 * Y0_1) * (-2.0 * alpha * r).exp();
    assert!(
        rel(got, h_sq * g_force) < 1e-8,
        "{got} vs {}",
        h_sq * g_force
    );
    // Acceleration is ω⁴ times displacement; the two-sided per rad/s form is 1/(4π) of it.
    let acc = src
        .ground_psd_at(&hs, r, f, Quantity::Acceleration, Convention::TwoSidedRad)
        .unwrap();
    assert!(rel(acc, got * w.powi(4) / (2.0 * TAU)) < 1e-12);
    // A two-sided table of the same force gives 4π times the one-sided output.
    let src2 = flat(g_force, Convention::TwoSidedRad, SourceKind::Force);
    let got2 = src2
        .ground_psd_at(&hs, r, f, Quantity::Displacement, Convention::OneSidedHz)
        .unwrap();
    assert!(rel(got2, got * 2.0 * TAU) < 1e-12);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn response_source_is_carried_by_the_ratio_of_eq13() {
    let p = Params::paper();
    let v = p.values();
    let hs = HalfSpace::new(&p);
    let kind = SourceKind::Response {
        distance_m: 5.0,
        quantity: Quantity::Acceleration,
    };
    let src = flat(1e-6, Convention::OneSidedHz, kind);
    // At the reference distance the table comes back (converted to displacement: / ω⁴).
    let f = 8.0;
    let w = TAU * f;
    let at_r0 = src
        .ground_psd_at(&hs, 5.0, f, Quantity::Displacement, Convention::OneSidedHz)
        .unwrap();
    assert!(rel(at_r0, 1e-6 / w.powi(4)) < 1e-12);
    // Far away, cylindrical spreading and the damping exponent: (r0/r)·e^{−2α(r−r0)}
    // to O(1/(kr)) (kr > 50 at 30 m: 1 % margin for the r0 = 5 m end (k r0 ≈ 1.4) is not
    // enough, so compare two far stations instead).
    let (r1, r2) = (200.0, 400.0);
    let s1 = src
        .ground_psd_at(&hs, r1, f, Quantity::Acceleration, Convention::OneSidedHz)
        .unwrap();
    let s2 = src
        .ground_psd_at(&hs, r2, f, Quantity::Acceleration, Convention::OneSidedHz)
        .unwrap();
    let alpha = v.damping * w * w / (2.0 * v.v_r);
    let expect = (r1 / r2) * (-2.0 * alpha * (r2 - r1)).exp();
    assert!(rel(s2 / s1, expect) < 1e-3, "{} vs {expect}", s2 / s1);
    // K and ρ cancel from the response form.
    let p2 = p.with("k", 0.12).unwrap().with("rho", 1500.0).unwrap();
    let s1b = src
        .ground_psd_at(
            &HalfSpace::new(&p2),
            r1,
            f,
            Quantity::Acceleration,
            Convention::OneSidedHz,
        )
        .unwrap();
    assert!(rel(s1b, s1) < 1e-12);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn table_is_interpolated_log_log_and_not_extrapolated() {
    let src = SourceSpectrum::new(
        vec![1.0, 2.0, 4.0, 8.0],
        vec![1.0, 4.0, 0.0, 2.0],
        Convention::OneSidedHz,
        SourceKind::Force,
    )
    .unwrap();
    // Power law between 1 and 2 Hz (G = f²), linear next to the zero.
    assert!(rel(src.interpolate(1.5).unwrap(), 2.25) < 1e-12);
    assert!(rel(src.interpolate(3.0).unwrap(), 2.0) < 1e-12);
    assert!(rel(src.interpolate(6.0).unwrap(), 1.0) < 1e-12);
    assert_eq!(src.interpolate(8.0), Some(2.0));
    assert_eq!(src.interpolate(1.0), Some(1.0));
    assert_eq!(src.interpolate(0.99), None);
    assert_eq!(src.interpolate(f64::NAN), None);
    let hs = HalfSpace::new(&Params::paper());
    let inside = FrequencyGrid::log_spaced(1.0, 8.0, 9).unwrap();
    let c = src
        .curve(
            &hs,
            18.0,
            &inside,
            Quantity::Acceleration,
            Convention::OneSidedHz,
        )
        .unwrap();
    assert_eq!(c.psd.len(), 9);
    assert_eq!(c.unit, "(m/s^2)^2/Hz");
    let outside = FrequencyGrid::log_spaced(1.0, 9.0, 5).unwrap();
    let e = src
        .curve(
            &hs,
            18.0,
            &outside,
            Quantity::Acceleration,
            Convention::OneSidedHz,
        )
        .unwrap_err();
    assert!(
        e.to_string()
            .contains("outside the source spectrum's range"),
        "{e}"
    );
    assert!(src
        .curve(
            &hs,
            -1.0,
            &inside,
            Quantity::Acceleration,
            Convention::OneSidedHz
        )
        .is_err());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn bad_tables_are_rejected_with_the_row() {
    let k = SourceKind::Force;
    let c = Convention::OneSidedHz;
    let cases: [(Vec<f64>, Vec<f64>, &str); 6] = [
        (vec![1.0], vec![1.0], "at least 2"),
        (vec![1.0, 2.0], vec![1.0], "frequencies but"),
        (vec![0.0, 2.0], vec![1.0, 1.0], "row 0"),
        (vec![1.0, 1.0], vec![1.0, 1.0], "row 1"),
        (vec![1.0, 2.0], vec![1.0, -1.0], "row 1: PSD"),
        (vec![1.0, 2.0], vec![f64::NAN, 1.0], "row 0: PSD"),
    ];
    for (f, g, want) in cases {
        let e = SourceSpectrum::new(f, g, c, k).unwrap_err();
        assert!(e.to_string().contains(want), "{e} lacks {want}");
    }
    let bad_r0 = SourceKind::Response {
        distance_m: 0.0,
        quantity: Quantity::Acceleration,
    };
    assert!(SourceSpectrum::new(vec![1.0, 2.0], vec![1.0, 1.0], c, bad_r0).is_err());
}
