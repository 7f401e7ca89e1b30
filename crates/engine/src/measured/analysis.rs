//! Site investigation from measured records (issue 4): spectral estimates, time delays and the
//! soil properties derived from them.
//!
//! * [`Record`]: a validated, uniformly sampled record (any unit `u`, sample rate in Hz).
//! * [`welch`]: Welch's averaged periodogram (P. D. Welch 1967, IEEE Trans. Audio
//!   Electroacoust. 15(2), 70–73), scaled one-sided per Hz like the engine's
//!   [`crate::Convention::OneSidedHz`]: `∫ G(f) df = variance`, so white noise of variance σ²
//!   sampled at `fs` has `G = 2σ²/fs`.
//! * [`cross_spectrum`]: `G_xy`, coherence `γ² = |G_xy|²/(G_xx G_yy)` and `H1 = G_xy/G_xx`
//!   (Bendat & Piersol, *Random Data*, 4th ed., ch. 9).
//! * [`cross_correlation`], [`peak_lag`], [`wave_velocity`]: delay between two sensors and the
//!   apparent wave speed.
//! * [`rms`], [`attenuation_coefficient`] (Benčat 1993, eq. 12), [`shear_modulus`],
//!   [`loss_factor`], [`damping_from_attenuation`]: soil properties.
//!
//! Conventions: the discrete Fourier transform is `X_k = Σ_n x_n e^{−2πikn/N}` (realfft);
//! the cross-spectrum is `G_xy ∝ conj(X)·Y`, so `H1` is the response of `y` to `x`.

use num_complex::Complex64;
use realfft::RealFftPlanner;

use crate::error::Error;

const PI: f64 = core::f64::consts::PI;
const TAU: f64 = core::f64::consts::TAU;

/// Fewest samples a [`Record`] may have.
pub const MIN_SAMPLES: usize = 16;
/// Fewest samples of one Welch segment.
pub const MIN_SEGMENT: usize = 8;
/// Default Welch segment length (samples), clamped to the record length.
pub const DEFAULT_SEGMENT: usize = 1024;
/// Largest Welch overlap fraction.
pub const MAX_OVERLAP: f64 = 0.95;

fn invalid(message: String) -> Error {
    Error::InvalidRecord { message }
}

/// A uniformly sampled, validated record: at least [`MIN_SAMPLES`] finite samples (any unit
/// `u`, e.g. m/s²) at a finite, positive sample rate (Hz).
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    samples: Vec<f64>,
    sample_rate_hz: f64,
}

impl Record {
    /// Validate a record.
    ///
    /// # Errors
    /// [`Error::InvalidRecord`] naming `samples` (too few, or the index of the first
    /// non-finite value) or `sample_rate_hz` (not finite or not positive).
    ///
    /// ```
    /// use groundvib_engine::measured::analysis::Record;
    /// assert!(Record::new(vec![0.0; 16], 100.0).is_ok());
    /// assert!(Record::new(vec![0.0; 15], 100.0).is_err());
    /// assert!(Record::new(vec![0.0; 16], 0.0).is_err());
    /// ```
    pub fn new(samples: Vec<f64>, sample_rate_hz: f64) -> Result<Self, Error> {
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
            return Err(invalid(format!(
                "sample_rate_hz = {sample_rate_hz} must be finite and > 0 Hz"
            )));
        }
        if samples.len() < MIN_SAMPLES {
            return Err(invalid(format!(
                "samples: {} given, at least {MIN_SAMPLES} needed",
                samples.len()
            )));
        }
        if let Some((i, x)) = samples.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(invalid(format!("samples[{i}] = {x} is not finite")));
        }
        Ok(Self {
            samples,
            sample_rate_hz,
        })
    }

    /// The samples (unit `u`).
    pub fn samples(&self) -> &[f64] {
        &self.samples
    }

    /// Sample rate `fs`, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// Always `false` (a record has at least [`MIN_SAMPLES`] samples); for API symmetry.
    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// Duration `N/fs`, s.
    pub fn duration_s(&self) -> f64 {
        self.samples.len() as f64 / self.sample_rate_hz
    }

    /// Arithmetic mean (unit `u`).
    pub fn mean(&self) -> f64 {
        self.samples.iter().sum::<f64>() / self.samples.len() as f64
    }
}

