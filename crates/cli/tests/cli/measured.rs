//! Measured data (issue 4): `analyze` recovers the synthetic site's velocity and attenuation,
//! `fit` recovers `v_r` and damping, method (ii) is the source table times eq. (13), and bad
//! record files and requests name the line, column or option.

use groundvib_engine::Params;

use crate::common::{f64s, input_error, json, ok, psd_json, rel, TempFile, RECORDS, SPECTRA, TAU};

const STATIONS: [&str; 6] = [
    "--distance",
    "a10m=10",
    "--distance",
    "a30m=30",
    "--distance",
    "a70m=70",
];

#[test]
fn analyze_recovers_the_synthetic_site() {
    // Fixture truth (crates/engine/examples/make_fixtures.rs): v = 150 m/s, d = 0.02 1/m.
    let mut args = vec!["analyze", RECORDS];
    args.extend_from_slice(&STATIONS);
    let v = json(&args);
    assert_eq!(v["sample_rate_hz"].as_f64(), Some(200.0));
    assert_eq!(v["samples"].as_u64(), Some(16384));
    let f = f64s(&v["frequency_hz"]);
    assert_eq!(f.len(), 513);
    let ch = v["channels"].as_array().unwrap();
    assert_eq!(ch.len(), 3);
    for (c, (name, d)) in ch
        .iter()
        .zip([("a10m", 10.0), ("a30m", 30.0), ("a70m", 70.0)])
    {
        assert_eq!(c["name"], name);
        assert_eq!(c["distance_m"].as_f64(), Some(d));
        assert!(c["rms"].as_f64().unwrap() > 0.0);
        // Welch PSD integrates to the variance (one-sided per Hz).
        let g = f64s(&c["psd"]);
        let var: f64 = g.iter().sum::<f64>() * (f[1] - f[0]);
        assert!(rel(var.sqrt(), c["rms"].as_f64().unwrap()) < 0.02, "{var}");
    }
    let pairs = v["pairs"].as_array().unwrap();
    assert_eq!(pairs.len(), 2);
    for (p, (from, to)) in pairs.iter().zip([("a10m", "a30m"), ("a30m", "a70m")]) {
        assert_eq!(p["from"], from);
        assert_eq!(p["to"], to);
        let sep = p["separation_m"].as_f64().unwrap();
        assert!(rel(p["lag_s"].as_f64().unwrap(), sep / 150.0) < 0.01, "{p}");
        assert!(
            rel(p["velocity_m_s"].as_f64().unwrap(), 150.0) < 0.01,
            "{p}"
        );
        assert!(
            rel(p["attenuation_per_m"].as_f64().unwrap(), 0.02) < 0.05,
            "{p}"
        );
        assert!(p["coherence_mean"].as_f64().unwrap() > 0.99, "{p}");
        for k in [
            "shear_modulus_pa",
            "wavelength_m",
            "loss_factor",
            "damping_s",
        ] {
            assert!(p[k].as_f64().unwrap() > 0.0, "{k}: {p}");
        }
    }
    assert_eq!(v["warnings"].as_array().unwrap().len(), 0);
    assert!(v.get("curves").is_none());
    // With --curves: the correlation peaks at the reported lag; coherence and |H1| per bin.
    args.push("--curves");
    let v = json(&args);
    let c = &v["curves"][0];
    let (lag, corr) = (f64s(&c["lag_s"]), f64s(&c["correlation"]));
    let i = (0..corr.len())
        .max_by(|&i, &j| corr[i].total_cmp(&corr[j]))
        .unwrap();
    assert!((lag[i] - v["pairs"][0]["lag_s"].as_f64().unwrap()).abs() <= 1.0 / 200.0);
    assert_eq!(f64s(&c["coherence"]).len(), 513);
    let h1 = f64s(&c["h1_magnitude"]);
    // |H1| between 10 and 30 m is the synthetic gain (10/30)^½ e^{−0.02·20} at every frequency.
    let gain = (10.0f64 / 30.0).sqrt() * (-0.4f64).exp();
    let fq = f64s(&c["frequency_hz"]);
    for (fj, hj) in fq.iter().zip(&h1) {
        if (2.0..=30.0).contains(fj) {
            assert!(rel(*hj, gain) < 0.02, "{fj} Hz: |H1| {hj} vs {gain}");
        }
    }
}

