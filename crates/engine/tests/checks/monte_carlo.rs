//! Seeded Monte Carlo check of the two-dimensional load spectrum, eq. (10) as corrected:
//! `S_pp(γ,ω) = (1/v) S_mm(ω/v) S_z̈z̈(γ + ω/v)` ([`traffic::load_psd`]), and a demonstration
//! that the form printed in the paper, with `S_mm(γ)` ([`traffic::load_psd_as_printed`]), does
//! not describe the same load.
//!
//! # Method
//!
//! The load `p(x,t) = m(x − vt)·z̈(x)` is simulated on a periodic domain: road length `L` in `N`
//! cells (`dx = L/N`), time step `dt = dx/v` and `N` steps (`T = L/v`), so that the mass pattern
//! moves by exactly one cell per step and `p` is exactly periodic in `x` and in `t`.
//!
//! * `m` (kg/m): axles at the points of a Poisson process of mean spacing `u0` on `[0, L)`
//!   (exponential gaps), independent masses uniform on `m̄1 ± √3 σ_m1` (mean `m̄1`, standard
//!   deviation `σ_m1`; only the second moment enters eq. 9), each spread evenly over a patch of
//!   length `w0` centred on the axle and wrapped periodically. The grid value is the exact
//!   cell average of the patches.
//! * `z̈` (m/s²): zero-mean Gaussian field by the spectral representation at the grid
//!   wavenumbers `β_k = 2πk/L`, `0 < |k| < N/2`: complex Gaussian coefficients `A_k` with
//!   `E|A_k|² = S_z̈z̈(β_k)·Δβ` ([`traffic::accel_field_psd`], `Δβ = 2π/L`), `A_{−k} = conj(A_k)`,
//!   summed by an inverse FFT. The mean (`k = 0`) and the Nyquist term are zero.
//! * `p[j,l] = m(x_j − v t_l)·z̈(x_j)` is formed in physical space and transformed in 2-D
//!   (rustfft, `e^{−iγx − iωt}`, over `t` then over `x`). The two-sided density estimate is
//!   `Ŝ(γ_p, ω_q) = (dx dt)²/((2π)² L T)·|P[p,q]|²` with `γ_p = 2πp/L`, `ω_q = 2πq/T`; its
//!   discrete Parseval sum `Σ Ŝ dγ dω` (`dγ = 2π/L`, `dω = 2π/T`) is the grid variance of `p`.
//!   Only the half-plane `ω > 0` is compared: `p` is real, so `Ŝ(−γ,−ω) = Ŝ(γ,ω)` exactly in
//!   every realisation — the mirrored bins carry no independent data. `ω = 0` (the static
//!   mean load) is excluded.
//!
//! # What the estimator's expectation is
//!
//! Because the mass pattern moves one cell per step, the transform factorises exactly:
//! `P[p,q] = Ẑ[p+q]·conj(M̂[q])`, with `E|Ẑ[k]|² = N²·S_z̈z̈(β_k)Δβ` by construction. For the
//! Poisson patches, the Fourier coefficients of the continuous `m` at distinct `q ≠ 0` are
//! uncorrelated with `E|c_q|² = 2π S_mm(κ_q)/L`; cell averaging multiplies the coefficient at
//! `κ` by `sinc(κ dx/2)` and sampling aliases `κ_q + 2πr/dx` onto `κ_q`. Hence, exactly,
//! `E Ŝ(γ_p, ω_q) = S_pp(γ_p, ω_q)·G(ω_q/v)` for `0 < |p+q| < N/2`, with the grid factor
//! `G(κ) = Σ_r sinc²(κ_r w0/2) sinc²(κ_r dx/2) / sinc²(κ w0/2)`, `κ_r = κ + 2πr/dx` — a property
//! of the simulated mass field alone, computed here independently of the engine and applied
//! to both forms of eq. (10). In the compared band `G` is 0.89–1.00.
//!
//! The factorisation also means that the bins `k = p+q` and `−k` at the same `q`, i.e.
//! `(γ, ω)` and `(−γ − 2ω/v, ω)`, hold the same value in every realisation (and the theory is
//! equal there too), so the groups below pool both signs of `k`: the independent data of one
//! realisation are the 48 values `|M̂[q]|²` and the 64 values `|Ẑ[k]|²`, combined in all
//! 6144 products. The check still separates the two forms of eq. (10), which evaluate `S_mm`
//! at `ω/v` (index `q`) or at `γ` (index `p = k − q`).
//!
//! # Statistics
//!
//! Each bin value is a product of two independent, (nearly) exponential variables (relative
//! standard deviation ≈ √3, not 1), and bins sharing `q` or `p+q` are correlated, so no
//! analytic bin count is trusted: every statistic (band mean ratio, group mean ratios) is
//! formed per realisation, and its standard error is the sample standard deviation over the
//! independent, separately seeded realisations divided by `√R`.

