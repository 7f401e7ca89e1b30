//! Argument parsing, parameter assembly and output formatting of the `groundvib` command.
//!
//! Everything here is pure: [`run`] takes the arguments and returns either the complete text
//! for stdout (plus warnings for stderr) or a [`Failure`]. Nothing is printed from this module,
//! so a failure can never leave half an output on stdout.
//!
//! Parameters are assembled in one order: defaults (the paper's values), then the `--params`
//! file, then each `--set KEY=VALUE` in the order given; the result is validated once by
//! [`Params::new`]. The file is read once ([`ParamsFile`]), view and all: the fields of the
//! page's view that change an answer (the railway, the vehicle mix, the quantity and
//! convention, the axles per vehicle, the simulation's settings) are used or refused, never
//! dropped.

use std::ffi::OsString;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::error::ErrorKind;
use clap::{Args, CommandFactory, Parser, Subcommand, ValueEnum};
use groundvib_engine::bands::{model_band_rms, velocity_level_db, V_REF_ISO_M_S, V_REF_VDB_M_S};
use groundvib_engine::criteria::{Criterion, CRITERIA};
use groundvib_engine::halfspace::HalfSpace;
use groundvib_engine::mix::{Mix, StreamSpec, VEHICLE_KEYS};
use groundvib_engine::params::{self, apply_assignment};
use groundvib_engine::presets;
use groundvib_engine::railway::{Railway, RailwayConfig};
use groundvib_engine::report::Report;
use groundvib_engine::road::{IsoClass, TrackClass};
use groundvib_engine::simulation::{chi2_band, realisation_seed, Simulation};
use groundvib_engine::solve::{criterion_margin, solve, Margin, Unsolved, Variable};
use groundvib_engine::source::SourceKind;
use groundvib_engine::spectrum::{F_MAX_HZ, F_MIN_HZ};
use groundvib_engine::stats::TimeStats;
use groundvib_engine::synthesis;
use groundvib_engine::traffic;
use groundvib_engine::train;
use groundvib_engine::uncertainty::{elasticities, percentile_band, Percentiles, Vary};
use groundvib_engine::{
    Convention, Curve, Error, FrequencyGrid, Method, Model, Params, Quantity, RawParams, Warning,
};
use serde_json::Value;

use crate::measured::{self, AnalyzeArgs, FitArgs, SourceArgs};
use crate::params_file::{json_kind, ParamsFile};

const TAU: f64 = core::f64::consts::TAU;

/// Lower end of the default frequency axis, Hz.
pub const DEFAULT_FMIN_HZ: f64 = 0.5;
/// Upper end of the default frequency axis, Hz.
pub const DEFAULT_FMAX_HZ: f64 = 100.0;
/// Number of points of the default frequency axis.
pub const DEFAULT_POINTS: usize = 512;

/// Power spectral density of traffic-induced ground vibration by random process theory
/// (Benčat 1993, after Hunt 1991).
#[derive(Debug, Parser)]
#[command(name = "groundvib", version)]
pub struct Cli {
    /// What to compute.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Ground PSD on a frequency axis (CSV or JSON on stdout).
    Psd(PsdArgs),
    /// Print the default (paper) parameters as a JSON parameter file.
    Defaults,
    /// Print the vehicle's coupled natural frequencies and damped modes as JSON.
    Modes(ParamArgs),
    /// Site investigation of a record file: RMS and Welch PSD per station; delay, velocity,
    /// attenuation (eq. 12), coherence and soil values per pair of stations (JSON or CSV).
    Analyze(AnalyzeArgs),
    /// Least-squares fit of v_r and damping (and k) to PSDs at two or more distances (JSON).
    Fit(FitArgs),
    /// A seeded random ground record with the predicted PSD (CSV on stdout, or a WAV file).
    Synth(SynthArgs),
    /// List the presets (vehicles, rail vehicle, soils) with their sources, and the track
    /// classes, as JSON.
    Presets,
    /// Time statistics of the ground motion from its PSD (JSON): spectral moments, Rice's
    /// rates, Vanmarcke's bandwidth, Davenport's expected maximum over a duration, and the
    /// probability that a level is exceeded.
    Stats(StatsArgs),
    /// One-third-octave band velocity levels and the verdict of criteria (CSV or JSON).
    Bands(BandsArgs),
    /// The largest speed, the smallest distance or the largest flow at which a criterion is
    /// just met (JSON); exit status 2 when it is met, or exceeded, over the whole bracket.
    Solve(SolveArgs),
    /// A summary for a report: parameters, one-third-octave bands with the criteria's
    /// verdicts, the time statistics of the velocity and the model's caveats (Markdown or
    /// JSON).
    Report(ReportArgs),
    /// Simulate the random process itself (Poisson vehicles with random masses on a random
    /// road profile, the half-space response at the receiver) on a ring, and compare the
    /// averaged periodogram with the model's PSD (CSV or JSON).
    Simulate(SimulateArgs),
    /// The elasticity d ln(band RMS)/d ln p of every parameter at the given state, sorted by
    /// magnitude (JSON).
    Sensitivity(SensitivityArgs),
}

/// Options of `groundvib sensitivity`.
#[derive(Debug, Args)]
pub struct SensitivityArgs {
    /// The model: parameters and, optionally, the railway.
    #[command(flatten)]
    pub model: ModelArgs,
    /// Which ground motion's band RMS [default: the parameter file's view, else acceleration].
    #[arg(long, value_enum)]
    pub quantity: Option<QuantityArg>,
    /// The band [default: 0.5 to 100 Hz].
    #[command(flatten)]
    pub band: BandArgs,
    /// Output format (JSON only).
    #[arg(long, value_enum, default_value_t = JsonFormat::Json)]
    pub format: JsonFormat,
}

/// A JSON-only `--format`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum JsonFormat {
    /// One JSON object.
    Json,
}

/// Options of `groundvib simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Parameters.
    #[command(flatten)]
    pub params: ParamArgs,
    /// Number of independent realisations averaged [default: the parameter file's
    /// `view.simulation.realisations`, else 64].
    #[arg(long, value_name = "N")]
    pub realisations: Option<usize>,
    /// Seed (realisation i uses its own seed drawn from this one: the same seed gives the same
    /// output everywhere).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Length of the ring road, m (the frequency step is v/L; the Rayleigh peaks are resolved
    /// where Dω²L/2v_R ≥ 2π) [default: the parameter file's `view.simulation.length_m`, else
    /// 4096].
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub length: Option<f64>,
    /// Lowest frequency printed, Hz [default: the lowest resolved one].
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    pub fmin: Option<f64>,
    /// Highest frequency simulated, Hz [default: the parameter file's
    /// `view.simulation.f_max_hz`, else 30].
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    pub fmax: Option<f64>,
    /// Which ground motion [default: the parameter file's view, else acceleration].
    #[arg(long, value_enum)]
    pub quantity: Option<QuantityArg>,
    /// Spectral convention [default: the parameter file's view, else one-sided-hz].
    #[arg(long, value_enum)]
    pub spectrum: Option<SpectrumArg>,
    /// Output format: CSV `frequency_hz,simulated,theory`, or JSON with the χ² band too.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
}

/// `--format` of `report`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ReportFormat {
    /// Markdown: headings and tables for a document.
    Markdown,
    /// One JSON object.
    Json,
}

/// Options of `groundvib report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// The model: parameters and, optionally, the railway.
    #[command(flatten)]
    pub model: ModelArgs,
    /// A criterion to assess (repeatable) [default: iso-perception and fta-cat1].
    #[arg(long, value_name = "ID")]
    pub criterion: Vec<String>,
    /// A vehicle mix file, as for `psd --mix`: the report is of the streams' total. A
    /// parameter file's `view.mix` is used the same way; give one of them.
    #[arg(long, value_name = "FILE.json", conflicts_with = "railway")]
    pub mix: Option<PathBuf>,
    /// The band of the assessment [default: 1 to 80 Hz, the criteria's range].
    #[command(flatten)]
    pub band: BandArgs,
    /// Duration of the time statistics, s.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 60.0,
        allow_negative_numbers = true
    )]
    pub duration: f64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = ReportFormat::Markdown)]
    pub format: ReportFormat,
}

/// Options of `groundvib bands`.
#[derive(Debug, Args)]
pub struct BandsArgs {
    /// The model: parameters and, optionally, the railway.
    #[command(flatten)]
    pub model: ModelArgs,
    /// A criterion to assess (repeatable; `groundvib bands --help` lists none: see `groundvib
    /// criteria`).
    #[arg(long, value_name = "ID")]
    pub criterion: Vec<String>,
    /// A vehicle mix file, as for `psd --mix`: the bands are of the streams' total (per band
    /// `√Σ rms²`). A parameter file's `view.mix` is used the same way; give one of them.
    #[arg(long, value_name = "FILE.json", conflicts_with = "railway")]
    pub mix: Option<PathBuf>,
    /// The band of the assessment [default: 1 to 80 Hz, the criteria's range].
    #[command(flatten)]
    pub band: BandArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Json)]
    pub format: Format,
}

/// What `groundvib solve` solves for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SolveFor {
    /// The speed `v`, m/s.
    V,
    /// The distance `a`, m.
    A,
    /// The flow, vehicles per hour (with `--axles`).
    Flow,
}

/// Options of `groundvib solve`.
#[derive(Debug, Args)]
pub struct SolveArgs {
    /// The model: parameters and, optionally, the railway (not with `--for flow`).
    #[command(flatten)]
    pub model: ModelArgs,
    /// The criterion to meet.
    #[arg(long, value_name = "ID", required = true)]
    pub criterion: String,
    /// What to solve for: `v` (largest speed), `a` (smallest distance) or `flow` (largest
    /// flow, vehicles per hour, with `--axles`).
    #[arg(long = "for", value_enum, value_name = "v|a|flow")]
    pub solve_for: SolveFor,
    /// Lower end of the bracket [default: v 2 m/s, a 1 m, flow 1 per hour].
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    pub lo: Option<f64>,
    /// Upper end of the bracket [default: v 80 m/s, a 1000 m, flow 20 000 per hour].
    #[arg(long, value_name = "Y", allow_negative_numbers = true)]
    pub hi: Option<f64>,
    /// Not taken yet: the solver varies one traffic stream (accepted only to be refused by
    /// name, like a parameter file's `view.mix`).
    #[arg(long, value_name = "FILE.json", hide = true)]
    pub mix: Option<PathBuf>,
    /// The band of the assessment [default: 1 to 80 Hz, the criteria's range].
    #[command(flatten)]
    pub band: BandArgs,
}

