//! Accuracy and cost of the eq. (6) quadrature against its tolerance, on the default curve
//! (paper case, 512 log-spaced points 0.5–100 Hz): the engine's nested Gauss–Kronrod–Patterson
//! quadrature and, side by side, the Gauss–Kronrod 7/15 bisection of commit `b0ddf6f`
//! (`benches/reference/ground_b0ddf6f.rs`), both against a 1e-12 reference.
//!
//! The reference is the engine at 1e-12; its distance from the old quadrature at 1e-12 is
//! printed as a bound on the reference's own error. Times are the best of five runs of the
//! whole curve (single thread).
//!
//! Run with `cargo run --release -p groundvib-engine --example tolstudy`.
#![allow(missing_docs)]

#[path = "../benches/reference/ground_b0ddf6f.rs"]
mod reference;

use groundvib_engine::quad::Integral;
use groundvib_engine::*;

fn run(w: &[f64], f: impl Fn(f64) -> Integral) -> (Vec<Integral>, std::time::Duration) {
    let mut best = std::time::Duration::MAX;
    let mut out = Vec::new();
    for _ in 0..5 {
        let t = std::time::Instant::now();
        out = w.iter().map(|&w| f(w)).collect();
        best = best.min(t.elapsed());
    }
    (out, best)
}

fn main() {
    let m = Model::new(&Params::paper());
    let grid = FrequencyGrid::default_axis();
    let w: Vec<f64> = grid
        .hz()
        .iter()
        .map(|f| std::f64::consts::TAU * f)
        .collect();
    let truth: Vec<f64> = w
        .iter()
        .map(|&w| m.ground_displacement_psd_tol(w, 1e-12).value)
        .collect();
    let old_tight = w
        .iter()
        .zip(&truth)
        .map(|(&w, t)| {
            (reference::ground_displacement_psd_reference(&m, w, 1e-12).value / t - 1.0).abs()
        })
        .fold(0.0, f64::max);
    println!(
        "default tolerance GROUND_REL_TOL = {:e}; reference: engine at 1e-12 (old quadrature at 1e-12 within {old_tight:.1e} of it)",
        tolerances::GROUND_REL_TOL
    );
    println!("tolerance | old (b0ddf6f): worst rel error, evals/freq, time | new: worst rel error, evals/freq, time");
    for tol in [1e-5, 1e-6, 1e-7, 1e-8, 1e-9] {
        let stats = |r: &[Integral]| {
            let worst = r
                .iter()
                .zip(&truth)
                .map(|(x, y)| (x.value / y - 1.0).abs())
                .fold(0.0, f64::max);
            let ev: usize = r.iter().map(|x| x.evaluations).sum();
            (worst, ev as f64 / r.len() as f64)
        };
        let (old, t_old) = run(&w, |w| {
            reference::ground_displacement_psd_reference(&m, w, tol)
        });
        let (new, t_new) = run(&w, |w| m.ground_displacement_psd_tol(w, tol));
        let ((eo, vo), (en, vn)) = (stats(&old), stats(&new));
        println!("{tol:e} | {eo:.2e}, {vo:.0}, {t_old:.2?} | {en:.2e}, {vn:.0}, {t_new:.2?}");
    }
}