use std::f64::consts::TAU;
use std::sync::OnceLock;

use groundvib_engine::model::road::Road;
use groundvib_engine::model::traffic::{self, Traffic};
use groundvib_engine::model::vehicle::Vehicle;
use groundvib_engine::params::Params;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rustfft::num_complex::Complex64;
use rustfft::FftPlanner;

/// Base seed; realisation `i` uses `ChaCha8Rng::seed_from_u64(SEED + i)`.
const SEED: u64 = 0x6772_6f75_6e64_7669;
/// Number of independent realisations `R`.
const REALISATIONS: usize = 200;
/// Grid size `N` in `x` and in `t` (a power of two).
const N: usize = 256;
/// Road length `L`, m (`dx = 1 m`).
const LENGTH: f64 = 256.0;
/// Contact patch `w0`, m: large enough that `sinc²(ω w0/2v)` and `sinc²(γ w0/2)` differ by
/// orders of magnitude over the band (first zero at 2π/w0 = 1.57 rad/m), and `≥ dx`.
const W0: f64 = 4.0;
/// Mean axle spacing `u0`, m: 32 axles per realisation on average.
const U0: f64 = 8.0;
/// Compared frequencies `ω_q`, `q = 1..=Q_MAX` (κ = ω/v up to 1.18 rad/m, Nyquist π rad/m).
const Q_MAX: usize = 48;
/// Compared wavenumbers `γ_p` such that `k = p + q` (the index of `γ + ω/v`) satisfies
/// `0 < |k| <= K_MAX` (`|γ + ω/v|` up to 1.57 rad/m; `|γ|` up to 2.75 rad/m).
const K_MAX: i64 = 64;
/// Groups of neighbouring bins: `Q_GROUP` frequencies by `K_GROUP` values of `|k|` (both
/// signs of `k` together: they carry identical data, see the module doc).
const Q_GROUP: usize = 8;
/// See [`Q_GROUP`].
const K_GROUP: i64 = 16;
/// Number of `|k|` groups.
const K_GROUPS: usize = (K_MAX / K_GROUP) as usize;
/// Number of bin groups.
const GROUPS: usize = (Q_MAX / Q_GROUP) * K_GROUPS;
/// Agreement bound in standard errors: a mean of `R = 200` independent realisations is close
/// to Gaussian, and the two-sided tail beyond 4.5σ is 7e-6, so even over the 24 groups plus
/// the band and subsets a false failure has probability below 2e-4 (and the seeds are fixed).
const Z_AGREE: f64 = 4.5;
/// Rejection bound in standard errors for the printed form.
const Z_REJECT: f64 = 10.0;
/// Rejection bound as a relative discrepancy for the printed form.
const REL_REJECT: f64 = 0.3;
/// Bins "where the two forms differ by more than a factor 2": printed/corrected above this,
/// or below its inverse.
const FORM_FACTOR: f64 = 2.0;
/// Bins where the printed form is within this factor of one of its zeros are left out of the
/// under-estimate set (the ratio to a near-zero theory is meaningless).
const FORM_FACTOR_CAP: f64 = 50.0;
/// The band statistics must be this precise for the checks to have power (the band mean over
/// 6144 correlated bins has a relative sd ≈ 0.27 per realisation, so SE ≈ 0.019 at R = 200).
const MAX_BAND_SE: f64 = 0.03;
/// Discrete Parseval is an identity: rounding only (sums of 65536 terms in f64).
const PARSEVAL_REL: f64 = 1e-10;
/// Aliases `r = −ALIAS_TERMS..=ALIAS_TERMS` in the grid factor; terms decay as `r⁻⁴`, so the
/// truncation error is below 1e-9 relative.
const ALIAS_TERMS: i32 = 400;