/// Options of `groundvib stats`.
#[derive(Debug, Args)]
pub struct StatsArgs {
    /// The model: parameters and, optionally, the railway.
    #[command(flatten)]
    pub model: ModelArgs,
    /// Which ground motion [default: the parameter file's view, else acceleration].
    #[arg(long, value_enum)]
    pub quantity: Option<QuantityArg>,
    /// A vehicle mix file, as for `psd --mix`: the statistics are of the streams' total (their
    /// moments add). A parameter file's `view.mix` is used the same way; give one of them.
    #[arg(long, value_name = "FILE.json", conflicts_with = "railway")]
    pub mix: Option<PathBuf>,
    /// The band [default: 0.5 to 100 Hz].
    #[command(flatten)]
    pub band: BandArgs,
    /// Duration over which the expected maximum is taken, s.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 60.0,
        allow_negative_numbers = true
    )]
    pub duration: f64,
    /// A level (in the quantity's unit) whose probability of being exceeded at least once in
    /// the duration is given as `exceedance_probability`.
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    pub level: Option<f64>,
}

/// Options of `groundvib synth`.
#[derive(Debug, Args)]
pub struct SynthArgs {
    /// Parameters.
    #[command(flatten)]
    pub params: ParamArgs,
    /// Which ground motion [default: the parameter file's view, else acceleration].
    #[arg(long, value_enum)]
    pub quantity: Option<QuantityArg>,
    /// Sample rate, Hz.
    #[arg(long, value_name = "HZ", default_value_t = 200.0)]
    pub sample_rate: f64,
    /// Duration, s (rounded to an even number of samples).
    #[arg(long, value_name = "S", default_value_t = 60.0)]
    pub duration: f64,
    /// Seed of the random amplitudes (the same seed gives the same record everywhere).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = SynthFormat::Csv)]
    pub format: SynthFormat,
    /// Output file (required for WAV; CSV goes to stdout without it).
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// `--format` of `synth`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SynthFormat {
    /// `time_s,VALUE` rows.
    Csv,
    /// Mono 32-bit float WAV, normalised to −6 dBFS; a JSON line on stdout gives the scale
    /// (`full_scale`: the quantity's value of a sample 1.0).
    Wav,
}

/// Where the parameters come from.
#[derive(Debug, Args)]
pub struct ParamArgs {
    /// JSON parameter file: one flat object of canonical keys (missing keys take the
    /// defaults), and optionally the page's `view` (its mode, railway, vehicle mix, quantity,
    /// convention, axles per vehicle and simulation settings are used or refused; see the
    /// guide).
    #[arg(long, value_name = "FILE.json")]
    pub params: Option<PathBuf>,
    /// ISO 8608 road class A..H: sets `s_y0` to the class mean, `n` = 2 and `gamma0` = 1
    /// (after the file, before `--set`).
    #[arg(long, value_name = "A..H")]
    pub road_class: Option<String>,
    /// A named preset (vehicle or soil, see `groundvib presets`), e.g. `--preset coach
    /// --preset soft-clay`: sets its keys after the file and road class, before `--set`
    /// (repeatable, in order).
    #[arg(long, value_name = "NAME")]
    pub preset: Vec<String>,
    /// Set one parameter, e.g. `--set v=25`; applied after the file, in order (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Speed in km/h (sets `v` = V/3.6 m/s, after `--set`; not with `--set v=…`).
    #[arg(long, value_name = "V", allow_negative_numbers = true)]
    pub speed_kmh: Option<f64>,
    /// Traffic flow, vehicles per hour: sets the mean axle spacing `u0 = v·3600/(flow·axles)`
    /// from the speed (after `--set` and `--speed-kmh`; not with `--set u0=…`).
    #[arg(long, value_name = "VEH_PER_HOUR", allow_negative_numbers = true)]
    pub flow: Option<f64>,
    /// Axles per vehicle for `--flow` [default: the parameter file's `view.traffic.axles`,
    /// else 2].
    #[arg(
        long,
        value_name = "K",
        requires = "flow",
        allow_negative_numbers = true
    )]
    pub axles: Option<f64>,
}

/// The model a command assesses: the parameters and, optionally, the railway.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// Parameters.
    #[command(flatten)]
    pub params: ParamArgs,
    /// Railway mode, as for `psd --railway`.
    #[arg(long, value_name = "KEY=VALUE,...", num_args = 0..=1, default_missing_value = "")]
    pub railway: Option<String>,
}

/// What [`ModelArgs::build`] gives: everything a command needs of the model.
struct Built {
    params: Params,
    /// The railway as configured (railway mode).
    config: Option<RailwayConfig>,
    /// The railway validated with the parameters.
    railway: Option<Railway>,
    /// The model of one stream (or the railway).
    model: Model,
    /// The vehicle mix (`--mix`, or the file's `view.mix`), when there is one: the commands
    /// that take one compute with it instead of `model`.
    mix: Option<Mix>,
    /// The parameter file, when one was given.
    file: Option<ParamsFile>,
    /// The validity notes that apply (of the mix, when there is one).
    warnings: Vec<String>,
}

impl ModelArgs {
    /// The parameters, the railway (`--railway`, or a parameter file's view), the vehicle mix
    /// (`mix`: the command's `--mix`, or the file's `view.mix`), the model and its validity
    /// notes.
    ///
    /// # Errors
    /// [`Failure::Input`] naming the bad option, file or field; a mix together with a
    /// railway.
    fn build(&self, mix: Option<&Path>) -> Result<Built, Failure> {
        let Assembled { params, file } = assemble(&self.params)?;
        let mix_in = mix_input(mix, file.as_ref(), &self.params)?;
        let choice = railway_choice(file.as_ref(), self.railway.as_ref())?;
        if let (Some(m), Some(_)) = (&mix_in, &choice) {
            return Err(Failure::Input(format!(
                "--railway: {} is a mix of road vehicles, not with a railway: give one",
                m.named
            )));
        }
        let (config, railway) = match choice {
            Some((c, source)) => {
                let r = c
                    .build(&params)
                    .map_err(|e| Failure::Input(format!("{source}: {e}")))?;
                (Some(c), Some(r))
            }
            None => (None, None),
        };
        let (model, mut warnings) = model_for(&params, config.as_ref())?;
        let mix = match mix_in {
            Some(m) => {
                let mix = m.build(&params)?;
                warnings = mix_warnings(&params, &mix);
                Some(mix)
            }
            None => None,
        };
        Ok(Built {
            params,
            config,
            railway,
            model,
            mix,
            file,
            warnings,
        })
    }

    /// [`ModelArgs::build`] for a command that computes one traffic stream (`command`, e.g.
    /// "`groundvib solve`"): a parameter file with a vehicle mix is refused, naming
    /// `view.mix`.
    ///
    /// # Errors
    /// As [`ModelArgs::build`]; [`Failure::Input`] naming `view.mix`.
    fn build_one_stream(&self, command: &str) -> Result<Built, Failure> {
        let built = self.build(None)?;
        if let Some(f) = &built.file {
            f.refuse_mix(command)?;
        }
        Ok(built)
    }
}

/// A frequency band, `--fmin` and `--fmax`, whose defaults are the command's.
#[derive(Debug, Args)]
pub struct BandArgs {
    /// Lowest frequency, Hz.
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    pub fmin: Option<f64>,
    /// Highest frequency, Hz.
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    pub fmax: Option<f64>,
}

impl BandArgs {
    /// The band, with `default` for what is not given.
    fn or(&self, default: (f64, f64)) -> (f64, f64) {
        (
            self.fmin.unwrap_or(default.0),
            self.fmax.unwrap_or(default.1),
        )
    }
}

/// Options of `groundvib psd`.
#[derive(Debug, Args)]
pub struct PsdArgs {
    /// Parameters.
    #[command(flatten)]
    pub params: ParamArgs,
    /// Explicit frequencies in Hz, comma-separated (exclusive with --fmin/--fmax/--points).
    #[arg(
        long,
        value_name = "F1,F2,...",
        allow_hyphen_values = true,
        conflicts_with_all = ["fmin", "fmax", "points"]
    )]
    pub freqs: Option<String>,
    /// Lowest frequency of the log-spaced axis, Hz [default: 0.5].
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    pub fmin: Option<f64>,
    /// Highest frequency of the log-spaced axis, Hz [default: 100].
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    pub fmax: Option<f64>,
    /// Number of log-spaced points [default: 512].
    #[arg(long, value_name = "N")]
    pub points: Option<usize>,
    /// Which ground motion [default: the parameter file's view, else acceleration].
    #[arg(long, value_enum)]
    pub quantity: Option<QuantityArg>,
    /// Spectral convention: one-sided per Hz, or two-sided per rad/s [default: the parameter
    /// file's view, else one-sided-hz].
    #[arg(long, value_enum)]
    pub spectrum: Option<SpectrumArg>,
    /// How the half-space transform is evaluated (literal is about 1000 times slower)
    /// [default: closed-form].
    #[arg(long, value_enum)]
    pub method: Option<MethodArg>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
    /// Method (ii): prediction from a source spectrum table.
    #[command(flatten)]
    pub source: SourceArgs,
    /// Railway mode, configured as on the page: `--railway` alone takes the defaults (the
    /// Manchester coach in 8-car trains on FRA class 4, 10 trains an hour); `--railway
    /// track=german-high,cars=6,trains_per_hour=12` sets fields (track, cars, car_m,
    /// bogie_m, axle_m, trains_per_hour, wheelset_ratio). Every axle weighs `m1`; the headway
    /// is `v·3600/trains_per_hour`; the track spectrum replaces the road roughness.
    #[arg(
        long,
        value_name = "KEY=VALUE,...",
        num_args = 0..=1,
        default_missing_value = "",
        conflicts_with_all = ["method", "source_spectrum", "train"]
    )]
    pub railway: Option<String>,
    /// A parameter given as a range, `KEY=LO..HI` (uniform) or `KEY=LO..HI:log`
    /// (log-uniform), repeatable: the output is the percentile band of the PSD over
    /// `--samples` Latin-hypercube samples, columns `frequency_hz,p10,p50,p90,mean`.
    #[arg(long, value_name = "KEY=LO..HI[:log]", conflicts_with_all = ["mix", "method", "source_spectrum", "train"])]
    pub vary: Vec<String>,
    /// Samples of `--vary`.
    #[arg(long, value_name = "N", default_value_t = 200)]
    pub samples: usize,
    /// Seed of `--vary`'s Latin hypercube.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// A vehicle mix: a JSON file `{"streams": [{"preset": "car", "flow_per_hour": 1200,
    /// "axles": 2}, {"preset": "truck", "flow_per_hour": 80}]}` (each stream: an optional
    /// `label`, an optional vehicle `preset`, any vehicle keys m1, sigma_m1, w0, mu, omega1,
    /// omega2, xi1, xi2, its `flow_per_hour` and `axles`, default 2). The ground PSD is the
    /// sum of the streams'; the output adds one column (CSV) or array (JSON) per stream. A
    /// parameter file's `view.mix` (the page's mix) is used the same way; give one of them.
    #[arg(long, value_name = "FILE.json", conflicts_with_all = ["railway", "train", "source_spectrum", "method"])]
    pub mix: Option<PathBuf>,
    /// Trains instead of road traffic: `CARS:CAR_M:BOGIE_M:AXLE_M:AXLE_KG` (identical cars
    /// with two two-axle bogies; the axle mass spectrum of the train stream replaces eq. 9;
    /// the contact patch is `w0`).
    #[arg(long, value_name = "CARS:CAR_M:BOGIE_M:AXLE_M:AXLE_KG", conflicts_with_all = ["method", "source_spectrum"])]
    pub train: Option<String>,
    /// Mean headway of the trains (front to front), m [default: 10 train lengths].
    #[arg(long, value_name = "M", requires = "train")]
    pub headway: Option<f64>,
    /// Track irregularity in place of the road roughness (railway mode): `fra1`..`fra6`
    /// (US FRA classes, 6 best), `german-low`, `german-high`. Without it the road's eq. (7)
    /// stands in for the track.
    #[arg(long, value_name = "CLASS", requires = "train")]
    pub track: Option<String>,
    /// Wheelset mass over the body mass per axle, `m_w/m1`, with `--track` [default: the
    /// Manchester coach's 0.2266]; its inertia adds `m_w ÿ` to each axle's force.
    #[arg(
        long,
        value_name = "R",
        requires = "track",
        allow_negative_numbers = true
    )]
    pub wheelset_ratio: Option<f64>,
    /// Threads that share a log-spaced axis [default: every core]; the numbers are the same
    /// for any count (grids under 64 points run on one thread).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
}

