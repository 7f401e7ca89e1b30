//! `groundvib`: command-line front end of the groundvib engine.
//!
//! Power spectral density of traffic-induced ground vibration beside a road, by random process
//! theory (Benčat 1993, after Hunt 1991). The subcommands are
//!
//! * `groundvib psd` — the ground PSD on a frequency axis, as CSV or JSON;
//! * `groundvib defaults` — the default (paper) parameters as a JSON parameter file;
//! * `groundvib modes` — the coupled natural frequencies and damped modes of the vehicle;
//! * `groundvib analyze` — site investigation of a record file (delays, velocities,
//!   attenuation, coherence, soil values, Welch PSDs);
//! * `groundvib fit` — least-squares `v_R`, `D` (and `K`) from spectra at several distances.
//!
//! `groundvib psd --source-spectrum FILE` predicts by the paper's method (ii), eq. (11).
//!
//! Exit status: 0 on success, 2 on any bad input (one `error: ` line on stderr, nothing on
//! stdout), 1 on a runtime failure that is not the user's. All parsing and computing is done
//! in [`cli`]; this file only prints and exits.

#![forbid(unsafe_code)]

mod cli;
mod measured;
mod params_file;

use std::io::{self, Write};
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    match cli::run(args) {
        Ok(out) => {
            let mut stderr = io::stderr().lock();
            for w in &out.warnings {
                // A closed stderr must not turn a successful run into a panic.
                let _ = writeln!(stderr, "warning: {}", cli::one_line(w));
            }
            drop(stderr);
            write_stdout(&out.stdout)
        }
        Err(cli::Failure::Info(text)) => {
            // --help / --version: printed as clap renders them, exit 0.
            match io::stdout().lock().write_all(text.as_bytes()) {
                Ok(()) | Err(_) => ExitCode::SUCCESS,
            }
        }
        Err(e) => {
            let _ = writeln!(io::stderr().lock(), "error: {}", cli::one_line(e.message()));
            ExitCode::from(e.exit_code())
        }
    }
}

/// Write the finished output; a closed pipe (`groundvib psd | head`) ends the run quietly.
fn write_stdout(text: &str) -> ExitCode {
    let mut stdout = io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            let _ = writeln!(io::stderr().lock(), "error: cannot write output: {e}");
            ExitCode::from(1)
        }
    }
}
