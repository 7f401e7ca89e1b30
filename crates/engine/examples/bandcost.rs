//! The cost of `groundvib bands` over random valid sets (issue 26): for each set, the
//! one-third-octave bands of 1 to 80 Hz and the overall band RMS, timed, with the eq. (6)
//! integrand evaluations they took and the most any one band took. Prints the slowest sets.
//!
//! `cargo run --release -p groundvib-engine --example bandcost -- [SETS] [SEED]`
use groundvib_engine::assess::bands::third_octave_bands;
use groundvib_engine::params::{KEYS, SPECS};
use groundvib_engine::{Model, Params, Quantity, RawParams};

/// SplitMix64: a small seeded generator.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A valid value for key `i`, drawn as the robustness tests draw it.
fn value(r: &mut Rng, i: usize) -> f64 {
    let s = SPECS[i];
    let lo = if s.min > 0.0 { s.min } else { 1e-9 * s.default };
    match r.next() % 11 {
        0..=2 => s.default,
        3 if s.accepts(s.min) => s.min,
        4 if s.accepts(s.max) => s.max,
        3 | 4 => s.default,
        _ => (lo.ln() + r.unit() * (s.max.ln() - lo.ln())).exp(),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let sets: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(50);
    let seed: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(26);
    let mut r = Rng(seed);
    let mut rows = Vec::new();
    for _ in 0..sets {
        let mut raw = RawParams::default();
        for (i, k) in KEYS.iter().enumerate() {
            raw.set(k, value(&mut r, i)).unwrap();
        }
        let Ok(p) = Params::new(raw) else { continue };
        let m = Model::new(&p);
        let t = std::time::Instant::now();
        let (mut total, mut worst, mut bands) = (0u64, 0u64, 0usize);
        for b in third_octave_bands(1.0, 80.0).unwrap() {
            let (_, e) = m
                .band_rms_counted(Quantity::Velocity, b.lower_hz, b.upper_hz)
                .unwrap();
            total += e;
            worst = worst.max(e);
            bands += 1;
        }
        let (_, e) = m.band_rms_counted(Quantity::Velocity, 1.0, 80.0).unwrap();
        total += e;
        worst = worst.max(e);
        let s = t.elapsed().as_secs_f64();
        let set: Vec<String> = KEYS
            .iter()
            .zip(SPECS)
            .filter(|(k, s)| p.values().get(k).unwrap() != s.default)
            .map(|(k, _)| format!("{k}={:e}", p.values().get(k).unwrap()))
            .collect();
        eprintln!(
            "{s:.2} s {total} evals (worst integral {worst}) {}",
            set.join(",")
        );
        rows.push((s, total, worst, bands + 1, set.join(",")));
    }
    rows.sort_by(|a, b| b.0.total_cmp(&a.0));
    for (s, total, worst, n, set) in rows.iter().take(15) {
        println!("{s:.2} s, {total} evaluations over {n} band integrals (worst {worst}), {:.1} ns each: {set}", 1e9 * s / *total as f64);
    }
}