/// `--quantity` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum QuantityArg {
    /// Vertical acceleration, PSD in (m/s^2)^2 per unit.
    Acceleration,
    /// Vertical velocity, PSD in (m/s)^2 per unit.
    Velocity,
    /// Vertical displacement, PSD in m^2 per unit.
    Displacement,
}

/// `--spectrum` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SpectrumArg {
    /// One-sided per Hz, `G(f) = 4π S(2πf)`.
    OneSidedHz,
    /// Two-sided per rad/s, `S(ω)`.
    TwoSidedRad,
}

/// `--method` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// Closed-form half-space transform (fast path).
    ClosedForm,
    /// Literal eq. (13) transformed numerically (check path).
    Literal,
}

/// `--format` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Header row, then `frequency_hz,psd` rows.
    Csv,
    /// One JSON object with the curve, its unit, the options and the warnings.
    Json,
}

impl QuantityArg {
    /// The engine's quantity.
    pub(crate) fn engine(self) -> Quantity {
        match self {
            Self::Acceleration => Quantity::Acceleration,
            Self::Velocity => Quantity::Velocity,
            Self::Displacement => Quantity::Displacement,
        }
    }
}

impl SpectrumArg {
    /// The engine's convention.
    pub(crate) fn engine(self) -> Convention {
        match self {
            Self::OneSidedHz => Convention::OneSidedHz,
            Self::TwoSidedRad => Convention::TwoSidedRad,
        }
    }
}

impl MethodArg {
    fn engine(self) -> Method {
        match self {
            Self::ClosedForm => Method::ClosedForm,
            Self::Literal => Method::Literal,
        }
    }
}

/// The name clap accepts for a value-enum value (used to echo the options in JSON output).
fn value_name(v: &impl ValueEnum) -> String {
    v.to_possible_value()
        .map(|p| p.get_name().to_owned())
        .unwrap_or_default()
}

/// A successful run: the whole of stdout, and warnings destined for stderr.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Output {
    /// Complete text for stdout.
    pub stdout: String,
    /// Warning messages (without the `warning: ` prefix) for stderr.
    pub warnings: Vec<String>,
}

/// Why a run produced no output.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Failure {
    /// `--help` or `--version`: the text to print on stdout; exit status 0.
    Info(String),
    /// Bad input of any kind: exit status 2.
    Input(String),
    /// Not the user's fault: exit status 1.
    Runtime(String),
}

impl Failure {
    /// The message (without the `error: ` prefix), or the help text for [`Failure::Info`].
    pub fn message(&self) -> &str {
        match self {
            Self::Info(s) | Self::Input(s) | Self::Runtime(s) => s,
        }
    }

    /// Process exit status.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Info(_) => 0,
            Self::Input(_) => 2,
            Self::Runtime(_) => 1,
        }
    }
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        Self::Input(e.to_string())
    }
}

/// Make `s` a single line: control characters (newlines included) are escaped.
pub fn one_line(s: &str) -> String {
    let s = s.trim_end();
    if s.chars().any(char::is_control) {
        s.chars()
            .map(|c| {
                if c.is_control() {
                    c.escape_default().to_string()
                } else {
                    c.to_string()
                }
            })
            .collect()
    } else {
        s.to_owned()
    }
}

/// Reduce clap's multi-line error to one line (without the leading `error: `): the first
/// paragraph (the error and its `[possible values: ...]` continuation), without usage and
/// `--help` hints.
fn clap_one_line(e: &clap::Error) -> String {
    let rendered = e.render().to_string();
    let text: Vec<&str> = rendered
        .lines()
        .map(str::trim)
        .skip_while(|l| l.is_empty())
        .take_while(|l| !l.is_empty())
        .collect();
    let joined = text.join(" ");
    let joined = joined
        .strip_prefix("error:")
        .map_or(joined.as_str(), str::trim_start);
    if joined.is_empty() {
        format!("invalid command line ({:?})", e.kind())
    } else {
        joined.to_owned()
    }
}

/// The message for a command line without a subcommand, listing the subcommands.
fn missing_subcommand() -> String {
    let cmd = Cli::command();
    let names: Vec<&str> = cmd
        .get_subcommands()
        .map(clap::Command::get_name)
        .filter(|n| *n != "help")
        .collect();
    format!(
        "missing subcommand: expected one of {} (see `groundvib --help`)",
        names.join(", ")
    )
}

/// Run the command line `args` (program name first) to completion, without printing.
///
/// # Errors
/// [`Failure::Input`] for any bad input, [`Failure::Info`] for `--help`/`--version`.
pub fn run<I, T>(args: I) -> Result<Output, Failure>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = Cli::try_parse_from(args).map_err(|e| match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => Failure::Info(e.render().to_string()),
        // Without a subcommand clap would print the whole help as the "error".
        ErrorKind::MissingSubcommand | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            Failure::Input(missing_subcommand())
        }
        _ => Failure::Input(clap_one_line(&e)),
    })?;
    match cli.command {
        Command::Psd(a) => psd(&a),
        Command::Defaults => defaults(),
        Command::Modes(a) => modes(&a),
        Command::Analyze(a) => measured::analyze(&a),
        Command::Fit(a) => measured::fit_cmd(&a),
        Command::Synth(a) => synth(&a),
        Command::Presets => presets_cmd(),
        Command::Stats(a) => stats_cmd(&a),
        Command::Bands(a) => bands_cmd(&a),
        Command::Solve(a) => solve_cmd(&a),
        Command::Report(a) => report_cmd(&a),
        Command::Simulate(a) => simulate_cmd(&a),
        Command::Sensitivity(a) => sensitivity_cmd(&a),
    }
}

/// The parameters of a command and the parameter file they were read from.
#[derive(Debug)]
pub struct Assembled {
    /// The parameters, validated.
    pub params: Params,
    /// The `--params` file (its view included), when one was given.
    pub file: Option<ParamsFile>,
}

/// Defaults, then the file, then each `--set`, validated once.
///
/// # Errors
/// [`Failure::Input`] naming the file, key, value or range that is wrong.
pub fn assemble(args: &ParamArgs) -> Result<Assembled, Failure> {
    let file = args.params.as_deref().map(ParamsFile::read).transpose()?;
    let mut raw = file.as_ref().map_or_else(RawParams::default, |f| f.raw);
    if let Some(c) = &args.road_class {
        let class = IsoClass::parse(c).ok_or_else(|| {
            Failure::Input(format!(
                "--road-class `{c}`: expected one of the ISO 8608 classes A, B, C, D, E, F, G, H"
            ))
        })?;
        raw.s_y0 = class.s_y0();
        raw.n = 2.0;
        raw.gamma0 = 1.0;
    }
    for name in &args.preset {
        presets::find(name)
            .map_err(|e| Failure::Input(format!("--preset: {e}")))?
            .apply(&mut raw);
    }
    for assignment in &args.set {
        if !assignment.contains('=') {
            return Err(Failure::Input(format!(
                "--set `{assignment}`: expected KEY=VALUE, e.g. --set v=25"
            )));
        }
        apply_assignment(&mut raw, assignment)
            .map_err(|e| Failure::Input(format!("--set: {e}")))?;
    }
    if let Some(kmh) = args.speed_kmh {
        if sets_key(args, "v") {
            return Err(Failure::Input(
                "--speed-kmh and --set v=… both set the speed: give one".into(),
            ));
        }
        let spec = params::spec("v")?;
        if !spec.accepts(kmh / 3.6) {
            return Err(Failure::Input(format!(
                "--speed-kmh {kmh}: gives the speed v = {} m/s, outside {} ({} km/h = {} m/s)",
                kmh / 3.6,
                spec.allowed,
                kmh,
                kmh / 3.6
            )));
        }
        raw.v = kmh / 3.6;
    }
    if let Some(flow) = args.flow {
        if sets_key(args, "u0") {
            return Err(Failure::Input(
                "--flow and --set u0=… both set the axle spacing: give one".into(),
            ));
        }
        let axles = axles_per_vehicle(args, file.as_ref());
        let u0 = traffic::axle_spacing_from_flow(raw.v, flow, axles)
            .map_err(|e| Failure::Input(format!("--flow: {e}")))?;
        let spec = params::spec("u0")?;
        if !spec.accepts(u0) {
            return Err(Failure::Input(format!(
                "--flow {flow} --axles {axles} at v = {} m/s gives the mean axle spacing u0 = {} m, outside {}",
                raw.v,
                groundvib_engine::format::sig4(u0),
                spec.allowed
            )));
        }
        raw.u0 = u0;
    }
    Ok(Assembled {
        params: Params::new(raw)?,
        file,
    })
}

/// Whether a `--set` of `args` sets `key`.
fn sets_key(args: &ParamArgs, key: &str) -> bool {
    args.set
        .iter()
        .any(|a| a.split('=').next().map(str::trim) == Some(key))
}

