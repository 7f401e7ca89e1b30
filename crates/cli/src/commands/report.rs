//! `groundvib report`: a summary for a report (Markdown or JSON).

use groundvib_engine::assess::report::Report;
use groundvib_engine::Error;

use crate::args::{ReportArgs, ReportFormat};
use crate::output::{pretty_json, Failure, Output};
use crate::params::{self, Built, ASSESS_BAND_HZ};

/// `groundvib report`: the summary as Markdown or JSON.
///
/// # Errors
/// [`Failure::Input`] naming the bad option, file, criterion, band or duration.
pub fn run(a: &ReportArgs) -> Result<Output, Failure> {
    let Built {
        params,
        config,
        model,
        mix,
        file,
        warnings,
        ..
    } = params::model(&a.model, a.mix.as_deref())?;
    let criteria = params::criteria_of(&a.criteria, file.as_ref())?;
    let band = a.band.or(ASSESS_BAND_HZ);
    // A mix: the report of its total (as the page's summary).
    let report = match &mix {
        Some(m) => Report::build_mix(m, &params, &criteria, band, a.duration.duration),
        None => Report::build(
            &model,
            &params,
            config.as_ref(),
            &criteria,
            band,
            a.duration.duration,
        ),
    }
    .map_err(|e| match e {
        Error::InvalidOption { key, message } if key == "band" => {
            let p = params.values();
            Failure::Input(format!(
                "at a = {} m and damping = {} s {message}",
                groundvib_engine::format::shortest(p.a),
                groundvib_engine::format::shortest(p.damping)
            ))
        }
        Error::InvalidOption { message, .. } => Failure::Input(format!("--duration: {message}")),
        e @ Error::OverBudget { .. } => {
            Failure::Input(format!("--fmax: {}", crate::output::over_budget(&e)))
        }
        e => Failure::Input(format!("--fmin/--fmax: {e}")),
    })?;
    match a.format {
        ReportFormat::Markdown => Ok(Output {
            stdout: report.to_markdown(),
            warnings,
        }),
        ReportFormat::Json => pretty_json(&report),
    }
}
