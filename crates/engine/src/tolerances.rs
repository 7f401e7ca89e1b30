//! Every numerical tolerance of the engine and of its tests, in one place.
//!
//! Engine controls come first; the `TEST_*` constants are the acceptance bounds of the checks in
//! `crates/engine/tests/` (and of the same checks compiled for the browser).

/// Relative accuracy requested from the wavenumber integral of eq. (6).
pub const GROUND_REL_TOL: f64 = 1e-6;
/// The attainable relative accuracy of eq. (6) where a sharp feature is narrower than double
/// precision resolves: the Rayleigh peak at `γ ≈ k` has half-width `α = Dω²/2v_R`, and `γ`
/// near `k` is only known to `ε k` (`ε` the machine epsilon), so the integrand is sampled with a
/// relative jitter of about `ε k/α` there (the same for a vehicle resonance of width `ζΩ/v`).
/// The requested tolerance is raised to this fraction of `ε k/α` for the narrowest feature
/// kept (`Model::ground_displacement_psd_mass`): the error estimate stalls at about
/// 2e-4 to 4e-4 times `ε k/α` (paper case, `D` = 1e-14 and 1e-15 s, 1 to 80 Hz, where the
/// quadrature used to spend its whole [`GROUND_MAX_EVALS`] on noise, and `bands` took 28 s);
/// the values themselves keep their logarithmic law in `D` to 1e-6 (the peak's integral is
/// `∝ ln(1/α)`). Above `D` of about 1e-13 s the floor is below [`GROUND_REL_TOL`] and changes
/// nothing.
pub const RAYLEIGH_RESOLUTION_FLOOR: f64 = 1e-3;
/// A sharp feature whose peak score is below this fraction of `GROUND_REL_TOL` times the
/// largest score gets no breakpoint of its own (see `Model::features`).
pub const FEATURE_KEEP_FRACTION: f64 = 1e-3;
/// Evaluation budget of one wavenumber integral (per frequency); past it the best estimate is
/// returned with `converged = false`.
pub const GROUND_MAX_EVALS: usize = 20_000;
/// Half-width of the analytically integrated core around the roughness point `gamma = -omega/v`,
/// as a fraction of the narrowest nearby feature.
pub const ROUGHNESS_CORE_FRACTION: f64 = 1e-7;
/// Sinh width of the broadside feature of eq. (6) at `γ = 0` (`Model::with_broadside`), in
/// standard deviations of its Gaussian: the map is nearly linear over the core, where the
/// Gaussian falls to `e^{-12.5}`, and logarithmic over the tail (5 gave the fewest evaluations
/// of 0.5 to 10 on the default curve at the default tolerance, with no loss of accuracy).
pub const BROADSIDE_WIDTH_SIGMAS: f64 = 5.0;
/// The wavenumber integral is truncated where `exp(-2 a sqrt(gamma^2 - k^2))` is below
/// `exp(-TAIL_EXPONENT)`.
pub const TAIL_EXPONENT: f64 = 120.0;
/// Relative accuracy of band-RMS integrals over frequency.
pub const BAND_REL_TOL: f64 = 1e-7;
/// A band-RMS integral's relative tolerance is at least this many times the relative error
/// of its integrand, eq. (6), at the band's ends and middle (`Model::band_rms`): the rule
/// cannot resolve a noise it is not told about, and a PSD known to 1e-3 gives its band's mean
/// square to about as much.
pub const BAND_NOISE_FACTOR: f64 = 2.0;
/// Budget of PSD evaluations of one band-RMS integral.
pub const BAND_MAX_EVALS: usize = 4_000;
/// Relative accuracy of the vehicle's damped-mode polynomial roots.
pub const MODE_ROOT_REL_TOL: f64 = 1e-13;
/// Golden-section refinement of a local maximum stops at this relative bracket width.
pub const PEAK_REL_TOL: f64 = 1e-7;
/// Largest magnitude of a record file's sample ([`crate::measured::table::TimeSeries::from_table`]):
/// the spectra sum squares over up to 2^21 samples, and `1e150² × 2^21 ≈ 2e306` stays below the
/// largest double (1.8e308); no measured motion in SI units comes near it.
pub const RECORD_MAX_ABS: f64 = 1e150;
/// Uniform-sampling check of a record file ([`crate::measured::table::TimeSeries::from_table`]): every
/// time step must lie within this fraction of the mean step `(t_last - t_first)/(n - 1)`.
pub const TIME_STEP_REL_TOL: f64 = 0.01;