/// Data window applied to each Welch segment (serialized as `"hann"`, `"rectangular"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Window {
    /// Periodic Hann window `w_n = sin²(πn/L)` (Harris 1978, Proc. IEEE 66(1)).
    #[default]
    Hann,
    /// No tapering, `w_n = 1`.
    Rectangular,
}

impl Window {
    /// The `len` window weights.
    pub fn weights(self, len: usize) -> Vec<f64> {
        match self {
            Window::Hann => (0..len)
                .map(|n| {
                    let s = (PI * n as f64 / len as f64).sin();
                    s * s
                })
                .collect(),
            Window::Rectangular => vec![1.0; len],
        }
    }
}

/// Settings of Welch's method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WelchOptions {
    /// Segment length in samples; `None` means [`DEFAULT_SEGMENT`] clamped to the record
    /// length. An explicit value must satisfy `MIN_SEGMENT <= segment <= record length`
    /// (a power of two is not required).
    pub segment: Option<usize>,
    /// Overlap of consecutive segments as a fraction of the segment, `0 <= overlap <= 0.95`.
    pub overlap: f64,
    /// Data window.
    pub window: Window,
}

impl Default for WelchOptions {
    /// Segment 1024 (clamped), overlap 0.5, Hann window.
    fn default() -> Self {
        Self {
            segment: None,
            overlap: 0.5,
            window: Window::Hann,
        }
    }
}

/// A one-sided PSD estimate per Hz.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// Frequencies `k fs/L`, `k = 0..=L/2`, Hz.
    pub frequency_hz: Vec<f64>,
    /// One-sided PSD `G(f)`, u²/Hz, with `Σ G Δf ≈ variance`.
    pub psd: Vec<f64>,
    /// Number of averaged segments `K`.
    pub averages: usize,
    /// Segment length `L`, samples.
    pub segment: usize,
    /// Equivalent degrees of freedom `ν` of each bin's estimate ([`welch_dof`]): `G/E[G]` is
    /// about `χ²_ν/ν` for a Gaussian record.
    pub dof: f64,
}

/// The equivalent degrees of freedom `ν` of a Welch estimate averaging `averages` segments of
/// `segment` samples, `hop` samples apart, tapered by `window` (Percival & Walden 1993,
/// *Spectral Analysis for Physical Applications*, eq. 292b, after Welch 1967):
/// `ν = 2K / (1 + 2 Σ_{m=1}^{K−1} (1 − m/K) ρ(m·hop))` with the overlap correlation
/// `ρ(s) = (Σ_t w_t w_{t+s})² / (Σ_t w_t²)²` (zero once `s ≥ L`). Segments that do not
/// overlap give `ν = 2K`; the Hann window at half overlap has `ρ(L/2) = (1/6)² ≈ 0.0278`, so
/// `ν ≈ 1.89 K` for many segments. The work is at most `L/hop ≤ 20` sums of `L` terms.
///
/// ```
/// use groundvib_engine::measured::analysis::{welch_dof, Window};
/// assert_eq!(welch_dof(256, 256, 10, Window::Hann), 20.0);
/// // Hann, half overlap: ρ = (1/6)², the square of Harris's 16.7 % overlap correlation
/// let nu = welch_dof(1024, 512, 100, Window::Hann);
/// assert!((nu - 200.0 / (1.0 + 2.0 * 0.99 * 0.02778)).abs() < 0.05);
/// ```
pub fn welch_dof(segment: usize, hop: usize, averages: usize, window: Window) -> f64 {
    let k = averages.max(1);
    let hop = hop.max(1);
    let w = window.weights(segment);
    let s2: f64 = w.iter().map(|v| v * v).sum();
    let mut sum = 0.0;
    let mut m = 1;
    while m < k && m * hop < segment {
        let shift = m * hop;
        let c: f64 = (0..segment - shift).map(|t| w[t] * w[t + shift]).sum();
        sum += (1.0 - m as f64 / k as f64) * (c / s2).powi(2);
        m += 1;
    }
    2.0 * k as f64 / (1.0 + 2.0 * sum)
}

/// Cross-spectral estimate of two records (same Welch settings for all three spectra).
#[derive(Debug, Clone, PartialEq)]
pub struct CrossSpectrum {
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// One-sided auto-spectrum of `x`, u_x²/Hz.
    pub gxx: Vec<f64>,
    /// One-sided auto-spectrum of `y`, u_y²/Hz.
    pub gyy: Vec<f64>,
    /// One-sided cross-spectrum `G_xy = (2/(fs Σw²)) ⟨conj(X) Y⟩`, u_x·u_y/Hz.
    pub gxy: Vec<Complex64>,
    /// Number of averaged segments.
    pub averages: usize,
    /// Segment length, samples.
    pub segment: usize,
}

