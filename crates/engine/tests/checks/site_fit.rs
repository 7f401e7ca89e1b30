//! The site fit ([`groundvib_engine::measured::fit`]): synthetic PSDs at several distances made with a
//! known `v_R`, `D` (and `K`), fitted from a different start. The truth is the paper's site.

use groundvib_engine::measured::fit::{fit, FitOptions, Spreading, Station};
use groundvib_engine::model::halfspace::HalfSpace;
use groundvib_engine::tolerances::{TEST_FIT_NOISY_SIGMAS, TEST_FIT_REL};
use groundvib_engine::{Convention, FrequencyGrid, Model, Params, Quantity};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::common::{rel, TAU};

const V_R: f64 = 180.38;
const D: f64 = 0.00146;

fn start() -> Params {
    Params::paper()
        .with("v_r", 260.0)
        .unwrap()
        .with("damping", 0.004)
        .unwrap()
}

fn freqs(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    FrequencyGrid::log_spaced(lo, hi, n).unwrap().hz().to_vec()
}

/// Point-source spectra: an arbitrary, ragged source spectrum (the traffic) times `|H(r,ω)|²`.
fn point_stations(f: &[f64], distances: &[f64], noise_ln: f64, seed: u64) -> Vec<Station> {
    let hs = HalfSpace::new(&Params::paper());
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let source: Vec<f64> = f
        .iter()
        .map(|&x| 1e5 / (1.0 + x * x) * (1.0 + 0.5 * rng.random::<f64>()))
        .collect();
    distances
        .iter()
        .map(|&r| Station {
            name: format!("r{r}"),
            distance_m: r,
            psd: f
                .iter()
                .zip(&source)
                .map(|(&x, &s)| {
                    let z: f64 = (0..12).map(|_| rng.random::<f64>()).sum::<f64>() - 6.0;
                    s * hs.frf_literal(r, TAU * x).norm_sqr() * (noise_ln * z).exp()
                })
                .collect(),
        })
        .collect()
}

