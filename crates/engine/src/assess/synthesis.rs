//! Random records with a given PSD, by the spectral representation (S. O. Rice 1944; for road
//! profiles D. Cebon & D. E. Newland 1983): independent Gaussian cosine and sine amplitudes
//! at the frequencies `f_k = k fs/N`, summed by one inverse real FFT.
//!
//! `x_n = Σ_{k=1}^{N/2−1} (a_k cos 2πf_k t_n + b_k sin 2πf_k t_n)`, `a_k, b_k ~ N(0, G(f_k) Δf)`,
//! `Δf = fs/N`, with `G` one-sided per Hz. The record is a Gaussian, stationary (periodic)
//! process whose variance is `Σ G(f_k) Δf`, the rectangle-rule `∫ G df`; its periodogram at
//! `f_k` has mean `G(f_k)`. The DC and Nyquist terms are zero. Seeded: the same seed gives the
//! same record on every platform.

use num_complex::Complex64;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use realfft::RealFftPlanner;

use crate::error::Error;
use crate::measured::analysis::{Record, MIN_SAMPLES};

/// Longest record [`synthesize`] makes (samples).
pub const MAX_SYNTH_SAMPLES: usize = 1 << 24;

/// A record of `n` samples at `sample_rate_hz` whose one-sided PSD per Hz is `psd(f_hz)`
/// (negative or non-finite values count as zero).
///
/// # Errors
/// [`Error::InvalidRecord`] if `n` is odd, below [`MIN_SAMPLES`] or above
/// [`MAX_SYNTH_SAMPLES`], or the sample rate is not finite and positive.
///
/// ```
/// use groundvib_engine::assess::synthesis::synthesize;
/// // White noise of one-sided level 2e-3 per Hz at 1 kHz: variance ≈ G·fs/2 = 1.
/// let r = synthesize(|_| 2e-3, 1000.0, 1 << 16, 7).unwrap();
/// let var = r.samples().iter().map(|x| x * x).sum::<f64>() / r.len() as f64;
/// assert!((var - 1.0).abs() < 0.03);
/// ```
pub fn synthesize(
    psd: impl Fn(f64) -> f64,
    sample_rate_hz: f64,
    n: usize,
    seed: u64,
) -> Result<Record, Error> {
    if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
        return Err(Error::InvalidRecord {
            message: format!("synthesis: sample rate {sample_rate_hz} Hz must be finite and > 0"),
        });
    }
    if n % 2 != 0 || !(MIN_SAMPLES..=MAX_SYNTH_SAMPLES).contains(&n) {
        return Err(Error::InvalidRecord {
            message: format!(
                "synthesis: {n} samples; expected an even number in {MIN_SAMPLES}..={MAX_SYNTH_SAMPLES}"
            ),
        });
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let df = sample_rate_hz / n as f64;
    let mut spectrum = vec![Complex64::new(0.0, 0.0); n / 2 + 1];
    for (k, c) in spectrum.iter_mut().enumerate().take(n / 2).skip(1) {
        let g = psd(k as f64 * df);
        let sd = if g.is_finite() && g > 0.0 {
            (g * df).sqrt()
        } else {
            0.0
        };
        let a: f64 = StandardNormal.sample(&mut rng);
        let b: f64 = StandardNormal.sample(&mut rng);
        // realfft's inverse sums X_0 + 2 Re Σ X_k e^{+2πikn/N} (+ Nyquist): X_k = (a − ib)/2.
        *c = Complex64::new(0.5 * sd * a, -0.5 * sd * b);
    }
    let mut planner = RealFftPlanner::<f64>::new();
    let inverse = planner.plan_fft_inverse(n);
    let mut out = inverse.make_output_vec();
    inverse
        .process(&mut spectrum, &mut out)
        .map_err(|e| Error::InvalidRecord {
            message: format!("synthesis: inverse FFT failed: {e}"),
        })?;
    Record::new(out, sample_rate_hz)
}

/// A record whose one-sided PSD per Hz is the sampled `curve` (any quantity and convention;
/// converted to one-sided per Hz), interpolated log-log between its samples and zero outside
/// them. The record's unit is the curve's quantity (m, m/s or m/s²).
///
/// # Errors
/// As [`synthesize`].
///
/// ```
/// use groundvib_engine::{Convention, FrequencyGrid, Method, Model, Params, Quantity};
/// use groundvib_engine::assess::synthesis::from_curve;
/// let m = Model::new(&Params::paper());
/// let grid = FrequencyGrid::log_spaced(0.5, 50.0, 200).unwrap();
/// let c = m.curve(&grid, Quantity::Acceleration, Convention::OneSidedHz, Method::ClosedForm);
/// let r = from_curve(&c, 100.0, 1 << 14, 1).unwrap();
/// assert_eq!(r.sample_rate_hz(), 100.0);
/// ```
pub fn from_curve(
    curve: &crate::Curve,
    sample_rate_hz: f64,
    n: usize,
    seed: u64,
) -> Result<Record, Error> {
    synthesize(curve_psd(curve), sample_rate_hz, n, seed)
}