impl CrossSpectrum {
    /// Ordinary coherence `γ²(f) = |G_xy|²/(G_xx G_yy)` (Bendat & Piersol eq. 9.71), in
    /// `[0, 1]`; 0 where either auto-spectrum vanishes.
    pub fn coherence(&self) -> Vec<f64> {
        self.gxy
            .iter()
            .zip(self.gxx.iter().zip(&self.gyy))
            .map(|(g, (a, b))| {
                let d = a * b;
                if d > 0.0 {
                    (g.norm_sqr() / d).min(1.0)
                } else {
                    0.0
                }
            })
            .collect()
    }

    /// Frequency-response estimate `H1(f) = G_xy/G_xx` (Bendat & Piersol eq. 9.66), u_y/u_x;
    /// 0 where `G_xx` vanishes.
    pub fn h1(&self) -> Vec<Complex64> {
        self.gxy
            .iter()
            .zip(&self.gxx)
            .map(|(g, a)| {
                if *a > 0.0 {
                    g / a
                } else {
                    Complex64::new(0.0, 0.0)
                }
            })
            .collect()
    }
}

/// Resolved Welch plan: segment length and hop.
fn plan(n: usize, opts: &WelchOptions) -> Result<(usize, usize), Error> {
    if !(opts.overlap.is_finite() && (0.0..=MAX_OVERLAP).contains(&opts.overlap)) {
        return Err(invalid(format!(
            "overlap = {} is outside 0 <= overlap <= {MAX_OVERLAP}",
            opts.overlap
        )));
    }
    let segment = match opts.segment {
        None => DEFAULT_SEGMENT.min(n),
        Some(s) => {
            if s < MIN_SEGMENT {
                return Err(invalid(format!(
                    "segment = {s} samples is below the minimum {MIN_SEGMENT}"
                )));
            }
            if s > n {
                return Err(invalid(format!(
                    "segment = {s} samples is longer than the record ({n} samples)"
                )));
            }
            s
        }
    };
    let hop = ((segment as f64 * (1.0 - opts.overlap)).round() as usize).max(1);
    Ok((segment, hop))
}

/// Averaged one-sided spectra of one or two equally long signals (without `y`, only `gxx` is
/// filled; `gyy` and `gxy` stay zero) (Welch 1967): each segment
/// has its mean removed, is windowed and transformed; the estimates are
/// `G = c·⟨conj(X) Y⟩` with `c = 2/(fs Σw²)` (`c = 1/(fs Σw²)` at DC and, for even `L`,
/// Nyquist).
fn welch_core(
    x: &[f64],
    y: Option<&[f64]>,
    fs: f64,
    opts: &WelchOptions,
) -> Result<CrossSpectrum, Error> {
    let n = x.len();
    let (segment, hop) = plan(n, opts)?;
    let w = opts.window.weights(segment);
    let s2: f64 = w.iter().map(|v| v * v).sum();
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(segment);
    let bins = segment / 2 + 1;
    let mut inx = fft.make_input_vec();
    let mut outx = fft.make_output_vec();
    let mut iny = fft.make_input_vec();
    let mut outy = fft.make_output_vec();
    let mut gxx = vec![0.0; bins];
    let mut gyy = vec![0.0; bins];
    let mut gxy = vec![Complex64::new(0.0, 0.0); bins];
    let fft_err = |e: realfft::FftError| invalid(format!("FFT failed: {e}"));
    let mut k = 0usize;
    let mut start = 0usize;
    while start + segment <= n {
        let seg = &x[start..start + segment];
        let m = seg.iter().sum::<f64>() / segment as f64;
        for ((d, s), wi) in inx.iter_mut().zip(seg).zip(&w) {
            *d = (s - m) * wi;
        }
        fft.process(&mut inx, &mut outx).map_err(fft_err)?;
        if let Some(y) = y {
            let seg = &y[start..start + segment];
            let m = seg.iter().sum::<f64>() / segment as f64;
            for ((d, s), wi) in iny.iter_mut().zip(seg).zip(&w) {
                *d = (s - m) * wi;
            }
            fft.process(&mut iny, &mut outy).map_err(fft_err)?;
            for i in 0..bins {
                gxx[i] += outx[i].norm_sqr();
                gyy[i] += outy[i].norm_sqr();
                gxy[i] += outx[i].conj() * outy[i];
            }
        } else {
            for i in 0..bins {
                gxx[i] += outx[i].norm_sqr();
            }
        }
        k += 1;
        start += hop;
    }
    let f: Vec<f64> = (0..bins).map(|i| i as f64 * fs / segment as f64).collect();
    for i in 0..bins {
        let single = i == 0 || (segment % 2 == 0 && i == segment / 2);
        let c = if single { 1.0 } else { 2.0 } / (fs * s2 * k as f64);
        gxx[i] *= c;
        gyy[i] *= c;
        gxy[i] *= c;
    }
    Ok(CrossSpectrum {
        frequency_hz: f,
        gxx,
        gyy,
        gxy,
        averages: k,
        segment,
    })
}