/// `sin(x)/x` (local, so that the grid factor is independent of the engine).
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-8 {
        1.0
    } else {
        x.sin() / x
    }
}

/// Standard normal variate (Box–Muller, one of the pair).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>(); // in (0, 1]
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos()
}

/// Mean and standard error of the mean.
fn mean_se(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1.0);
    (mean, (var / n).sqrt())
}

/// The model pieces and the precomputed theory of the compared bins.
struct Setup {
    traffic: Traffic,
    dx: f64,
    dt: f64,
    /// `S_z̈z̈(β_k)` for `k = 0..N/2` (entry 0 unused).
    s_zz: Vec<f64>,
    bins: Vec<Bin>,
}

/// One compared bin `(γ_p, ω_q)`, `q > 0`.
struct Bin {
    /// Flat index `q·N + p` into the transformed array.
    index: usize,
    /// Group of neighbouring bins.
    group: usize,
    /// `load_psd · G`: the expectation of the estimate.
    corrected: f64,
    /// `load_psd_as_printed · G`.
    printed: f64,
}

impl Setup {
    fn new() -> Self {
        let params = Params::paper()
            .with("w0", W0)
            .and_then(|p| p.with("u0", U0))
            .expect("valid test parameters");
        let road = Road::new(&params);
        let vehicle = Vehicle::new(&params);
        let traffic = Traffic::new(&params);
        let v = traffic.v;
        let dx = LENGTH / N as f64;
        let dt = dx / v;
        let period = N as f64 * dt;
        assert!(
            W0 >= dx,
            "the closed-form cell variance below assumes w0 >= dx"
        );

        let s_zz = (0..N / 2)
            .map(|k| match k {
                0 => 0.0,
                _ => traffic::accel_field_psd(&road, &vehicle, v, TAU * k as f64 / LENGTH),
            })
            .collect();

        // Grid factor of the cell-averaged, sampled mass field (module doc).
        let grid_factor = |kappa: f64| -> f64 {
            let shape = |k: f64| sinc(0.5 * k * W0).powi(2) * sinc(0.5 * k * dx).powi(2);
            let aliased: f64 = (-ALIAS_TERMS..=ALIAS_TERMS)
                .map(|r| shape(kappa + TAU * f64::from(r) / dx))
                .sum();
            aliased / sinc(0.5 * kappa * W0).powi(2)
        };

        let mut bins = Vec::new();
        for q in 1..=Q_MAX {
            let omega = TAU * q as f64 / period;
            let g = grid_factor(omega / v);
            for k in (-K_MAX..=K_MAX).filter(|&k| k != 0) {
                let p = k - q as i64;
                assert!(p.unsigned_abs() < N as u64 / 2, "γ index inside the grid");
                let gamma = TAU * p as f64 / LENGTH;
                let group = ((q - 1) / Q_GROUP) * K_GROUPS + ((k.abs() - 1) / K_GROUP) as usize;
                bins.push(Bin {
                    index: q * N + p.rem_euclid(N as i64) as usize,
                    group,
                    corrected: traffic::load_psd(&road, &vehicle, &traffic, gamma, omega) * g,
                    printed: traffic::load_psd_as_printed(&road, &vehicle, &traffic, gamma, omega)
                        * g,
                });
            }
        }
        Self {
            traffic,
            dx,
            dt,
            s_zz,
            bins,
        }
    }