/// The axles per vehicle: `--axles`, else the file's `view.traffic.axles`, else 2.
fn axles_per_vehicle(args: &ParamArgs, file: Option<&ParamsFile>) -> f64 {
    args.axles
        .or_else(|| file.and_then(ParamsFile::axles))
        .unwrap_or(traffic::DEFAULT_AXLES_PER_VEHICLE)
}

/// [`assemble`] for a command of one road stream (`command`, e.g. "`groundvib fit`"): a file
/// in railway mode or with a vehicle mix is refused, naming the view's field.
///
/// # Errors
/// As [`assemble`]; [`Failure::Input`] naming `view.mix` or `view.mode`.
pub fn assemble_road(args: &ParamArgs, command: &str) -> Result<Params, Failure> {
    let a = assemble(args)?;
    if let Some(f) = &a.file {
        f.refuse_mix(command)?;
        f.refuse_rail(command)?;
    }
    Ok(a.params)
}

/// The quantity of a command: `--quantity`, else the parameter file's `view.quantity`, else
/// acceleration.
fn quantity_of(given: Option<QuantityArg>, file: Option<&ParamsFile>) -> QuantityArg {
    given
        .or_else(|| file.and_then(ParamsFile::quantity))
        .unwrap_or(QuantityArg::Acceleration)
}

/// The convention of a command: `--spectrum`, else the parameter file's `view.spectrum`, else
/// one-sided per Hz.
fn spectrum_of(given: Option<SpectrumArg>, file: Option<&ParamsFile>) -> SpectrumArg {
    given
        .or_else(|| file.and_then(ParamsFile::spectrum))
        .unwrap_or(SpectrumArg::OneSidedHz)
}

/// A vehicle mix as given, before it is built on the parameters: its streams and where they
/// came from (for messages).
struct MixInput {
    specs: Vec<StreamSpec>,
    /// `mix file `PATH`` or `params file `PATH`: view.mix` (the prefix of its errors).
    source: String,
    /// The mix in a sentence: `the mix file `PATH`` or `the params file `PATH`'s view.mix`.
    named: String,
}

/// The vehicle mix of a command: `--mix FILE` (`option`), or the parameter file's
/// `view.mix`, or none. A mix gives each stream its flow, so `--flow` and `--set u0=…`, which
/// set the one stream's axle spacing, are refused with it.
///
/// # Errors
/// [`Failure::Input`] for both a `--mix` and a view mix, a bad mix file, `--mix` with a file
/// in railway mode, and `--flow` or `--set u0=…` with a mix.
fn mix_input(
    option: Option<&Path>,
    file: Option<&ParamsFile>,
    args: &ParamArgs,
) -> Result<Option<MixInput>, Failure> {
    let view = file.and_then(|f| f.mix().map(|m| (f, m)));
    let input = match (option, view) {
        (Some(path), Some((f, _))) => {
            return Err(Failure::Input(format!(
                "--mix `{}` and the params file `{}`'s view.mix both give a vehicle mix: give one (remove `mix` from the file's view, or drop --mix)",
                path.display(),
                f.path.display()
            )))
        }
        (Some(path), None) => {
            if let Some(f) = file.filter(|f| f.railway().is_some()) {
                return Err(f.failure(format!(
                    "view.mode = \"rail\": --mix `{}` is a mix of road vehicles, not with the file's railway (set the view's mode to \"road\")",
                    path.display()
                )));
            }
            MixInput {
                specs: read_mix(path)?,
                source: format!("mix file `{}`", path.display()),
                named: format!("the mix file `{}`", path.display()),
            }
        }
        (None, Some((f, m))) => MixInput {
            specs: m.to_vec(),
            source: format!("params file `{}`: view.mix", f.path.display()),
            named: format!("the params file `{}`'s view.mix", f.path.display()),
        },
        (None, None) => return Ok(None),
    };
    if let Some(flow) = args.flow {
        return Err(Failure::Input(format!(
            "--flow {flow} sets the axle spacing of one stream, and {} is a vehicle mix whose streams have their own flows: give one",
            input.named
        )));
    }
    if sets_key(args, "u0") {
        return Err(Failure::Input(format!(
            "--set u0=… sets the axle spacing of one stream, and {} is a vehicle mix whose streams have their own flows (u0 = v·3600/(flow·axles) each): give one",
            input.named
        )));
    }
    Ok(Some(input))
}

impl MixInput {
    /// The mix on `params`.
    ///
    /// # Errors
    /// [`Failure::Input`] naming the source, the stream (counted from 1), the field and the
    /// engine's reason.
    fn build(&self, params: &Params) -> Result<Mix, Failure> {
        Mix::new(params, &self.specs).map_err(|e| {
            let text = match &e {
                // The engine's key `streams[i].key` (0-based) as people count: "stream i+1".
                Error::InvalidOption { key, message } => key
                    .strip_prefix("streams[")
                    .and_then(|k| k.split_once(']'))
                    .and_then(|(i, _)| i.parse::<usize>().ok())
                    .map_or_else(|| e.to_string(), |i| format!("stream {}: {message}", i + 1)),
                _ => e.to_string(),
            };
            Failure::Input(format!("{}: {text}", self.source))
        })
    }
}

/// The validity notes of a mix on `params`: those of the parameters, with the `a < u0` note
/// about the axles of all the streams together (`1/u0 = Σ 1/u0_i`).
fn mix_warnings(params: &Params, mix: &Mix) -> Vec<String> {
    let mut warnings: Vec<String> = params.warnings().iter().map(ToString::to_string).collect();
    warnings.retain(|w| !w.contains("u0"));
    let density: f64 = mix
        .streams()
        .iter()
        .map(|s| 1.0 / s.params.values().u0)
        .sum();
    let u0 = 1.0 / density;
    if params.values().a < u0 {
        warnings.push(format!(
            "{} (all streams together)",
            Warning::DistanceBelowSpacing {
                a: params.values().a,
                u0: (u0 * 1e3).round() / 1e3
            }
        ));
    }
    warnings
}

/// The frequency axis of `psd`: `--freqs`, or the log-spaced axis with defaults filled in.
///
/// # Errors
/// [`Failure::Input`] naming the bad frequency, bound or point count.
pub fn frequency_grid(a: &PsdArgs) -> Result<FrequencyGrid, Failure> {
    if let Some(list) = &a.freqs {
        let mut f = Vec::new();
        for item in list.split(',') {
            let item = item.trim();
            let x: f64 = item.parse().map_err(|_| {
                Failure::Input(format!("--freqs: `{item}` is not a number (in `{list}`)"))
            })?;
            f.push(x);
        }
        return Ok(FrequencyGrid::from_hz(f)?);
    }
    Ok(FrequencyGrid::log_spaced(
        a.fmin.unwrap_or(DEFAULT_FMIN_HZ),
        a.fmax.unwrap_or(DEFAULT_FMAX_HZ),
        a.points.unwrap_or(DEFAULT_POINTS),
    )?)
}

/// The railway configuration of `--railway`: the defaults, then each `KEY=VALUE`.
///
/// # Errors
/// [`Failure::Input`] naming the field, the value and the allowed range.
pub fn railway_config(settings: &str) -> Result<RailwayConfig, Failure> {
    let mut config = RailwayConfig::default();
    for item in settings.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        if !item.contains('=') {
            return Err(Failure::Input(format!(
                "--railway `{item}`: expected KEY=VALUE, e.g. --railway track=fra4,cars=8 (fields: {})",
                RailwayConfig::keys().join(", ")
            )));
        }
        config
            .assign(item)
            .map_err(|e| Failure::Input(format!("--railway: {e}")))?;
    }
    config
        .validate()
        .map_err(|e| Failure::Input(format!("--railway: {e}")))?;
    Ok(config)
}

/// The threads of `--threads`, else every core the system reports (one if it cannot tell).
///
/// # Errors
/// [`Failure::Input`] for `--threads 0`.
pub fn threads(a: &PsdArgs) -> Result<usize, Failure> {
    match a.threads {
        Some(0) => Err(Failure::Input(
            "--threads 0: at least one thread is needed".to_owned(),
        )),
        Some(n) => Ok(n),
        None => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
    }
}

/// A train or railway model's curve: the PSD at each of `--freqs` (lines and all), or on a
/// log axis the mean over each cell (so the lines keep their power).
fn line_curve(model: &Model, a: &PsdArgs, shown: Shown) -> Result<Curve, Failure> {
    let grid = frequency_grid(a)?;
    let (q, c) = (shown.quantity.engine(), shown.spectrum.engine());
    Ok(if a.freqs.is_some() {
        let psd = grid.hz().iter().map(|&f| model.psd_at(f, q, c)).collect();
        Curve {
            frequency_hz: grid.hz().to_vec(),
            psd,
            unit: c.unit(q),
            quantity: q,
            convention: c,
            evaluations: vec![0; grid.hz().len()],
            converged: true,
            cell_averaged: false,
        }
    } else {
        model.curve_parallel(&grid, q, c, Method::ClosedForm, threads(a)?)
    })
}

/// The quantity and convention `psd` computes in (the options, else the file's view).
#[derive(Debug, Clone, Copy)]
struct Shown {
    quantity: QuantityArg,
    spectrum: SpectrumArg,
}

