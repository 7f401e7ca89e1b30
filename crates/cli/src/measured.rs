//! Measured data on the command line: `groundvib analyze` (site investigation of a record
//! file), `groundvib fit` (least-squares `v_R`, `D`, `K` from spectra at several distances) and
//! the method (ii) source spectrum of `groundvib psd --source-spectrum`.
//!
//! Files are read in chunks through the engine's streaming [`TableReader`], so a large record
//! file never has to be held twice in memory; every message names the file and, for a bad
//! cell, its line and column.

use std::fmt::Write as _;
use std::io::Read;
use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use groundvib_engine::analysis::{welch, WelchOptions, Window};
use groundvib_engine::fit::{fit, FitOptions, Spreading, Station};
use groundvib_engine::site::{analyze as analyze_site, SiteOptions, StationRecord, PAPER_F_RE};
use groundvib_engine::source::{SourceKind, SourceSpectrum};
use groundvib_engine::table::{SpectrumTable, Table, TableReader, TimeSeries};
use groundvib_engine::Convention;
use serde_json::Value;

use crate::cli::{assemble_road, Failure, Output, ParamArgs, QuantityArg, SpectrumArg};

/// Read size of one chunk, bytes.
const CHUNK: usize = 1 << 20;

/// Read and parse a table file in chunks.
///
/// # Errors
/// [`Failure::Input`] naming the file: unreadable, or a parse error with its line and column.
pub fn read_table(path: &Path) -> Result<Table, Failure> {
    let shown = path.display();
    let mut file = std::fs::File::open(path)
        .map_err(|e| Failure::Input(format!("cannot read `{shown}`: {e}")))?;
    let mut reader = TableReader::new();
    let mut buf = vec![0u8; CHUNK];
    loop {
        let n = match file.read(&mut buf) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(Failure::Input(format!("cannot read `{shown}`: {e}"))),
        };
        reader
            .push(&buf[..n])
            .map_err(|e| Failure::Input(format!("`{shown}`: {e}")))?;
    }
    reader
        .finish()
        .map_err(|e| Failure::Input(format!("`{shown}`: {e}")))
}

/// `COLUMN=METERS` pairs of `--distance`, checked against the file's columns.
fn distances(
    path: &Path,
    table: &Table,
    given: &[String],
) -> Result<Vec<(usize, String, f64)>, Failure> {
    let shown = path.display();
    let columns = table.headers()[1..].join(", ");
    if given.is_empty() {
        return Err(Failure::Input(format!(
            "give each station's distance from the road with --distance COLUMN=METERS (columns of `{shown}`: {columns})"
        )));
    }
    let mut out: Vec<(usize, String, f64)> = Vec::new();
    for item in given {
        let Some((name, value)) = item.rsplit_once('=') else {
            return Err(Failure::Input(format!(
                "--distance `{item}`: expected COLUMN=METERS, e.g. --distance a18m=18"
            )));
        };
        let name = name.trim();
        let idx = table.column_index(name).filter(|&i| i > 0).ok_or_else(|| {
            Failure::Input(format!(
                "--distance `{item}`: `{shown}` has no data column `{name}` (columns: {columns})"
            ))
        })?;
        let m: f64 = value.trim().parse().map_err(|_| {
            Failure::Input(format!(
                "--distance `{item}`: `{}` is not a number of meters",
                value.trim()
            ))
        })?;
        if !(m.is_finite() && m > 0.0) {
            return Err(Failure::Input(format!(
                "--distance `{item}`: distance {m} m must be finite and > 0"
            )));
        }
        if out.iter().any(|(i, _, _)| *i == idx) {
            return Err(Failure::Input(format!(
                "--distance: column `{name}` is given twice"
            )));
        }
        out.push((idx, name.to_owned(), m));
    }
    Ok(out)
}

/// `--window` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum WindowArg {
    /// Hann window (default).
    Hann,
    /// Rectangular window (no taper).
    Rectangular,
}

/// Welch settings shared by `analyze` and `fit --input records`.
#[derive(Debug, Args)]
pub struct WelchArgs {
    /// Welch segment length, samples [default: 1024, or the record length if shorter].
    #[arg(long, value_name = "N")]
    pub segment: Option<usize>,
    /// Overlap of consecutive segments as a fraction, 0 to 0.95.
    #[arg(
        long,
        value_name = "F",
        default_value_t = 0.5,
        allow_negative_numbers = true
    )]
    pub overlap: f64,
    /// Data window of the Welch segments.
    #[arg(long, value_enum, default_value_t = WindowArg::Hann)]
    pub window: WindowArg,
}

