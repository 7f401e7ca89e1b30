//! [`Model::curve_parallel`] against [`Model::curve`]: the same curve to the last bit (values,
//! evaluation counts, convergence) for the road's closed form and literal method and for
//! railway mode, whatever the number of threads (on wasm32 both run on one thread).

use groundvib_engine::model::railway::Railway;
use groundvib_engine::model::track::TrackClass;
use groundvib_engine::model::train::{Train, TrainStream};
use groundvib_engine::{Convention, Curve, FrequencyGrid, Method, Model, Params, Quantity};

fn assert_same(serial: &Curve, parallel: &Curve, what: &str) {
    assert_eq!(serial.frequency_hz, parallel.frequency_hz, "{what}");
    let bits = |c: &Curve| c.psd.iter().map(|y| y.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(serial), bits(parallel), "{what}: psd");
    assert_eq!(
        serial.evaluations, parallel.evaluations,
        "{what}: evaluations"
    );
    assert_eq!(serial.converged, parallel.converged, "{what}: converged");
    assert_eq!(serial.cell_averaged, parallel.cell_averaged, "{what}");
    assert_eq!(serial.unit, parallel.unit, "{what}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn parallel_road_curve_is_bit_identical() {
    let m = Model::new(&Params::paper());
    let grid = FrequencyGrid::default_axis();
    for (q, c) in [
        (Quantity::Acceleration, Convention::OneSidedHz),
        (Quantity::Displacement, Convention::TwoSidedRad),
    ] {
        let serial = m.curve(&grid, q, c, Method::ClosedForm);
        for threads in [0, 1, 2, 3, 7, 64] {
            let parallel = m.curve_parallel(&grid, q, c, Method::ClosedForm, threads);
            assert_same(
                &serial,
                &parallel,
                &format!("{q:?} {c:?}, {threads} threads"),
            );
        }
    }
    // Short grids stay on one thread; a grid of odd length splits unevenly.
    for n in [2, 63, 64, 97] {
        let g = FrequencyGrid::log_spaced(1.0, 60.0, n).unwrap();
        let (q, c) = (Quantity::Velocity, Convention::OneSidedHz);
        let serial = m.curve(&g, q, c, Method::ClosedForm);
        assert_same(
            &serial,
            &m.curve_parallel(&g, q, c, Method::ClosedForm, 3),
            &format!("{n} points"),
        );
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn parallel_literal_curve_is_bit_identical() {
    // Each thread plans its own FFTs; the plans, and so the values, are the same.
    let m = Model::new(&Params::paper());
    let grid = FrequencyGrid::log_spaced(0.5, 30.0, 64).unwrap();
    let (q, c) = (Quantity::Acceleration, Convention::OneSidedHz);
    let serial = m.curve(&grid, q, c, Method::Literal);
    assert_same(
        &serial,
        &m.curve_parallel(&grid, q, c, Method::Literal, 2),
        "literal",
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn parallel_railway_curve_is_bit_identical() {
    let p = Params::paper();
    let t = Train::uniform(8, 26.4, 19.0, 2.5, 8000.0, 0.01).unwrap();
    let rail = Railway::new(
        TrackClass::Fra(4).spectrum(),
        TrainStream::new(t, 3000.0).unwrap(),
        0.2,
    )
    .unwrap();
    let m = Model::railway(&p, &rail);
    let grid = FrequencyGrid::default_axis();
    let (q, c) = (Quantity::Acceleration, Convention::OneSidedHz);
    let serial = m.curve(&grid, q, c, Method::ClosedForm);
    assert!(serial.cell_averaged);
    for threads in [2, 5] {
        assert_same(
            &serial,
            &m.curve_parallel(&grid, q, c, Method::ClosedForm, threads),
            &format!("railway, {threads} threads"),
        );
    }
}
