//! Writes the synthetic measured-data fixtures under `tests/data/records/` (deterministic:
//! the same files on every run and platform). Run from the workspace root:
//! `cargo run --release -p groundvib-engine --example make_fixtures`.
//!
//! * `site_synthetic.csv`: three stations at 10, 30 and 70 m. The 10 m record is synthesised
//!   from the paper model's acceleration PSD at 10 m; the others are copies delayed by
//!   `Δl/v` with `v = 150 m/s` and scaled by `(l0/ly)^{1/2} e^{−d(ly−l0)}` with
//!   `d = 0.02 1/m` (eq. 12). Truth: velocity 150 m/s, attenuation 0.02 1/m.
//! * `site_spectra.csv`: eq. (6) acceleration PSDs (one-sided per Hz) of the paper site at
//!   18 and 118 m, 1–25 Hz. Truth: `v_r = 180.38 m/s`, `damping = 0.00146 s`.

use std::fmt::Write as _;

use groundvib_engine::assess::synthesis::synthesize;
use groundvib_engine::{Convention, FrequencyGrid, Method, Model, Params, Quantity};
use num_complex::Complex64;
use realfft::RealFftPlanner;

const TAU: f64 = std::f64::consts::TAU;

fn main() {
    let dir = std::path::Path::new("tests/data/records");
    std::fs::create_dir_all(dir).expect("fixture folder");

    // Records.
    let (fs, n) = (200.0, 1 << 14);
    let model = Model::new(&Params::paper().with("a", 10.0).expect("valid"));
    let grid = FrequencyGrid::log_spaced(0.5, 99.0, 300).expect("grid");
    let curve = model.curve(
        &grid,
        Quantity::Acceleration,
        Convention::OneSidedHz,
        Method::ClosedForm,
    );
    let g = |f: f64| {
        let x = &curve.frequency_hz;
        if !(f >= x[0] && f <= x[x.len() - 1]) {
            return 0.0;
        }
        let j = x.partition_point(|&v| v < f).max(1);
        let t = (f / x[j - 1]).ln() / (x[j] / x[j - 1]).ln();
        curve.psd[j - 1] * (curve.psd[j] / curve.psd[j - 1]).powf(t)
    };
    let src = synthesize(g, fs, n, 2026).expect("synthesis");
    let (v, d) = (150.0, 0.02);
    let mut planner = RealFftPlanner::<f64>::new();
    let fwd = planner.plan_fft_forward(n);
    let inv = planner.plan_fft_inverse(n);
    let mut input = src.samples().to_vec();
    let mut spec = fwd.make_output_vec();
    fwd.process(&mut input, &mut spec).expect("fft");
    let station = |l: f64| -> Vec<f64> {
        let tau = (l - 10.0) / v;
        let gain = (10.0 / l).sqrt() * (-d * (l - 10.0)).exp();
        let mut s: Vec<Complex64> = spec
            .iter()
            .enumerate()
            .map(|(k, c)| {
                c * Complex64::from_polar(gain / n as f64, -TAU * k as f64 * fs / n as f64 * tau)
            })
            .collect();
        s[0].im = 0.0;
        s[n / 2].im = 0.0;
        let mut out = inv.make_output_vec();
        inv.process(&mut s, &mut out).expect("ifft");
        out
    };
    let (a, b, c) = (station(10.0), station(30.0), station(70.0));
    let mut text = String::new();
    text.push_str(
        "# groundvib fixture (crates/engine/examples/make_fixtures.rs): synthetic records\n",
    );
    text.push_str("# stations at 10, 30, 70 m; v = 150 m/s, d = 0.02 1/m; acceleration, m/s^2\n");
    text.push_str("time_s,a10m,a30m,a70m\n");
    for i in 0..n {
        let _ = writeln!(text, "{},{:e},{:e},{:e}", i as f64 / fs, a[i], b[i], c[i]);
    }
    std::fs::write(dir.join("site_synthetic.csv"), text).expect("write records");

    // Spectra.
    let f = FrequencyGrid::log_spaced(1.0, 25.0, 40).expect("grid");
    let m18 = Model::new(&Params::paper().with("a", 18.0).expect("valid"));
    let m118 = Model::new(&Params::paper().with("a", 118.0).expect("valid"));
    let mut text = String::new();
    text.push_str("# groundvib fixture (crates/engine/examples/make_fixtures.rs): eq. (6) PSDs of the paper site\n");
    text.push_str(
        "# acceleration, one-sided per Hz; truth v_r = 180.38 m/s, damping = 0.00146 s\n",
    );
    text.push_str("frequency_hz,a18m,a118m\n");
    for &x in f.hz() {
        let _ = writeln!(
            text,
            "{x},{:e},{:e}",
            m18.psd_at(x, Quantity::Acceleration, Convention::OneSidedHz),
            m118.psd_at(x, Quantity::Acceleration, Convention::OneSidedHz)
        );
    }
    std::fs::write(dir.join("site_spectra.csv"), text).expect("write spectra");
    println!("wrote {}", dir.display());
}