impl WelchArgs {
    fn options(&self) -> WelchOptions {
        WelchOptions {
            segment: self.segment,
            overlap: self.overlap,
            window: match self.window {
                WindowArg::Hann => Window::Hann,
                WindowArg::Rectangular => Window::Rectangular,
            },
        }
    }
}

/// `--format` of `analyze`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AnalyzeFormat {
    /// The full summary as one JSON object.
    Json,
    /// The Welch PSDs as a spectrum table (`frequency_hz,COLUMN,...`), readable by `fit` and
    /// `psd --source-spectrum`.
    Csv,
}

/// Options of `groundvib analyze`.
#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    /// Record file (CSV or whitespace text): header row, first column time in seconds
    /// (uniform), then one column per station.
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Distance of a station from the road, `COLUMN=METERS` (repeat for each station).
    #[arg(long = "distance", value_name = "COLUMN=METERS")]
    pub distance: Vec<String>,
    /// Welch settings.
    #[command(flatten)]
    pub welch: WelchArgs,
    /// Lower end of the band for the mean coherence and the dominant frequency, Hz.
    #[arg(long, value_name = "F", default_value_t = 1.0)]
    pub fmin: f64,
    /// Upper end of that band, Hz (clamped to the Nyquist frequency).
    #[arg(long, value_name = "F", default_value_t = 30.0)]
    pub fmax: f64,
    /// Largest delay searched between two stations, s [default: separation / 30 m/s].
    #[arg(long, value_name = "S")]
    pub max_lag: Option<f64>,
    /// Soil density for the shear modulus, kg/m^3.
    #[arg(long, value_name = "KG_M3", default_value_t = 1982.0)]
    pub rho: f64,
    /// `F_RE` of `G0 = v^2 rho F_RE` [default: the paper's 1.0695012; an elastic half-space has
    /// (v_S/v_R)^2 = 1.1332 at Poisson's ratio 0.38].
    #[arg(long, value_name = "F", default_value_t = PAPER_F_RE)]
    pub f_re: f64,
    /// Rayleigh wavelength for the loss factor, m [default: velocity / dominant frequency].
    #[arg(long, value_name = "M")]
    pub wavelength: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = AnalyzeFormat::Json)]
    pub format: AnalyzeFormat,
    /// Add each pair's curves to the JSON: the cross-correlation within the searched lags,
    /// and the coherence and |H1| (the ground's frequency response between the stations) on
    /// the Welch frequencies.
    #[arg(long)]
    pub curves: bool,
}

fn positive_opt(name: &str, x: f64) -> Result<(), Failure> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(Failure::Input(format!(
            "--{name} = {x} must be finite and > 0"
        )))
    }
}

fn time_series(path: &Path, table: &Table) -> Result<TimeSeries, Failure> {
    TimeSeries::from_table(table).map_err(|e| Failure::Input(format!("`{}`: {e}", path.display())))
}

/// Check the Welch segment against the record before the engine does, to name the file and
/// the data rows in the message.
fn check_segment(path: &Path, table: &Table, opts: &WelchOptions) -> Result<(), Failure> {
    let n = table.n_rows();
    if let Some(seg) = opts.segment {
        if seg > n {
            return Err(Failure::Input(format!(
                "--segment {seg}: `{}` has only {n} samples per station (lines {}..={}); choose a segment of at most {n}",
                path.display(),
                table.first_data_line(),
                table.line_of_row(n - 1).unwrap_or(0)
            )));
        }
    }
    Ok(())
}

