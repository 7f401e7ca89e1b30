//! The eq. (6) quadrature of commit `b0ddf6f`, frozen for side-by-side measurements (the
//! `curve` benchmark and the `tolstudy` example): the same features, significance probes,
//! midpoint-split sinh segments, roughness core and globally adaptive Gauss–Kronrod 7/15
//! (QUADPACK `qk15` error heuristic) as the engine had before issue 13, rebuilt on the
//! engine's public API only, so that later changes to the engine do not move it.
//!
//! Not part of the engine: nothing outside the benchmarks and examples uses it.
#![allow(dead_code)]

use groundvib_engine::model::vehicle::Vehicle;
use groundvib_engine::quad::{Integral, Map, Segment};
use groundvib_engine::tolerances::{
    FEATURE_KEEP_FRACTION, GROUND_MAX_EVALS, ROUGHNESS_CORE_FRACTION, TAIL_EXPONENT,
};
use groundvib_engine::{Convention, Curve, FrequencyGrid, Model, Quantity};

const TAU: f64 = core::f64::consts::TAU;
const PI: f64 = core::f64::consts::PI;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Rayleigh,
    Vehicle,
    Roughness,
}

#[derive(Debug, Clone, Copy)]
struct Feature {
    center: f64,
    width: f64,
    kind: Kind,
}

/// `Model::features` of `b0ddf6f`.
fn features(m: &Model, omega: f64) -> (Vec<Feature>, f64) {
    let a = m.params().values().a;
    let (k, alpha) = m.halfspace().wavenumber(omega);
    let big_gamma = k + TAIL_EXPONENT / (2.0 * a);
    let v = m.traffic().v;
    let kabs = k.hypot(alpha);
    let c = (k * k - alpha * alpha).max(0.0).sqrt();
    let wr = if c > 0.0 {
        (k * alpha / c).min(kabs)
    } else {
        kabs
    };
    let mut f = Vec::with_capacity(8);
    f.push(Feature {
        center: c,
        width: wr,
        kind: Kind::Rayleigh,
    });
    if c > 0.0 {
        f.push(Feature {
            center: -c,
            width: wr,
            kind: Kind::Rayleigh,
        });
    }
    for md in m
        .modes()
        .damped
        .iter()
        .filter(|md| md.damping_ratio < 1.0 / core::f64::consts::SQRT_2)
    {
        let w = (md.damping_ratio * md.natural_rad_s / v).max(1e-300);
        for s in [1.0, -1.0] {
            f.push(Feature {
                center: (s * md.damped_rad_s - omega) / v,
                width: w,
                kind: Kind::Vehicle,
            });
        }
    }
    let s0 = -omega / v;
    let near = f
        .iter()
        .map(|g| (g.center - s0).abs() + g.width)
        .fold(omega / v, f64::min);
    f.push(Feature {
        center: s0,
        width: (ROUGHNESS_CORE_FRACTION * near).max(f64::MIN_POSITIVE),
        kind: Kind::Roughness,
    });
    f.retain(|g| g.center.abs() < big_gamma && g.width.is_finite());
    f.sort_by(|x, y| x.center.total_cmp(&y.center));
    let mut merged: Vec<Feature> = Vec::with_capacity(f.len());
    for g in f {
        if let Some(last) = merged.last_mut() {
            if (g.center - last.center).abs() <= last.width.min(g.width) {
                if g.kind == Kind::Roughness
                    || (last.kind != Kind::Roughness && g.width < last.width)
                {
                    *last = g;
                }
                continue;
            }
        }
        merged.push(g);
    }
    (merged, big_gamma)
}