/// Welch PSD estimate of a record, one-sided per Hz (u²/Hz) (Welch 1967; scaling as
/// [`crate::Convention::OneSidedHz`], `∫ G df = variance`). Segments of `L` samples, hop
/// `round(L(1 − overlap))`, each with its mean removed and windowed; `G(f_k) =
/// 2 ⟨|X_k|²⟩/(fs Σ w_n²)`, single-sided (factor 1) at DC and Nyquist. White noise of
/// variance σ² gives `E G = 2σ²/fs`.
///
/// # Errors
/// [`Error::InvalidRecord`] naming `segment` (below [`MIN_SEGMENT`] or longer than the record)
/// or `overlap` (outside `[0, 0.95]`).
///
/// ```
/// use groundvib_engine::measured::analysis::{welch, Record, WelchOptions};
/// let x: Vec<f64> = (0..256).map(|i| (i as f64 * 0.7).sin()).collect();
/// let s = welch(&Record::new(x, 100.0).unwrap(), &WelchOptions::default()).unwrap();
/// assert_eq!(s.segment, 256);
/// assert_eq!(s.psd.len(), 129);
/// ```
pub fn welch(record: &Record, opts: &WelchOptions) -> Result<Spectrum, Error> {
    let c = welch_core(&record.samples, None, record.sample_rate_hz, opts)?;
    let (_, hop) = plan(record.samples.len(), opts)?;
    Ok(Spectrum {
        dof: welch_dof(c.segment, hop, c.averages, opts.window),
        frequency_hz: c.frequency_hz,
        psd: c.gxx,
        averages: c.averages,
        segment: c.segment,
    })
}

fn check_pair(x: &Record, y: &Record) -> Result<(), Error> {
    if x.sample_rate_hz != y.sample_rate_hz {
        return Err(invalid(format!(
            "records differ in sample_rate_hz: x at {} Hz, y at {} Hz",
            x.sample_rate_hz, y.sample_rate_hz
        )));
    }
    if x.len() != y.len() {
        return Err(invalid(format!(
            "records differ in length: x has {} samples, y has {}",
            x.len(),
            y.len()
        )));
    }
    Ok(())
}

/// Welch cross-spectrum of `x` and `y` with their auto-spectra (one-sided per Hz; Bendat &
/// Piersol ch. 11), from which [`CrossSpectrum::coherence`] and [`CrossSpectrum::h1`]
/// follow. `G_xy = 2⟨conj(X) Y⟩/(fs Σw²)`.
///
/// # Errors
/// [`Error::InvalidRecord`] if the records differ in sample rate or length, or for bad
/// Welch settings (as [`welch`]).
pub fn cross_spectrum(x: &Record, y: &Record, opts: &WelchOptions) -> Result<CrossSpectrum, Error> {
    check_pair(x, y)?;
    welch_core(&x.samples, Some(&y.samples), x.sample_rate_hz, opts)
}

/// A cross-correlation function.
#[derive(Debug, Clone, PartialEq)]
pub struct Correlation {
    /// Lags `τ_j = j/fs`, `j = −(N−1)..=N−1`, s.
    pub lag_s: Vec<f64>,
    /// Correlation coefficient `ρ_xy(τ_j)`, dimensionless, in `[−1, 1]`.
    pub coefficient: Vec<f64>,
}