fn psd(a: &PsdArgs) -> Result<Output, Failure> {
    let Assembled { params, file } = assemble(&a.params)?;
    let file = file.as_ref();
    let shown = Shown {
        quantity: quantity_of(a.quantity, file),
        spectrum: spectrum_of(a.spectrum, file),
    };
    let mut warnings: Vec<String> = params.warnings().iter().map(ToString::to_string).collect();
    if let Some(mix) = mix_input(a.mix.as_deref(), file, &a.params)? {
        // `--mix` itself conflicts with these (clap); a file's view.mix is refused with them.
        let clash = [
            (
                !a.vary.is_empty(),
                "--vary (the percentile band is of one stream)",
            ),
            (a.train.is_some(), "--train"),
            (a.railway.is_some(), "--railway"),
            (a.source.source_spectrum.is_some(), "--source-spectrum"),
            (
                a.method.is_some(),
                "--method (a mix is computed in closed form)",
            ),
        ];
        if let Some((_, what)) = clash.iter().find(|(on, _)| *on) {
            return Err(Failure::Input(format!(
                "{what}: {} is a vehicle mix, which psd does not take with this option: give one",
                mix.named
            )));
        }
        return mix_psd(a, &params, &mix, shown);
    }
    if !a.vary.is_empty() {
        return vary_psd(a, &params, file, shown, warnings);
    }
    // `--train` is its own railway; otherwise `--railway`, or the railway of a file's view.
    let rail = if a.train.is_some() {
        None
    } else {
        railway_choice(file, a.railway.as_ref())?
    };
    if let (Some((_, source)), None) = (&rail, &a.railway) {
        // The file's railway mode: what the command line asks of the road is refused.
        let clash = [
            (
                a.source.source_spectrum.is_some(),
                "--source-spectrum (method (ii) is of a source spectrum, not of trains)",
            ),
            (
                a.method.is_some(),
                "--method (the railway's curve is computed in closed form)",
            ),
        ];
        if let Some((_, what)) = clash.iter().find(|(on, _)| *on) {
            return Err(Failure::Input(format!(
                "{what}: not with the railway of the {source} (view.mode = \"rail\"): set the view's mode to \"road\", or drop the option"
            )));
        }
    }
    let (curve, method) = if let Some((config, source)) = rail {
        let railway = config
            .build(&params)
            .map_err(|e| Failure::Input(format!("{source}: {e}")))?;
        let model = Model::railway(&params, &railway);
        warnings.retain(|w| !w.contains("u0"));
        warnings.push(format!(
            "railway: {}; trains of {} cars of {} m ({} m), {} an hour, one every {} m; wheelset ratio {}; the two-degree-of-freedom vehicle is the rail vehicle per axle (body on the secondary, bogie on the primary suspension)",
            config.track.label(),
            config.cars,
            config.car_m,
            config.train_length_m(),
            config.trains_per_hour,
            config.headway_m(params.values().v),
            config.wheelset_ratio
        ));
        (line_curve(&model, a, shown)?, "railway".to_owned())
    } else if let Some(spec) = &a.train {
        let stream = train_stream(spec, a.headway, params.values().w0)?;
        let summary = format!(
            "{} axles of {} kg over {} m at a mean headway of {} m",
            stream.train().axles().len(),
            stream.train().mass_kg() / stream.train().axles().len() as f64,
            stream.train().length_m(),
            stream.headway_m(),
        );
        let model = match &a.track {
            Some(name) => {
                let class = TrackClass::parse(name).ok_or_else(|| {
                    Failure::Input(format!(
                        "--track `{name}`: expected fra1, fra2, fra3, fra4, fra5, fra6, german-low or german-high"
                    ))
                })?;
                let ratio = a
                    .wheelset_ratio
                    .unwrap_or(presets::MANCHESTER.wheelset_ratio);
                let rail = train::Railway::new(class.spectrum(), stream, ratio)
                    .map_err(|e| Failure::Input(format!("--wheelset-ratio: {e}")))?;
                warnings.push(format!(
                    "railway: {summary}; track {}; wheelset ratio {ratio}; the two-degree-of-freedom vehicle is the rail vehicle per axle (body on the secondary, bogie on the primary suspension)",
                    class.label()
                ));
                Model::railway(&params, &rail)
            }
            None => {
                warnings.push(format!(
                    "trains: {summary}; the road roughness and the two-degree-of-freedom vehicle stand in for the rail irregularity and the rail vehicle (use --track for a track spectrum)"
                ));
                Model::new(&params).with_trains(stream)
            }
        };
        warnings.retain(|w| !w.contains("u0"));
        let curve = line_curve(&model, a, shown)?;
        let method = if a.track.is_some() {
            "railway"
        } else {
            "trains"
        };
        (curve, method.to_owned())
    } else if let Some(path) = &a.source.source_spectrum {
        // Method (ii), eq. (11).
        let (src, column) = measured::source_spectrum(&a.source, path, shown.spectrum.engine())?;
        let own_axis =
            a.freqs.is_none() && a.fmin.is_none() && a.fmax.is_none() && a.points.is_none();
        let grid = if own_axis {
            let f: Vec<f64> = src
                .frequency_hz()
                .iter()
                .copied()
                .filter(|f| (F_MIN_HZ..=F_MAX_HZ).contains(f))
                .collect();
            FrequencyGrid::from_hz(f)?
        } else {
            frequency_grid(a)?
        };
        let hs = HalfSpace::new(&params);
        let curve = src.curve(
            &hs,
            params.values().a,
            &grid,
            shown.quantity.engine(),
            shown.spectrum.engine(),
        )?;
        warnings.retain(|w| !w.contains("u0"));
        warnings.push(format!(
            "method (ii): `{}` column `{column}` as a {} spectrum, point-source eq. (13) at a = {} m",
            path.display(),
            match src.kind() {
                SourceKind::Force => "force".to_owned(),
                SourceKind::Response { distance_m, .. } => format!("response (measured at {distance_m} m)"),
            },
            params.values().a
        ));
        (curve, "source-spectrum".to_owned())
    } else {
        let grid = frequency_grid(a)?;
        let model = Model::new(&params);
        let method = a.method.unwrap_or(MethodArg::ClosedForm);
        let curve = model.curve_parallel(
            &grid,
            shown.quantity.engine(),
            shown.spectrum.engine(),
            method.engine(),
            threads(a)?,
        );
        (curve, value_name(&method))
    };
    match a.format {
        Format::Csv => Ok(Output {
            stdout: csv(&curve),
            warnings,
        }),
        Format::Json => Ok(Output {
            stdout: psd_json(&curve, shown, &method, &warnings),
            warnings: Vec::new(),
        }),
    }
}

/// Read a mix file: `{"streams": [...]}` with the keys of [`StreamSpec`].
///
/// # Errors
/// [`Failure::Input`] naming the file, the stream (1-based) and the key.
fn read_mix(path: &Path) -> Result<Vec<StreamSpec>, Failure> {
    let shown = path.display();
    let text = std::fs::read_to_string(path)
        .map_err(|e| Failure::Input(format!("cannot read mix file `{shown}`: {e}")))?;
    let value: Value = serde_json::from_str(&text)
        .map_err(|e| Failure::Input(format!("mix file `{shown}` is not valid JSON: {e}")))?;
    let bad = |what: String| Failure::Input(format!("mix file `{shown}`: {what}"));
    let Value::Object(top) = value else {
        return Err(bad(format!(
            "expected an object {{\"streams\": [...]}}, found {}",
            json_kind(&value)
        )));
    };
    for key in top.keys() {
        if key != "streams" {
            return Err(bad(format!("unknown key `{key}`; expected `streams`")));
        }
    }
    let Some(Value::Array(list)) = top.get("streams") else {
        return Err(bad("expected `streams`: an array of streams".into()));
    };
    let mut specs = Vec::with_capacity(list.len());
    for (i, item) in list.iter().enumerate() {
        let n = i + 1;
        let Value::Object(map) = item else {
            return Err(bad(format!(
                "stream {n} must be an object, found {}",
                json_kind(item)
            )));
        };
        let mut spec = StreamSpec {
            label: None,
            preset: None,
            values: Vec::new(),
            flow_per_hour: f64::NAN,
            axles: traffic::DEFAULT_AXLES_PER_VEHICLE,
        };
        let mut has_flow = false;
        for (key, v) in map {
            let number = || {
                v.as_f64()
                    .ok_or_else(|| bad(format!("stream {n}: `{key}` = {v} is not a number")))
            };
            match key.as_str() {
                "label" | "preset" => {
                    let text = v.as_str().ok_or_else(|| {
                        bad(format!("stream {n}: `{key}` = {v} is not a string"))
                    })?;
                    if key == "label" {
                        spec.label = Some(text.to_owned());
                    } else {
                        spec.preset = Some(text.to_owned());
                    }
                }
                "flow_per_hour" => {
                    spec.flow_per_hour = number()?;
                    has_flow = true;
                }
                "axles" => spec.axles = number()?,
                k if VEHICLE_KEYS.contains(&k) => spec.values.push((key.clone(), number()?)),
                _ => {
                    return Err(bad(format!(
                        "stream {n}: unknown key `{key}`; expected label, preset, flow_per_hour, axles or a vehicle key ({})",
                        VEHICLE_KEYS.join(", ")
                    )))
                }
            }
        }
        if !has_flow {
            return Err(bad(format!("stream {n}: `flow_per_hour` is missing")));
        }
        specs.push(spec);
    }
    Ok(specs)
}

/// `psd --mix` (or a parameter file's `view.mix`): the sum of the streams' PSDs, and each
/// stream's.
fn mix_psd(
    a: &PsdArgs,
    params: &Params,
    input: &MixInput,
    shown: Shown,
) -> Result<Output, Failure> {
    let mix = input.build(params)?;
    let grid = frequency_grid(a)?;
    let (total, parts) = mix.curves(
        &grid,
        shown.quantity.engine(),
        shown.spectrum.engine(),
        Method::ClosedForm,
    );
    let warnings = mix_warnings(params, &mix);
    let labels: Vec<&str> = mix.streams().iter().map(|s| s.label.as_str()).collect();
    match a.format {
        Format::Csv => {
            let mut s = String::new();
            let _ = write!(s, "frequency_hz,psd [{}]", total.unit);
            for l in &labels {
                let _ = write!(s, ",{} [{}]", csv_field(l), total.unit);
            }
            s.push('\n');
            for (i, f) in total.frequency_hz.iter().enumerate() {
                let _ = write!(s, "{f},{:e}", total.psd[i]);
                for p in &parts {
                    let _ = write!(s, ",{:e}", p.psd[i]);
                }
                s.push('\n');
            }
            Ok(Output {
                stdout: s,
                warnings,
            })
        }
        Format::Json => {
            let streams: Vec<Value> = labels
                .iter()
                .zip(&parts)
                .map(|(l, p)| {
                    object([
                        ("label", Value::from(*l)),
                        ("psd", Value::from(p.psd.clone())),
                    ])
                })
                .collect();
            let mut body = psd_json(&total, shown, "mix", &warnings);
            // The mix adds its streams after the documented fields.
            body.truncate(body.trim_end().len() - 1);
            let _ = write!(body, ",\"streams\":{}}}", Value::Array(streams));
            body.push('\n');
            Ok(Output {
                stdout: body,
                warnings: Vec::new(),
            })
        }
    }
}

