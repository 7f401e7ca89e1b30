//! `groundvib sensitivity`: the elasticity of the band RMS to every parameter (JSON).

use groundvib_engine::assess::uncertainty::elasticities;
use serde_json::Value;

use crate::args::SensitivityArgs;
use crate::output::{value_name, Failure, Output};
use crate::params::{self, quantity_of, Built, DEFAULT_FMAX_HZ, DEFAULT_FMIN_HZ};

/// `groundvib sensitivity`: the elasticities, sorted by magnitude.
///
/// # Errors
/// [`Failure::Input`] naming the bad option, file or band.
pub fn run(a: &SensitivityArgs) -> Result<Output, Failure> {
    let Built {
        params,
        railway,
        warnings,
        file,
        ..
    } = params::one_stream(&a.model, "`groundvib sensitivity`")?;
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