/// The one-sided PSD per Hz that [`from_curve`] synthesises from `curve`: the curve converted
/// to one-sided per Hz, interpolated log-log between its samples (linearly where a sample is
/// zero) and zero outside them.
///
/// ```
/// use groundvib_engine::spectrum::{Convention, Curve, Quantity};
/// use groundvib_engine::assess::synthesis::curve_psd;
/// let c = Curve { frequency_hz: vec![1.0, 4.0], psd: vec![4.0, 1.0], unit: String::new(),
///     quantity: Quantity::Velocity, convention: Convention::OneSidedHz,
///     evaluations: vec![], converged: true, cell_averaged: false };
/// let g = curve_psd(&c);
/// assert!((g(2.0) - 2.0).abs() < 1e-12); // a power law f⁻¹ between the samples
/// assert_eq!(g(5.0), 0.0);
/// ```
pub fn curve_psd(curve: &crate::Curve) -> impl Fn(f64) -> f64 + '_ {
    let to_one_sided = crate::Convention::OneSidedHz.factor() / curve.convention.factor();
    let f = &curve.frequency_hz;
    let g = &curve.psd;
    move |x| {
        let (Some(&lo), Some(&hi)) = (f.first(), f.last()) else {
            return 0.0;
        };
        if !(x >= lo && x <= hi) || f.len() < 2 {
            return 0.0;
        }
        let j = f.partition_point(|&v| v < x).clamp(1, f.len() - 1);
        let (f1, f2, g1, g2) = (f[j - 1], f[j], g[j - 1], g[j]);
        let v = if g1 > 0.0 && g2 > 0.0 {
            g1 * (g2 / g1).powf((x / f1).ln() / (f2 / f1).ln())
        } else {
            g1 + (g2 - g1) * (x - f1) / (f2 - f1)
        };
        v * to_one_sided
    }
}

/// A mono 32-bit float WAV file of `record`, normalised so that the largest magnitude is 0.5
/// (−6 dBFS); returns the bytes and the scale `s`: a sample value `w` in the file stands for
/// `w · s` in the record's unit. The sample rate is rounded to whole Hz.
///
/// # Errors
/// [`Error::InvalidRecord`] if the sample rate does not round to 1 Hz ..= 4 294 967 295 Hz.
///
/// ```
/// use groundvib_engine::measured::analysis::Record;
/// use groundvib_engine::assess::synthesis::to_wav;
/// let r = Record::new((0..64).map(|i| (i as f64).sin() * 1e-3).collect(), 200.0).unwrap();
/// let (bytes, scale) = to_wav(&r).unwrap();
/// assert_eq!(&bytes[..4], b"RIFF");
/// // Read back: the samples times the scale are the record (to f32 precision).
/// let mut rd = hound::WavReader::new(std::io::Cursor::new(bytes)).unwrap();
/// assert_eq!(rd.spec().sample_rate, 200);
/// let back: Vec<f32> = rd.samples::<f32>().map(Result::unwrap).collect();
/// for (w, x) in back.iter().zip(r.samples()) {
///     assert!((f64::from(*w) * scale - x).abs() < 1e-9);
/// }
/// ```
pub fn to_wav(record: &Record) -> Result<(Vec<u8>, f64), Error> {
    let rate = record.sample_rate_hz().round();
    if !(1.0..=f64::from(u32::MAX)).contains(&rate) {
        return Err(Error::InvalidRecord {
            message: format!(
                "WAV export: sample rate {} Hz must round to 1..=4294967295 Hz",
                record.sample_rate_hz()
            ),
        });
    }
    let peak = record.samples().iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let scale = if peak > 0.0 { 2.0 * peak } else { 1.0 };
    let spec = hound::WavSpec {
        channels: 1,
        sample_rate: rate as u32,
        bits_per_sample: 32,
        sample_format: hound::SampleFormat::Float,
    };
    let wav_err = |e: hound::Error| Error::InvalidRecord {
        message: format!("WAV export failed: {e}"),
    };
    let mut cursor = std::io::Cursor::new(Vec::new());
    {
        let mut w = hound::WavWriter::new(&mut cursor, spec).map_err(wav_err)?;
        for &x in record.samples() {
            w.write_sample((x / scale) as f32).map_err(wav_err)?;
        }
        w.finalize().map_err(wav_err)?;
    }
    Ok((cursor.into_inner(), scale))
}
