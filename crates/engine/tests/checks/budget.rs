//! The work budget (issue 26): the cost estimated before a computation is an upper bound of
//! the work it then does, over random valid inputs; and a cost over the budget is refused
//! before anything is allocated, naming the parameter and a value that fits.
//!
//! The number of cases is `GROUNDVIB_FUZZ_CASES` when set (`scripts/fuzz.sh` runs 100 000),
//! else a few hundred; the seed is proptest's (`PROPTEST_RNG_SEED` fixes it).

use groundvib_engine::budget::{Budget, INTEGRAL_MAX_EVALS};
use groundvib_engine::model::simulation::Simulation;
use groundvib_engine::{Error, Model, Params};
use proptest::prelude::*;

use crate::robustness::valid_raw;

/// Cases of a property: `GROUNDVIB_FUZZ_CASES` when set, else `default`.
pub(crate) fn cases(default: u32) -> u32 {
    std::env::var("GROUNDVIB_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// Most estimated work a case may run (larger estimates are only checked to be refused or
/// admitted consistently): a tenth of a second or so.
const RUN_AT_MOST: Budget = Budget {
    evaluations: 30_000_000,
    integrals: 2_000,
    bytes: 64 << 20,
};

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(64), ..ProptestConfig::default() })]

    /// A simulation over random valid parameters, rings and top frequencies: the work it
    /// counts (weighted evaluations, samples, realisations, bytes) never exceeds the estimate,
    /// and the budget check refuses exactly the estimates over the budget, naming a key.
    #[test]
    fn a_simulation_never_does_more_than_its_estimate(
        raw in valid_raw(),
        length in (64f64.ln()..2048f64.ln()).prop_map(f64::exp),
        fmax in (0.5f64..40.0),
        realisations in 1usize..4,
        seed in any::<u64>(),
    ) {
        let p = Params::new(raw).expect("generated inside every range");
        let Ok(sim) = Simulation::new(&p, length, fmax) else { return Ok(()); };
        let estimate = sim.cost(realisations);
        let budget = Budget::default();
        match sim.check_budget(realisations, &budget) {
            Ok(()) => prop_assert!(budget.fits(&estimate)),
            Err(Error::OverBudget { key, message }) => {
                prop_assert!(!budget.fits(&estimate));
                prop_assert!(["realisations", "u0", "v_r"].contains(&key.as_str()), "{key}");
                prop_assert!(message.contains(&key), "{message}");
            }
            Err(e) => prop_assert!(false, "unexpected {e}"),
        }
        if !RUN_AT_MOST.fits(&estimate) {
            return Ok(());
        }
        let seeds: Vec<u64> = (0..realisations as u64).map(|i| seed ^ i).collect();
        let (runs, work) = sim.run_counting(&seeds).unwrap();
        prop_assert_eq!(runs.len(), realisations);
        prop_assert!(work.within(&estimate), "work {work:?} > estimate {estimate:?}");
    }

    /// Every eq. (6) integral over random valid parameters and frequencies takes at most
    /// `INTEGRAL_MAX_EVALS` integrand evaluations: the bound behind `Cost::integrals`.
    #[test]
    fn an_integral_never_takes_more_than_its_bound(raw in valid_raw(), f in (1e-3f64.ln()..1e4f64.ln()).prop_map(f64::exp)) {
        let m = Model::new(&Params::new(raw).expect("generated inside every range"));
        let r = m.ground_displacement_psd(std::f64::consts::TAU * f);
        prop_assert!(r.evaluations as u64 <= INTEGRAL_MAX_EVALS, "{} evaluations at {f} Hz", r.evaluations);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(48), ..ProptestConfig::default() })]

    /// Band levels (one-third-octave bands and the overall RMS, of one model or a mix of two)
    /// over random valid parameters and band ranges, on a meter of a random allowance: the
    /// eq. (6) integrand evaluations counted never exceed the meter's bound (its allowance
    /// plus one integral's first step), and a meter run out is a refusal naming `fmax`, never
    /// a value.
    #[test]
    fn band_levels_never_do_more_than_their_bound(
        raw in valid_raw(),
        other in valid_raw(),
        two in any::<bool>(),
        lo in (1e-2f64.ln()..1e3f64.ln()).prop_map(f64::exp),
        decades in 0.2f64..2.0,
        allowance in (1e4f64.ln()..3e6f64.ln()).prop_map(f64::exp),
    ) {
        use groundvib_engine::assess::bands::band_levels_metered;
        use groundvib_engine::budget::Meter;
        use groundvib_engine::Quantity;
        let mut models = vec![Model::new(&Params::new(raw).expect("valid"))];
        if two {
            models.push(Model::new(&Params::new(other).expect("valid")));
        }
        let hi = (lo * 10f64.powf(decades)).min(1e4);
        let mut meter = Meter::with_allowance(allowance as u64);
        let r = band_levels_metered(&models, Quantity::Velocity, (lo, hi), &mut meter);
        prop_assert!(meter.used <= meter.bound(), "{} > {}", meter.used, meter.bound());
        match r {
            Ok((bands, overall)) => {
                prop_assert!(!meter.ran_out);
                prop_assert!(overall.is_finite() && bands.iter().all(|b| b.rms.is_finite()));
            }
            Err(Error::OverBudget { key, message }) => {
                prop_assert!(meter.ran_out);
                prop_assert_eq!(key.as_str(), "fmax");
                prop_assert!(message.contains("fmax = "), "{message}");
            }
            Err(e) => prop_assert!(false, "unexpected {e}"),
        }
    }
}