/// Agreement with the independent reference values of the paper case (relative).
pub const TEST_REFERENCE_REL: f64 = 1e-6;
/// The engine's curve against values it wrote into a fixture earlier (relative), e.g.
/// `tests/data/records/site_spectra.csv`: both meet [`GROUND_REL_TOL`], and the worst actual
/// error of the integral at that tolerance is about 6e-9 (`examples/tolstudy`), so a change of
/// quadrature moves such values by up to about 1e-8; 1e-7 leaves room without hiding a change of
/// the physics.
pub const TEST_STORED_CURVE_REL: f64 = 1e-7;
/// Closed-form spatial transform against a direct numerical transform (relative).
pub const TEST_TRANSFORM_REL: f64 = 1e-6;
/// Incoherent line source: `(2 pi)^2 ∫|G|^2 q/(2 pi) dgamma` against `q ∫ |H|^2 dx` (relative).
pub const TEST_PARSEVAL_REL: f64 = 1e-7;
/// Literal eq. (13) against the closed form, up to 30 Hz (relative).
pub const TEST_LITERAL_VS_CLOSED_REL: f64 = 0.015;
/// Literal transform (FFT with asymptote subtraction) against brute-force quadrature (relative).
pub const TEST_LITERAL_TRANSFORM_REL: f64 = 1e-3;
/// Unit rescaling invariance (relative).
pub const TEST_UNITS_REL: f64 = 1e-8;
/// Peak frequencies of the paper case (Hz, absolute).
pub const TEST_PEAK_HZ: f64 = 0.05;
/// Welch white-noise check: number of standard deviations of the estimator allowed (the
/// standard deviation itself is computed from the number of averages).
pub const TEST_WELCH_SIGMAS: f64 = 5.0;
/// Allowance, as a fraction of σ, for Davenport's asymptotic expected maximum against the
/// mean block maximum of a synthesised record (its expansion drops `O(1/ln² ν0T)` terms and
/// rests on Poisson up-crossings), beside the sampling error.
pub const TEST_DAVENPORT_MODEL_SIGMA: f64 = 0.02;
/// Relative agreement of Davenport's standard deviation of the maximum with the spread of
/// block maxima (a few hundred blocks: the sample sd itself scatters by several %).
pub const TEST_MAXIMA_SD_REL: f64 = 0.25;
/// Allowance for the Poisson up-crossing model's exceedance probability against the fraction
/// of blocks whose maximum passes the level, beside the binomial sampling error.
pub const TEST_EXCEEDANCE_MODEL: f64 = 0.05;
/// Time-delay estimate by the cross-correlation peak (samples, absolute).
pub const TEST_LAG_SAMPLES: f64 = 0.1;
/// Wave velocity from the delay (relative).
pub const TEST_VELOCITY_REL: f64 = 0.01;
/// Attenuation coefficient recovered from synthetic RMS values (relative).
pub const TEST_ATTENUATION_REL: f64 = 0.05;
/// H1 estimate of a known FIR filter against its frequency response, in the passband
/// (relative to `|H|`).
pub const TEST_H1_REL: f64 = 0.01;
/// Smallest coherence of the known FIR filter in its passband.
pub const TEST_COHERENCE_MIN: f64 = 0.99;
/// Shear modulus of the paper's example (Pa, absolute).
pub const TEST_G0_PA: f64 = 0.1e6;
/// A vehicle mix's moments and band RMS (sums over the streams, each by adaptive quadrature)
/// against the same integrals of the sampled total curve on a dense log grid (relative).
pub const TEST_MIX_SUM_REL: f64 = 2e-3;
/// Welch with a rectangular window and no overlap: `Σ G Δf` against the mean segment variance
/// (relative; exact up to rounding).
pub const TEST_WELCH_PARSEVAL_REL: f64 = 1e-10;