/// `groundvib analyze`.
///
/// # Errors
/// [`Failure::Input`] for a bad file, distance or setting.
pub fn analyze(a: &AnalyzeArgs) -> Result<Output, Failure> {
    positive_opt("rho", a.rho)?;
    positive_opt("f-re", a.f_re)?;
    if let Some(l) = a.wavelength {
        positive_opt("wavelength", l)?;
    }
    if let Some(l) = a.max_lag {
        positive_opt("max-lag", l)?;
    }
    let table = read_table(&a.file)?;
    let ts = time_series(&a.file, &table)?;
    let dist = distances(&a.file, &table, &a.distance)?;
    let welch_opts = a.welch.options();
    check_segment(&a.file, &table, &welch_opts)?;
    let stations: Vec<StationRecord<'_>> = dist
        .iter()
        .map(|(i, name, m)| StationRecord {
            name: name.as_str(),
            distance_m: *m,
            record: &ts.channels[i - 1].record,
        })
        .collect();
    let opts = SiteOptions {
        welch: welch_opts,
        band_hz: (a.fmin, a.fmax),
        max_lag_s: a.max_lag,
        rho: a.rho,
        f_re: a.f_re,
        wavelength_m: a.wavelength,
    };
    let site = analyze_site(&stations, &opts)?;
    let mut warnings = site.warnings.clone();
    let unused: Vec<&str> = table.headers()[1..]
        .iter()
        .enumerate()
        .filter(|(k, _)| !dist.iter().any(|(i, _, _)| *i == k + 1))
        .map(|(_, h)| h.as_str())
        .collect();
    if !unused.is_empty() {
        warnings.push(format!(
            "columns without --distance are not analysed: {}",
            unused.join(", ")
        ));
    }
    match a.format {
        AnalyzeFormat::Csv => {
            let mut s = String::new();
            let _ = writeln!(
                s,
                "# groundvib analyze {}: Welch PSD, one-sided per Hz, (record unit)^2/Hz; segment {}, {} averages",
                a.file.display(),
                site.segment,
                site.averages
            );
            let names: Vec<&str> = site.channels.iter().map(|c| c.name.as_str()).collect();
            let _ = writeln!(s, "frequency_hz,{}", names.join(","));
            let f = &site.channels[0].frequency_hz;
            for (j, fj) in f.iter().enumerate() {
                let _ = write!(s, "{fj}");
                for c in &site.channels {
                    let _ = write!(s, ",{:e}", c.psd[j]);
                }
                s.push('\n');
            }
            Ok(Output {
                stdout: s,
                warnings,
            })
        }
        AnalyzeFormat::Json => {
            let channels: Vec<Value> = site
                .channels
                .iter()
                .map(|c| {
                    ordered([
                        ("name", Value::from(c.name.clone())),
                        ("distance_m", Value::from(c.distance_m)),
                        ("rms", Value::from(c.rms)),
                        ("psd", Value::from(c.psd.clone())),
                    ])
                })
                .collect();
            let pairs: Vec<Value> = site
                .pairs
                .iter()
                .map(|p| serde_json::to_value(p).unwrap_or(Value::Null))
                .collect();
            let mut body = Ordered(vec![
                ("file", Value::from(a.file.display().to_string())),
                ("sample_rate_hz", Value::from(site.sample_rate_hz)),
                ("samples", Value::from(site.samples)),
                ("segment", Value::from(site.segment)),
                ("averages", Value::from(site.averages)),
                ("overlap", Value::from(a.welch.overlap)),
                ("band_hz", Value::from(vec![a.fmin, a.fmax])),
                ("psd_unit", Value::from("(record unit)^2/Hz, one-sided")),
                (
                    "frequency_hz",
                    Value::from(site.channels[0].frequency_hz.clone()),
                ),
                ("channels", Value::from(channels)),
                ("pairs", Value::from(pairs)),
                ("warnings", Value::from(warnings)),
            ]);
            if a.curves {
                let curves: Vec<Value> = site
                    .curves
                    .iter()
                    .map(|c| serde_json::to_value(c).unwrap_or(Value::Null))
                    .collect();
                body.0.push(("curves", Value::from(curves)));
            }
            Ok(Output {
                stdout: format!("{body}\n"),
                warnings: Vec::new(),
            })
        }
    }
}

/// A JSON object that keeps the given key order in its text (the fields are written one by
/// one: `serde_json`'s map is sorted).
struct Ordered(Vec<(&'static str, Value)>);

impl std::fmt::Display for Ordered {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("{")?;
        for (i, (k, v)) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(",")?;
            }
            write!(f, "\"{k}\":{v}")?;
        }
        f.write_str("}")
    }
}

/// A nested JSON object (its keys come out sorted; only the top level keeps its order).
fn ordered<const N: usize>(pairs: [(&'static str, Value); N]) -> Value {
    Value::Object(pairs.into_iter().map(|(k, v)| (k.to_owned(), v)).collect())
}

/// `--input` of `fit`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum InputArg {
    /// A spectrum table: frequency in Hz, then one PSD column per station.
    Spectra,
    /// A record file: time in seconds, then one record per station (Welch PSDs are taken).
    Records,
}

/// `--spreading` of `fit`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SpreadingArg {
    /// A line of moving loads: eq. (6) with the traffic and vehicle of the parameters.
    Line,
    /// A point source, eq. (11) with eq. (13): independent of the traffic.
    Point,
}

