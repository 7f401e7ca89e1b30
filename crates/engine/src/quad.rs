//! Globally adaptive quadrature over a list of mapped segments.
//!
//! The caller splits the domain at the integrand's known sharp features and gives each piece a
//! change of variable ([`Map`]) that smooths it. Two routines then refine whichever piece has
//! the largest error estimate until the total meets the tolerance:
//!
//! * [`integrate`]: Gauss–Kronrod 7/15 with bisection, in the manner of QUADPACK's QAG
//!   (Piessens et al. 1983, `qk15` error heuristic), without extrapolation;
//! * [`integrate_nested`]: the nested Gauss–Kronrod–Patterson family 7 → 15 → 31 → 63
//!   (Kronrod 1965; Patterson 1968), raising a piece's order first and bisecting only a piece
//!   already at 63 points; every error estimate is the difference between a rule and the one
//!   below it (no heuristic scaling), and the integrand is evaluated in batches
//!   ([`Integrand`]). This is the quadrature of eq. (6).

/// Gauss–Kronrod 15-point abscissae on [-1, 1] (non-negative half), QUADPACK `qk15`.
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
/// Kronrod weights.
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
/// Gauss 7-point weights (for XGK[1], XGK[3], XGK[5], XGK[7]).
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// A change of variable `x = x(t)` for one segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Map {
    /// `x = t`.
    Identity,
    /// `x = center + sign * width * sinh(t)`: clusters points within `width` of `center`, and
    /// spaces them logarithmically further out. A peak `1/sqrt((x-c)^2 + w^2)` becomes constant,
    /// a Lorentzian of width `w` becomes `sech(t)`, and a power law `|x - c|^p` becomes smooth.
    Sinh {
        /// Centre of the feature.
        center: f64,
        /// Width of the feature (> 0).
        width: f64,
        /// +1 for the right of the centre, -1 for the left.
        sign: f64,
    },
}