/// `psd --vary`: the percentile band over Latin-hypercube samples.
fn vary_psd(
    a: &PsdArgs,
    params: &Params,
    file: Option<&ParamsFile>,
    shown: Shown,
    warnings: Vec<String>,
) -> Result<Output, Failure> {
    let varies: Vec<Vary> = a
        .vary
        .iter()
        .map(|t| Vary::parse(t).map_err(|e| Failure::Input(format!("--vary: {e}"))))
        .collect::<Result<_, _>>()?;
    let railway = match railway_choice(file, a.railway.as_ref())? {
        Some((c, source)) => Some(
            c.build(params)
                .map_err(|e| Failure::Input(format!("{source}: {e}")))?,
        ),
        None => None,
    };
    let grid = frequency_grid(a)?;
    let band = percentile_band(
        params,
        railway.as_ref(),
        &varies,
        a.samples,
        a.seed,
        &grid,
        shown.quantity.engine(),
        shown.spectrum.engine(),
        &[],
    )
    .map_err(|e| match e {
        Error::InvalidOption { key, message } if key == "samples" => {
            Failure::Input(format!("--samples: {message}"))
        }
        e => Failure::Input(format!("--vary: {e}")),
    })?;
    let u = &band.unit;
    match a.format {
        Format::Csv => {
            let mut s = format!("frequency_hz,p10 [{u}],p50 [{u}],p90 [{u}],mean [{u}]\n");
            for (f, p) in band.frequency_hz.iter().zip(&band.psd) {
                let _ = writeln!(s, "{f},{:e},{:e},{:e},{:e}", p.p10, p.p50, p.p90, p.mean);
            }
            Ok(Output {
                stdout: s,
                warnings,
            })
        }
        Format::Json => {
            let col = |g: fn(&Percentiles) -> f64| {
                Value::from(band.psd.iter().map(g).collect::<Vec<f64>>())
            };
            let out = object([
                ("frequency_hz", Value::from(band.frequency_hz.clone())),
                ("p10", col(|p| p.p10)),
                ("p50", col(|p| p.p50)),
                ("p90", col(|p| p.p90)),
                ("mean", col(|p| p.mean)),
                ("unit", Value::from(u.clone())),
                ("rms", json_value(&band.rms)?),
                ("vdb", json_value(&band.vdb)?),
                ("samples", Value::from(a.samples)),
                ("seed", Value::from(a.seed)),
                ("vary", json_value(&varies)?),
                ("warnings", Value::from(warnings)),
            ]);
            Ok(Output {
                stdout: format!("{out}\n"),
                warnings: Vec::new(),
            })
        }
    }
}

/// `groundvib sensitivity`: the elasticities, sorted by magnitude.
fn sensitivity_cmd(a: &SensitivityArgs) -> Result<Output, Failure> {
    let Built {
        params,
        railway,
        warnings,
        file,
        ..
    } = a.model.build_one_stream("`groundvib sensitivity`")?;
    let quantity = quantity_of(a.quantity, file.as_ref());
    let (lo, hi) = a.band.or((DEFAULT_FMIN_HZ, DEFAULT_FMAX_HZ));
    let e = elasticities(&params, railway.as_ref(), quantity.engine(), lo, hi)
        .map_err(|e| Failure::Input(format!("--fmin/--fmax: {e}")))?;
    // Written by hand: the keys in the order of the elasticities' magnitude.
    let body: Vec<String> = e
        .iter()
        .map(|(k, v)| format!("\"{k}\":{}", v.map_or(Value::Null, Value::from)))
        .collect();
    Ok(Output {
        stdout: format!(
            "{{\"elasticities\":{{{}}},\"band_hz\":[{},{}],\"quantity\":\"{}\"}}\n",
            body.join(","),
            Value::from(lo),
            Value::from(hi),
            value_name(&quantity)
        ),
        warnings,
    })
}

/// A CSV field, quoted when it holds a comma, a quote or a line end (RFC 4180).
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// CSV: header `frequency_hz,psd [UNIT]`, then one row per frequency. Frequencies are printed
/// with `{}` and PSD values with `{:e}`, both shortest round-trip (parsing back is exact).
pub fn csv(curve: &Curve) -> String {
    let mut s = String::with_capacity(32 * (curve.psd.len() + 1));
    let _ = writeln!(s, "frequency_hz,psd [{}]", curve.unit);
    for (f, p) in curve.frequency_hz.iter().zip(&curve.psd) {
        let _ = writeln!(s, "{f},{p:e}");
    }
    s
}

fn psd_json(curve: &Curve, shown: Shown, method: &str, warnings: &[String]) -> String {
    // Written field by field to keep the documented key order (serde_json's map is sorted).
    let fields = [
        ("frequency_hz", Value::from(curve.frequency_hz.clone())),
        ("psd", Value::from(curve.psd.clone())),
        ("unit", Value::from(curve.unit.clone())),
        ("quantity", Value::from(value_name(&shown.quantity))),
        ("spectrum", Value::from(value_name(&shown.spectrum))),
        ("method", Value::from(method)),
        ("warnings", Value::from(warnings.to_vec())),
    ];
    let body: Vec<String> = fields.iter().map(|(k, v)| format!("\"{k}\":{v}")).collect();
    format!("{{{}}}\n", body.join(","))
}

/// A JSON object from key/value pairs.
fn object<const N: usize>(pairs: [(&str, Value); N]) -> Value {
    Value::Object(pairs.into_iter().map(|(k, v)| (k.to_owned(), v)).collect())
}

/// `value` as a JSON value.
fn json_value(value: &impl serde::Serialize) -> Result<Value, Failure> {
    serde_json::to_value(value).map_err(|e| Failure::Runtime(format!("cannot format JSON: {e}")))
}

/// `value` as pretty JSON on stdout, with a final newline and no warnings.
fn pretty_json(value: &impl serde::Serialize) -> Result<Output, Failure> {
    let mut s = serde_json::to_string_pretty(value)
        .map_err(|e| Failure::Runtime(format!("cannot format JSON: {e}")))?;
    s.push('\n');
    Ok(Output {
        stdout: s,
        warnings: Vec::new(),
    })
}

fn presets_cmd() -> Result<Output, Failure> {
    let tracks: Vec<Value> = TrackClass::ALL
        .iter()
        .map(|c| {
            let s = c.spectrum();
            object([
                ("key", Value::from(c.key())),
                ("label", Value::from(c.label())),
                ("a_m2_rad_per_m", Value::from(s.a)),
                ("omega_c_rad_per_m", Value::from(s.omega_c)),
                ("omega_r_rad_per_m", Value::from(s.omega_r)),
            ])
        })
        .collect();
    let out = object([
        ("presets", json_value(&presets::all())?),
        ("rail_train", json_value(&presets::MANCHESTER)?),
        ("tracks", Value::Array(tracks)),
    ]);
    pretty_json(&out)
}

/// `groundvib stats`: the time statistics over the band, JSON with the documented keys in
/// order; the validity notes go to stderr.
fn stats_cmd(a: &StatsArgs) -> Result<Output, Failure> {
    let Built {
        model,
        mix,
        file,
        mut warnings,
        ..
    } = a.model.build(a.mix.as_deref())?;
    let (lo, hi) = a.band.or((DEFAULT_FMIN_HZ, DEFAULT_FMAX_HZ));
    let q = quantity_of(a.quantity, file.as_ref()).engine();
    // A mix: the total's moments, the sums of its streams' (as the page's time statistics).
    let moments = match &mix {
        Some(m) => m.moments(q, lo, hi),
        None => model.moments(q, lo, hi),
    }
    .map_err(|e| Failure::Input(format!("--fmin/--fmax: {e}")))?;
    let s = TimeStats::new(&moments, a.duration).map_err(|e| match e {
        Error::InvalidOption { message, .. } => Failure::Input(format!("--duration: {message}")),
        e => Failure::Input(format!("--fmin/--fmax: {e}")),
    })?;
    if !s.davenport_reliable() {
        warnings.push(format!(
            "only {} zero up-crossings are expected in {} s: Davenport's expected maximum is an asymptotic form, reliable from about 10",
            groundvib_engine::format::sig4(s.zero_upcrossing_rate_hz * s.duration_s),
            s.duration_s
        ));
    }
    let u = q.unit();
    let units = object([
        ("rms", Value::from(u)),
        ("m0", Value::from(format!("({u})^2"))),
        ("m1", Value::from(format!("({u})^2*rad/s"))),
        ("m2", Value::from(format!("({u})^2*(rad/s)^2"))),
        ("m4", Value::from(format!("({u})^2*(rad/s)^4"))),
        ("zero_upcrossing_rate_hz", Value::from("Hz")),
        ("maxima_rate_hz", Value::from("Hz")),
        ("irregularity_factor", Value::from("-")),
        ("bandwidth_vanmarcke", Value::from("-")),
        ("duration_s", Value::from("s")),
        ("expected_max", Value::from(u)),
        ("expected_max_sd", Value::from(u)),
        ("peak_factor", Value::from("-")),
        ("exceedance_probability", Value::from("-")),
    ]);
    let mut fields = vec![
        ("rms", Value::from(s.rms)),
        ("m0", Value::from(moments.m0)),
        ("m1", Value::from(moments.m1)),
        ("m2", Value::from(moments.m2)),
        ("m4", Value::from(moments.m4)),
        (
            "zero_upcrossing_rate_hz",
            Value::from(s.zero_upcrossing_rate_hz),
        ),
        ("maxima_rate_hz", Value::from(s.maxima_rate_hz)),
        ("irregularity_factor", Value::from(s.irregularity_factor)),
        ("bandwidth_vanmarcke", Value::from(s.bandwidth_vanmarcke)),
        ("duration_s", Value::from(s.duration_s)),
        ("expected_max", Value::from(s.expected_max)),
        ("expected_max_sd", Value::from(s.expected_max_sd)),
        ("peak_factor", Value::from(s.peak_factor)),
        ("units", units),
    ];
    if let Some(x) = a.level {
        let p = s.exceedance_probability(x).map_err(|e| match e {
            Error::InvalidOption { message, .. } => Failure::Input(format!("--level: {message}")),
            e => Failure::from(e),
        })?;
        fields.push(("exceedance_probability", Value::from(p)));
    }
    // Written field by field to keep the documented key order.
    let body: Vec<String> = fields.iter().map(|(k, v)| format!("\"{k}\":{v}")).collect();
    Ok(Output {
        stdout: format!("{{{}}}\n", body.join(",")),
        warnings,
    })
}

/// Default band of the criteria's assessment, Hz: the range over which the FTA and ISO curves
/// are defined.
const ASSESS_BAND_HZ: (f64, f64) = (1.0, 80.0);

/// The railway of a command: `--railway`, else the railway of a parameter file's view
/// (`"view": {"mode": "rail", "railway": {...}}`, as the page writes it), else none; with the
/// name of where it came from, for messages.
///
/// # Errors
/// [`Failure::Input`] naming the option and the bad field.
fn railway_choice(
    file: Option<&ParamsFile>,
    railway: Option<&String>,
) -> Result<Option<(RailwayConfig, String)>, Failure> {
    if let Some(settings) = railway {
        return Ok(Some((railway_config(settings)?, "--railway".to_owned())));
    }
    Ok(file.and_then(|f| {
        f.railway().map(|c| {
            (
                c,
                format!("params file `{}`: view.railway", f.path.display()),
            )
        })
    }))
}