/// Biased cross-correlation coefficient (Bendat & Piersol eq. 8.86 normalised):
/// `ρ_xy(τ_j) = (1/N) Σ_n x̃_n ỹ_{n+j} / (s_x s_y)`, with `x̃, ỹ` the records minus their
/// means and `s` their (1/N) standard deviations, computed by FFT with zero padding to at
/// least `2N − 1` (no circular wrap-around). Sign convention: if `y(t) = x(t − τ0)` (y lags
/// x), `ρ_xy` peaks at `τ = +τ0`.
///
/// # Errors
/// [`Error::InvalidRecord`] if the records differ in sample rate or length, or either is
/// constant (zero variance).
pub fn cross_correlation(x: &Record, y: &Record) -> Result<Correlation, Error> {
    check_pair(x, y)?;
    let n = x.len();
    let (sx, sy) = (rms(x), rms(y));
    for (name, s) in [("x", sx), ("y", sy)] {
        if s.is_nan() || s <= 0.0 {
            return Err(invalid(format!(
                "record {name} is constant: its correlation is undefined"
            )));
        }
    }
    let nfft = (2 * n - 1).next_power_of_two();
    let mut planner = RealFftPlanner::<f64>::new();
    let fwd = planner.plan_fft_forward(nfft);
    let inv = planner.plan_fft_inverse(nfft);
    let fft_err = |e: realfft::FftError| invalid(format!("FFT failed: {e}"));
    let transform = |r: &Record| -> Result<Vec<Complex64>, Error> {
        let m = r.mean();
        let mut input = fwd.make_input_vec();
        for (d, s) in input.iter_mut().zip(&r.samples) {
            *d = s - m;
        }
        let mut out = fwd.make_output_vec();
        fwd.process(&mut input, &mut out).map_err(fft_err)?;
        Ok(out)
    };
    let xs = transform(x)?;
    let ys = transform(y)?;
    let mut prod: Vec<Complex64> = xs.iter().zip(&ys).map(|(a, b)| a.conj() * b).collect();
    prod[0].im = 0.0;
    if let Some(last) = prod.last_mut() {
        last.im = 0.0;
    }
    let mut r = inv.make_output_vec();
    inv.process(&mut prod, &mut r).map_err(fft_err)?;
    // r[j] = nfft · Σ_n x̃_n ỹ_{n+j} (lag j ≥ 0), r[nfft − j] for lag −j.
    let scale = 1.0 / (nfft as f64 * n as f64 * sx * sy);
    let fs = x.sample_rate_hz;
    let mut lag_s = Vec::with_capacity(2 * n - 1);
    let mut coefficient = Vec::with_capacity(2 * n - 1);
    for j in -(n as i64 - 1)..=(n as i64 - 1) {
        let idx = if j >= 0 {
            j as usize
        } else {
            nfft - (-j) as usize
        };
        lag_s.push(j as f64 / fs);
        coefficient.push((r[idx] * scale).clamp(-1.0, 1.0));
    }
    Ok(Correlation { lag_s, coefficient })
}

/// Lag of the largest (positive) cross-correlation coefficient within `|τ| <= max_lag_s`,
/// refined to a fraction of a sample by the vertex of the parabola through the peak and its
/// two neighbours: `δ = (ρ_{−1} − ρ_{+1}) / (2(ρ_{−1} − 2ρ_0 + ρ_{+1}))` samples. Returns the
/// lag in s; `y(t) = x(t − τ0)` gives `+τ0` (see [`cross_correlation`]).
///
/// # Errors
/// As [`cross_correlation`], and [`Error::InvalidRecord`] naming `max_lag_s` if it is not
/// finite, negative, or shorter than one sample.
pub fn peak_lag(x: &Record, y: &Record, max_lag_s: f64) -> Result<f64, Error> {
    check_pair(x, y)?;
    let fs = x.sample_rate_hz;
    if !(max_lag_s.is_finite() && max_lag_s * fs >= 1.0) {
        return Err(invalid(format!(
            "max_lag_s = {max_lag_s} s must be finite and at least one sample (1/fs = {} s)",
            1.0 / fs
        )));
    }
    let c = cross_correlation(x, y)?;
    Ok(peak_lag_in(&c, fs, max_lag_s))
}

