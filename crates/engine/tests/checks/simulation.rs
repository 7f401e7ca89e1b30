//! The random process simulated on a ring ([`groundvib_engine::model::simulation`]): the ring's
//! wavenumber sum equals the model's eq. 6 integral at the resolved frequencies; the averaged
//! periodogram of 64 realisations lies within its χ² band around the model at ≥ 95 % of
//! them; the scatter of the estimate shrinks as 1/√n; the record carries the periodogram's
//! power (Parseval) and the same seed gives the same realisation.

use groundvib_engine::model::simulation::{chi2_band, Simulation};
use groundvib_engine::tolerances::TEST_SIM_RING_REL;
use groundvib_engine::{Convention, Params, Quantity, RawParams};

use crate::common::rel;

fn site() -> Params {
    Params::new(RawParams {
        a: 60.0,
        ..RawParams::default()
    })
    .unwrap()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn ring_sum_is_the_model_integral_where_resolved() {
    // A 4096 m ring at 30 m/s: frequencies every 30/4096 Hz; the Rayleigh peaks are resolved
    // (α L ≥ 2π) from 3.1 Hz up for the paper's soil.
    let sim = Simulation::new(&site(), 4096.0, 30.0).unwrap();
    let f = sim.frequencies_hz();
    let resolved = sim.resolved();
    let first = resolved.iter().position(|&r| r).unwrap();
    assert!(
        (f[first] - 3.1).abs() < 0.05,
        "resolved from {} Hz",
        f[first]
    );
    assert!(resolved[first..].iter().all(|&r| r));
    let expected = sim.expected();
    let theory = sim.theory(Quantity::Displacement, Convention::TwoSidedRad);
    for i in first..f.len() {
        assert!(
            rel(expected[i], theory[i]) < TEST_SIM_RING_REL,
            "{} Hz: ring {} vs model {}",
            f[i],
            expected[i],
            theory[i]
        );
    }
    // Below, the images of the ring are not damped out: the sum is not the integral.
    assert!(rel(expected[10], theory[10]) > 0.1);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn averaged_periodograms_converge_within_their_chi2_band() {
    let sim = Simulation::new(&site(), 4096.0, 30.0).unwrap();
    let resolved = sim.resolved();
    let theory = sim.theory(Quantity::Acceleration, Convention::OneSidedHz);
    let seeds: Vec<u64> = (1000..1064).collect();
    let mut calls = 0;
    let runs = sim
        .run(&seeds, |_| {
            calls += 1;
            true
        })
        .unwrap()
        .unwrap();
    assert!(calls > 1, "progress is reported");
    let average = |n: usize| -> Vec<f64> {
        let mut avg = vec![0.0; theory.len()];
        for r in &runs[..n] {
            for (a, x) in avg.iter_mut().zip(sim.periodogram(
                r,
                Quantity::Acceleration,
                Convention::OneSidedHz,
            )) {
                *a += x / n as f64;
            }
        }
        avg
    };
    // 64 realisations: within the 99 % band at 95 % of the resolved frequencies or more.
    let avg = average(64);
    let (lo, hi) = chi2_band(64, 0.99);
    let (mut n, mut inside) = (0, 0);
    for i in 0..theory.len() {
        if resolved[i] {
            n += 1;
            let q = avg[i] / theory[i];
            if (lo..=hi).contains(&q) {
                inside += 1;
            }
        }
    }
    let fraction = inside as f64 / n as f64;
    assert!(fraction >= 0.95, "{inside} of {n} inside [{lo}, {hi}]");
    // The scatter of log(estimate/theory) shrinks as 1/√n: 4 against 64 realisations.
    let spread = |avg: &[f64]| {
        let logs: Vec<f64> = (0..avg.len())
            .filter(|&i| resolved[i])
            .map(|i| (avg[i] / theory[i]).ln())
            .collect();
        let m = logs.iter().sum::<f64>() / logs.len() as f64;
        (logs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / logs.len() as f64).sqrt()
    };
    let ratio = spread(&average(4)) / spread(&avg);
    assert!(
        (ratio - 4.0).abs() < 1.2,
        "scatter ratio {ratio}, 1/√n predicts 4"
    );
    // Cancelling stops the run.
    assert!(sim.run(&seeds[..2], |_| false).unwrap().is_none());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn the_record_carries_the_periodogram_s_power_and_seeds_repeat() {
    let sim = Simulation::new(&site(), 1024.0, 20.0).unwrap();
    let a = sim.run(&[7], |_| true).unwrap().unwrap();
    let b = sim.run(&[7], |_| true).unwrap().unwrap();
    assert_eq!(a, b, "same seed, same realisation");
    let r = &a[0];
    assert!(!r.axles.is_empty());
    assert!(r
        .axles
        .iter()
        .all(|&(x, m)| (0.0..1024.0).contains(&x) && m > 0.0));
    // Parseval: the record's mean square is Σ G df of its one-sided periodogram (velocity).
    let rec = sim.record(r, Quantity::Velocity, 4096);
    let ms = rec.iter().map(|p| p.1 * p.1).sum::<f64>() / rec.len() as f64;
    let g = sim.periodogram(r, Quantity::Velocity, Convention::OneSidedHz);
    let df = 1.0 / sim.period_s();
    let power: f64 = g.iter().sum::<f64>() * df;
    assert!(rel(ms, power) < 1e-9, "{ms} vs {power}");
    // Bad set-ups are errors naming the setting.
    assert_eq!(
        Simulation::new(&site(), 10.0, 20.0).unwrap_err().key(),
        Some("length_m")
    );
    assert_eq!(
        Simulation::new(&site(), 1024.0, 0.001).unwrap_err().key(),
        Some("f_max_hz")
    );
    assert_eq!(
        sim.run(&[], |_| true).unwrap_err().key(),
        Some("realisations")
    );
    // The band widens for fewer realisations and contains 1.
    let (l4, h4) = chi2_band(4, 0.95);
    let (l64, h64) = chi2_band(64, 0.95);
    assert!(l4 < l64 && h4 > h64 && l64 < 1.0 && h64 > 1.0);
}
