//! Issue 26's reproducers: every valid input finishes or is refused at once (exit 2, one
//! line naming the option, the parameter and a value that fits), and nothing is allocated
//! before the check.

use std::time::{Duration, Instant};

use crate::common::{input_error, ok, run};

/// A refusal that comes at once (well under a second on any machine; 5 s leaves room for a
/// loaded one).
fn refused_at_once(args: &[&str], needles: &[&str]) {
    let t = Instant::now();
    input_error(args, needles);
    assert!(
        t.elapsed() < Duration::from_secs(5),
        "{args:?} took {:?}",
        t.elapsed()
    );
}

#[test]
fn simulate_refuses_what_would_not_fit_naming_the_driver() {
    refused_at_once(
        &["simulate", "--set", "v_r=1e-6"],
        &["work budget", "v_r = 1e-6", "would fit", "--budget"],
    );
    refused_at_once(
        &["simulate", "--set", "u0=1e-6"],
        &["work budget", "u0 = 1e-6", "u0 = ", "would fit"],
    );
    refused_at_once(
        &["simulate", "--realisations", "1", "--set", "u0=1e-3"],
        &["u0 = 0.001", "would fit"],
    );
    refused_at_once(
        &["simulate", "--realisations", "1000000000"],
        &["--realisations", "1000000000", "expected 1 to 4096"],
    );
    refused_at_once(
        &["simulate", "--realisations", "18446744073709551615"],
        &[
            "--realisations",
            "18446744073709551615",
            "expected 1 to 4096",
        ],
    );
    refused_at_once(
        &["simulate", "--realisations", "4096"],
        &["--realisations", "realisations = 4096", "would fit"],
    );
}

#[test]
fn the_value_said_to_fit_does_fit() {
    let out = run(&[
        "simulate",
        "--realisations",
        "4096",
        "--length",
        "512",
        "--budget",
        "0.01",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let n: String = stderr
        .split("; realisations = ")
        .nth(1)
        .and_then(|t| t.split(' ').next())
        .unwrap_or_else(|| panic!("{stderr}"))
        .to_owned();
    let (stdout, _) = ok(&[
        "simulate",
        "--realisations",
        &n,
        "--length",
        "256",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(v["realisations"].as_u64().unwrap().to_string(), n);
}

#[test]
fn the_budget_can_be_raised_knowingly_and_is_checked() {
    // Over the default budget, under ten times it: refused, then run.
    refused_at_once(
        &[
            "simulate",
            "--realisations",
            "200",
            "--length",
            "512",
            "--budget",
            "0.01",
        ],
        &["realisations = 200"],
    );
    let (stdout, _) = ok(&[
        "simulate",
        "--realisations",
        "2",
        "--length",
        "256",
        "--budget",
        "0.5",
    ]);
    assert!(stdout.lines().count() > 2);
    for bad in ["0", "-1", "nan", "1e9"] {
        refused_at_once(&["simulate", "--budget", bad], &["--budget"]);
    }
}

#[test]
fn a_percentile_band_is_capped_by_samples_times_points() {
    refused_at_once(
        &["psd", "--vary", "v=20..40", "--samples", "20000"],
        &["--samples", "samples = 20000", "samples = 1953 would fit"],
    );
    refused_at_once(
        &[
            "psd",
            "--vary",
            "v=20..40",
            "--samples",
            "2",
            "--points",
            "1000000",
        ],
        &["--points", "points = 1000000", "would fit"],
    );
    refused_at_once(
        &["psd", "--method", "literal", "--points", "100000"],
        &["--points", "points = 3333 would fit"],
    );
}

#[test]
fn threads_are_capped() {
    refused_at_once(
        &["psd", "--threads", "100000"],
        &["--threads 100000", "1 to 256"],
    );
    let (a, _) = ok(&["psd", "--points", "200", "--threads", "256"]);
    let (b, _) = ok(&["psd", "--points", "200", "--threads", "1"]);
    assert_eq!(a, b);
}

/// The tiniest damping used to take 28 s (bands) and 98 s (sensitivity): the quadrature spent
/// its whole cap on rounding noise at the Rayleigh peaks. Now well under 10 s, with finite
/// output.
#[test]
fn the_tiniest_damping_is_quick() {
    for args in [
        &["bands", "--set", "damping=1e-15", "--format", "json"][..],
        &["sensitivity", "--set", "damping=1e-15", "--format", "json"][..],
    ] {
        let t = Instant::now();
        let (stdout, _) = ok(args);
        assert!(
            t.elapsed() < Duration::from_secs(10),
            "{args:?} took {:?}",
            t.elapsed()
        );
        assert!(
            !stdout.contains("null") && !stdout.contains("inf") && !stdout.contains("NaN"),
            "{stdout}"
        );
    }
}

/// `--set KEY=VALUE` pairs of a comma-separated set.
fn sets(set: &str) -> Vec<String> {
    set.split(',')
        .flat_map(|kv| ["--set".to_owned(), kv.to_owned()])
        .collect()
}

/// "Nine random valid sets were still running at 90 s": the slowest of `examples/bandcost.rs`.
/// Seed 26's slowest (27 s before: its band rules chased eq. (6)'s rounding noise) finishes
/// with finite levels; seed 7's second (33 s before: real structure, 2e8 evaluations by 45 Hz)
/// is refused by the band meter in one line naming `--fmax` (here on a twentieth of the
/// budget, so that the refusal comes in a fraction of a second; at the default budget it
/// comes after about 10 s of one core, docs/performance.md).
#[test]
fn random_extreme_band_sets_finish_or_are_refused() {
    let noisy = sets(
        "v=1e6,u0=9.874252404981921e-1,sigma_m1=8.785817197920839e-3,w0=2.096830909352011e-2,\
         omega1=2.196690802403077e-3,omega2=1e-6,xi1=1e2,xi2=5.6409204179168834e-8,\
         s_y0=1.1358795369045898e-22,gamma0=1e9,n=2.753046089853372e0,v_r=1e9,\
         rho=1.6692868186344192e-11,k=1e3,damping=2.868756523826938e-7,a=1.4149293350090744e2",
    );
    let mut args: Vec<&str> = vec!["bands", "--format", "json"];
    args.extend(noisy.iter().map(String::as_str));
    let (stdout, _) = ok(&args);
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let bands = v["bands"].as_array().unwrap();
    assert_eq!(bands.len(), 20, "{stdout}");
    assert!(bands
        .iter()
        .all(|b| b["rms"].as_f64().is_some_and(f64::is_finite)));
    let sharp = sets(
        "v=1e6,u0=8.806027693519313e4,w0=1.990365740328476e-6,mu=7.67443294793045e-5,\
         omega1=2.1053396641253826e3,omega2=1.2045171179365674e1,xi2=4.4228031698717696e-9,\
         s_y0=7.768896741746802e1,gamma0=2.0204445835857555e-8,n=2.662875251021488e-9,\
         k=2.423978466768491e-3,a=1e-6",
    );
    let mut args: Vec<&str> = vec!["bands", "--budget", "0.05"];
    args.extend(sharp.iter().map(String::as_str));
    input_error(
        &args,
        &[
            "--fmax",
            "fmax = 80",
            "integrand evaluations",
            "a lower fmax takes less",
            "--budget",
        ],
    );
}