/// The peak search of [`peak_lag`] on a correlation already computed by
/// [`cross_correlation`] at sample rate `fs` (Hz); `max_lag_s` should be finite and at least
/// one sample (otherwise the search window is clamped to `0..=N−1` samples); `NaN` for an empty
/// correlation.
pub fn peak_lag_in(c: &Correlation, fs: f64, max_lag_s: f64) -> f64 {
    let n = (c.coefficient.len() as i64 + 1) / 2;
    if n < 1 {
        return f64::NAN;
    }
    let max_j = ((max_lag_s * fs).floor() as i64).clamp(0, n - 1);
    let centre = (n - 1) as usize;
    let lo = centre - max_j as usize;
    let hi = centre + max_j as usize;
    let mut best = lo;
    for i in lo..=hi {
        if c.coefficient[i] > c.coefficient[best] {
            best = i;
        }
    }
    let mut delta = 0.0;
    if best > 0 && best + 1 < c.coefficient.len() {
        let (a, b, d) = (
            c.coefficient[best - 1],
            c.coefficient[best],
            c.coefficient[best + 1],
        );
        let den = a - 2.0 * b + d;
        if den < 0.0 {
            delta = (0.5 * (a - d) / den).clamp(-0.5, 0.5);
        }
    }
    (best as f64 - centre as f64 + delta) / fs
}

fn positive(name: &str, x: f64, unit: &str) -> Result<(), Error> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(invalid(format!(
            "{name} = {x} {unit} must be finite and > 0"
        )))
    }
}

/// Apparent wave velocity `v = Δl/τ` (m/s) from the sensor distance `distance_m` (m) and the
/// travel time `lag_s` (s), e.g. from [`peak_lag`].
///
/// # Errors
/// [`Error::InvalidRecord`] naming `distance_m` or `lag_s` if not finite and positive.
pub fn wave_velocity(distance_m: f64, lag_s: f64) -> Result<f64, Error> {
    positive("distance_m", distance_m, "m")?;
    positive("lag_s", lag_s, "s")?;
    Ok(distance_m / lag_s)
}

/// Root mean square about the mean, `σ = √((1/N) Σ (x_n − x̄)²)`, unit `u`.
pub fn rms(record: &Record) -> f64 {
    let m = record.mean();
    let s: f64 = record.samples.iter().map(|x| (x - m) * (x - m)).sum();
    (s / record.len() as f64).sqrt()
}

/// Attenuation coefficient `d` (1/m) from RMS amplitudes at two distances, Benčat (1993)
/// eq. 12: `d = ln(k σ0/σy)/(ly − l0)` with `k = (l0/ly)^{1/2}` for the geometric spreading
/// of cylindrical (Rayleigh) waves, i.e. `σy = σ0 (l0/ly)^{1/2} e^{−d(ly − l0)}`.
/// `sigma0`, `sigma_y` in any common unit; `l0`, `ly` in m.
///
/// # Errors
/// [`Error::InvalidRecord`] naming the argument that is not finite and positive, or if
/// `ly == l0`.
pub fn attenuation_coefficient(sigma0: f64, l0: f64, sigma_y: f64, ly: f64) -> Result<f64, Error> {
    positive("sigma0", sigma0, "")?;
    positive("l0", l0, "m")?;
    positive("sigma_y", sigma_y, "")?;
    positive("ly", ly, "m")?;
    if ly == l0 {
        return Err(invalid(format!("ly = {ly} m must differ from l0 = {l0} m")));
    }
    let k = (l0 / ly).sqrt();
    Ok((k * sigma0 / sigma_y).ln() / (ly - l0))
}

/// Shear modulus `G0 = v_R² ρ F_RE` (Pa) from the Rayleigh wave velocity `v_r` (m/s), the
/// density `rho` (kg/m³) and the dimensionless factor `F_RE` (Benčat 1993: 180.38 m/s,
/// 1982 kg/m³, 1.0695012 → 68.9 MPa).
///
/// `F_RE` is the real part of a root of the frequency equation (Martinček 1968). For an
/// *elastic* half-space it would be `(v_S/v_R)²` of the Rayleigh equation: 1.1332 at Poisson's
/// ratio 0.38, and never below 1.0957 (the incompressible limit). The paper's 1.0695 is below
/// that limit, so it is not the elastic ratio; it is used here as the paper gives it.
///
/// # Errors
/// [`Error::InvalidRecord`] naming the argument that is not finite and positive.
///
/// ```
/// let g0 = groundvib_engine::measured::analysis::shear_modulus(180.38, 1982.0, 1.0695012).unwrap();
/// assert!((g0 / 1e6 - 68.9).abs() < 0.1);
/// ```
pub fn shear_modulus(v_r: f64, rho: f64, f_re: f64) -> Result<f64, Error> {
    positive("v_r", v_r, "m/s")?;
    positive("rho", rho, "kg/m^3")?;
    positive("f_re", f_re, "")?;
    Ok(v_r * v_r * rho * f_re)
}

