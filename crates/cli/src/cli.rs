//! Argument parsing, parameter assembly and output formatting of the `groundvib` command.
//!
//! Everything here is pure: [`run`] takes the arguments and returns either the complete text
//! for stdout (plus warnings for stderr) or a [`Failure`]. Nothing is printed from this module,
//! so a failure can never leave half an output on stdout.
//!
//! Parameters are assembled in one order: defaults (the paper's values), then the `--params`
//! file, then each `--set KEY=VALUE` in the order given; the result is validated once by
//! [`Params::new`].

use std::ffi::OsString;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::error::ErrorKind;
use clap::{Args, CommandFactory, Parser, Subcommand, ValueEnum};
use groundvib_engine::halfspace::HalfSpace;
use groundvib_engine::params::{self, apply_assignment};
use groundvib_engine::presets;
use groundvib_engine::railway::RailwayConfig;
use groundvib_engine::road::{IsoClass, TrackClass};
use groundvib_engine::source::SourceKind;
use groundvib_engine::spectrum::{F_MAX_HZ, F_MIN_HZ};
use groundvib_engine::synthesis;
use groundvib_engine::train;
use groundvib_engine::{
    Convention, Curve, Error, FrequencyGrid, Method, Model, Params, Quantity, RawParams,
};
use serde_json::Value;

use crate::measured::{self, AnalyzeArgs, FitArgs, SourceArgs};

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
}

/// Options of `groundvib synth`.
#[derive(Debug, Args)]
pub struct SynthArgs {
    /// Parameters.
    #[command(flatten)]
    pub params: ParamArgs,
    /// Which ground motion.
    #[arg(long, value_enum, default_value_t = QuantityArg::Acceleration)]
    pub quantity: QuantityArg,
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
    /// JSON parameter file: one flat object of canonical keys; missing keys take the defaults.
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
    /// Which ground motion.
    #[arg(long, value_enum, default_value_t = QuantityArg::Acceleration)]
    pub quantity: QuantityArg,
    /// Spectral convention: one-sided per Hz, or two-sided per rad/s.
    #[arg(long, value_enum, default_value_t = SpectrumArg::OneSidedHz)]
    pub spectrum: SpectrumArg,
    /// How the half-space transform is evaluated (literal is about 1000 times slower).
    #[arg(long, value_enum, default_value_t = MethodArg::ClosedForm)]
    pub method: MethodArg,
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
    }
}

/// Defaults, then the file, then each `--set`, validated once.
///
/// # Errors
/// [`Failure::Input`] naming the file, key, value or range that is wrong.
pub fn assemble_params(args: &ParamArgs) -> Result<Params, Failure> {
    let mut raw = match &args.params {
        Some(path) => read_params_file(path)?,
        None => RawParams::default(),
    };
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
    Ok(Params::new(raw)?)
}

/// Read a params file: one flat JSON object of canonical keys with numeric values.
///
/// Keys and values are checked one by one (rather than by serde alone) so that the message
/// names the unknown key or the non-numeric value, together with the file.
///
/// # Errors
/// [`Failure::Input`] for an unreadable file, invalid JSON, a non-object, an unknown key or a
/// non-numeric value.
pub fn read_params_file(path: &Path) -> Result<RawParams, Failure> {
    let shown = path.display();
    let text = std::fs::read_to_string(path)
        .map_err(|e| Failure::Input(format!("cannot read params file `{shown}`: {e}")))?;
    let value: Value = serde_json::from_str(&text)
        .map_err(|e| Failure::Input(format!("params file `{shown}` is not valid JSON: {e}")))?;
    let Value::Object(map) = value else {
        return Err(Failure::Input(format!(
            "params file `{shown}` must be one flat JSON object of parameter keys, found {}",
            json_kind(&value)
        )));
    };
    let mut raw = RawParams::default();
    for (key, v) in &map {
        params::spec(key).map_err(|e| Failure::Input(format!("params file `{shown}`: {e}")))?;
        let x = v.as_f64().ok_or_else(|| {
            let e = Error::NotANumber {
                key: key.clone(),
                text: v.to_string(),
            };
            Failure::Input(format!("params file `{shown}`: {e}"))
        })?;
        raw.set(key, x)
            .map_err(|e| Failure::Input(format!("params file `{shown}`: {e}")))?;
    }
    Ok(raw)
}

fn json_kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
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
fn line_curve(model: &Model, a: &PsdArgs) -> Result<Curve, Failure> {
    let grid = frequency_grid(a)?;
    let (q, c) = (a.quantity.engine(), a.spectrum.engine());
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

fn psd(a: &PsdArgs) -> Result<Output, Failure> {
    let params = assemble_params(&a.params)?;
    let mut warnings: Vec<String> = params.warnings().iter().map(ToString::to_string).collect();
    let (curve, method) = if let Some(settings) = &a.railway {
        let config = railway_config(settings)?;
        let railway = config
            .build(&params)
            .map_err(|e| Failure::Input(format!("--railway: {e}")))?;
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
        (line_curve(&model, a)?, "railway".to_owned())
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
        let curve = line_curve(&model, a)?;
        let method = if a.track.is_some() {
            "railway"
        } else {
            "trains"
        };
        (curve, method.to_owned())
    } else if let Some(path) = &a.source.source_spectrum {
        // Method (ii), eq. (11).
        let (src, column) = measured::source_spectrum(&a.source, path, a.spectrum.engine())?;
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
            a.quantity.engine(),
            a.spectrum.engine(),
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
        let curve = model.curve_parallel(
            &grid,
            a.quantity.engine(),
            a.spectrum.engine(),
            a.method.engine(),
            threads(a)?,
        );
        (curve, value_name(&a.method))
    };
    match a.format {
        Format::Csv => Ok(Output {
            stdout: csv(&curve),
            warnings,
        }),
        Format::Json => Ok(Output {
            stdout: psd_json(&curve, a, &method, &warnings),
            warnings: Vec::new(),
        }),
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

fn psd_json(curve: &Curve, a: &PsdArgs, method: &str, warnings: &[String]) -> String {
    // Written field by field to keep the documented key order (serde_json's map is sorted).
    let fields = [
        ("frequency_hz", Value::from(curve.frequency_hz.clone())),
        ("psd", Value::from(curve.psd.clone())),
        ("unit", Value::from(curve.unit.clone())),
        ("quantity", Value::from(value_name(&a.quantity))),
        ("spectrum", Value::from(value_name(&a.spectrum))),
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

fn defaults() -> Result<Output, Failure> {
    pretty_json(&RawParams::default())
}

fn modes(a: &ParamArgs) -> Result<Output, Failure> {
    let params = assemble_params(a)?;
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
    let params = assemble_params(&a.params)?;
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
    let quantity = a.quantity.engine();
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
                value_name(&a.quantity)
            );
            let _ = writeln!(
                s,
                "time_s,{} [{}]",
                value_name(&a.quantity),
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