#[test]
fn analyze_csv_feeds_fit_and_source_spectrum() {
    let mut args = vec!["analyze", RECORDS, "--format", "csv", "--segment", "512"];
    args.extend_from_slice(&STATIONS);
    let (csv, _) = ok(&args);
    let mut lines = csv.lines().filter(|l| !l.starts_with('#'));
    assert_eq!(lines.next(), Some("frequency_hz,a10m,a30m,a70m"));
    assert_eq!(lines.count(), 257);
    let file = TempFile::new("welch.csv", &csv);
    // The point-source fit of the synthetic stations (pure e^{-d r} r^{-1/2} decay, which is
    // not eq. 13) runs and reports; its numbers are not a truth test.
    let v = json(&[
        "fit",
        file.path(),
        "--distance",
        "a10m=10",
        "--distance",
        "a70m=70",
        "--spreading",
        "point",
        "--fmin",
        "2",
        "--fmax",
        "20",
    ]);
    assert_eq!(v["estimates"].as_array().unwrap().len(), 2);
    // Method (ii) with the 10 m Welch PSD as a response table: at a = 10 m it comes back.
    let (f, g) = psd_json(&[
        "--source-spectrum",
        file.path(),
        "--source-kind",
        "response",
        "--source-distance",
        "10",
        "--set",
        "a=10",
        "--fmin",
        "2",
        "--fmax",
        "20",
        "--points",
        "7",
    ]);
    let table: Vec<Vec<f64>> = csv
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('f'))
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    for (fi, gi) in f.iter().zip(&g) {
        let j = table.iter().position(|r| r[0] >= *fi).unwrap();
        let (lo, hi) = (
            table[j - 1][1].min(table[j][1]),
            table[j - 1][1].max(table[j][1]),
        );
        assert!(
            *gi >= lo * (1.0 - 1e-12) && *gi <= hi * (1.0 + 1e-12),
            "{fi} Hz: {gi} not in [{lo}, {hi}]"
        );
    }
}

#[test]
fn fit_recovers_v_r_and_damping_from_two_distances() {
    let v = json(&[
        "fit",
        SPECTRA,
        "--distance",
        "a18m=18",
        "--distance",
        "a118m=118",
        "--set",
        "v_r=250",
        "--set",
        "damping=0.003",
    ]);
    let est = v["estimates"].as_array().unwrap();
    assert_eq!(est[0]["key"], "v_r");
    assert_eq!(est[1]["key"], "damping");
    assert!(rel(est[0]["value"].as_f64().unwrap(), 180.38) < 1e-3, "{v}");
    assert!(
        rel(est[1]["value"].as_f64().unwrap(), 0.00146) < 1e-3,
        "{v}"
    );
    assert_eq!(v["converged"], true);
    assert_eq!(v["spreading"], "line");
    // The fitted parameter set is a params file for `psd`.
    let fitted = TempFile::new("fitted.json", &v["params"].to_string());
    let (_, g) = psd_json(&["--params", fitted.path(), "--freqs", "8.5"]);
    assert!(rel(g[0], 2.103836e-09) < 1e-3, "{g:?}");
}

#[test]
fn fit_from_records_runs_welch_first() {
    let v = json(&[
        "fit",
        RECORDS,
        "--input",
        "records",
        "--distance",
        "a10m=10",
        "--distance",
        "a70m=70",
        "--spreading",
        "point",
        "--vary",
        "damping",
        "--set",
        "v_r=150",
    ]);
    let est = v["estimates"].as_array().unwrap();
    assert_eq!(est.len(), 1);
    assert_eq!(est[0]["key"], "damping");
    assert!(est[0]["value"].as_f64().unwrap() > 0.0);
}

#[test]
fn method_ii_force_table_times_eq13() {
    // A flat force spectrum: the output is |H(a,ω)|² G_F ω⁴ for acceleration.
    let table = TempFile::new("force.csv", "frequency_hz,force\n1,2e6\n50,2e6\n");
    let (f, g) = psd_json(&[
        "--source-spectrum",
        table.path(),
        "--freqs",
        "2,5,10",
        "--set",
        "a=30",
    ]);
    let p = Params::paper().with("a", 30.0).unwrap();
    let hs = groundvib_engine::model::halfspace::HalfSpace::new(&p);
    for (fi, gi) in f.iter().zip(&g) {
        let w = TAU * fi;
        let want = hs.frf_literal(30.0, w).norm_sqr() * 2e6 * w.powi(4);
        assert!(rel(*gi, want) < 1e-12, "{fi}: {gi} vs {want}");
    }
    // Without an axis the table's own frequencies are used.
    let v = json(&["psd", "--format", "json", "--source-spectrum", table.path()]);
    assert_eq!(f64s(&v["frequency_hz"]), vec![1.0, 50.0]);
    assert_eq!(v["method"], "source-spectrum");
}

