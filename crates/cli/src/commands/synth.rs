//! `groundvib synth`: a seeded random ground record with the predicted PSD (CSV, or a WAV
//! file).

use std::fmt::Write as _;

use groundvib_engine::assess::synthesis;
use groundvib_engine::spectrum::{F_MAX_HZ, F_MIN_HZ};
use groundvib_engine::{Convention, FrequencyGrid, Method, Model};
use serde_json::Value;

use crate::args::{SynthArgs, SynthFormat};
use crate::output::{object, value_name, Failure, Output};
use crate::params::{assemble, quantity_of, Assembled};

/// Largest record `synth` writes, samples.
const MAX_SYNTH_SAMPLES: f64 = 16_777_216.0;

/// `groundvib synth`.
///
/// # Errors
/// [`Failure::Input`] for bad input; [`Failure::Runtime`] when the file cannot be written.
pub fn run(a: &SynthArgs) -> Result<Output, Failure> {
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