/// Options of `groundvib fit`.
#[derive(Debug, Args)]
pub struct FitArgs {
    /// Spectrum table (or a record file with `--input records`).
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Distance of a station from the road, `COLUMN=METERS` (at least two, or one with
    /// `--absolute`).
    #[arg(long = "distance", value_name = "COLUMN=METERS")]
    pub distance: Vec<String>,
    /// What the file holds.
    #[arg(long, value_enum, default_value_t = InputArg::Spectra)]
    pub input: InputArg,
    /// Welch settings (with `--input records`).
    #[command(flatten)]
    pub welch: WelchArgs,
    /// Spreading model.
    #[arg(long, value_enum, default_value_t = SpreadingArg::Line)]
    pub spreading: SpreadingArg,
    /// Compare absolute levels with eq. (6) instead of ratios between stations (trusts the
    /// traffic parameters and the file's quantity and convention).
    #[arg(long)]
    pub absolute: bool,
    /// Parameters to vary, comma-separated, from v_r, damping, k (k only with --absolute).
    #[arg(long, value_name = "KEYS", default_value = "v_r,damping")]
    pub vary: String,
    /// Lower end of the fit band, Hz.
    #[arg(long, value_name = "F", default_value_t = 1.0)]
    pub fmin: f64,
    /// Upper end of the fit band, Hz.
    #[arg(long, value_name = "F", default_value_t = 30.0)]
    pub fmax: f64,
    /// Spectra are averaged into at most this many log-spaced bins.
    #[arg(long, value_name = "N", default_value_t = 48)]
    pub bins: usize,
    /// Quantity of the spectra (matters with --absolute).
    #[arg(long, value_enum, default_value_t = QuantityArg::Acceleration)]
    pub quantity: QuantityArg,
    /// Convention of the spectra (matters with --absolute; records' Welch PSDs are one-sided
    /// per Hz).
    #[arg(long, value_enum, default_value_t = SpectrumArg::OneSidedHz)]
    pub spectrum: SpectrumArg,
    /// Starting parameters (and, for line spreading, the traffic and vehicle).
    #[command(flatten)]
    pub params: ParamArgs,
}

/// `groundvib fit`.
///
/// # Errors
/// [`Failure::Input`] for a bad file, distance, option or an impossible fit.
pub fn fit_cmd(a: &FitArgs) -> Result<Output, Failure> {
    let base = assemble_road(&a.params, "`groundvib fit`")?;
    if a.bins == 0 {
        return Err(Failure::Input("--bins 0: expected at least 1".into()));
    }
    let table = read_table(&a.file)?;
    let dist = distances(&a.file, &table, &a.distance)?;
    let (frequency_hz, stations, convention) = match a.input {
        InputArg::Spectra => {
            let sp = SpectrumTable::from_table(&table).map_err(|e| {
                let first = table.headers()[0].to_ascii_lowercase();
                let hint = if first.starts_with('t') {
                    " (the first column looks like time: for a record file use --input records)"
                } else {
                    ""
                };
                Failure::Input(format!("`{}`: {e}{hint}", a.file.display()))
            })?;
            let st = dist
                .iter()
                .map(|(i, name, m)| Station {
                    name: name.clone(),
                    distance_m: *m,
                    psd: sp.columns[i - 1].1.clone(),
                })
                .collect();
            (sp.frequency_hz, st, a.spectrum.engine())
        }
        InputArg::Records => {
            let ts = time_series(&a.file, &table)?;
            let opts = a.welch.options();
            check_segment(&a.file, &table, &opts)?;
            let mut f = Vec::new();
            let mut st = Vec::new();
            for (i, name, m) in &dist {
                let s = welch(&ts.channels[i - 1].record, &opts)
                    .map_err(|e| Failure::Input(format!("station `{name}`: {e}")))?;
                f = s.frequency_hz;
                st.push(Station {
                    name: name.clone(),
                    distance_m: *m,
                    psd: s.psd,
                });
            }
            (f, st, Convention::OneSidedHz)
        }
    };
    let opts = FitOptions {
        spreading: match a.spreading {
            SpreadingArg::Line => Spreading::Line,
            SpreadingArg::Point => Spreading::Point,
        },
        absolute: a.absolute,
        vary: a
            .vary
            .split(',')
            .map(|s| s.trim().to_owned())
            .filter(|s| !s.is_empty())
            .collect(),
        quantity: a.quantity.engine(),
        convention,
        f_lo_hz: a.fmin,
        f_hi_hz: a.fmax,
        max_bins: a.bins,
    };
    let r = fit(&base, &frequency_hz, &stations, &opts)?;
    let mut fitted = base;
    for e in &r.estimates {
        fitted = fitted.with(e.key, e.value)?;
    }
    let body = Ordered(vec![
        (
            "estimates",
            serde_json::to_value(&r.estimates).unwrap_or(Value::Null),
        ),
        ("correlation", Value::from(r.correlation.clone())),
        ("rms_residual_db", Value::from(r.rms_residual_db)),
        ("bins", Value::from(r.bins)),
        ("residuals", Value::from(r.residuals)),
        ("iterations", Value::from(r.iterations)),
        ("converged", Value::from(r.converged)),
        (
            "spreading",
            Value::from(match a.spreading {
                SpreadingArg::Line => "line",
                SpreadingArg::Point => "point",
            }),
        ),
        ("absolute", Value::from(a.absolute)),
        (
            "params",
            serde_json::to_value(fitted.values()).unwrap_or(Value::Null),
        ),
        ("warnings", Value::from(r.warnings.clone())),
    ]);
    Ok(Output {
        stdout: format!("{body}\n"),
        warnings: Vec::new(),
    })
}

/// `--source-kind` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SourceKindArg {
    /// The table is the PSD of an equivalent point force at the road, N^2 per unit (eq. 11
    /// literally).
    Force,
    /// The table is a ground-response PSD measured at --source-distance, carried to `a` by
    /// the ratio of eq. (13).
    Response,
}