#[test]
fn bad_record_files_name_line_and_column() {
    let d = ["--distance", "b=5"];
    let cases: [(&str, &str, &[&str]); 6] = [
        (
            "text.csv",
            "t,b\n0,1\n0.1,x\n",
            &["line 3, column 2", "non-numeric"],
        ),
        (
            "step.csv",
            &records_text(20, Some(7)),
            &["line 9, column 1", "non-uniform time step"],
        ),
        ("empty.csv", "", &["empty file"]),
        ("fields.csv", "t,b\n0,1\n0.1\n", &["line 3", "fields"]),
        ("short.csv", &records_text(10, None), &["has 10 samples"]),
        ("nan.csv", "t,b\n0,nan\n", &["line 2, column 2", "finite"]),
    ];
    for (name, text, needles) in cases {
        let f = TempFile::new(name, text);
        let mut args = vec!["analyze", f.path()];
        args.extend_from_slice(&d);
        let mut n = needles.to_vec();
        n.push(f.path());
        input_error(&args, &n);
    }
    let f = TempFile::new("ok.csv", &records_text(40, None));
    input_error(
        &["analyze", f.path(), "--distance", "b=5", "--segment", "64"],
        &["--segment 64", "40 samples", "lines 2..=41"],
    );
    input_error(
        &["analyze", f.path()],
        &["--distance COLUMN=METERS", "columns of"],
    );
    input_error(
        &["analyze", f.path(), "--distance", "c=5"],
        &["no data column `c`", "columns: b"],
    );
    input_error(
        &["analyze", f.path(), "--distance", "t=5"],
        &["no data column `t`"],
    );
    input_error(
        &["analyze", f.path(), "--distance", "b"],
        &["expected COLUMN=METERS"],
    );
    input_error(
        &["analyze", f.path(), "--distance", "b=x"],
        &["not a number"],
    );
    input_error(
        &["analyze", f.path(), "--distance", "b=-3"],
        &["must be finite and > 0"],
    );
    input_error(
        &[
            "analyze",
            f.path(),
            "--distance",
            "b=3",
            "--overlap",
            "0.99",
        ],
        &["overlap"],
    );
    input_error(
        &["analyze", "/nonexistent/x.csv", "--distance", "b=3"],
        &["cannot read"],
    );
}

#[test]
fn bad_fit_and_source_requests() {
    input_error(&["fit", SPECTRA, "--distance", "a18m=18"], &["at least 2"]);
    input_error(
        &[
            "fit",
            SPECTRA,
            "--distance",
            "a18m=18",
            "--distance",
            "a118m=118",
            "--vary",
            "k",
        ],
        &["cancels"],
    );
    input_error(
        &[
            "fit",
            SPECTRA,
            "--distance",
            "a18m=18",
            "--distance",
            "a118m=118",
            "--vary",
            "rho",
        ],
        &["cannot vary `rho`"],
    );
    input_error(
        &[
            "fit",
            SPECTRA,
            "--distance",
            "a18m=18",
            "--distance",
            "a118m=118",
            "--bins",
            "0",
        ],
        &["--bins 0"],
    );
    input_error(
        &[
            "fit",
            RECORDS,
            "--distance",
            "a10m=10",
            "--distance",
            "a30m=30",
        ],
        &["negative PSD", "--input records"],
    );
    input_error(
        &["psd", "--source-spectrum", SPECTRA, "--source-column", "zz"],
        &["no PSD column", "a18m, a118m"],
    );
    input_error(
        &[
            "psd",
            "--source-spectrum",
            SPECTRA,
            "--source-kind",
            "response",
        ],
        &["--source-distance"],
    );
    input_error(
        &[
            "psd",
            "--source-spectrum",
            SPECTRA,
            "--source-distance",
            "3",
        ],
        &["response only"],
    );
    input_error(
        &["psd", "--source-spectrum", SPECTRA, "--method", "literal"],
        &["cannot be used with"],
    );
    input_error(
        &["psd", "--source-spectrum", SPECTRA, "--fmax", "40"],
        &["outside the source spectrum's range"],
    );
}

/// A uniform record file `t,b` of `n` rows at 10 Hz; with `Some(k)` row `k` has a late time.
fn records_text(n: usize, late: Option<usize>) -> String {
    let mut s = String::from("t,b\n");
    for i in 0..n {
        let t = if Some(i) == late {
            i as f64 * 0.1 + 0.05
        } else {
            i as f64 * 0.1
        };
        s.push_str(&format!("{t},{}\n", (i as f64).sin()));
    }
    s
}
