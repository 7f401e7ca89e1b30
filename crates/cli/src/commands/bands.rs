//! `groundvib bands`: one-third-octave band velocity levels and the criteria's verdicts.

use std::fmt::Write as _;

use groundvib_engine::assess::bands::{
    band_levels, level_why, margin_why, velocity_level_db, V_REF_ISO_M_S, V_REF_VDB_M_S,
};
use groundvib_engine::assess::criteria::Criterion;
use groundvib_engine::assess::solve::{criterion_margin, Margin};
use groundvib_engine::{Error, Quantity};
use serde_json::Value;

use crate::args::{BandsArgs, BandsFormat};
use crate::output::{csv_field, json_number, object, with_why, Failure, Output};
use crate::params::{self, Built, ASSESS_BAND_HZ};

/// `groundvib bands`: the one-third-octave velocity table and the criteria's verdicts.
///
/// # Errors
/// [`Failure::Input`] naming the bad option, file, criterion or band.
pub fn run(a: &BandsArgs) -> Result<Output, Failure> {
    let Built {
        model,
        mix,
        warnings,
        file,
        ..
    } = params::model(&a.model, a.mix.as_deref())?;
    let criteria = params::criteria_of(&a.criteria, file.as_ref())?;
    let (lo, hi) = a.band.or(ASSESS_BAND_HZ);
    // A mix: the total's bands and overall level, from its independent streams' mean squares.
    let models = match &mix {
        Some(m) => m.models(),
        None => vec![model],
    };
    let budget = a.model.params.work_budget()?;
    let (bands, overall) =
        band_levels(&models, Quantity::Velocity, lo, hi, &budget).map_err(|e| match e {
            Error::OverBudget { .. } => {
                Failure::Input(format!("--fmax: {}", crate::output::over_budget(&e)))
            }
            e => Failure::Input(format!("--fmin/--fmax: {e}")),
        })?;
    let verdicts: Vec<(&Criterion, Margin)> = criteria
        .iter()
        .map(|c| (*c, criterion_margin(c, &bands, overall)))
        .collect();
    let stdout = match a.format {
        BandsFormat::Json => {
            let rows: Vec<Value> = bands
                .iter()
                .map(|b| {
                    let mut row = object([
                        ("center_hz", Value::from(b.band.nominal_hz)),
                        ("lo_hz", Value::from(b.band.lower_hz)),
                        ("hi_hz", Value::from(b.band.upper_hz)),
                        ("rms", json_number(b.rms)),
                        (
                            "level_db_re_1nm_s",
                            json_number(velocity_level_db(b.rms, V_REF_ISO_M_S)),
                        ),
                        ("vdb", json_number(velocity_level_db(b.rms, V_REF_VDB_M_S))),
                    ]);
                    with_why(&mut row, level_why(b.rms));
                    row
                })
                .collect();
            let crit: Vec<Value> = verdicts
                .iter()
                .map(|(c, m)| {
                    let mut row = object([
                        ("id", Value::from(c.id)),
                        (
                            "worst_band_hz",
                            m.worst_band_hz.map_or(Value::Null, Value::from),
                        ),
                        ("margin_db", json_number(m.margin_db)),
                        ("exceeded", Value::from(m.exceeded())),
                    ]);
                    with_why(&mut row, margin_why(m.margin_db));
                    row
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
        BandsFormat::Csv => {
            let mut s = String::from(
                "center_hz,lo_hz,hi_hz,rms [m/s],level_db_re_1nm_s [dB],vdb [VdB re 1 µin/s],note\n",
            );
            for b in &bands {
                let why = level_why(b.rms);
                let level = |r: f64| {
                    if why.is_some() {
                        String::new()
                    } else {
                        format!("{}", velocity_level_db(b.rms, r))
                    }
                };
                let _ = writeln!(
                    s,
                    "{},{},{},{:e},{},{},{}",
                    b.band.nominal_hz,
                    b.band.lower_hz,
                    b.band.upper_hz,
                    b.rms,
                    level(V_REF_ISO_M_S),
                    level(V_REF_VDB_M_S),
                    csv_field(why.unwrap_or(""))
                );
            }
            for (c, m) in &verdicts {
                let margin = match margin_why(m.margin_db) {
                    Some(why) => format!("no finite margin: {why}"),
                    None => format!("margin {} dB", m.margin_db),
                };
                let _ = writeln!(
                    s,
                    "# criterion {}: {margin}{} ({})",
                    c.id,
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