    /// Expected grid variance of `p`: `E[m²]·E[z̈²]`, with the cell-average statistics of `m`
    /// from Campbell's theorem (not from the spectrum): mean `m̄1/u0`, variance
    /// `(m̄1² + σ²)/u0 · ∫ b²`, `b` the overlap of a patch with a cell over `w0 dx`,
    /// `∫ b² = (w0 − dx/3)/w0²` for `w0 ≥ dx`.
    fn variance_theory(&self) -> f64 {
        let t = &self.traffic;
        let mean = t.m1 / t.u0;
        let var_m =
            (t.m1 * t.m1 + t.sigma_m1 * t.sigma_m1) / t.u0 * (t.w0 - self.dx / 3.0) / (t.w0 * t.w0);
        let var_z: f64 = self.s_zz.iter().map(|s| 2.0 * s * TAU / LENGTH).sum();
        (mean * mean + var_m) * var_z
    }
}

/// Per-realisation statistics.
#[derive(Clone, Default)]
struct Realisation {
    /// Band mean of `Ŝ / (load_psd·G)`.
    band: f64,
    /// Group means of `Ŝ / (load_psd·G)`.
    groups: Vec<f64>,
    /// Over the bins where printed/corrected > [`FORM_FACTOR`]: mean of `Ŝ/(load_psd·G)`.
    over_corrected: f64,
    /// Same bins: mean of `Ŝ/(load_psd_as_printed·G)`.
    over_printed: f64,
    /// Over the bins where printed/corrected < 1/[`FORM_FACTOR`]: mean of `Ŝ/(load_psd·G)`.
    under_corrected: f64,
    /// Same bins: mean of `Ŝ/(load_psd_as_printed·G)`.
    under_printed: f64,
    /// Grid variance of `p`, N².
    variance: f64,
    /// `|Σ Ŝ dγ dω / variance − 1|`.
    parseval_rel: f64,
}

/// Whether the printed form over-estimates the corrected one by more than [`FORM_FACTOR`].
fn is_over(b: &Bin) -> bool {
    b.printed > FORM_FACTOR * b.corrected
}

/// Whether it under-estimates it by more than [`FORM_FACTOR`] (away from its zeros).
fn is_under(b: &Bin) -> bool {
    b.printed * FORM_FACTOR < b.corrected && b.printed * FORM_FACTOR_CAP > b.corrected
}

