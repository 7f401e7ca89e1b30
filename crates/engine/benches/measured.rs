//! Criterion benchmarks of the measured-data path: parsing a record file, the site analysis of
//! three stations, and the two-distance fit.
//!
//! Run with `cargo bench -p groundvib-engine --bench measured`.
#![allow(missing_docs)]

use std::fmt::Write as _;
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use groundvib_engine::assess::synthesis::synthesize;
use groundvib_engine::measured::analysis::WelchOptions;
use groundvib_engine::measured::fit::{fit, FitOptions, Station};
use groundvib_engine::measured::site::{analyze, SiteOptions, StationRecord};
use groundvib_engine::measured::table::{parse_table, TableReader, TimeSeries};
use groundvib_engine::{Convention, FrequencyGrid, Model, Params, Quantity};

/// A 4-column record file of about 10 MB (time and three stations, `{:e}` values).
fn record_file() -> String {
    let n = 200_000;
    let r = synthesize(|f| if f < 40.0 { 1e-4 } else { 0.0 }, 200.0, n, 1).expect("synth");
    let x = r.samples();
    let mut s = String::from("time_s,a,b,c\n");
    for (i, xi) in x.iter().enumerate() {
        let _ = writeln!(
            s,
            "{},{:e},{:e},{:e}",
            i as f64 / 200.0,
            xi,
            0.5 * xi,
            0.25 * xi
        );
    }
    s
}

fn parsing(c: &mut Criterion) {
    let text = record_file();
    let mut g = c.benchmark_group("parse");
    g.sample_size(10);
    g.throughput(Throughput::Bytes(text.len() as u64));
    g.bench_function("records_10mb_one_shot", |b| {
        b.iter(|| black_box(parse_table(black_box(text.as_bytes())).expect("parse")))
    });
    g.bench_function("records_10mb_1mib_chunks", |b| {
        b.iter(|| {
            let mut r = TableReader::new();
            for chunk in text.as_bytes().chunks(1 << 20) {
                r.push(chunk).expect("push");
            }
            black_box(r.finish().expect("finish"))
        })
    });
    g.finish();
}

fn site(c: &mut Criterion) {
    let t = parse_table(record_file().as_bytes()).expect("parse");
    let ts = TimeSeries::from_table(&t).expect("records");
    let st: Vec<StationRecord<'_>> = ts
        .channels
        .iter()
        .zip([10.0, 30.0, 70.0])
        .map(|(ch, d)| StationRecord {
            name: &ch.name,
            distance_m: d,
            record: &ch.record,
        })
        .collect();
    let opts = SiteOptions {
        welch: WelchOptions::default(),
        ..SiteOptions::default()
    };
    let mut g = c.benchmark_group("site");
    g.sample_size(10);
    g.bench_function("analyze_3x200k", |b| {
        b.iter(|| black_box(analyze(black_box(&st), &opts).expect("analyze")))
    });
    g.finish();
}

fn fitting(c: &mut Criterion) {
    let f = FrequencyGrid::log_spaced(1.0, 25.0, 200)
        .expect("grid")
        .hz()
        .to_vec();
    let st: Vec<Station> = [18.0, 118.0]
        .iter()
        .map(|&a| {
            let m = Model::new(&Params::paper().with("a", a).expect("a"));
            Station {
                name: format!("a{a}"),
                distance_m: a,
                psd: f
                    .iter()
                    .map(|&x| m.psd_at(x, Quantity::Acceleration, Convention::OneSidedHz))
                    .collect(),
            }
        })
        .collect();
    let start = Params::paper()
        .with("v_r", 250.0)
        .expect("v_r")
        .with("damping", 0.003)
        .expect("d");
    let mut g = c.benchmark_group("fit");
    g.sample_size(10);
    g.bench_function("line_2_stations_48_bins", |b| {
        b.iter(|| black_box(fit(&start, &f, &st, &FitOptions::default()).expect("fit")))
    });
    g.finish();
}

criterion_group!(benches, parsing, site, fitting);
criterion_main!(benches);
