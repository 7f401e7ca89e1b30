//! Measured data read from files, shared by `groundvib analyze`, `groundvib fit` and the
//! method (ii) source spectrum of `groundvib psd --source-spectrum`.
//!
//! Files are read in chunks through the engine's streaming [`TableReader`], so a large record
//! file never has to be held twice in memory; every message names the file and, for a bad
//! cell, its line and column.

use std::io::Read;
use std::path::Path;

use groundvib_engine::measured::analysis::WelchOptions;
use groundvib_engine::measured::source::{SourceKind, SourceSpectrum};
use groundvib_engine::measured::table::{SpectrumTable, Table, TableReader, TimeSeries};
use groundvib_engine::Convention;

use crate::args::{SourceArgs, SourceKindArg};
use crate::output::Failure;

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
pub fn distances(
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

/// `--NAME` must be finite and positive.
pub fn positive_opt(name: &str, x: f64) -> Result<(), Failure> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(Failure::Input(format!(
            "--{name} = {x} must be finite and > 0"
        )))
    }
}

/// The record file `path` as time series.
pub fn time_series(path: &Path, table: &Table) -> Result<TimeSeries, Failure> {
    TimeSeries::from_table(table).map_err(|e| Failure::Input(format!("`{}`: {e}", path.display())))
}

/// Check the Welch segment against the record before the engine does, to name the file and
/// the data rows in the message.
pub fn check_segment(path: &Path, table: &Table, opts: &WelchOptions) -> Result<(), Failure> {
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