/// The model of a parameter set, road or railway, with the validity notes that apply.
fn model_for(
    params: &Params,
    railway: Option<&RailwayConfig>,
) -> Result<(Model, Vec<String>), Failure> {
    let mut warnings: Vec<String> = params.warnings().iter().map(ToString::to_string).collect();
    let model = match railway {
        Some(config) => {
            let r = config
                .build(params)
                .map_err(|e| Failure::Input(format!("--railway: {e}")))?;
            warnings.retain(|w| !w.contains("u0"));
            Model::railway(params, &r)
        }
        None => Model::new(params),
    };
    Ok((model, warnings))
}

/// A criterion by id, or an error listing the known ids.
fn criterion(id: &str) -> Result<&'static Criterion, Failure> {
    Criterion::by_id(id).ok_or_else(|| {
        let known: Vec<&str> = CRITERIA.iter().map(|c| c.id).collect();
        Failure::Input(format!(
            "--criterion `{id}` is not known; expected one of {}",
            known.join(", ")
        ))
    })
}

/// `groundvib bands`: the one-third-octave velocity table and the criteria's verdicts.
fn bands_cmd(a: &BandsArgs) -> Result<Output, Failure> {
    let Built {
        model,
        mix,
        warnings,
        ..
    } = a.model.build(a.mix.as_deref())?;
    let criteria: Vec<&Criterion> = a
        .criterion
        .iter()
        .map(|id| criterion(id))
        .collect::<Result<_, _>>()?;
    let (lo, hi) = a.band.or(ASSESS_BAND_HZ);
    // A mix: the total's bands and overall level, from its independent streams' mean squares.
    let (bands, overall) = match &mix {
        Some(m) => (
            m.third_octave_rms(Quantity::Velocity, lo, hi),
            m.band_rms(Quantity::Velocity, lo, hi),
        ),
        None => (
            model_band_rms(&model, Quantity::Velocity, lo, hi),
            model.band_rms(Quantity::Velocity, lo, hi),
        ),
    };
    let band_error = |e: Error| Failure::Input(format!("--fmin/--fmax: {e}"));
    let (bands, overall) = (bands.map_err(band_error)?, overall.map_err(band_error)?);
    let verdicts: Vec<(&Criterion, Margin)> = criteria
        .iter()
        .map(|c| (*c, criterion_margin(c, &bands, overall)))
        .collect();
    let stdout = match a.format {
        Format::Json => {
            let rows: Vec<Value> = bands
                .iter()
                .map(|b| {
                    object([
                        ("center_hz", Value::from(b.band.nominal_hz)),
                        ("lo_hz", Value::from(b.band.lower_hz)),
                        ("hi_hz", Value::from(b.band.upper_hz)),
                        ("rms", Value::from(b.rms)),
                        (
                            "level_db_re_1nm_s",
                            Value::from(velocity_level_db(b.rms, V_REF_ISO_M_S)),
                        ),
                        ("vdb", Value::from(velocity_level_db(b.rms, V_REF_VDB_M_S))),
                    ])
                })
                .collect();
            let crit: Vec<Value> = verdicts
                .iter()
                .map(|(c, m)| {
                    object([
                        ("id", Value::from(c.id)),
                        (
                            "worst_band_hz",
                            m.worst_band_hz.map_or(Value::Null, Value::from),
                        ),
                        ("margin_db", json_number(m.margin_db)),
                        ("exceeded", Value::from(m.exceeded())),
                    ])
                })
                .collect();
            let mut s = object([
                ("bands", Value::Array(rows)),
                ("criteria", Value::Array(crit)),
            ])
            .to_string();
            s.push('\n');
            s
        }
        Format::Csv => {
            let mut s = String::from(
                "center_hz,lo_hz,hi_hz,rms [m/s],level_db_re_1nm_s [dB],vdb [VdB re 1 µin/s]\n",
            );
            for b in &bands {
                let _ = writeln!(
                    s,
                    "{},{},{},{:e},{},{}",
                    b.band.nominal_hz,
                    b.band.lower_hz,
                    b.band.upper_hz,
                    b.rms,
                    velocity_level_db(b.rms, V_REF_ISO_M_S),
                    velocity_level_db(b.rms, V_REF_VDB_M_S)
                );
            }
            for (c, m) in &verdicts {
                let _ = writeln!(
                    s,
                    "# criterion {}: margin {} dB{} ({})",
                    c.id,
                    m.margin_db,
                    m.worst_band_hz
                        .map_or(String::new(), |f| format!(" in the {f} Hz band")),
                    if m.exceeded() { "exceeded" } else { "met" }
                );
            }
            s
        }
    };
    Ok(Output { stdout, warnings })
}

/// `groundvib simulate`: the averaged periodogram of simulated realisations against the
/// model, at the resolved frequencies in `[--fmin, --fmax]`.
fn simulate_cmd(a: &SimulateArgs) -> Result<Output, Failure> {
    let Assembled { params, file } = assemble(&a.params)?;
    let file = file.as_ref();
    if let Some(f) = file {
        f.refuse_mix("`groundvib simulate` (the simulation is of one traffic stream)")?;
        f.refuse_rail("`groundvib simulate`")?;
    }
    // Each setting: the option, else the file's view.simulation, else the default; a bad
    // value is named by where it came from.
    let sim_view = file.and_then(ParamsFile::simulation).unwrap_or_default();
    let setting = |given: Option<f64>, view: Option<f64>, option: &str, field: &str, default| match (
        given, view,
    ) {
        (Some(x), _) => (x, option.to_owned()),
        (None, Some(x)) => (x, in_file(file, field)),
        (None, None) => (default, option.to_owned()),
    };
    let (length, length_name) =
        setting(a.length, sim_view.length_m, "--length", "length_m", 4096.0);
    let (fmax, fmax_name) = setting(a.fmax, sim_view.f_max_hz, "--fmax", "f_max_hz", 30.0);
    let (realisations, realisations_name) = match (a.realisations, sim_view.realisations) {
        (Some(n), _) => (n, "--realisations".to_owned()),
        (None, Some(n)) => (n, in_file(file, "realisations")),
        (None, None) => (64, "--realisations".to_owned()),
    };
    let sim = Simulation::new(&params, length, fmax).map_err(|e| match e {
        Error::InvalidOption { key, message } if key == "length_m" => {
            Failure::Input(format!("{length_name}: {message}"))
        }
        Error::InvalidOption { message, .. } => Failure::Input(format!("{fmax_name}: {message}")),
        e => Failure::from(e),
    })?;
    let seeds: Vec<u64> = (0..realisations as u64)
        .map(|i| realisation_seed(a.seed, i))
        .collect();
    let runs = sim
        .run(&seeds, |_| true)
        .map_err(|e| match e {
            Error::InvalidOption { message, .. } => {
                Failure::Input(format!("{realisations_name}: {message}"))
            }
            e => Failure::from(e),
        })?
        .unwrap_or_default();
    let (q, c) = (
        quantity_of(a.quantity, file).engine(),
        spectrum_of(a.spectrum, file).engine(),
    );
    let f = sim.frequencies_hz();
    let theory = sim.theory(q, c);
    let mut avg = vec![0.0; f.len()];
    for r in &runs {
        for (x, y) in avg.iter_mut().zip(sim.periodogram(r, q, c)) {
            *x += y / runs.len() as f64;
        }
    }
    let resolved = sim.resolved();
    let lowest = resolved
        .iter()
        .position(|&r| r)
        .map(|i| f[i])
        .ok_or_else(|| {
            Failure::Input(format!(
                "no frequency up to --fmax {fmax} Hz is resolved on a {length} m ring (the Rayleigh peaks need D ω² L / 2 v_R >= 2π): lengthen the ring with --length"
            ))
        })?;
    let fmin = a.fmin.unwrap_or(lowest);
    let keep: Vec<usize> = (0..f.len())
        .filter(|&i| resolved[i] && f[i] >= fmin)
        .collect();
    let mut warnings: Vec<String> = params.warnings().iter().map(ToString::to_string).collect();
    warnings.push(format!(
        "simulated on a {} m ring: frequencies every {} Hz; the ring's periodic images are damped out (α L >= 2π) from {} Hz, and only those frequencies are given",
        length,
        groundvib_engine::format::sig4(1.0 / sim.period_s()),
        groundvib_engine::format::sig4(lowest)
    ));
    if fmin < lowest {
        warnings.push(format!(
            "--fmin {fmin} Hz is below the lowest resolved frequency {} Hz",
            groundvib_engine::format::sig4(lowest)
        ));
    }
    let (lo, hi) = chi2_band(runs.len(), 0.95);
    let unit = c.unit(q);
    match a.format {
        Format::Csv => {
            let mut s = format!("frequency_hz,simulated [{unit}],theory [{unit}]\n");
            for &i in &keep {
                let _ = writeln!(s, "{},{:e},{:e}", f[i], avg[i], theory[i]);
            }
            Ok(Output {
                stdout: s,
                warnings,
            })
        }
        Format::Json => {
            let pick = |v: &[f64]| Value::from(keep.iter().map(|&i| v[i]).collect::<Vec<f64>>());
            let out = object([
                ("frequency_hz", pick(&f)),
                ("simulated", pick(&avg)),
                ("theory", pick(&theory)),
                ("band_95", Value::from(vec![lo, hi])),
                ("realisations", Value::from(runs.len())),
                ("length_m", Value::from(length)),
                ("unit", Value::from(unit)),
                ("warnings", Value::from(warnings)),
            ]);
            Ok(Output {
                stdout: format!("{out}\n"),
                warnings: Vec::new(),
            })
        }
    }
}

/// The name of the view's simulation setting `field` in messages: `params file `PATH`:
/// view.simulation.FIELD`.
fn in_file(file: Option<&ParamsFile>, field: &str) -> String {
    let path = file.map_or_else(String::new, |f| f.path.display().to_string());
    format!("params file `{path}`: view.simulation.{field}")
}

/// The criteria a report assesses when none are named: the page's defaults.
const REPORT_CRITERIA: [&str; 2] = ["iso-perception", "fta-cat1"];

/// `groundvib report`: the summary as Markdown or JSON.
fn report_cmd(a: &ReportArgs) -> Result<Output, Failure> {
    let Built {
        params,
        config,
        model,
        mix,
        ..
    } = a.model.build(a.mix.as_deref())?;
    let ids: Vec<&str> = if a.criterion.is_empty() {
        REPORT_CRITERIA.to_vec()
    } else {
        a.criterion.iter().map(String::as_str).collect()
    };
    let criteria: Vec<&Criterion> = ids
        .iter()
        .map(|id| criterion(id))
        .collect::<Result<_, _>>()?;
    let band = a.band.or(ASSESS_BAND_HZ);
    // A mix: the report of its total (as the page's summary).
    let report = match &mix {
        Some(m) => Report::build_mix(m, &params, &criteria, band, a.duration),
        None => Report::build(
            &model,
            &params,
            config.as_ref(),
            &criteria,
            band,
            a.duration,
        ),
    }
    .map_err(|e| match e {
        Error::InvalidOption { message, .. } => Failure::Input(format!("--duration: {message}")),
        e => Failure::Input(format!("--fmin/--fmax: {e}")),
    })?;
    match a.format {
        ReportFormat::Markdown => Ok(Output {
            stdout: report.to_markdown(),
            warnings: Vec::new(),
        }),
        ReportFormat::Json => pretty_json(&report),
    }
}

