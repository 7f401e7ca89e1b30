//! Tolerance study over random parameter sets: actual error of the engine's eq. (6) at 1e-5,
//! 1e-6 and 1e-8 against the engine at 1e-12 (cross-checked with the frozen b0ddf6f
//! quadrature at 1e-11), and the same for the b0ddf6f quadrature.
#![allow(missing_docs)]
#[path = "../benches/reference/ground_b0ddf6f.rs"]
mod reference;
use groundvib_engine::*;

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.next()).exp()
    }
}

fn main() {
    let sets: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(40);
    let mut rng = Lcg(12345);
    let grid = FrequencyGrid::log_spaced(0.3, 150.0, 48).unwrap();
    let tols = [1e-5, 1e-6, 1e-8];
    let mut worst_new = [0.0f64; 3];
    let mut worst_old = [0.0f64; 3];
    let mut worst_case = vec![String::new(); 3];
    let mut viol_new = [0usize; 3];
    let mut viol_old = [0usize; 3];
    let mut ev_new = [0usize; 3];
    let mut ev_old = [0usize; 3];
    let mut ref_disagree = 0.0f64;
    let mut count = 0usize;
    for s in 0..sets {
        let mut p = Params::paper();
        let a = rng.log_uniform(2.0, 500.0);
        p = p.with("a", a).unwrap();
        let n = [2.0, 2.0, 2.0, 1.5, 2.5, 3.0, 3.7][(rng.next() * 7.0) as usize];
        p = p.with("n", n).unwrap();
        p = p.with("v", rng.log_uniform(5.0, 60.0)).unwrap();
        p = p.with("v_r", rng.log_uniform(80.0, 600.0)).unwrap();
        p = p.with("damping", rng.log_uniform(2e-4, 1e-2)).unwrap();
        p = p.with("xi1", rng.log_uniform(0.01, 0.5)).unwrap();
        p = p.with("xi2", rng.log_uniform(0.005, 0.3)).unwrap();
        p = p.with("omega1", rng.log_uniform(5.0, 30.0)).unwrap();
        p = p.with("omega2", rng.log_uniform(30.0, 150.0)).unwrap();
        p = p.with("w0", rng.log_uniform(0.05, 1.0)).unwrap();
        let m = Model::new(&p);
        if let Ok(c) = std::env::var("CASE") {
            let v: Vec<f64> = c.split(',').map(|x| x.parse().unwrap()).collect();
            if s != v[0] as usize {
                continue;
            }
            println!("{:?}", p.values());
            let f = grid
                .hz()
                .iter()
                .copied()
                .min_by(|x, y| (x - v[1]).abs().total_cmp(&(y - v[1]).abs()))
                .unwrap();
            let w = std::f64::consts::TAU * f;
            let truth = m.ground_displacement_psd_tol(w, 1e-12).value;
            let r = m.ground_displacement_psd_tol(w, v[2]);
            println!(
                "f={f} truth {truth:e} got {:e} err {:.1e} est {:.1e} evals {}",
                r.value,
                (r.value / truth - 1.0).abs(),
                r.abs_error / r.value,
                r.evaluations
            );
            let segs = m.ground_segments(w, v[2]);
            let fun = |x: f64| m.wavenumber_integrand(x, w);
            for sg in &segs {
                let ex = groundvib_engine::quad::integrate_nested(
                    &groundvib_engine::quad::Pointwise(fun),
                    &[*sg],
                    1e-13,
                    0.0,
                    100000,
                )
                .value;
                let q = groundvib_engine::quad::integrate_nested(
                    &groundvib_engine::quad::Pointwise(fun),
                    &[*sg],
                    v[2] * truth.abs() / ex.abs().max(1e-300),
                    0.0,
                    100000,
                );
                println!(
                    "  {:?} [{:.3},{:.3}] share {:.2e}",
                    sg.map,
                    sg.t0,
                    sg.t1,
                    ex / truth
                );
                let mut line = String::new();
                for i in 0..=60 {
                    let t = sg.t0 + (sg.t1 - sg.t0) * i as f64 / 60.0;
                    let (x, j) = sg.map.eval(t);
                    line += &format!("{:.1e} ", fun(x) * j);
                }
                println!("      shape: {line}");
                for tol2 in [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9] {
                    let q = groundvib_engine::quad::integrate_nested(
                        &groundvib_engine::quad::Pointwise(fun),
                        &[*sg],
                        tol2,
                        0.0,
                        100000,
                    );
                    println!(
                        "      tol {tol2:e}: err {:.1e} est {:.1e} evals {}",
                        (q.value - ex).abs() / ex,
                        q.abs_error / ex,
                        q.evaluations
                    );
                }
                let k15 = groundvib_engine::quad::integrate_nested(
                    &groundvib_engine::quad::Pointwise(fun),
                    &[*sg],
                    1.0,
                    0.0,
                    15,
                );
                println!("      K15 err {:.1e} est {:.1e};  alone at share-scaled tol: err {:.1e} est {:.1e} evals {}", (k15.value - ex).abs() / truth, k15.abs_error / truth, (q.value - ex).abs() / truth, q.abs_error / truth, q.evaluations);
            }
            return;
        }
        for &f in grid.hz() {
            let w = std::f64::consts::TAU * f;
            let truth = m.ground_displacement_psd_tol(w, 1e-12).value;
            let old_tight = reference::ground_displacement_psd_reference(&m, w, 1e-11).value;
            // Subnormal or zero results carry no relative precision.
            if truth.is_nan() || truth <= 1e-290 {
                continue;
            }
            let dis = (old_tight / truth - 1.0).abs();
            if dis > 1e-9 && std::env::var("V").is_ok() {
                let r13 = m.ground_displacement_psd_tol(w, 1e-13);
                println!("disagree {dis:.1e}: set {s} a={a:.1} n={n} f={f:.2} truth {truth:e} old11 {old_tight:e} new13 {:e} conv {}", r13.value, r13.converged);
            }
            ref_disagree = ref_disagree.max(dis);
            count += 1;
            for (i, &tol) in tols.iter().enumerate() {
                let r = m.ground_displacement_psd_tol(w, tol);
                let o = reference::ground_displacement_psd_reference(&m, w, tol);
                let en = (r.value / truth - 1.0).abs();
                let eo = (o.value / truth - 1.0).abs();
                ev_new[i] += r.evaluations;
                ev_old[i] += o.evaluations;
                if en > worst_new[i] {
                    worst_new[i] = en;
                    worst_case[i] = format!("set {s} a={a:.1} n={n} f={f:.2}");
                }
                worst_old[i] = worst_old[i].max(eo);
                if en > tol {
                    viol_new[i] += 1;
                }
                if eo > tol {
                    viol_old[i] += 1;
                }
                if (en > tol || eo > tol) && std::env::var("V").is_ok() {
                    println!("violation tol {tol:e}: set {s} a={a:.1} n={n} f={f:.2}: new {en:.1e} (est {:.1e}, conv {}), old {eo:.1e}; truth {truth:e}, old11 vs truth {:.1e}", r.abs_error / r.value, r.converged, (old_tight / truth - 1.0).abs());
                }
            }
        }
    }
    println!("{count} frequencies; reference (engine at 1e-12) vs old at 1e-11: worst {ref_disagree:.1e}");
    for (i, tol) in tols.iter().enumerate() {
        println!("tol {tol:e}: new worst {:.1e} ({}), above tol {}, evals {:.0} | old worst {:.1e}, above tol {}, evals {:.0}",
            worst_new[i], worst_case[i], viol_new[i], ev_new[i] as f64 / count as f64, worst_old[i], viol_old[i], ev_old[i] as f64 / count as f64);
    }
}