impl Map {
    /// `(x(t), dx/dt)`.
    #[inline]
    pub fn eval(&self, t: f64) -> (f64, f64) {
        match *self {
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

    /// Segment in `t` covering distances `d0 <= |x - center| <= d1` on one side (Sinh), or the
    /// plain interval `[d0, d1]` (Identity).
    pub fn segment(self, d0: f64, d1: f64) -> Segment {
        match self {
            Map::Identity => Segment {
                map: self,
                t0: d0,
                t1: d1,
            },
            Map::Sinh { width, .. } => Segment {
                map: self,
                // Most segments start at their feature's centre: asinh 0 = 0 without a call.
                t0: if d0 == 0.0 { 0.0 } else { asinh(d0 / width) },
                t1: asinh(d1 / width),
            },
        }
    }
}

/// `asinh x = sign(x) ln(|x| + √(x² + 1))`, written as `ln_1p(|x| + x²/(1 + √(1 + x²)))`
/// (no cancellation for small `|x|`) and as `ln|x| + ln 2` beyond `|x| = 1e8`, where
/// `√(x² + 1) = |x|` in double precision; a few ulp, and cheaper than `f64::asinh`, which goes
/// through `hypot`.
fn asinh(x: f64) -> f64 {
    let a = x.abs();
    let r = if a > 1e8 {
        a.ln() + core::f64::consts::LN_2
    } else {
        (a + a * a / (1.0 + (1.0 + a * a).sqrt())).ln_1p()
    };
    r.copysign(x)
}

/// `e^x` written out so that it inlines into the quadrature's loops and vectorises with them
/// (the C library's `exp` is an opaque call that stops both); within 2 ulp of `f64::exp`.
///
/// fdlibm's `e_exp.c` (Sun Microsystems 1993), without branches: `x = k ln 2 + r` with `k` the
/// nearest integer to `x/ln 2` (found by adding and subtracting `1.5·2⁵²`) and `|r| ≤ ln 2 / 2`,
/// kept as `hi − lo` (Cody–Waite: `ln 2` split in two); then `e^r = 1 + 2r/(2 − R(r))` with fdlibm's degree-10 Remez fit `R` (error below
/// 2⁻⁵⁹ there), written as `1 − ((lo − r c/(2 − c)) − hi)`, `c = r − r² P(r²)`; then the scale
/// `2^k` built in the exponent bits. `x` is clamped to `[−709, 710]`, where `k = −1023` makes
/// the scale exactly 0 and `k = 1024` makes it `+∞`.
///
/// Range: within 2 ulp of `f64::exp` for `−708.39 ≤ x ≤ 709.43`. From −708.74 to −708.39 the
/// results are subnormal, rounded once; below −708.74 (`k = −1023`, where `e^x` is under the
/// smallest normal number, 2.2e-308) it returns 0. Above 709.43 (`k = 1024`) it returns `+∞`
/// (`f64::exp` overflows only beyond 709.78). NaN gives NaN.
///
/// ```
/// # use groundvib_engine::quad::exp;
/// assert_eq!(exp(0.0), 1.0);
/// assert!((exp(1.0) - std::f64::consts::E).abs() <= 2.0 * f64::EPSILON * std::f64::consts::E);
/// assert_eq!(exp(-800.0), 0.0);
/// assert!(exp(f64::NAN).is_nan() && exp(f64::INFINITY).is_infinite());
/// ```
#[inline(always)]
pub fn exp(x: f64) -> f64 {
    // x/ln 2 = −1022.9 at LO (k = −1023, a zero scale) and 1024.3 at HI (k = 1024, an
    // infinite scale); adding SHIFT = 1.5·2⁵² rounds to an integer; LN2_HI, LN2_LO and P1–P5
    // are fdlibm's (the low 21 bits of LN2_HI are zero, so k·LN2_HI is exact).
    const LO: f64 = -709.0;
    const HI: f64 = 710.0;
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
    const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
    const P1: f64 = f64::from_bits(0x3fc5_5555_5555_553e);
    const P2: f64 = f64::from_bits(0xbf66_c16c_16be_bd93);
    const P3: f64 = f64::from_bits(0x3f11_566a_af25_de2c);
    const P4: f64 = f64::from_bits(0xbebb_bd41_c5d2_6bf1);
    const P5: f64 = f64::from_bits(0x3e66_3769_72be_a4d0);
    // Clamps that keep NaN (a NaN compares false and passes through).
    let xc = if x < LO { LO } else { x };
    let xc = if xc > HI { HI } else { xc };
    let t = xc * core::f64::consts::LOG2_E + SHIFT;
    let kf = t - SHIFT;
    let hi = xc - kf * LN2_HI;
    let lo = kf * LN2_LO;
    let r = hi - lo;
    let r2 = r * r;
    let c = r - r2 * (P1 + r2 * (P2 + r2 * (P3 + r2 * (P4 + r2 * P5))));
    let er = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
    // t's low bits hold k (−1023 ≤ k ≤ 1024 here), so 2^k has the exponent field k + 1023:
    // 0 (a zero scale) at k = −1023, 2047 (infinity) at k = 1024.
    let k = t.to_bits().wrapping_sub(SHIFT.to_bits());
    er * f64::from_bits(k.wrapping_add(1023) << 52)
}

/// One piece of the domain: `t` from `t0` to `t1` under `map`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// The change of variable.
    pub map: Map,
    /// Start in `t`.
    pub t0: f64,
    /// End in `t`.
    pub t1: f64,
}

/// Result of an adaptive integral.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Integral {
    /// The estimate.
    pub value: f64,
    /// Estimated absolute error.
    pub abs_error: f64,
    /// Number of integrand evaluations used.
    pub evaluations: usize,
    /// Whether the requested tolerance was met within the budget.
    pub converged: bool,
}

#[derive(Clone, Copy)]
struct Piece {
    seg: Segment,
    value: f64,
    err: f64,
}