/// The slowest random set of `examples/bandcost.rs` (seed 26; 27 s of `groundvib bands`
/// before): eq. (6) there is known only to 1e-4 to 1e-2 (its peaks are narrower than double
/// precision resolves), and the band rules asked 1e-7 of it. They now stop at the noise, and
/// the band levels fit the default budget's meter with room to spare.
#[test]
fn the_noisy_band_set_fits_its_meter() {
    use groundvib_engine::assess::bands::band_levels_metered;
    use groundvib_engine::budget::Meter;
    use groundvib_engine::Quantity;
    let set = [
        ("v", 1e6),
        ("u0", 9.874252404981921e-1),
        ("sigma_m1", 8.785817197920839e-3),
        ("w0", 2.096830909352011e-2),
        ("omega1", 2.196690802403077e-3),
        ("omega2", 1e-6),
        ("xi1", 1e2),
        ("xi2", 5.6409204179168834e-8),
        ("s_y0", 1.1358795369045898e-22),
        ("gamma0", 1e9),
        ("n", 2.753046089853372),
        ("v_r", 1e9),
        ("rho", 1.6692868186344192e-11),
        ("k", 1e3),
        ("damping", 2.868756523826938e-7),
        ("a", 1.4149293350090744e2),
    ];
    let mut p = Params::paper();
    for (k, x) in set {
        p = p.with(k, x).unwrap();
    }
    let mut meter = Meter::new(&Budget::default());
    let (bands, overall) = band_levels_metered(
        &[Model::new(&p)],
        Quantity::Velocity,
        (1.0, 80.0),
        &mut meter,
    )
    .unwrap();
    assert!(overall.is_finite() && bands.len() == 20, "{bands:?}");
    // It took 5.1e8 evaluations; now under a third of the meter's 2e8.
    assert!(meter.used < meter.allowance / 3, "{meter:?}");
}

/// The reproducers are refused at once, naming the parameter and a value that fits;
/// the default run fits.
#[test]
fn the_reproducers_are_refused_naming_what_fits() {
    let budget = Budget::default();
    let sim = |key: &str, x: f64| {
        Simulation::new(&Params::paper().with(key, x).unwrap(), 4096.0, 30.0).unwrap()
    };
    for (key, x) in [("v_r", 1e-6), ("u0", 1e-6), ("u0", 1e-3)] {
        match sim(key, x).check_budget(64, &budget) {
            Err(Error::OverBudget { key: k, message }) => {
                assert_eq!(k, key, "{message}");
                assert!(message.contains("would fit"), "{message}");
            }
            other => panic!("{key} = {x}: {other:?}"),
        }
    }
    let default = Simulation::new(&Params::paper(), 4096.0, 30.0).unwrap();
    assert!(default.check_budget(64, &budget).is_ok());
    match default.check_budget(4096, &budget) {
        Err(Error::OverBudget { key, message }) => {
            assert_eq!(key, "realisations");
            // The value said to fit does fit, and one more does not.
            let n: usize = message
                .split("realisations = ")
                .nth(2)
                .and_then(|t| t.split(' ').next())
                .and_then(|t| t.parse().ok())
                .unwrap_or_else(|| panic!("{message}"));
            assert!(
                budget.fits(&default.cost(n)) && !budget.fits(&default.cost(n + 1)),
                "{message}"
            );
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        Simulation::check_realisations(u64::MAX),
        Err(Error::InvalidOption { .. })
    ));
}

/// The tiniest damping (1e-15 s): the Rayleigh peaks are narrower than double precision
/// resolves, and the quadrature stops at the attainable accuracy instead of spending its whole
/// cap on noise. The values keep the logarithmic law of the peak's integral in `D` (equal steps
/// per decade), and a band RMS takes a fraction of a second (it took 28 s).
#[test]
fn the_tiniest_damping_is_fast_and_keeps_its_law() {
    use groundvib_engine::tolerances::GROUND_MAX_EVALS;
    use groundvib_engine::Quantity;
    let psd = |d: f64, f: f64| {
        let m = Model::new(&Params::paper().with("damping", d).unwrap());
        m.ground_displacement_psd(std::f64::consts::TAU * f)
    };
    for f in [1.0, 5.0, 20.0] {
        let (a, b, c) = (psd(1e-13, f), psd(1e-14, f), psd(1e-15, f));
        for r in [a, b, c] {
            assert!(
                r.converged && r.evaluations < GROUND_MAX_EVALS / 2,
                "{f} Hz: {r:?}"
            );
        }
        let (s1, s2) = (b.value - a.value, c.value - b.value);
        assert!(
            (s2 / s1 - 1.0).abs() < 2e-3,
            "{f} Hz: steps {s1:e} and {s2:e}"
        );
    }
    let m = Model::new(&Params::paper().with("damping", 1e-15).unwrap());
    let t = std::time::Instant::now();
    let rms = m.band_rms(Quantity::Velocity, 1.0, 80.0).unwrap();
    assert!(rms.is_finite() && rms > 0.0);
    assert!(t.elapsed().as_secs_f64() < 5.0, "{:?}", t.elapsed());
}