/// Step in `ln(parameter)` of the forward-difference Jacobian of the site fit
/// (`fit::fit`); large against the eq. (6) quadrature noise (`GROUND_REL_TOL`).
pub const FIT_JACOBIAN_STEP: f64 = 1e-3;
/// The site fit stops when no parameter's `ln` changes by more than this in one step.
pub const FIT_STEP_TOL: f64 = 1e-7;
/// Iteration limit of the site fit.
pub const FIT_MAX_ITERATIONS: usize = 60;
/// A fitted parameter whose relative standard error exceeds this is reported as poorly
/// determined.
pub const FIT_POORLY_DETERMINED_REL: f64 = 0.25;
/// Site fit on noise-free synthetic spectra: recovered parameters against the truth
/// (relative; the eq. (6) quadrature noise sets the floor).
pub const TEST_FIT_REL: f64 = 2e-3;
/// Site fit on noisy synthetic spectra: the truth must lie within this many reported standard
/// errors of the estimate.
pub const TEST_FIT_NOISY_SIGMAS: f64 = 4.0;

/// Most samples of the train mass spectrum averaged over one frequency cell of a curve
/// ([`crate::model::train::TrainStream::cell_samples`]).
pub const TRAIN_CELL_MAX_SAMPLES: usize = 256;
/// Grid density of [`crate::Model::band_rms`] in railway mode (cell averages on a fine grid
/// instead of adaptive quadrature, which the trains' lines would defeat), points per decade.
pub const RAIL_BAND_POINTS_PER_DECADE: f64 = 400.0;

/// Points of the logarithmic scan of a bracket by [`crate::assess::solve::solve`] (a crossing closer
/// than one scan step to another can be missed: the scan is 41 points over the bracket).
pub const SOLVE_SCAN_POINTS: usize = 41;
/// Frequencies per decade of the sampled velocity curve behind each scanned margin of
/// [`crate::assess::solve::solve`] (its band RMS is within about 0.1 % of the quadrature's).
pub const SOLVE_CURVE_POINTS_PER_DECADE: f64 = 160.0;
/// [`crate::assess::solve::solve`]'s bisection stops when its bracket is this narrow, relative.
pub const SOLVE_REL_TOL: f64 = 1e-6;
/// A "just meets" answer of [`crate::assess::solve::solve`] has an accurate margin in
/// `[-SOLVE_JUST_MEETS_DB, 0]` dB (unless its bracket is already [`SOLVE_REL_TOL`] narrow).
pub const SOLVE_JUST_MEETS_DB: f64 = 0.005;
/// Most steps of [`crate::assess::solve::solve`] from the quick margin's answer to the meeting
/// side of the accurate margin, and most steps of its regula falsi there.
pub const SOLVE_SIDE_STEPS: usize = 40;

/// The simulation on a ring ([`crate::model::simulation`]) sums the wavenumbers out to where the
/// evanescent field at the receiver is below `exp(-SIM_TAIL_EXPONENT)` of its value at the
/// Rayleigh wavenumber (far tighter than the periodogram's sampling error).
pub const SIM_TAIL_EXPONENT: f64 = 30.0;
/// The ring's wavenumber sum ([`crate::model::simulation::Simulation::expected`]) against the model's
/// eq. 6 integral at the resolved frequencies (measured: 3.5e-4 at worst on a 4096 m ring, at
/// the first resolved frequency, where the images are damped by exactly e^{-2π}).
pub const TEST_SIM_RING_REL: f64 = 2e-3;
/// Step in `ln p` of the central differences of [`crate::assess::uncertainty::elasticities`]: the
/// truncation error is `O(h²)` (1e-4 relative) and the band quadrature's noise, at
/// [`BAND_REL_TOL`], adds at most `BAND_REL_TOL/h` = 1e-5.
pub const ELASTICITY_LOG_STEP: f64 = 1e-2;

