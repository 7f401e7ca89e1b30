//! `groundvib modes`: the vehicle's coupled natural frequencies and damped modes as JSON.

use groundvib_engine::Model;
use serde_json::Value;

use crate::args::ParamArgs;
use crate::output::{object, pretty_json, Failure, Output};
use crate::params::{assemble, Assembled};

const TAU: f64 = core::f64::consts::TAU;

/// `groundvib modes`.
///
/// # Errors
/// [`Failure::Input`] for bad parameters or a parameter file with a vehicle mix.
pub fn run(a: &ParamArgs) -> Result<Output, Failure> {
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
