//! Criterion benchmarks of the default curve (paper case, 512 log-spaced points 0.5–100 Hz).
//!
//! `closed_form_512` is the engine's curve; `closed_form_512_b0ddf6f` is the same curve by the
//! eq. (6) quadrature of commit `b0ddf6f` (Gauss–Kronrod 7/15 bisection, frozen in
//! `reference/ground_b0ddf6f.rs`), so that one run measures old and new side by side on the
//! same machine. `closed_form_512_parallel` is [`Model::curve_parallel`] on every core.
//!
//! Run with `cargo bench -p groundvib-engine --bench curve` (or `-- closed_form` for the
//! closed-form group alone).
#![allow(missing_docs)]

#[path = "reference/ground_b0ddf6f.rs"]
mod reference;

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use groundvib_engine::model::railway::Railway;
use groundvib_engine::model::track::TrackClass;
use groundvib_engine::model::train::{Train, TrainStream};
use groundvib_engine::tolerances::GROUND_REL_TOL;
use groundvib_engine::{Convention, FrequencyGrid, Method, Model, Params, Quantity};

fn default_curve(c: &mut Criterion) {
    let model = Model::new(&Params::paper());
    let grid = FrequencyGrid::default_axis();
    let mut g = c.benchmark_group("closed_form");
    g.bench_function("closed_form_512", |b| {
        b.iter(|| {
            black_box(model.curve(
                black_box(&grid),
                Quantity::Acceleration,
                Convention::OneSidedHz,
                Method::ClosedForm,
            ))
        })
    });
    g.bench_function("closed_form_512_b0ddf6f", |b| {
        b.iter(|| {
            black_box(reference::curve_reference(
                &model,
                black_box(&grid),
                Quantity::Acceleration,
                Convention::OneSidedHz,
                GROUND_REL_TOL,
            ))
        })
    });
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    g.bench_function("closed_form_512_parallel", |b| {
        b.iter(|| {
            black_box(model.curve_parallel(
                black_box(&grid),
                Quantity::Acceleration,
                Convention::OneSidedHz,
                Method::ClosedForm,
                threads,
            ))
        })
    });
    g.finish();
    c.bench_function("model_new", |b| {
        b.iter(|| black_box(Model::new(black_box(&Params::paper()))))
    });
    // Railway mode: the Manchester coach on FRA class 4, 8-car trains (cell means).
    let mut raw = groundvib_engine::RawParams::default();
    groundvib_engine::presets::find("coach")
        .expect("preset")
        .apply(&mut raw);
    let p = Params::new(raw).expect("valid preset");
    let rp = groundvib_engine::presets::MANCHESTER;
    let train = Train::uniform(8, rp.car_m, rp.bogie_m, rp.axle_m, raw.m1, raw.w0).expect("train");
    let rail = Railway::new(
        TrackClass::Fra(4).spectrum(),
        TrainStream::new(train, 5400.0).expect("stream"),
        rp.wheelset_ratio,
    )
    .expect("railway");
    let rail_model = Model::railway(&p, &rail);
    c.bench_function("railway_512", |b| {
        b.iter(|| {
            black_box(rail_model.curve(
                black_box(&grid),
                Quantity::Acceleration,
                Convention::OneSidedHz,
                Method::ClosedForm,
            ))
        })
    });
    let mut g = c.benchmark_group("literal");
    g.sample_size(10);
    g.bench_function("literal_512", |b| {
        b.iter(|| {
            black_box(model.curve(
                black_box(&grid),
                Quantity::Acceleration,
                Convention::OneSidedHz,
                Method::Literal,
            ))
        })
    });
    g.finish();
}

criterion_group!(benches, default_curve);
criterion_main!(benches);