/// Counted up-crossings and maxima of a long synthesised record against the predicted rates
/// (`crates/engine/src/assess/peaks.rs`): within this many standard errors `√N` of a Poisson
/// count of the expected number `N`.
pub const TEST_COUNT_STANDARD_ERRORS: f64 = 4.0;
/// The peak-height density of Cartwright & Longuet-Higgins integrated by Simpson's rule
/// against 1, and near `α = 1` against Rayleigh's (absolute; the error function's fit is good
/// to about 1e-7).
pub const TEST_PEAK_DENSITY_ABS: f64 = 1e-6;
/// A long synthesised record's RMS and mean height of a maximum against the predictions
/// (relative; their sampling errors are well below 1 % for the records of the test).
pub const TEST_RECORD_STAT_REL: f64 = 0.02;

/// The work budget ([`crate::budget`]): most kernel evaluations of explicit loops, each
/// weighted by its measured cost in units of about 5 ns of one core (the `WEIGHT_*` below), so
/// that the budget is about 10 s (the default `groundvib simulate`, 64 realisations, is about
/// 1.2e9 and runs in 4 s).
pub const BUDGET_EVALUATIONS: u64 = 2_000_000_000;
/// Weight of one term `G z_k` of the simulation's wavenumber sum (a complex multiply-add).
pub const WEIGHT_SUM_TERM: f64 = 1.0;
/// Weight of one axle's phase `M e^{iκξ}` (a sine and a cosine; measured about 40 ns).
pub const WEIGHT_PHASE: f64 = 8.0;
/// Weight of one field coefficient of the simulation (a road PSD, two normal draws and the
/// vehicle's frequency response).
pub const WEIGHT_FIELD: f64 = 10.0;
/// Weight of one closed-form transform of eq. 5.1 (a complex square root and exponential;
/// measured about 100 ns).
pub const WEIGHT_TRANSFORM: f64 = 20.0;
/// Weight of one integrand evaluation of eq. (6) inside a band-RMS integral (a vehicle
/// frequency response and a closed-form field; measured 48 to 54 ns on the slowest random
/// sets of `examples/bandcost.rs`, about 30 ns on the paper case): the band meter
/// ([`crate::budget::Meter`]) allows `BUDGET_EVALUATIONS / WEIGHT_INTEGRAND` of them.
pub const WEIGHT_INTEGRAND: f64 = 10.0;
/// The work budget: most adaptive eq. (6) integrals (one per frequency of a curve, each at most
/// [`GROUND_MAX_EVALS`] evaluations, typically 100 to 300 at about 30 ns): 1e6 is a few seconds
/// of one core on ordinary inputs (the default `psd --vary … --samples 200` is 1e5).
pub const BUDGET_INTEGRALS: u64 = 1_000_000;
/// The work budget: most bytes a computation allocates at its peak (512 MiB).
pub const BUDGET_BYTES: u64 = 512 << 20;
/// The largest factor of `--budget` (the budget raised knowingly; 1000 times the default is
/// hours of work and 512 GiB).
pub const BUDGET_MAX_FACTOR: f64 = 1000.0;
/// Most threads the command line starts (`--threads`): more than any machine it runs on has
/// cores, few enough that their stacks (2 MiB each) stay small.
pub const MAX_THREADS: usize = 256;
/// Integrals of the budget one frequency of the literal eq. (13) counts for (its numerical
/// transform takes about 300 times the closed form's time: 1.3 ms against 4 µs).
pub const LITERAL_INTEGRAL_WEIGHT: f64 = 300.0;
/// Largest parameter or mix file (JSON) the command line reads, bytes (4 MiB: a page export
/// is a few KiB); a larger file, or an endless one (`/dev/zero`), is refused after reading one
/// byte past it.
pub const MAX_JSON_FILE_BYTES: u64 = 4 << 20;
/// Longest name or value echoed back in a message, characters (a longer one is cut, with
/// "…" and its length).
pub const ECHO_MAX_CHARS: usize = 80;