/// Line-source spectra: the paper site's eq. (6) PSD at each distance.
fn model_stations(f: &[f64], distances: &[f64], q: Quantity, c: Convention) -> Vec<Station> {
    let truth = Params::paper();
    distances
        .iter()
        .map(|&a| {
            let m = Model::new(&truth.with("a", a).unwrap());
            Station {
                name: format!("a{a}"),
                distance_m: a,
                psd: f.iter().map(|&x| m.psd_at(x, q, c)).collect(),
            }
        })
        .collect()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn point_spreading_recovers_v_r_and_d_whatever_the_source() {
    let f = freqs(1.0, 30.0, 120);
    let st = point_stations(&f, &[8.0, 25.0, 70.0], 0.0, 1);
    let opts = FitOptions {
        spreading: Spreading::Point,
        ..FitOptions::default()
    };
    let r = fit(&start(), &f, &st, &opts).unwrap();
    assert!(r.converged, "{r:?}");
    let v = r.get("v_r").unwrap().value;
    let d = r.get("damping").unwrap().value;
    assert!(rel(v, V_R) < TEST_FIT_REL, "v_r {v}");
    assert!(rel(d, D) < TEST_FIT_REL, "damping {d}");
    // Only the averaging of ln S over log-frequency bins leaves a residual (curvature within a
    // bin, second order in the bin width).
    assert!(r.rms_residual_db < 0.01, "{}", r.rms_residual_db);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn line_spreading_recovers_v_r_and_d_from_two_distances() {
    let f = freqs(1.0, 25.0, 40);
    let st = model_stations(
        &f,
        &[18.0, 118.0],
        Quantity::Acceleration,
        Convention::OneSidedHz,
    );
    let r = fit(&start(), &f, &st, &FitOptions::default()).unwrap();
    let v = r.get("v_r").unwrap().value;
    let d = r.get("damping").unwrap().value;
    assert!(rel(v, V_R) < TEST_FIT_REL, "v_r {v} {r:?}");
    assert!(rel(d, D) < TEST_FIT_REL, "damping {d} {r:?}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn absolute_levels_recover_k_as_well() {
    let f = freqs(1.0, 20.0, 24);
    let st = model_stations(
        &f,
        &[18.0, 60.0],
        Quantity::Velocity,
        Convention::TwoSidedRad,
    );
    let opts = FitOptions {
        absolute: true,
        vary: vec!["v_r".into(), "damping".into(), "k".into()],
        quantity: Quantity::Velocity,
        convention: Convention::TwoSidedRad,
        ..FitOptions::default()
    };
    let r = fit(&start().with("k", 0.12).unwrap(), &f, &st, &opts).unwrap();
    let k = r.get("k").unwrap().value;
    assert!(rel(k, 0.191) < TEST_FIT_REL, "k {k} {r:?}");
    assert!(
        rel(r.get("v_r").unwrap().value, V_R) < TEST_FIT_REL,
        "{r:?}"
    );
    assert!(
        rel(r.get("damping").unwrap().value, D) < TEST_FIT_REL,
        "{r:?}"
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn noisy_spectra_give_honest_standard_errors() {
    let f = freqs(1.0, 30.0, 200);
    let opts = FitOptions {
        spreading: Spreading::Point,
        ..FitOptions::default()
    };
    // 20 seeds: the truth lies within a few standard errors every time.
    for seed in 0..20 {
        let st = point_stations(&f, &[10.0, 40.0], 0.2, 100 + seed);
        let r = fit(&start(), &f, &st, &opts).unwrap();
        for (key, truth) in [("v_r", V_R), ("damping", D)] {
            let e = r.get(key).unwrap();
            assert!(e.std_error.is_finite() && e.std_error > 0.0, "{r:?}");
            let z = (e.value - truth).abs() / e.std_error;
            assert!(
                z < TEST_FIT_NOISY_SIGMAS,
                "seed {seed} {key}: {} ± {} (z = {z})",
                e.value,
                e.std_error
            );
        }
        assert!((-1.0..=1.0).contains(&r.correlation[0][1]));
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn far_field_data_flag_v_r_as_poorly_determined() {
    // Far from the road (kr > 30) the ratio carries D/v_R only.
    let f = freqs(15.0, 30.0, 60);
    let st = point_stations(&f, &[150.0, 300.0], 0.2, 7);
    let opts = FitOptions {
        spreading: Spreading::Point,
        ..FitOptions::default()
    };
    let r = fit(&Params::paper().with("v_r", 200.0).unwrap(), &f, &st, &opts).unwrap();
    assert!(
        r.warnings
            .iter()
            .any(|w| w.contains("`v_r` is poorly determined")),
        "{r:?}"
    );
    assert!(r.correlation[0][1].abs() > 0.9, "{r:?}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn bad_fit_requests_are_errors() {
    let f = freqs(1.0, 30.0, 20);
    let st = point_stations(&f, &[10.0, 40.0], 0.0, 3);
    let p = Params::paper();
    let with = |o: FitOptions, s: &[Station]| fit(&p, &f, s, &o).unwrap_err().to_string();
    assert!(with(FitOptions::default(), &st[..1]).contains("at least 2"));
    let o = FitOptions {
        vary: vec!["k".into()],
        ..FitOptions::default()
    };
    assert!(with(o, &st).contains("cancels"));
    let o = FitOptions {
        vary: vec!["rho".into()],
        ..FitOptions::default()
    };
    assert!(with(o, &st).contains("cannot vary `rho`"));
    let o = FitOptions {
        vary: vec![],
        ..FitOptions::default()
    };
    assert!(with(o, &st).contains("nothing to vary"));
    let o = FitOptions {
        spreading: Spreading::Point,
        absolute: true,
        ..FitOptions::default()
    };
    assert!(with(o, &st).contains("line spreading"));
    let o = FitOptions {
        f_lo_hz: 50.0,
        f_hi_hz: 60.0,
        ..FitOptions::default()
    };
    assert!(with(o, &st).contains("no frequency"));
    let mut short = st.clone();
    short[1].psd.pop();
    assert!(with(FitOptions::default(), &short).contains("PSD values for"));
    let mut far = st.clone();
    far[0].distance_m = f64::NAN;
    assert!(with(FitOptions::default(), &far).contains("distance"));
    let o = FitOptions {
        f_lo_hz: 2.0,
        f_hi_hz: 2.5,
        ..FitOptions::default()
    };
    assert!(with(o, &st).contains("degrees of freedom"));
}