/// `Model::significant` of `b0ddf6f`.
fn significant(
    m: &Model,
    features: Vec<Feature>,
    omega: f64,
    f: &impl Fn(f64) -> f64,
    rel_tol: f64,
) -> (Vec<Feature>, usize) {
    let (k, _) = m.halfspace().wavenumber(omega);
    let score = |i: usize| {
        let g = &features[i];
        if g.kind == Kind::Roughness {
            let gap = features
                .iter()
                .filter(|h| h.kind != Kind::Roughness)
                .map(|h| (h.center - g.center).abs())
                .fold(omega / m.traffic().v, f64::min);
            f(g.center + 0.5 * gap).max(f(g.center - 0.5 * gap)) * gap
        } else {
            f(g.center) * g.width
        }
    };
    let scores: Vec<f64> = (0..features.len()).map(|i| score(i).max(0.0)).collect();
    let probes = features.len()
        + features
            .iter()
            .filter(|g| g.kind == Kind::Roughness)
            .count()
        + 1;
    let reference = scores.iter().copied().fold(f(0.0) * k, f64::max);
    let keep_singular = m.road().low_wavenumber_asymptote().1 >= 4.0;
    let kept = features
        .into_iter()
        .zip(scores)
        .filter(|(g, s)| {
            (keep_singular && g.kind == Kind::Roughness)
                || reference.is_nan()
                || reference <= 0.0
                || *s >= FEATURE_KEEP_FRACTION * rel_tol * reference
        })
        .map(|(g, _)| g)
        .collect();
    (kept, probes)
}

/// `Map::segment` of `b0ddf6f` (`f64::asinh` of the distances over the width).
fn map_segment(map: Map, d0: f64, d1: f64) -> Segment {
    match map {
        Map::Sinh { width, .. } => Segment {
            map,
            t0: (d0 / width).asinh(),
            t1: (d1 / width).asinh(),
        },
        Map::Identity => Segment {
            map,
            t0: d0,
            t1: d1,
        },
    }
}

/// `Model::segments` of `b0ddf6f`.
fn segments(features: &[Feature], big_gamma: f64) -> Vec<Segment> {
    let mut segs = Vec::with_capacity(2 * features.len() + 2);
    let start = |g: &Feature| {
        if g.kind == Kind::Roughness {
            g.width
        } else {
            0.0
        }
    };
    let map = |g: &Feature, sign: f64| Map::Sinh {
        center: g.center,
        width: g.width,
        sign,
    };
    if let (Some(first), Some(last)) = (features.first(), features.last()) {
        segs.push(map_segment(
            map(first, -1.0),
            start(first),
            first.center + big_gamma,
        ));
        segs.push(map_segment(
            map(last, 1.0),
            start(last),
            big_gamma - last.center,
        ));
    } else {
        segs.push(map_segment(Map::Identity, -big_gamma, big_gamma));
    }
    for w in features.windows(2) {
        let half = 0.5 * (w[1].center - w[0].center);
        segs.push(map_segment(map(&w[0], 1.0), start(&w[0]), half));
        segs.push(map_segment(map(&w[1], -1.0), start(&w[1]), half));
    }
    segs
}

/// `Model::roughness_core` of `b0ddf6f`.
fn roughness_core(
    m: &Model,
    features: &[Feature],
    mass_psd: f64,
    g_sq_at: impl Fn(f64) -> f64,
) -> f64 {
    let Some(core) = features.iter().find(|g| g.kind == Kind::Roughness) else {
        return 0.0;
    };
    let v = m.traffic().v;
    let eps = core.width;
    let (c, n0) = m.road().low_wavenumber_asymptote();
    let total = 1.0 + m.vehicle().mu + m.vehicle().mu_w;
    let p = 5.0 - n0;
    let shape = c * total * total * v.powi(4) * 2.0 * eps.powf(p) / p;
    let value = TAU * TAU * g_sq_at(core.center) * mass_psd / v * shape;
    if value.is_finite() {
        value
    } else {
        0.0
    }
}

/// `(|κ|², Im κ)` of `halfspace::kappa_norm_im` at `b0ddf6f`.
#[inline]
fn kappa_norm_im(re: f64, im: f64) -> (f64, f64) {
    let m = (re * re + im * im).sqrt();
    let d = if re > 0.0 { im * im / (m + re) } else { m - re };
    (m, -(0.5 * d).sqrt())
}

/// `halfspace::ClosedSq` of `b0ddf6f`.
#[derive(Clone, Copy)]
struct ClosedSq {
    c_sq_over_pi2: f64,
    z_re0: f64,
    z_im: f64,
    two_a: f64,
}

impl ClosedSq {
    fn new(m: &Model, omega: f64) -> Self {
        let hs = m.halfspace();
        let (k, alpha) = hs.wavenumber(omega);
        Self {
            c_sq_over_pi2: hs.prefactor(omega).norm_sqr() / (PI * PI),
            z_re0: k * k - alpha * alpha,
            z_im: -2.0 * k * alpha,
            two_a: 2.0 * m.params().values().a,
        }
    }
    #[inline]
    fn parts(&self, gamma: f64) -> (f64, f64) {
        let (mm, im) = kappa_norm_im(self.z_re0 - gamma * gamma, self.z_im);
        (self.c_sq_over_pi2 * (self.two_a * im).exp(), mm)
    }
    #[inline]
    fn eval(&self, gamma: f64) -> f64 {
        let (n, d) = self.parts(gamma);
        n / d
    }
}

