//! Half-space checks: Hankel values, the closed-form spatial transform (eq. 5.1) against a
//! direct numerical transform, the literal eq. (13) transform against brute force, literal
//! against closed form for the ground PSD, and the incoherent line-source (Parseval) identity.

use groundvib_engine::model::halfspace::{hankel0_2, HalfSpace, LiteralTransform};
use groundvib_engine::quad::{integrate, Map, Segment};
use groundvib_engine::tolerances::{
    TEST_LITERAL_TRANSFORM_REL, TEST_LITERAL_VS_CLOSED_REL, TEST_PARSEVAL_REL, TEST_TRANSFORM_REL,
};
use groundvib_engine::{Convention, FrequencyGrid, Method, Model, Params, Quantity};
use num_complex::Complex64;

use crate::common::{rel, TAU};

/// `(1/π) ∫_0^X h(√(a²+x²)) cos(γx) dx` by adaptive quadrature on half-wavelength pieces, to
/// an absolute accuracy of `TEST_TRANSFORM_REL/10⁴` times `scale` (the expected magnitude; a
/// relative tolerance is useless for an oscillatory sum that cancels).
fn direct_transform(
    h: impl Fn(f64) -> Complex64,
    a: f64,
    gamma: f64,
    k: f64,
    x_max: f64,
    scale: f64,
) -> Complex64 {
    let piece = (std::f64::consts::PI / (k + gamma.abs())).min(a);
    let n = (x_max / piece).ceil() as usize;
    let segs: Vec<Segment> = (0..n)
        .map(|i| Map::Identity.segment(i as f64 * piece, (i + 1) as f64 * piece))
        .collect();
    let part = |re: bool| {
        integrate(
            |x| {
                let v = h((a * a + x * x).sqrt()) * (gamma * x).cos();
                if re {
                    v.re
                } else {
                    v.im
                }
            },
            &segs,
            0.0,
            1e-4 * TEST_TRANSFORM_REL * scale * std::f64::consts::PI,
            10_000_000,
        )
        .value
    };
    Complex64::new(part(true), part(false)) / std::f64::consts::PI
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn hankel_matches_independent_values() {
    // scipy.special.hankel2(0, z) (AMOS zbesh), independent of the Rust port.
    let cases = [
        (
            Complex64::new(1.0, 0.0),
            0.765_197_686_557_966_4,
            -0.088_256_964_215_677,
        ),
        (
            Complex64::new(0.05, 0.0),
            0.999_375_097_649_468_5,
            1.979_311_000_817_21,
        ),
        (
            Complex64::new(3.0, -0.2),
            -0.202_095_269_775_145_83,
            -0.314_181_515_206_514_6,
        ),
        (
            Complex64::new(40.0, -1.5),
            0.002_168_868_064_777_317,
            -0.028_051_356_643_848_478,
        ),
        (
            Complex64::new(0.3, -0.001),
            0.975_333_390_677_279_1,
            0.807_418_478_453_708_3,
        ),
    ];
    for (z, re, im) in cases {
        let h = hankel0_2(z);
        let want = Complex64::new(re, im);
        assert!(
            (h - want).norm() / want.norm() < 1e-12,
            "H0(2)({z}) = {h}, want {want}"
        );
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn closed_form_transform_equals_direct_numerical_transform() {
    let hs = HalfSpace::new(&Params::paper());
    for (f_hz, a) in [(30.0, 18.0), (8.0, 18.0), (5.0, 118.0)] {
        let w = TAU * f_hz;
        let (k, alpha) = hs.wavenumber(w);
        let x_max = 64.0 / alpha; // kernel decays like exp(-alpha r)
                                  // Up to the evanescent γ where |G| has fallen by e^{-6} (beyond, direct quadrature of
                                  // the cancelling oscillatory integral cannot reach 1e-6).
        let evanescent = (k * k + (6.0f64 / a).powi(2)).sqrt();
        for gamma in [0.0, 0.5 * k, 0.97 * k, k, evanescent] {
            let closed = hs.transform_closed(a, gamma, w);
            // The accuracy target scales with the expected magnitude (only the target).
            let direct = direct_transform(
                |r| hs.frf_complex_k(r, w),
                a,
                gamma,
                k,
                x_max,
                closed.norm(),
            );
            let err = (closed - direct).norm() / direct.norm();
            assert!(
                err < TEST_TRANSFORM_REL,
                "f={f_hz} a={a} γ={gamma}: {closed} vs {direct} ({err:e})"
            );
            // the hot-path |G|² agrees with the complex closed form
            let sq = hs.transform_closed_sq(a, gamma, w);
            assert!(rel(sq, closed.norm_sqr()) < 1e-12);
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn literal_transform_equals_brute_force() {
    let hs = HalfSpace::new(&Params::paper());
    let mut planner = rustfft::FftPlanner::new();
    for (f_hz, a) in [(30.0, 18.0), (8.0, 18.0)] {
        let w = TAU * f_hz;
        let (k, alpha) = hs.wavenumber(w);
        let lt = LiteralTransform::new(&hs, a, w, &mut planner);
        let scale = lt.eval(0.0).norm();
        let evanescent = (k * k + (6.0f64 / a).powi(2)).sqrt();
        for gamma in [0.0, 0.5 * k, 0.97 * k, k, evanescent] {
            let brute =
                direct_transform(|r| hs.frf_literal(r, w), a, gamma, k, 64.0 / alpha, scale);
            let got = lt.eval(gamma);
            let err = (got - brute).norm() / brute.norm().max(1e-2 * scale);
            assert!(
                err < TEST_LITERAL_TRANSFORM_REL,
                "f={f_hz} γ={gamma}: {got} vs {brute} ({err:e})"
            );
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn literal_eq13_agrees_with_closed_form_to_30_hz() {
    let m = Model::new(&Params::paper());
    let grid = FrequencyGrid::log_spaced(0.5, 30.0, 12).unwrap();
    let q = Quantity::Acceleration;
    let c = Convention::OneSidedHz;
    let closed = m.curve(&grid, q, c, Method::ClosedForm);
    let literal = m.curve(&grid, q, c, Method::Literal);
    let d: Vec<f64> = literal
        .psd
        .iter()
        .zip(&closed.psd)
        .map(|(l, c)| l / c - 1.0)
        .collect();
    for (f, d) in grid.hz().iter().zip(&d) {
        assert!(
            d.abs() < TEST_LITERAL_VS_CLOSED_REL,
            "{f} Hz: literal/closed - 1 = {d:e}"
        );
    }
    // The forms really differ (the literal path is not the closed form in disguise): about
    // 0.1 % at 5 Hz and about 1 % at 30 Hz for the paper's site, growing with frequency.
    let at = |f: f64| {
        let w = TAU * f;
        let mut p = rustfft::FftPlanner::new();
        m.ground_displacement_psd_literal(w, &mut p).value / m.ground_displacement_psd(w).value
            - 1.0
    };
    let d5 = at(5.0);
    let d30 = at(30.0);
    assert!(d5 > 5e-4 && d5 < 2e-3, "5 Hz: {d5:e}");
    assert!(
        d30 > 7e-3 && d30 < TEST_LITERAL_VS_CLOSED_REL,
        "30 Hz: {d30:e}"
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn incoherent_line_source_parseval() {
    // A spatially white load S_pp = q/2π gives S_ww = q ∫ |H(r)|² dx.
    let q = 1.0;
    for (f_hz, a) in [(2.0, 18.0), (8.5, 118.0), (40.0, 5.0)] {
        let m = crate::common::paper_with("a", a);
        let w = TAU * f_hz;
        let s = m.ground_psd_for_load(w, |_| q / TAU);
        let hs = m.halfspace();
        let (_, alpha) = hs.wavenumber(w);
        let x_max = 40.0 / alpha;
        let seg = Map::Sinh {
            center: 0.0,
            width: a,
            sign: 1.0,
        }
        .segment(0.0, x_max);
        let line = 2.0
            * q
            * integrate(
                |x| hs.frf_complex_k((a * a + x * x).sqrt(), w).norm_sqr(),
                &[seg],
                1e-12,
                0.0,
                1_000_000,
            )
            .value;
        assert!(s.converged);
        assert!(
            rel(s.value, line) < TEST_PARSEVAL_REL,
            "f={f_hz} a={a}: {} vs {line}",
            s.value
        );
    }
}
