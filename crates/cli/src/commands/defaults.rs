//! `groundvib defaults`: the default (paper) parameters as a JSON parameter file.

use groundvib_engine::RawParams;

use crate::output::{pretty_json, Failure, Output};

/// `groundvib defaults`.
///
/// # Errors
/// [`Failure::Runtime`] if the JSON cannot be formatted.
pub fn run() -> Result<Output, Failure> {
    pretty_json(&RawParams::default())
}
