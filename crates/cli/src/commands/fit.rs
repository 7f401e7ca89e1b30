//! `groundvib fit`: least-squares `v_R`, `D` (and `K`) from spectra at several distances.

use groundvib_engine::measured::analysis::welch;
use groundvib_engine::measured::fit::{fit, FitOptions, Spreading, Station};
use groundvib_engine::measured::table::SpectrumTable;
use groundvib_engine::Convention;
use serde_json::Value;

use super::measured::{check_segment, distances, read_table, time_series};
use crate::args::{FitArgs, InputArg, SpreadingArg};
use crate::output::{Failure, Ordered, Output};
use crate::params::assemble_road;

/// `groundvib fit`.
///
/// # Errors
/// [`Failure::Input`] for a bad file, distance, option or an impossible fit.
pub fn run(a: &FitArgs) -> Result<Output, Failure> {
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