/// `Vehicle::gain_sq_parts` of `b0ddf6f`.
#[inline]
fn gain_sq_parts(veh: &Vehicle, omega: f64) -> (f64, f64) {
    let x = omega * omega;
    let mu = veh.mu;
    let a0 = veh.omega1 * veh.omega1;
    let a1 = 2.0 * veh.xi1 * veh.omega1;
    let b0 = mu * veh.omega2 * veh.omega2;
    let b1 = 2.0 * mu * veh.xi2 * veh.omega2;
    let m1 = 1.0 + mu;
    let det_re = (mu * x - (a1 * b1 + m1 * a0 + b0)) * x + a0 * b0;
    let det_im = (a0 * b1 + a1 * b0) - x * (m1 * a1 + b1);
    let t = m1 * a0 - mu * x;
    let den = det_re * det_re + x * det_im * det_im;
    if veh.mu_w == 0.0 {
        let num = x * x * (b0 * b0 + b1 * b1 * x) * (t * t + m1 * m1 * a1 * a1 * x);
        return (num, den);
    }
    let n_re = b0 * t - b1 * m1 * a1 * x + veh.mu_w * det_re;
    let n_im = b1 * t + b0 * m1 * a1 + veh.mu_w * det_im;
    (x * x * (n_re * n_re + x * n_im * n_im), den)
}

/// Eq. (6) as `Model::ground_displacement_psd_mass` computed it at `b0ddf6f`.
pub fn ground_displacement_psd_reference(m: &Model, omega: f64, rel_tol: f64) -> Integral {
    let v = m.traffic().v;
    let s_mm = m.mass_psd(omega / v);
    let (features, big_gamma) = features(m, omega);
    let g = ClosedSq::new(m, omega);
    let mass = s_mm / v;
    let pre = TAU * TAU * mass;
    let shift = omega / v;
    let road = *m.road();
    let veh = *m.vehicle();
    let f = |gamma: f64| {
        let beta = gamma + shift;
        let (gn, gd) = g.parts(gamma);
        let (hn, hd) = gain_sq_parts(&veh, v * beta);
        if road.track.is_none() && road.n == 2.0 {
            let b = beta / road.gamma0;
            pre * road.s_y0 * gn * hn / (gd * hd * b * b)
        } else {
            pre * gn * hn / (gd * hd) * road.psd(beta)
        }
    };
    let (features, probes) = significant(m, features, omega, &f, rel_tol);
    let segs = segments(&features, big_gamma);
    let mut out = integrate(f, &segs, rel_tol, 0.0, GROUND_MAX_EVALS);
    out.evaluations += probes;
    out.value += roughness_core(m, &features, s_mm, |x| g.eval(x));
    out
}

/// `Model::curve` of `b0ddf6f` for the closed form on a road (no trains).
pub fn curve_reference(
    m: &Model,
    grid: &FrequencyGrid,
    quantity: Quantity,
    convention: Convention,
    rel_tol: f64,
) -> Curve {
    let mut psd = Vec::with_capacity(grid.hz().len());
    let mut evaluations = Vec::with_capacity(grid.hz().len());
    let mut converged = true;
    for &f in grid.hz() {
        let w = TAU * f;
        let r = ground_displacement_psd_reference(m, w, rel_tol);
        converged &= r.converged;
        evaluations.push(r.evaluations);
        let y = r.value * quantity.factor(w) * convention.factor();
        psd.push(if y.is_finite() && y > 0.0 { y } else { 0.0 });
    }
    Curve {
        frequency_hz: grid.hz().to_vec(),
        psd,
        unit: convention.unit(quantity),
        quantity,
        convention,
        evaluations,
        converged,
        cell_averaged: false,
    }
}

// ---- quad.rs of b0ddf6f: globally adaptive Gauss–Kronrod 7/15 ----

const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

#[derive(Clone, Copy)]
struct Piece {
    seg: Segment,
    value: f64,
    err: f64,
}

