//! Train mass spectra ([`groundvib_engine::model::train`]): the periodic axle pattern against its
//! closed form, the one-axle train against eq. (9), the lines at the car-passing wavenumbers,
//! and the normalisation by Parseval (`∫ S_mm dκ = Σ m_j²/(w0 H)` for non-overlapping patches).

use groundvib_engine::model::train::{Train, TrainStream};
use groundvib_engine::quad::{integrate, Map};
use groundvib_engine::{Convention, Params, Quantity};

use crate::common::{paper_with, rel, TAU};

fn sinc(x: f64) -> f64 {
    if x == 0.0 {
        1.0
    } else {
        x.sin() / x
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn uniform_train_matches_its_closed_form() {
    let (n, lc, lb, la, m, w0) = (8usize, 26.4, 19.0, 2.5, 16_000.0, 0.01);
    let t = Train::uniform(n, lc, lb, la, m, w0).unwrap();
    for i in 1..2000 {
        let k = 0.0037 * i as f64;
        let d = (n as f64 * k * lc / 2.0).sin() / (k * lc / 2.0).sin();
        let closed = m
            * m
            * sinc(k * w0 / 2.0).powi(2)
            * 4.0
            * (k * la / 2.0).cos().powi(2)
            * 4.0
            * (k * lb / 2.0).cos().powi(2)
            * d
            * d;
        let got = t.form_factor_sq(k);
        assert!(
            (got - closed).abs() <= 1e-9 * closed.max(m * m),
            "κ = {k}: {got} vs {closed}"
        );
    }
    // At κ = 0 the whole train's mass: |F|² = M².
    assert!(rel(t.form_factor_sq(0.0), (32.0 * m) * (32.0 * m)) < 1e-12);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn car_passing_lines_grow_with_the_number_of_cars() {
    // At κ = 2πk/L_c the car factor is N² (Dirichlet kernel), between lines it is O(1).
    let (lc, lb, la, m, w0) = (26.4, 19.0, 2.5, 16_000.0, 0.01);
    let one = Train::uniform(1, lc, lb, la, m, w0).unwrap();
    let ten = Train::uniform(10, lc, lb, la, m, w0).unwrap();
    for k in 1..6 {
        let kappa = TAU * k as f64 / lc;
        assert!(rel(ten.form_factor_sq(kappa), 100.0 * one.form_factor_sq(kappa)) < 1e-9);
    }
    // A quarter of the way from line 1 to line 2, sin(10·1.25π)/sin(1.25π) = 1/(−√½): the
    // 10-car train has exactly twice the one-car value; half-way (κL_c/2 = 1.5π) it is zero.
    let kappa = TAU * 1.25 / lc;
    assert!(rel(ten.form_factor_sq(kappa), 2.0 * one.form_factor_sq(kappa)) < 1e-9);
    let kappa = TAU * 1.5 / lc;
    assert!(ten.form_factor_sq(kappa) < 1e-20 * one.form_factor_sq(kappa).max(m * m));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn one_axle_trains_are_eq_9_and_give_the_same_ground_psd() {
    // Eq. (9) with σ_m = 0: S = m̄²/(2π u0) sinc²(κ w0/2).
    let p = Params::paper().with("sigma_m1", 1e-9).unwrap();
    let v = p.values();
    let t = Train::new(vec![(0.0, v.m1)], v.w0, v.w0).unwrap();
    let s = TrainStream::new(t, v.u0).unwrap();
    let model = groundvib_engine::Model::new(&p);
    for f in [1.0, 2.0, 5.0, 8.5, 20.0] {
        let k = TAU * f / v.v;
        let eq9 = v.m1 * v.m1 / (TAU * v.u0) * sinc(k * v.w0 / 2.0).powi(2);
        assert!(rel(s.mass_psd(k), eq9) < 1e-12, "{f} Hz");
        let g_train = model.clone().with_trains(s.clone()).psd_at(
            f,
            Quantity::Acceleration,
            Convention::OneSidedHz,
        );
        let g_road = model.psd_at(f, Quantity::Acceleration, Convention::OneSidedHz);
        assert!(rel(g_train, g_road) < 1e-9, "{f} Hz: {g_train} vs {g_road}");
    }
    assert!(rel(s.mean_mass_per_m(), v.m1 / v.u0) < 1e-15);
    // The ground PSD is linear in the mass spectrum at ω/v.
    let heavy = TrainStream::new(
        Train::new(vec![(0.0, 2.0 * v.m1)], v.w0, v.w0).unwrap(),
        v.u0,
    )
    .unwrap();
    let m = paper_with("sigma_m1", 1e-9);
    let at = |t: &TrainStream| {
        m.clone()
            .with_trains(t.clone())
            .psd_at(3.0, Quantity::Velocity, Convention::TwoSidedRad)
    };
    let r = at(&heavy) / at(&s);
    assert!(rel(r, 4.0) < 1e-9);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn mass_spectrum_integrates_to_the_mean_square_density() {
    // Shot noise: ∫ S_mm dκ = (1/H) ∫ ρ_train(x)² dx = Σ m_j²/(w0 H) for patches that do not
    // overlap (each axle's mass spread as m/w0 over w0).
    let (m, w0, h) = (8_000.0, 0.2, 120.0);
    let t = Train::new(vec![(1.0, m), (3.0, 0.5 * m), (7.5, m)], 9.0, w0).unwrap();
    let s = TrainStream::new(t, h).unwrap();
    let want = (m * m + 0.25 * m * m + m * m) / (w0 * h);
    // Integrate 2 ∫_0^K over many short segments (the integrand oscillates), with the tail of
    // sinc² beyond K bounded by (2/w0)² · Σ|F|²... ≤ 2·M²·(2/w0)²/(2πH)/K.
    let kmax = 4000.0;
    let segs: Vec<_> = (0..4000)
        .map(|i| Map::Identity.segment(i as f64 * kmax / 4000.0, (i + 1) as f64 * kmax / 4000.0))
        .collect();
    let r = integrate(|k| 2.0 * s.mass_psd(k), &segs, 1e-10, 0.0, 2_000_000);
    let total_mass: f64 = 2.5 * m;
    let tail = 2.0 * total_mass * total_mass * (2.0 / w0).powi(2) / (TAU * h) / kmax;
    assert!(
        (r.value - want).abs() < tail + 1e-6 * want,
        "{} vs {want} (tail ≤ {tail})",
        r.value
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn bad_trains_are_rejected() {
    assert!(Train::new(vec![], 10.0, 0.01).is_err());
    assert!(Train::new(vec![(11.0, 1.0)], 10.0, 0.01)
        .unwrap_err()
        .to_string()
        .contains("axle 0"));
    assert!(Train::new(vec![(1.0, -1.0)], 10.0, 0.01)
        .unwrap_err()
        .to_string()
        .contains("mass of axle 0"));
    assert!(Train::uniform(2, 10.0, 9.0, 2.0, 1.0, 0.01)
        .unwrap_err()
        .to_string()
        .contains("exceed"));
    assert!(Train::uniform(0, 26.0, 19.0, 2.5, 1.0, 0.01).is_err());
    let t = Train::uniform(2, 26.0, 19.0, 2.5, 1.0, 0.01).unwrap();
    assert!(TrainStream::new(t, 40.0)
        .unwrap_err()
        .to_string()
        .contains("headway"));
}