fn realise(setup: &Setup, seed: u64) -> Realisation {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let t = &setup.traffic;
    let dx = setup.dx;

    // Mass per unit length: cell averages of the Poisson patches.
    let mut m = vec![0.0; N];
    let mut x = -t.u0 * (1.0 - rng.random::<f64>()).ln();
    while x < LENGTH {
        let mass = t.m1 + 3f64.sqrt() * t.sigma_m1 * (2.0 * rng.random::<f64>() - 1.0);
        let (lo, hi) = (x - 0.5 * t.w0, x + 0.5 * t.w0);
        for c in (lo / dx).floor() as i64..=(hi / dx).floor() as i64 {
            let overlap = hi.min((c + 1) as f64 * dx) - lo.max(c as f64 * dx);
            if overlap > 0.0 {
                m[c.rem_euclid(N as i64) as usize] += mass * overlap / (t.w0 * dx);
            }
        }
        x -= t.u0 * (1.0 - rng.random::<f64>()).ln();
    }

    // Acceleration field by the spectral representation.
    let mut planner = FftPlanner::<f64>::new();
    let mut z = vec![Complex64::new(0.0, 0.0); N];
    for k in 1..N / 2 {
        let s = (0.5 * setup.s_zz[k] * TAU / LENGTH).sqrt();
        let a = Complex64::new(s * normal(&mut rng), s * normal(&mut rng));
        z[k] = a;
        z[N - k] = a.conj();
    }
    planner.plan_fft_inverse(N).process(&mut z);

    // The load in physical space, rows j (x), columns l (t).
    let mut buf = vec![Complex64::new(0.0, 0.0); N * N];
    let (mut sum, mut sum_sq) = (0.0, 0.0);
    for j in 0..N {
        for l in 0..N {
            let value = m[(j + N - l) % N] * z[j].re;
            buf[j * N + l] = Complex64::new(value, 0.0);
            sum += value;
            sum_sq += value * value;
        }
    }
    let cells = (N * N) as f64;
    let variance = sum_sq / cells - (sum / cells).powi(2);

    // 2-D DFT: over t in each row, transpose, over x; result at [q·N + p].
    let fft = planner.plan_fft_forward(N);
    fft.process(&mut buf);
    let mut spec = vec![Complex64::new(0.0, 0.0); N * N];
    for j in 0..N {
        for q in 0..N {
            spec[q * N + j] = buf[j * N + q];
        }
    }
    fft.process(&mut spec);

    let period = N as f64 * setup.dt;
    let scale = (dx * setup.dt).powi(2) / (TAU * TAU * LENGTH * period);
    let (d_gamma, d_omega) = (TAU / LENGTH, TAU / period);
    let estimate = |i: usize| scale * spec[i].norm_sqr();

    let parseval: f64 = (1..N * N).map(estimate).sum::<f64>() * d_gamma * d_omega;

    let mut r = Realisation {
        groups: vec![0.0; GROUPS],
        variance,
        parseval_rel: (parseval / variance - 1.0).abs(),
        ..Realisation::default()
    };
    let mut group_count = [0usize; GROUPS];
    let (mut n_over, mut n_under) = (0usize, 0usize);
    for b in &setup.bins {
        let s = estimate(b.index);
        r.band += s / b.corrected;
        r.groups[b.group] += s / b.corrected;
        group_count[b.group] += 1;
        if is_over(b) {
            r.over_corrected += s / b.corrected;
            r.over_printed += s / b.printed;
            n_over += 1;
        }
        if is_under(b) {
            r.under_corrected += s / b.corrected;
            r.under_printed += s / b.printed;
            n_under += 1;
        }
    }
    r.band /= setup.bins.len() as f64;
    for (g, n) in r.groups.iter_mut().zip(group_count) {
        *g /= n as f64;
    }
    r.over_corrected /= n_over as f64;
    r.over_printed /= n_over as f64;
    r.under_corrected /= n_under as f64;
    r.under_printed /= n_under as f64;
    r
}

/// The simulation, run once for all the tests of this module (in parallel threads, each
/// realisation with its own seed, so the result does not depend on the thread count).
struct Simulation {
    setup: Setup,
    runs: Vec<Realisation>,
}

fn simulation() -> &'static Simulation {
    static SIM: OnceLock<Simulation> = OnceLock::new();
    SIM.get_or_init(|| {
        let setup = Setup::new();
        let mut runs = vec![Realisation::default(); REALISATIONS];
        // wasm32 in the browser has no threads: one sequential pass.
        if cfg!(target_arch = "wasm32") {
            for (i, slot) in runs.iter_mut().enumerate() {
                *slot = realise(&setup, SEED + i as u64);
            }
            return Simulation { setup, runs };
        }
        let threads = std::thread::available_parallelism()
            .map_or(1, usize::from)
            .clamp(1, 8);
        std::thread::scope(|scope| {
            for (c, chunk) in runs.chunks_mut(REALISATIONS.div_ceil(threads)).enumerate() {
                let setup = &setup;
                scope.spawn(move || {
                    let first = c * REALISATIONS.div_ceil(threads);
                    for (i, slot) in chunk.iter_mut().enumerate() {
                        *slot = realise(setup, SEED + (first + i) as u64);
                    }
                });
            }
        });
        Simulation { setup, runs }
    })
}