/// Loss factor `σ = d λ_R/π` (dimensionless) from the attenuation coefficient `d` (1/m) and
/// the Rayleigh wavelength `lambda_r` (m) (Benčat 1993; the amplitude decays by `e^{−πσ}`
/// per wavelength).
///
/// # Errors
/// [`Error::InvalidRecord`] naming the argument that is not finite and positive.
pub fn loss_factor(d: f64, lambda_r: f64) -> Result<f64, Error> {
    positive("d", d, "1/m")?;
    positive("lambda_r", lambda_r, "m")?;
    Ok(d * lambda_r / PI)
}

/// Soil damping coefficient `D` (s) of the engine's half-space, `e^{−Dω²r/(2v_R)}` (eq. 13),
/// implied by an attenuation `d` (1/m) measured at the frequency `f = v_R/λ_R`: setting
/// `α = Dω²/(2v_R)` equal to `d` gives `D = 2 v_R d/ω²`, `ω = 2π v_R/λ_R`. `v_r` in m/s,
/// `lambda_r` in m.
///
/// # Errors
/// [`Error::InvalidRecord`] naming the argument that is not finite and positive.
pub fn damping_from_attenuation(d: f64, v_r: f64, lambda_r: f64) -> Result<f64, Error> {
    positive("d", d, "1/m")?;
    positive("v_r", v_r, "m/s")?;
    positive("lambda_r", lambda_r, "m")?;
    let omega = TAU * v_r / lambda_r;
    Ok(2.0 * v_r * d / (omega * omega))
}

#[cfg(test)]
mod dof_tests {
    use super::{welch, Record, WelchOptions};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use rand_distr::{Distribution, StandardNormal};

    /// The spread of a Welch estimate of white Gaussian noise about its expectation `2σ²/fs`
    /// is `Var(G/E G) = 2/ν` (a χ²_ν/ν variable): the equivalent degrees of freedom of
    /// [`super::welch_dof`], checked on seeded records at no overlap (ν = 2K) and at the Hann
    /// window's half overlap (ν ≈ 1.89 K), pooling the bins away from DC and Nyquist of 320
    /// records. Seeds 11 and 12 give variances within 1 % of `2/ν`; at half overlap `ν = 2K`
    /// would be 5.6 % off, so the overlap's correction is what is tested.
    #[test]
    fn the_estimates_spread_is_that_of_its_degrees_of_freedom() {
        for (overlap, seed) in [(0.0, 11u64), (0.5, 12u64)] {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let mut ratios = Vec::new();
            let mut nu = 0.0;
            let mut k = 0;
            for _ in 0..320 {
                let x: Vec<f64> = (0..8192).map(|_| StandardNormal.sample(&mut rng)).collect();
                let opts = WelchOptions {
                    segment: Some(256),
                    overlap,
                    ..WelchOptions::default()
                };
                let s = welch(&Record::new(x, 1.0).unwrap(), &opts).unwrap();
                nu = s.dof;
                k = s.averages;
                let n = s.psd.len();
                ratios.extend(s.psd[2..n - 2].iter().map(|g| g / 2.0));
            }
            let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
            let var =
                ratios.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (ratios.len() - 1) as f64;
            assert!((mean - 1.0).abs() < 0.02, "overlap {overlap}: mean {mean}");
            eprintln!(
                "overlap {overlap}: K {k}, ν {nu}, var {var}, 2/ν {}",
                2.0 / nu
            );
            assert!(
                (var / (2.0 / nu) - 1.0).abs() < 0.03,
                "overlap {overlap}: variance {var} against 2/ν = {} (ν = {nu})",
                2.0 / nu
            );
            if overlap > 0.0 {
                // the overlap counts: ν = 2K would be refused
                assert!(
                    (var / (1.0 / k as f64) - 1.0).abs() > 0.03,
                    "{var} against 1/K"
                );
            }
        }
    }
}
