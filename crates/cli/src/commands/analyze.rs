//! `groundvib analyze`: site investigation of a record file (RMS and Welch PSD per station;
//! delay, velocity, attenuation, coherence and soil values per pair of stations).

use std::fmt::Write as _;

use groundvib_engine::measured::site::{analyze as analyze_site, SiteOptions, StationRecord};
use serde_json::Value;

use super::measured::{check_segment, distances, positive_opt, read_table, time_series};
use crate::args::{AnalyzeArgs, AnalyzeFormat};
use crate::output::{object, Failure, Ordered, Output};

/// `groundvib analyze`.
///
/// # Errors
/// [`Failure::Input`] for a bad file, distance or setting.
pub fn run(a: &AnalyzeArgs) -> Result<Output, Failure> {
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
                    object([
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