/// `Map::eval` of `b0ddf6f`.
fn map_eval(map: &Map, t: f64) -> (f64, f64) {
    match *map {
        Map::Identity => (t, 1.0),
        Map::Sinh {
            center,
            width,
            sign,
        } => {
            let e = t.exp();
            let ie = 1.0 / e;
            let sh = 0.5 * (e - ie);
            let ch = 0.5 * (e + ie);
            (center + sign * width * sh, width * ch)
        }
    }
}

fn gk15<F: FnMut(f64) -> f64>(f: &mut F, seg: &Segment) -> (f64, f64) {
    let c = 0.5 * (seg.t0 + seg.t1);
    let h = 0.5 * (seg.t1 - seg.t0);
    let mut g = |t: f64| {
        let (x, j) = map_eval(&seg.map, t);
        let y = f(x) * j;
        if y.is_finite() {
            y
        } else {
            0.0
        }
    };
    let fc = g(c);
    let mut resk = fc * WGK[7];
    let mut resg = fc * WG[3];
    let mut resabs = resk.abs();
    let mut fv = [0.0f64; 14];
    for i in 0..7 {
        let dx = h * XGK[i];
        let f1 = g(c - dx);
        let f2 = g(c + dx);
        fv[2 * i] = f1;
        fv[2 * i + 1] = f2;
        resk += WGK[i] * (f1 + f2);
        resabs += WGK[i] * (f1.abs() + f2.abs());
        if i % 2 == 1 {
            resg += WG[i / 2] * (f1 + f2);
        }
    }
    let mean = resk * 0.5;
    let mut resasc = WGK[7] * (fc - mean).abs();
    for i in 0..7 {
        resasc += WGK[i] * ((fv[2 * i] - mean).abs() + (fv[2 * i + 1] - mean).abs());
    }
    if !(h.is_finite() && c.is_finite()) {
        return (0.0, 0.0);
    }
    let hab = h.abs();
    let value = resk * h;
    resasc *= hab;
    resabs *= hab;
    let mut err = ((resk - resg) * h).abs();
    if resasc != 0.0 && err != 0.0 {
        err = resasc * (200.0 * err / resasc).powf(1.5).min(1.0);
    }
    if resabs > f64::MIN_POSITIVE / (50.0 * f64::EPSILON) {
        err = err.max(50.0 * f64::EPSILON * resabs);
    }
    (value, err)
}

fn integrate<F: FnMut(f64) -> f64>(
    mut f: F,
    segments: &[Segment],
    rel_tol: f64,
    abs_tol: f64,
    max_evals: usize,
) -> Integral {
    let mut pieces: Vec<Piece> = Vec::with_capacity(segments.len() * 4);
    let mut evals = 0usize;
    for seg in segments.iter().filter(|s| s.t1 != s.t0) {
        let (value, err) = gk15(&mut f, seg);
        evals += 15;
        pieces.push(Piece {
            seg: *seg,
            value,
            err,
        });
    }
    loop {
        let total: f64 = pieces.iter().map(|p| p.value).sum();
        let err: f64 = pieces.iter().map(|p| p.err).sum();
        let target = abs_tol.max(rel_tol * total.abs());
        if err <= target || evals + 30 > max_evals || pieces.is_empty() {
            return Integral {
                value: total,
                abs_error: err,
                evaluations: evals,
                converged: err <= target,
            };
        }
        let (iw, _) = pieces
            .iter()
            .enumerate()
            .fold((0, -1.0), |(bi, be), (i, p)| {
                if p.err > be || p.err.is_nan() {
                    (i, p.err)
                } else {
                    (bi, be)
                }
            });
        let worst = pieces[iw];
        let mid = 0.5 * (worst.seg.t0 + worst.seg.t1);
        if mid <= worst.seg.t0.min(worst.seg.t1) || mid >= worst.seg.t0.max(worst.seg.t1) {
            pieces[iw].err = 0.0;
            evals += 30;
            continue;
        }
        let left = Segment {
            t1: mid,
            ..worst.seg
        };
        let right = Segment {
            t0: mid,
            ..worst.seg
        };
        let (lv, le) = gk15(&mut f, &left);
        let (rv, re) = gk15(&mut f, &right);
        evals += 30;
        pieces[iw] = Piece {
            seg: left,
            value: lv,
            err: le,
        };
        pieces.push(Piece {
            seg: right,
            value: rv,
            err: re,
        });
    }
}