/// One 15-point Kronrod rule with its 7-point Gauss error estimate (QUADPACK `qk15` error
/// heuristic).
fn gk15<F: FnMut(f64) -> f64>(f: &mut F, seg: &Segment) -> (f64, f64) {
    let c = 0.5 * (seg.t0 + seg.t1);
    let h = 0.5 * (seg.t1 - seg.t0);
    let mut g = |t: f64| {
        let (x, j) = seg.map.eval(t);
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
        // An infinite segment cannot be integrated: contribute nothing, claim no accuracy.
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

/// Integrate `f(x)` over the union of `segments` to relative tolerance `rel_tol` (or absolute
/// `abs_tol`), using at most about `max_evals` evaluations.
///
/// Non-finite integrand values are treated as zero (they can only arise from underflow
/// products at the far tails); the result is always finite.
///
/// ```
/// use groundvib_engine::quad::{integrate, Map};
/// // ∫_0^1 sqrt(x) dx = 2/3 with a sinh map clustering at the singular end.
/// let seg = Map::Sinh { center: 0.0, width: 1e-3, sign: 1.0 }.segment(0.0, 1.0);
/// let r = integrate(|x: f64| x.sqrt(), &[seg], 1e-12, 0.0, 10_000);
/// assert!((r.value - 2.0 / 3.0).abs() < 1e-12 && r.converged);
/// ```
pub fn integrate<F: FnMut(f64) -> f64>(
    mut f: F,
    segments: &[Segment],
    rel_tol: f64,
    abs_tol: f64,
    max_evals: usize,
) -> Integral {
    let plan = Plan {
        rel_tol,
        abs_tol,
        max_evals,
        noise_factor: 0.0,
    };
    integrate_noisy(|x| (f(x), 0.0), segments, plan, || true)
}

/// The controls of [`integrate_noisy`].
#[derive(Debug, Clone, Copy)]
pub struct Plan {
    /// Relative tolerance asked.
    pub rel_tol: f64,
    /// Absolute tolerance asked.
    pub abs_tol: f64,
    /// Most evaluations (about: a step of 30 may pass it).
    pub max_evals: usize,
    /// The relative tolerance is raised to this many times the largest relative noise of the
    /// integrand's values seen so far.
    pub noise_factor: f64,
}

/// As [`integrate`], for an integrand whose values are themselves estimates: `f(x)` gives the
/// value and its relative error (its noise). The relative tolerance is raised to
/// `plan.noise_factor` times the largest noise seen so far, since no rule resolves finer than
/// its integrand is known; and the refinement stops, unconverged, as soon as `more()` says no
/// (a work meter shared by several integrals). The first rule on each segment is always
/// applied.
///
/// ```
/// use groundvib_engine::quad::{integrate_noisy, Map, Plan};
/// let seg = Map::Identity.segment(0.0, 1.0);
/// let plan = Plan { rel_tol: 1e-12, abs_tol: 0.0, max_evals: 10_000, noise_factor: 2.0 };
/// // A value known to 1e-3: the rule stops near that accuracy instead of at its cap.
/// let mut i = 0u32;
/// let r = integrate_noisy(|x: f64| { i += 1; (x * (1.0 + 1e-3 * (i as f64).sin()), 1e-3) }, &[seg], plan, || true);
/// assert!(r.converged && r.evaluations < 1000 && (r.value - 0.5).abs() < 1e-3);
/// ```
pub fn integrate_noisy<F: FnMut(f64) -> (f64, f64)>(
    mut f: F,
    segments: &[Segment],
    plan: Plan,
    mut more: impl FnMut() -> bool,
) -> Integral {
    let Plan {
        rel_tol,
        abs_tol,
        max_evals,
        noise_factor,
    } = plan;
    let noise = core::cell::Cell::new(0.0f64);
    let mut f = |x: f64| {
        let (y, r) = f(x);
        if r.is_finite() && r > noise.get() {
            noise.set(r);
        }
        y
    };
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
        let target = abs_tol.max(rel_tol.max(noise_factor * noise.get()) * total.abs());
        if err <= target || evals + 30 > max_evals || pieces.is_empty() || !more() {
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
            // Cannot bisect further in floating point: accept the piece as it is (and count
            // the step, so that the loop always ends within the budget).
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

mod gkp;

/// Non-negative nodes of each level of the nested family (`gkp::X[..n]`): 7, 15, 31 and 63
/// points.
const LEVEL_NODES: [usize; 4] = [4, 8, 16, 32];
/// The 63-point level: a piece whose estimate is still too large there is bisected.
const TOP_LEVEL: usize = 3;
/// Integrand evaluations of one bisection (two fresh 15-point rules).
const BISECTION_EVALS: usize = 30;

/// An integrand evaluated on a batch of abscissae, so that one call can fill a whole rule (and
/// an implementation can hoist its constants out of the loop).
pub trait Integrand {
    /// `y[i] = f(x[i])` for every `i`; `x` and `y` have the same length.
    fn eval(&self, x: &[f64], y: &mut [f64]);
}

/// Any `Fn(f64) -> f64` as an [`Integrand`], one point at a time.
///
/// ```
/// use groundvib_engine::quad::{integrate_nested, Map, Pointwise};
/// let r = integrate_nested(&Pointwise(|x: f64| x.exp()), &[Map::Identity.segment(0.0, 1.0)], 1e-12, 0.0, 1000);
/// assert!((r.value - (1f64.exp() - 1.0)).abs() < 1e-14 && r.converged);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Pointwise<F>(pub F);

impl<F: Fn(f64) -> f64> Integrand for Pointwise<F> {
    fn eval(&self, x: &[f64], y: &mut [f64]) {
        for (xi, yi) in x.iter().zip(y.iter_mut()) {
            *yi = (self.0)(*xi);
        }
    }
}

/// One piece of [`integrate_nested`]: its segment, the level reached, and the mapped
/// integrand `f(x(t)) x'(t)` at `c ± h X[i]` for the nodes sampled so far.
#[derive(Clone)]
struct NestedPiece {
    seg: Segment,
    level: usize,
    /// At `c + h X[i]` (and at `c` for `i = 0`).
    pos: [f64; 32],
    /// At `c − h X[i]` (unused for `i = 0`).
    neg: [f64; 32],
    value: f64,
    err: f64,
}

/// Largest `|centre| + |half-width|` of a segment in `t` for which the sinh map's
/// `e^{c ± hX} = e^c e^{±hX}` cannot overflow where the direct form would not.
const SPLIT_EXP_LIMIT: f64 = 700.0;

/// Evaluate the mapped integrand `f(x(t)) x'(t)` at the nodes `X[lo..hi]` of a piece
/// (both signs), writing into `pos`/`neg`; returns the number of evaluations. Non-finite
/// values (underflow products at the far tails) count as zero, as in [`integrate`].
///
/// The sinh map `x = c₀ + s w sinh t` (see [`Map::Sinh`]) takes `e^t` at `t = c ± hX` as
/// `e^c e^{±hX}`: one exponential and one reciprocal per pair of nodes. The work is done in
/// passes over the batch (exponentials, then arithmetic), so that independent points overlap.
fn sample<I: Integrand + ?Sized>(
    f: &I,
    seg: &Segment,
    lo: usize,
    hi: usize,
    pos: &mut [f64; 32],
    neg: &mut [f64; 32],
) -> usize {
    let c = 0.5 * (seg.t0 + seg.t1);
    let h = 0.5 * (seg.t1 - seg.t0);
    // Points: c + hX[i] for i in lo..hi, then c − hX[i] for i in max(lo, 1)..hi; at most 32
    // per call (the 63-point level adds 16 node pairs).
    let m_lo = lo.max(1);
    let np = hi - lo;
    let n = np + (hi - m_lo);
    let mut x = [0.0f64; 32];
    let mut jac = [0.0f64; 32];
    match seg.map {
        Map::Identity => {
            for (j, i) in (lo..hi).enumerate() {
                x[j] = c + h * gkp::X[i];
            }
            for (j, i) in (m_lo..hi).enumerate() {
                x[np + j] = c - h * gkp::X[i];
            }
            jac[..n].fill(1.0);
        }
        Map::Sinh {
            center,
            width,
            sign,
        } => {
            // e = e^t and ie = e^{-t} at every point.
            let mut e = [0.0f64; 32];
            let mut ie = [0.0f64; 32];
            if c.abs() + h.abs() <= SPLIT_EXP_LIMIT {
                let ec = exp(c);
                let iec = 1.0 / ec;
                let mut ed = [0.0f64; 16];
                for (j, i) in (lo..hi).enumerate() {
                    ed[j] = exp(h * gkp::X[i]);
                }
                let mut ied = [0.0f64; 16];
                for j in 0..np {
                    ied[j] = 1.0 / ed[j];
                }
                for j in 0..np {
                    e[j] = ec * ed[j];
                    ie[j] = iec * ied[j];
                }
                let skip = m_lo - lo;
                for j in 0..hi - m_lo {
                    e[np + j] = ec * ied[skip + j];
                    ie[np + j] = iec * ed[skip + j];
                }
            } else {
                for (j, i) in (lo..hi).enumerate() {
                    e[j] = (c + h * gkp::X[i]).exp();
                }
                for (j, i) in (m_lo..hi).enumerate() {
                    e[np + j] = (c - h * gkp::X[i]).exp();
                }
                for j in 0..n {
                    ie[j] = 1.0 / e[j];
                }
            }
            for j in 0..n {
                x[j] = center + sign * width * (0.5 * (e[j] - ie[j]));
                jac[j] = width * (0.5 * (e[j] + ie[j]));
            }
        }
    }
    let mut y = [0.0f64; 32];
    f.eval(&x[..n], &mut y[..n]);
    for j in 0..n {
        let v = y[j] * jac[j];
        y[j] = if v.is_finite() { v } else { 0.0 };
    }
    pos[lo..hi].copy_from_slice(&y[..np]);
    neg[m_lo..hi].copy_from_slice(&y[np..n]);
    n
}

/// The rule of `level` on a piece's samples: `(value, ∫|f|)` with the half-width `h`.
fn level_sum(pos: &[f64; 32], neg: &[f64; 32], level: usize, h: f64) -> (f64, f64) {
    let w = &gkp::W[level];
    let mut s = w[0] * pos[0];
    let mut a = s.abs();
    for i in 1..LEVEL_NODES[level] {
        s += w[i] * (pos[i] + neg[i]);
        a += w[i] * (pos[i].abs() + neg[i].abs());
    }
    (s * h, a * h.abs())
}

/// Error of a rule estimated by the rule below it, `|Q_new − Q_old|`, with QUADPACK's
/// round-off floor `50 ε ∫|f|` (Piessens et al. 1983).
fn nested_error(new: f64, old: f64, resabs: f64) -> f64 {
    let e = (new - old).abs();
    if resabs > f64::MIN_POSITIVE / (50.0 * f64::EPSILON) {
        e.max(50.0 * f64::EPSILON * resabs)
    } else {
        e
    }
}

/// Make `p` a fresh piece on `seg` at the 15-point level (Kronrod 1965), its error the
/// difference from the embedded 7-point Gauss rule. Works in place: a piece is about half a
/// kilobyte of samples.
fn start_piece<I: Integrand + ?Sized>(
    f: &I,
    p: &mut NestedPiece,
    seg: &Segment,
    evals: &mut usize,
) {
    p.seg = *seg;
    p.level = 1;
    p.value = 0.0;
    p.err = 0.0;
    let c = 0.5 * (seg.t0 + seg.t1);
    let h = 0.5 * (seg.t1 - seg.t0);
    if !(h.is_finite() && c.is_finite()) {
        // An infinite segment cannot be integrated: contribute nothing, claim no accuracy.
        p.level = TOP_LEVEL;
        return;
    }
    *evals += sample(f, seg, 0, LEVEL_NODES[1], &mut p.pos, &mut p.neg);
    let (g7, _) = level_sum(&p.pos, &p.neg, 0, h);
    let (k15, resabs) = level_sum(&p.pos, &p.neg, 1, h);
    p.value = k15;
    p.err = nested_error(k15, g7, resabs);
}

/// A new piece appended to `pieces` and started on `seg` ([`start_piece`]).
fn push_piece<I: Integrand + ?Sized>(
    f: &I,
    pieces: &mut Vec<NestedPiece>,
    seg: &Segment,
    evals: &mut usize,
) {
    pieces.push(NestedPiece {
        seg: *seg,
        level: 1,
        pos: [0.0; 32],
        neg: [0.0; 32],
        value: 0.0,
        err: 0.0,
    });
    if let Some(p) = pieces.last_mut() {
        start_piece(f, p, seg, evals);
    }
}

/// Raise a piece one level (15 → 31 → 63 points, Patterson 1968), reusing its samples; the new
/// error is the difference from the rule below.
fn raise_piece<I: Integrand + ?Sized>(f: &I, p: &mut NestedPiece, evals: &mut usize) {
    let h = 0.5 * (p.seg.t1 - p.seg.t0);
    let next = p.level + 1;
    *evals += sample(
        f,
        &p.seg,
        LEVEL_NODES[p.level],
        LEVEL_NODES[next],
        &mut p.pos,
        &mut p.neg,
    );
    let (q, resabs) = level_sum(&p.pos, &p.neg, next, h);
    p.err = nested_error(q, p.value, resabs);
    p.value = q;
    p.level = next;
}

/// Integrate `f` over the union of `segments` to relative tolerance `rel_tol` (or absolute
/// `abs_tol`), using at most about `max_evals` evaluations, with the nested
/// Gauss–Kronrod–Patterson rules 7 → 15 → 31 → 63 (see the module docs).
///
/// Every segment starts with the 15-point Kronrod rule, its error estimated by the embedded
/// 7-point Gauss rule. While the summed estimate exceeds the tolerance, the piece with the
/// largest estimate gets the next rule of the family (reusing all its samples), whose estimate
/// is its difference from the rule below; a piece already at 63 points is bisected into two
/// fresh 15-point pieces. Each estimate is the error of the lower rule, so it is conservative
/// for the value returned whenever the family converges.
///
/// Non-finite integrand values are treated as zero; the result is always finite.
///
/// ```
/// use groundvib_engine::quad::{integrate_nested, Map, Pointwise};
/// // ∫_{-1}^{1} w/(x²+w²) dx = 2 atan(1/w): a Lorentzian under sinh maps at its centre.
/// let w = 1e-6;
/// let segs = [-1.0, 1.0].map(|sign| Map::Sinh { center: 0.0, width: w, sign }.segment(0.0, 1.0));
/// let r = integrate_nested(&Pointwise(|x: f64| w / (x * x + w * w)), &segs, 1e-10, 0.0, 10_000);
/// assert!((r.value / (2.0 * (1.0 / w).atan()) - 1.0).abs() < 1e-10 && r.converged);
/// ```
pub fn integrate_nested<I: Integrand + ?Sized>(
    f: &I,
    segments: &[Segment],
    rel_tol: f64,
    abs_tol: f64,
    max_evals: usize,
) -> Integral {
    let mut pieces: Vec<NestedPiece> = Vec::with_capacity(segments.len() + 4);
    let mut evals = 0usize;
    for seg in segments.iter().filter(|s| s.t1 != s.t0) {
        push_piece(f, &mut pieces, seg, &mut evals);
    }
    loop {
        let total: f64 = pieces.iter().map(|p| p.value).sum();
        let err: f64 = pieces.iter().map(|p| p.err).sum();
        let target = abs_tol.max(rel_tol * total.abs());
        let done = |evals| Integral {
            value: total,
            abs_error: err,
            evaluations: evals,
            converged: err <= target,
        };
        if err <= target || pieces.is_empty() {
            return done(evals);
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
        let level = pieces[iw].level;
        let cost = if level < TOP_LEVEL {
            2 * (LEVEL_NODES[level + 1] - LEVEL_NODES[level])
        } else {
            BISECTION_EVALS
        };
        if evals + cost > max_evals {
            return done(evals);
        }
        if level < TOP_LEVEL {
            raise_piece(f, &mut pieces[iw], &mut evals);
            continue;
        }
        let seg = pieces[iw].seg;
        let mid = 0.5 * (seg.t0 + seg.t1);
        if mid <= seg.t0.min(seg.t1) || mid >= seg.t0.max(seg.t1) {
            // Cannot bisect further in floating point: accept the piece as it is (and count
            // the step, so that the loop always ends within the budget).
            pieces[iw].err = 0.0;
            evals += BISECTION_EVALS;
            continue;
        }
        start_piece(f, &mut pieces[iw], &Segment { t1: mid, ..seg }, &mut evals);
        push_piece(f, &mut pieces, &Segment { t0: mid, ..seg }, &mut evals);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place between two positive finite doubles.
    fn ulps(a: f64, b: f64) -> u64 {
        a.to_bits().abs_diff(b.to_bits())
    }

    #[test]
    fn exp_is_within_two_ulp_of_the_standard_library() {
        // A dense sweep of the whole range, the neighbourhood of zero, and the points where
        // the reduction changes k (odd multiples of ln2/2).
        let mut worst = 0;
        let n = 2_000_000;
        for i in 0..=n {
            let x = -708.39 + 1417.82 * i as f64 / n as f64;
            worst = worst.max(ulps(exp(x), x.exp()));
        }
        for i in -100_000..=100_000 {
            let x = i as f64 * 1e-6;
            worst = worst.max(ulps(exp(x), x.exp()));
        }
        for k in -2040..=2040 {
            let x = k as f64 * 0.5 * core::f64::consts::LN_2;
            for d in [-1e-13, 0.0, 1e-13] {
                if (-708.39..=709.43).contains(&(x + d)) {
                    worst = worst.max(ulps(exp(x + d), (x + d).exp()));
                }
            }
        }
        assert!(worst <= 2, "worst {worst} ulp");
    }

    #[test]
    fn exp_ends_and_special_values() {
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(exp(-0.0), 1.0);
        assert!(ulps(exp(-708.0), (-708.0f64).exp()) <= 2);
        assert!(ulps(exp(709.0), 709.0f64.exp()) <= 2);
        assert!(ulps(exp(-708.3), (-708.3f64).exp()) <= 2);
        // Subnormal results, rounded once, then zero.
        let sub = exp(-708.6);
        assert!(sub > 0.0 && (sub / (-708.6f64).exp() - 1.0).abs() < 1e-12);
        assert_eq!(exp(-708.8), 0.0);
        assert!(ulps(exp(709.43), 709.43f64.exp()) <= 2);
        assert_eq!(exp(-1e300), 0.0);
        assert_eq!(exp(f64::NEG_INFINITY), 0.0);
        assert_eq!(exp(709.44), f64::INFINITY);
        assert_eq!(exp(1e300), f64::INFINITY);
        assert_eq!(exp(f64::INFINITY), f64::INFINITY);
        assert!(exp(f64::NAN).is_nan());
    }

    #[test]
    fn asinh_matches_the_standard_library() {
        for i in -400..=400 {
            let x = (i as f64 * 0.1).exp() * if i % 2 == 0 { 1.0 } else { -1.0 };
            let (a, b) = (asinh(x), x.asinh());
            assert!(
                (a - b).abs() <= 4.0 * f64::EPSILON * b.abs(),
                "{x}: {a} vs {b}"
            );
        }
        assert_eq!(asinh(0.0), 0.0);
        assert!(asinh(f64::INFINITY).is_infinite() && asinh(f64::NAN).is_nan());
        assert!((asinh(1e300) - 1e300f64.asinh()).abs() < 1e-12 * 691.0);
    }

    #[test]
    fn nested_family_is_exact_to_its_degree() {
        // ∫_{-1}^{1} x^k dx against each rule, up to its degree of exactness (13, 23, 47, 95).
        for (level, degree) in [13usize, 23, 47, 95].into_iter().enumerate() {
            let w = &gkp::W[level];
            let n = LEVEL_NODES[level];
            assert!(w[..n].iter().all(|&x| x > 0.0));
            assert!(w[n..].iter().all(|&x| x == 0.0));
            for k in (0..=degree).step_by(2) {
                let mut s = w[0] * if k == 0 { 1.0 } else { 0.0 };
                for (wi, xi) in w[1..n].iter().zip(&gkp::X[1..n]) {
                    s += 2.0 * wi * xi.powi(k as i32);
                }
                let exact = 2.0 / (k as f64 + 1.0);
                let e = (s - exact).abs() / exact;
                assert!(e < 1e-14, "level {level}, x^{k}: {e:e}");
            }
        }
        // The 7- and 15-point levels are QUADPACK's qk15 rule.
        for i in 0..8 {
            let j = XGK.iter().position(|&x| (x - gkp::X[i]).abs() < 1e-15);
            let j = j.expect("K15 node");
            assert!((WGK[j] - gkp::W[1][i]).abs() < 1e-15);
        }
    }

    #[test]
    fn nested_rules_converge_and_report_evaluations() {
        // Degree 12 is exact at 7 and at 15 points: one rule, 15 evaluations.
        let r = integrate_nested(
            &Pointwise(|x: f64| x.powi(12) - 3.0 * x),
            &[Map::Identity.segment(-1.0, 2.0)],
            1e-12,
            0.0,
            1000,
        );
        let exact = (2f64.powi(13) + 1.0) / 13.0 - 1.5 * (4.0 - 1.0);
        assert!(
            (r.value - exact).abs() < 1e-12 * exact,
            "{} vs {exact}",
            r.value
        );
        assert_eq!(r.evaluations, 15);
        // A log peak: raises and bisects, and stays within its tolerance.
        let w = 1e-9;
        let seg = Map::Sinh {
            center: 0.0,
            width: w,
            sign: 1.0,
        }
        .segment(0.0, 1.0);
        let f = |x: f64| 1.0 / (x * x + w * w).sqrt();
        let r = integrate_nested(&Pointwise(f), &[seg], 1e-12, 0.0, 10_000);
        assert!(((r.value - (1.0 / w).asinh()) / r.value).abs() < 1e-12 && r.converged);
        // A kink needs bisection; the budget is honoured and reported.
        let r = integrate_nested(
            &Pointwise(|x: f64| (x - 0.3).abs()),
            &[Map::Identity.segment(0.0, 1.0)],
            1e-10,
            0.0,
            100_000,
        );
        assert!((r.value - (0.045 + 0.245)).abs() < 1e-10 && r.converged);
        let r = integrate_nested(
            &Pointwise(|x: f64| (1.0 / x).sin()),
            &[Map::Identity.segment(1e-6, 1.0)],
            1e-15,
            0.0,
            200,
        );
        assert!(!r.converged && r.value.is_finite() && r.evaluations <= 200);
    }

    #[test]
    fn nested_segments_that_cannot_be_integrated_give_finite_answers() {
        let r = integrate_nested(
            &Pointwise(|_| 1.0),
            &[Map::Identity.segment(0.0, f64::INFINITY)],
            1e-9,
            0.0,
            1000,
        );
        assert!(r.value.is_finite() && r.evaluations <= 1000);
        // A sinh segment out to t ≈ 710 (width 1e-300): the split exponential is not used
        // there, and overflowing samples count as zero.
        let s = Map::Sinh {
            center: 0.0,
            width: 1e-300,
            sign: 1.0,
        }
        .segment(0.0, 1.0);
        let r = integrate_nested(&Pointwise(|x: f64| (-x).exp()), &[s], 1e-9, 0.0, 5000);
        assert!(r.value.is_finite());
        // Split and direct exponentials agree where both are used.
        let seg = Map::Sinh {
            center: 0.3,
            width: 1e-3,
            sign: -1.0,
        }
        .segment(0.0, 2.0);
        let f = Pointwise(|x: f64| 1.0 / (1.0 + x * x));
        let (mut p, mut n) = ([0.0; 32], [0.0; 32]);
        for level in 0..TOP_LEVEL {
            let (lo, hi) = (LEVEL_NODES[level], LEVEL_NODES[level + 1]);
            let lo = if level == 0 { 0 } else { lo };
            sample(&f, &seg, lo, hi, &mut p, &mut n);
        }
        let (c, h) = (0.5 * (seg.t0 + seg.t1), 0.5 * (seg.t1 - seg.t0));
        for i in 0..32 {
            for (k, (y, t)) in [(p[i], c + h * gkp::X[i]), (n[i], c - h * gkp::X[i])]
                .into_iter()
                .enumerate()
            {
                if i == 0 && k == 1 {
                    continue;
                }
                let (x, j) = seg.map.eval(t);
                assert!((y / (f.0(x) * j) - 1.0).abs() < 1e-14, "node {i}");
            }
        }
    }

    #[test]
    fn polynomial_exact() {
        let r = integrate(
            |x| x.powi(6) - 3.0 * x,
            &[Map::Identity.segment(-1.0, 2.0)],
            1e-12,
            0.0,
            1000,
        );
        let exact = (2f64.powi(7) + 1.0) / 7.0 - 1.5 * (4.0 - 1.0);
        assert!((r.value - exact).abs() < 1e-12, "{} vs {}", r.value, exact);
        assert_eq!(r.evaluations, 15);
    }

    #[test]
    fn lorentzian_peak_with_sinh_map() {
        // ∫_{-1}^{1} w/(x^2+w^2) dx = 2 atan(1/w)
        let w = 1e-6;
        let f = |x: f64| w / (x * x + w * w);
        let segs = [
            Map::Sinh {
                center: 0.0,
                width: w,
                sign: 1.0,
            }
            .segment(0.0, 1.0),
            Map::Sinh {
                center: 0.0,
                width: w,
                sign: -1.0,
            }
            .segment(0.0, 1.0),
        ];
        let r = integrate(f, &segs, 1e-12, 0.0, 10_000);
        let exact = 2.0 * (1.0 / w).atan();
        assert!(((r.value - exact) / exact).abs() < 1e-11 && r.converged);
        assert!(r.evaluations < 400, "{}", r.evaluations);
    }

    #[test]
    fn log_peak_with_sinh_map() {
        // ∫_0^1 1/sqrt(x^2 + w^2) dx = asinh(1/w)
        let w = 1e-9;
        let seg = Map::Sinh {
            center: 0.0,
            width: w,
            sign: 1.0,
        }
        .segment(0.0, 1.0);
        let r = integrate(
            |x: f64| 1.0 / (x * x + w * w).sqrt(),
            &[seg],
            1e-12,
            0.0,
            10_000,
        );
        assert!(((r.value - (1.0 / w).asinh()) / r.value).abs() < 1e-11);
    }

    #[test]
    fn infinite_segments_end_with_a_finite_answer() {
        let r = integrate(
            |_| 1.0,
            &[Map::Identity.segment(0.0, f64::INFINITY)],
            1e-9,
            0.0,
            1000,
        );
        assert!(r.value.is_finite() && r.evaluations <= 1000);
        let s = Map::Sinh {
            center: 0.0,
            width: 1.0,
            sign: 1.0,
        }
        .segment(0.0, f64::INFINITY);
        let r = integrate(
            |x: f64| (-x).exp(),
            &[s, Map::Identity.segment(0.0, 1.0)],
            1e-9,
            0.0,
            1000,
        );
        assert!(r.value.is_finite());
    }

    #[test]
    fn budget_exhaustion_is_reported_not_hidden() {
        let r = integrate(
            |x: f64| (1.0 / x).sin(),
            &[Map::Identity.segment(1e-6, 1.0)],
            1e-15,
            0.0,
            200,
        );
        assert!(!r.converged && r.value.is_finite() && r.evaluations <= 200);
    }
}