/// A per-realisation statistic.
type Field = fn(&Realisation) -> f64;

/// Mean and standard error over the realisations of one per-realisation statistic.
fn stat(f: impl Fn(&Realisation) -> f64) -> (f64, f64) {
    let xs: Vec<f64> = simulation().runs.iter().map(f).collect();
    mean_se(&xs)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn corrected_eq10_matches_the_simulated_load() {
    let sim = simulation();
    let (band, se) = stat(|r| r.band);
    println!(
        "corrected eq. 10, band of {} bins: ratio {band:.4} ± {se:.4} (R = {REALISATIONS})",
        sim.setup.bins.len()
    );
    assert!(
        se < MAX_BAND_SE,
        "band standard error {se} too large to test anything"
    );
    assert!(
        (band - 1.0).abs() < Z_AGREE * se,
        "band ratio {band} ± {se}: off by {:.1} standard errors",
        (band - 1.0) / se
    );
    for g in 0..GROUPS {
        let (ratio, se) = stat(|r| r.groups[g]);
        let q_lo = (g / K_GROUPS) * Q_GROUP + 1;
        let k_lo = (g % K_GROUPS) as i64 * K_GROUP + 1;
        println!(
            "  group q {q_lo}..{}, |k| {k_lo}..{}: ratio {ratio:.4} ± {se:.4}",
            q_lo + Q_GROUP - 1,
            k_lo + K_GROUP - 1
        );
        assert!(
            (ratio - 1.0).abs() < Z_AGREE * se,
            "group {g} (q from {q_lo}, |k| from {k_lo}): ratio {ratio} ± {se}, off by {:.1} SE",
            (ratio - 1.0) / se
        );
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn printed_eq10_is_rejected_where_the_forms_differ() {
    let bins = &simulation().setup.bins;
    let n_over = bins.iter().filter(|b| is_over(b)).count();
    let n_under = bins.iter().filter(|b| is_under(b)).count();
    assert!(
        n_over >= 100 && n_under >= 100,
        "{n_over} and {n_under} bins differ by > 2"
    );
    let sets: [(&str, usize, Field, Field); 2] = [
        (
            "printed > 2 × corrected",
            n_over,
            |r| r.over_corrected,
            |r| r.over_printed,
        ),
        (
            "printed < corrected / 2",
            n_under,
            |r| r.under_corrected,
            |r| r.under_printed,
        ),
    ];
    for (name, n, corrected, printed) in sets {
        let (c, c_se) = stat(corrected);
        let (p, p_se) = stat(printed);
        println!(
            "{name} ({n} bins): simulated/corrected {c:.4} ± {c_se:.4}, simulated/printed {p:.4} ± {p_se:.4}"
        );
        assert!(
            (c - 1.0).abs() < Z_AGREE * c_se,
            "{name}: corrected form off by {:.1} SE ({c} ± {c_se})",
            (c - 1.0) / c_se
        );
        assert!(
            (p - 1.0).abs() > REL_REJECT && (p - 1.0).abs() > Z_REJECT * p_se,
            "{name}: printed form not rejected ({p} ± {p_se})"
        );
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn spectrum_normalisation_parseval() {
    let sim = simulation();
    let worst = sim.runs.iter().map(|r| r.parseval_rel).fold(0.0, f64::max);
    assert!(worst < PARSEVAL_REL, "discrete Parseval off by {worst:e}");
    let want = sim.setup.variance_theory();
    let (var, se) = stat(|r| r.variance / want);
    println!(
        "variance of p: {:.4e} N² expected, simulated/expected {var:.4} ± {se:.4}; Parseval {worst:.1e}",
        want
    );
    assert!(
        (var - 1.0).abs() < Z_AGREE * se,
        "grid variance {var} ± {se} of the expected E[m²]E[z̈²]"
    );
}