/// Method (ii) options of `groundvib psd`.
#[derive(Debug, Args)]
pub struct SourceArgs {
    /// Predict by method (ii), eq. (11): this spectrum table (frequency in Hz, PSD columns in
    /// the convention of --spectrum) times |H(a, ω)|^2.
    #[arg(long, value_name = "FILE.csv", conflicts_with = "method")]
    pub source_spectrum: Option<PathBuf>,
    /// Column of the source table [default: the first PSD column].
    #[arg(long, value_name = "NAME", requires = "source_spectrum")]
    pub source_column: Option<String>,
    /// What the source table holds.
    #[arg(long, value_enum, default_value_t = SourceKindArg::Force, requires = "source_spectrum")]
    pub source_kind: SourceKindArg,
    /// Distance at which a response table was measured, m (with --source-kind response).
    #[arg(long, value_name = "M", requires = "source_spectrum")]
    pub source_distance: Option<f64>,
    /// Quantity of a response table.
    #[arg(long, value_enum, default_value_t = QuantityArg::Acceleration, requires = "source_spectrum")]
    pub source_quantity: QuantityArg,
}

/// The method (ii) source spectrum of `psd`, read and validated.
///
/// # Errors
/// [`Failure::Input`] for a bad file, an unknown column or a missing reference distance.
pub fn source_spectrum(
    s: &SourceArgs,
    path: &Path,
    convention: Convention,
) -> Result<(SourceSpectrum, String), Failure> {
    let shown = path.display();
    let table = read_table(path)?;
    let sp =
        SpectrumTable::from_table(&table).map_err(|e| Failure::Input(format!("`{shown}`: {e}")))?;
    let names: Vec<&str> = sp.columns.iter().map(|(n, _)| n.as_str()).collect();
    let (name, column) = match &s.source_column {
        Some(c) => sp
            .columns
            .iter()
            .find(|(n, _)| n == c.trim())
            .ok_or_else(|| {
                Failure::Input(format!(
                    "--source-column `{c}`: `{shown}` has no PSD column of that name (columns: {})",
                    names.join(", ")
                ))
            })?,
        None => &sp.columns[0],
    };
    let kind = match s.source_kind {
        SourceKindArg::Force => {
            if s.source_distance.is_some() {
                return Err(Failure::Input(
                    "--source-distance applies to --source-kind response only".into(),
                ));
            }
            SourceKind::Force
        }
        SourceKindArg::Response => SourceKind::Response {
            distance_m: s.source_distance.ok_or_else(|| {
                Failure::Input(
                    "--source-kind response needs --source-distance METERS (where the table was measured)"
                        .into(),
                )
            })?,
            quantity: s.source_quantity.engine(),
        },
    };
    // Rows at 0 Hz (e.g. from a Welch estimate) cannot be interpolated log-log: dropped.
    let keep: Vec<usize> = (0..sp.frequency_hz.len())
        .filter(|&j| sp.frequency_hz[j] > 0.0)
        .collect();
    let f: Vec<f64> = keep.iter().map(|&j| sp.frequency_hz[j]).collect();
    let g: Vec<f64> = keep.iter().map(|&j| column[j]).collect();
    let src = SourceSpectrum::new(f, g, convention, kind)
        .map_err(|e| Failure::Input(format!("`{shown}`, column `{name}`: {e}")))?;
    Ok((src, name.clone()))
}