/// A number for JSON, `null` when it is not finite.
fn json_number(x: f64) -> Value {
    if x.is_finite() {
        Value::from(x)
    } else {
        Value::Null
    }
}

/// `groundvib solve`: where the criterion is just met.
fn solve_cmd(a: &SolveArgs) -> Result<Output, Failure> {
    if let Some(path) = &a.mix {
        return Err(Failure::Input(format!(
            "--mix `{}`: `groundvib solve` does not take a vehicle mix yet (the solver varies one traffic stream): solve for one stream, or assess the mix with bands or report",
            path.display()
        )));
    }
    let Built {
        params,
        railway,
        file,
        ..
    } = a
        .model
        .build_one_stream("`groundvib solve` (the solver varies one traffic stream)")?;
    let c = criterion(&a.criterion)?;
    let (variable, name, default) = match a.solve_for {
        SolveFor::V => (Variable::Speed, "v", (2.0, 80.0)),
        SolveFor::A => (Variable::Distance, "a", (1.0, 1000.0)),
        SolveFor::Flow => {
            if railway.is_some() {
                return Err(Failure::Input(
                    "--for flow counts road vehicles: not with --railway (vary trains_per_hour instead)".into(),
                ));
            }
            (
                Variable::Flow {
                    axles: axles_per_vehicle(&a.model.params, file.as_ref()),
                },
                "flow",
                (1.0, 20_000.0),
            )
        }
    };
    let bracket = (a.lo.unwrap_or(default.0), a.hi.unwrap_or(default.1));
    let band = a.band.or(ASSESS_BAND_HZ);
    let mut warnings: Vec<String> = Vec::new();
    match solve(&params, railway.as_ref(), c, variable, bracket, band) {
        Ok(s) => {
            if !s.monotone {
                warnings.push(format!(
                    "the margin of {} is not monotone in {name} over {}..{} {}: the crossing nearest the safe side is given",
                    c.id,
                    bracket.0,
                    bracket.1,
                    variable.unit()
                ));
            }
            let out = object([
                ("for", Value::from(name)),
                ("value", Value::from(s.value)),
                ("unit", Value::from(variable.unit())),
                ("criterion", Value::from(c.id)),
                ("margin_db", json_number(s.margin_db)),
                ("worst_band_hz", s.worst_band_hz.map_or(Value::Null, Value::from)),
                ("bracket", Value::from(vec![bracket.0, bracket.1])),
            ]);
            let order = ["for", "value", "unit", "criterion", "margin_db", "worst_band_hz", "bracket"];
            let body: Vec<String> = order
                .iter()
                .map(|k| format!("\"{k}\":{}", out[*k]))
                .collect();
            Ok(Output {
                stdout: format!("{{{}}}\n", body.join(",")),
                warnings,
            })
        }
        Err(Ok(u)) => Err(Failure::Input(format!(
            "{} is {} over the whole bracket {name} = {}..{} {}: no {} to report (widen it with --lo/--hi)",
            c.id,
            match u {
                Unsolved::MetEverywhere => "met",
                Unsolved::ExceededEverywhere => "exceeded",
            },
            bracket.0,
            bracket.1,
            variable.unit(),
            match a.solve_for {
                SolveFor::V => "largest speed",
                SolveFor::A => "smallest distance",
                SolveFor::Flow => "largest flow",
            }
        ))),
        Err(Err(e)) => Err(Failure::Input(format!("--lo/--hi: {e}"))),
    }
}

fn defaults() -> Result<Output, Failure> {
    pretty_json(&RawParams::default())
}

fn modes(a: &ParamArgs) -> Result<Output, Failure> {
    let Assembled { params, file } = assemble(a)?;
    if let Some(f) = &file {
        f.refuse_mix("`groundvib modes` (the modes are of the one vehicle of the parameters)")?;
    }
    let model = Model::new(&params);
    let m = model.modes();
    let damped: Vec<Value> = m
        .damped
        .iter()
        .map(|d| {
            object([
                ("natural_hz", Value::from(d.natural_hz())),
                ("natural_rad_s", Value::from(d.natural_rad_s)),
                ("damped_hz", Value::from(d.damped_rad_s / TAU)),
                ("damped_rad_s", Value::from(d.damped_rad_s)),
                ("damping_ratio", Value::from(d.damping_ratio)),
            ])
        })
        .collect();
    let v = object([
        ("undamped_hz", Value::from(m.undamped_hz.to_vec())),
        ("undamped_rad_s", Value::from(m.undamped_rad_s.to_vec())),
        ("damped", Value::from(damped)),
    ]);
    pretty_json(&v)
}

/// Largest record `synth` writes, samples.
const MAX_SYNTH_SAMPLES: f64 = 16_777_216.0;

fn synth(a: &SynthArgs) -> Result<Output, Failure> {
    let Assembled { params, file } = assemble(&a.params)?;
    if let Some(f) = &file {
        f.refuse_mix("`groundvib synth` (the record is of one traffic stream)")?;
        f.refuse_rail("`groundvib synth`")?;
    }
    let quantity_arg = quantity_of(a.quantity, file.as_ref());
    if !(a.sample_rate.is_finite() && a.sample_rate >= 1.0 && a.sample_rate <= 2.0 * F_MAX_HZ) {
        return Err(Failure::Input(format!(
            "--sample-rate {}: expected 1 ..= {} Hz",
            a.sample_rate,
            2.0 * F_MAX_HZ
        )));
    }
    let n = (a.duration * a.sample_rate / 2.0).round() * 2.0;
    if !(n.is_finite() && (16.0..=MAX_SYNTH_SAMPLES).contains(&n)) {
        return Err(Failure::Input(format!(
            "--duration {} s at {} Hz gives {n} samples; expected 16 ..= {MAX_SYNTH_SAMPLES}",
            a.duration, a.sample_rate
        )));
    }
    let n = n as usize;
    let fmax = (a.sample_rate / 2.0).min(F_MAX_HZ);
    let fmin = (a.sample_rate / n as f64).max(F_MIN_HZ).min(fmax / 2.0);
    let grid = FrequencyGrid::log_spaced(fmin, fmax, 400)?;
    let quantity = quantity_arg.engine();
    let curve =
        Model::new(&params).curve(&grid, quantity, Convention::OneSidedHz, Method::ClosedForm);
    let record = synthesis::from_curve(&curve, a.sample_rate, n, a.seed)?;
    let warnings: Vec<String> = params.warnings().iter().map(ToString::to_string).collect();
    match a.format {
        SynthFormat::Csv => {
            let mut s = String::with_capacity(28 * n);
            let _ = writeln!(
                s,
                "# groundvib synth: seed {}, {} Hz, {} samples; one-sided PSD = the model's {} PSD",
                a.seed,
                a.sample_rate,
                n,
                value_name(&quantity_arg)
            );
            let _ = writeln!(
                s,
                "time_s,{} [{}]",
                value_name(&quantity_arg),
                quantity.unit()
            );
            for (i, x) in record.samples().iter().enumerate() {
                let _ = writeln!(s, "{},{x:e}", i as f64 / a.sample_rate);
            }
            match &a.output {
                None => Ok(Output {
                    stdout: s,
                    warnings,
                }),
                Some(path) => {
                    std::fs::write(path, s).map_err(|e| {
                        Failure::Runtime(format!("cannot write `{}`: {e}", path.display()))
                    })?;
                    Ok(Output {
                        stdout: String::new(),
                        warnings,
                    })
                }
            }
        }
        SynthFormat::Wav => {
            let path = a.output.as_ref().ok_or_else(|| {
                Failure::Input("--format wav writes a binary file: give --output FILE.wav".into())
            })?;
            let (bytes, scale) = synthesis::to_wav(&record)?;
            std::fs::write(path, bytes)
                .map_err(|e| Failure::Runtime(format!("cannot write `{}`: {e}", path.display())))?;
            let summary = object([
                ("output", Value::from(path.display().to_string())),
                ("samples", Value::from(n)),
                ("sample_rate_hz", Value::from(a.sample_rate.round())),
                ("full_scale", Value::from(scale)),
                ("unit", Value::from(quantity.unit())),
            ]);
            Ok(Output {
                stdout: format!("{summary}\n"),
                warnings,
            })
        }
    }
}

/// The `--train` and `--headway` options as a validated train stream.
fn train_stream(spec: &str, headway: Option<f64>, w0: f64) -> Result<train::TrainStream, Failure> {
    let parts: Vec<&str> = spec.split(':').map(str::trim).collect();
    let bad = || {
        Failure::Input(format!(
            "--train `{spec}`: expected CARS:CAR_M:BOGIE_M:AXLE_M:AXLE_KG, e.g. 10:26.4:19:2.5:16000"
        ))
    };
    if parts.len() != 5 {
        return Err(bad());
    }
    let cars: usize = parts[0].parse().map_err(|_| bad())?;
    let mut x = [0.0f64; 4];
    for (v, t) in x.iter_mut().zip(&parts[1..]) {
        *v = t.parse().map_err(|_| bad())?;
    }
    let t = train::Train::uniform(cars, x[0], x[1], x[2], x[3], w0)
        .map_err(|e| Failure::Input(format!("--train `{spec}`: {e}")))?;
    let h = headway.unwrap_or(10.0 * t.length_m());
    train::TrainStream::new(t, h).map_err(|e| Failure::Input(format!("--headway: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stdout(args: &[&str]) -> String {
        match run(std::iter::once("groundvib").chain(args.iter().copied())) {
            Ok(out) => out.stdout,
            Err(e) => panic!("{args:?}: {}", e.message()),
        }
    }

    #[test]
    fn any_thread_count_gives_the_same_output() {
        let one = stdout(&["psd", "--points", "300", "--threads", "1"]);
        assert_eq!(one, stdout(&["psd", "--points", "300", "--threads", "3"]));
        assert_eq!(one, stdout(&["psd", "--points", "300"]));
        let rail = ["psd", "--railway", "", "--points", "200"];
        let one = stdout(&[&rail[..], &["--threads", "1"]].concat());
        assert_eq!(one, stdout(&[&rail[..], &["--threads", "2"]].concat()));
        match run(["groundvib", "psd", "--threads", "0"]) {
            Err(Failure::Input(m)) => assert!(m.contains("--threads"), "{m}"),
            _ => panic!("--threads 0 must be an input error"),
        }
    }
}
