//! Axis ticks and their numbers: steps of 1, 2 or 5 times a power of ten on a linear axis,
//! powers of ten (and their multiples on a narrow range) on a log axis, every number plain or as
//! a power of ten in Unicode superscripts (`10⁻⁸`, `2×10⁻⁸`), never `1e-8`.

/// `e` in superscript digits, with a superscript minus: `-8` → `⁻⁸`.
pub fn superscript(e: i32) -> String {
    e.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            '9' => '⁹',
            c => c,
        })
        .collect()
}

/// `s` without trailing zeros after a decimal point (and without the point then).
fn trim_zeros(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A negative sign as the typographic minus `−`.
fn signed(negative: bool, body: String) -> String {
    if negative {
        format!("−{body}")
    } else {
        body
    }
}

/// `v` as `m×10ᵉ` with at most `decimals` decimals in `m` (trailing zeros dropped), `10ᵉ`
/// alone when `m` is 1.
fn scientific(v: f64, decimals: usize) -> String {
    let a = v.abs();
    let mut e = a.log10().floor() as i32;
    let mut m = trim_zeros(format!("{:.*}", decimals, a / 10f64.powi(e)));
    if m.starts_with("10") {
        e += 1;
        m = trim_zeros(format!("{:.*}", decimals, a / 10f64.powi(e)));
    }
    let body = if m == "1" {
        format!("10{}", superscript(e))
    } else {
        format!("{m}×10{}", superscript(e))
    };
    signed(v < 0.0, body)
}

/// `v` in plain decimals with `decimals` decimals, trailing zeros dropped.
fn plain(v: f64, decimals: usize) -> String {
    let s = trim_zeros(format!("{:.*}", decimals, v.abs()));
    signed(v < 0.0 && s != "0", s)
}

/// Values written in plain decimals: `0.001 ≤ |v| < 10⁴`.
fn is_plain(v: f64) -> bool {
    let a = v.abs();
    a == 0.0 || (1e-3..1e4).contains(&a)
}

/// One number as a tick label: plain decimals (up to four significant digits) for
/// `0.001 ≤ |v| < 10⁴`, otherwise `10⁻⁸`, `2×10⁻⁸`, `1.5×10⁵` (Unicode superscripts and
/// minus signs, never `1e-8`).
pub fn format_tick(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if !v.is_finite() {
        "–".into()
    } else if is_plain(v) {
        let d = (3 - v.abs().log10().floor() as i32).clamp(0, 7) as usize;
        plain(v, d)
    } else {
        scientific(v, 3)
    }
}

/// The labels of the ticks `values` of one axis, in one style: plain decimals when every
/// value is between 0.001 and 10⁴, otherwise every value as a power of ten (`10²`, `10⁰`,
/// `5×10⁻³`). `step` is a linear axis' tick step (sets the decimals), `None` on a log axis.
pub fn tick_labels(values: &[f64], step: Option<f64>) -> Vec<String> {
    let all_plain = values.iter().all(|v| is_plain(*v));
    let exp = |v: f64| v.abs().log10().floor() as i32;
    values
        .iter()
        .map(|&v| {
            if v == 0.0 || step.is_some_and(|s| v.abs() < s * 1e-6) {
                return "0".into();
            }
            match (all_plain, step) {
                (true, Some(s)) => plain(v, (-exp(s)).clamp(0, 7) as usize),
                (true, None) => format_tick(v),
                (false, Some(s)) => scientific(v, (exp(v) - exp(s)).clamp(0, 6) as usize),
                (false, None) => scientific(v, 2),
            }
        })
        .collect()
}

/// The smallest 1, 2 or 5 times a power of ten at or above `v > 0`.
pub fn nice_up(v: f64) -> f64 {
    let p = 10f64.powf(v.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|x| *x >= v * (1.0 - 1e-12))
        .unwrap_or(10.0 * p)
}

/// The largest 1, 2 or 5 times a power of ten at or below `v > 0`.
pub fn nice_down(v: f64) -> f64 {
    let p = 10f64.powf(v.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * p)
        .find(|x| *x <= v * (1.0 + 1e-12))
        .unwrap_or(p)
}

/// A tick of an axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Tick {
    /// Where, in data units.
    pub value: f64,
    /// A grid line drawn darker (and, with a label, a numbered tick).
    pub major: bool,
    /// The number written at the tick, if any.
    pub label: Option<String>,
}

/// Ticks of a linear axis `lo..hi`: steps of 1, 2 or 5 times a power of ten, at most
/// `max_labels` of them (at least two).
pub fn linear_ticks(lo: f64, hi: f64, max_labels: usize) -> Vec<Tick> {
    let span = hi - lo;
    if !(span > 0.0 && span.is_finite()) {
        return Vec::new();
    }
    let target = max_labels.max(2);
    let mut step = nice_up(span / target as f64);
    let values = |step: f64| -> Vec<f64> {
        let k0 = (lo / step - 1e-9).ceil() as i64;
        let k1 = (hi / step + 1e-9).floor() as i64;
        (k0..=k1).map(|k| k as f64 * step).collect()
    };
    let mut v = values(step);
    while v.len() > target && v.len() > 2 {
        step = nice_up(step * 1.01);
        v = values(step);
    }
    while v.len() < 2 {
        step = nice_down(step * 0.99);
        v = values(step);
    }
    let labels = tick_labels(&v, Some(step));
    let mut ticks: Vec<Tick> = v
        .into_iter()
        .zip(labels)
        .map(|(value, label)| Tick {
            value,
            major: true,
            label: Some(label),
        })
        .collect();
    // light lines halfway between the numbered ones
    let half: Vec<Tick> = ticks
        .windows(2)
        .map(|w| Tick {
            value: 0.5 * (w[0].value + w[1].value),
            major: false,
            label: None,
        })
        .collect();
    ticks.extend(half);
    ticks
}

/// Ticks of a log axis `lo..hi` (`0 < lo < hi`), at most `max_labels` numbered (at least two,
/// however narrow the range): the powers of ten, every `k`-th numbered when there are many;
/// on less than two decades also 2× and 5×; on a range holding fewer than two of those, every
/// integer multiple of the power of ten; narrower still, linear steps.
pub fn log_ticks(lo: f64, hi: f64, max_labels: usize) -> Vec<Tick> {
    if !(lo > 0.0 && hi > lo && hi.is_finite()) {
        return Vec::new();
    }
    let max_labels = max_labels.max(2);
    let inside = |v: f64| v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9);
    let d0 = (lo.log10() - 1e-9).ceil() as i32;
    let d1 = (hi.log10() + 1e-9).floor() as i32;
    let decades = d1 - d0 + 1;
    // the multiples m·10^e in range
    let multiples = |ms: &[f64]| -> Vec<f64> {
        let mut out = Vec::new();
        for e in (d0 - 1)..=(d1 + 1) {
            for m in ms {
                let v = m * 10f64.powi(e);
                if inside(v) {
                    out.push(v);
                }
            }
        }
        out
    };
    let with = |labelled: Vec<f64>, grid: Vec<f64>| -> Vec<Tick> {
        let labels = tick_labels(&labelled, None);
        let mut t: Vec<Tick> = labelled
            .iter()
            .zip(labels)
            .map(|(v, l)| Tick {
                value: *v,
                major: true,
                label: Some(l),
            })
            .collect();
        for g in grid {
            if !labelled.iter().any(|v| (v / g - 1.0).abs() < 1e-9) {
                t.push(Tick {
                    value: g,
                    major: false,
                    label: None,
                });
            }
        }
        t
    };
    let all: Vec<f64> = (1..10).map(f64::from).collect();
    if decades >= 2 {
        let k = (decades as usize).div_ceil(max_labels).max(1) as i32;
        let powers: Vec<f64> = (d0..=d1).map(|e| 10f64.powi(e)).collect();
        let labelled: Vec<f64> = (d0..=d1)
            .filter(|e| (e - d0) % k == 0)
            .map(|e| 10f64.powi(e))
            .collect();
        let fives = multiples(&[1.0, 2.0, 5.0]);
        if k == 1 && fives.len() <= max_labels && decades <= 3 {
            return with(fives, multiples(&all));
        }
        // grid lines at every power of ten, unless there are very many
        let grid = if decades > 40 {
            labelled.clone()
        } else {
            powers
        };
        let mut t = with(labelled, grid);
        for tick in t.iter_mut() {
            tick.major = true;
        }
        if decades <= 6 {
            let minor: Vec<Tick> = multiples(&all[1..])
                .into_iter()
                .map(|value| Tick {
                    value,
                    major: false,
                    label: None,
                })
                .collect();
            t.extend(minor);
        }
        return t;
    }
    for ms in [&[1.0, 2.0, 5.0][..], &[1.0, 2.0, 3.0, 5.0][..], &all[..]] {
        let v = multiples(ms);
        if v.len() >= 2 {
            let v = if v.len() > max_labels {
                // keep every other one, still at least two
                v.iter().step_by(2).copied().collect()
            } else {
                v
            };
            return with(v, multiples(&all));
        }
    }
    linear_ticks(lo, hi, max_labels.min(4))
}

/// The edge value of an axis for the "below …" text.
pub(crate) fn edge_text(v: f64, log: bool) -> String {
    if log {
        tick_labels(&[v], None).remove(0)
    } else {
        format_tick(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(t: &[Tick]) -> Vec<String> {
        let mut v: Vec<(f64, String)> = t
            .iter()
            .filter_map(|t| t.label.clone().map(|l| (t.value, l)))
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v.into_iter().map(|x| x.1).collect()
    }

    #[test]
    fn tick_numbers_are_plain_or_powers_of_ten_in_superscript() {
        assert_eq!(format_tick(1e-8), "10⁻⁸");
        assert_eq!(format_tick(2e-8), "2×10⁻⁸");
        assert_eq!(format_tick(1.5e5), "1.5×10⁵");
        assert_eq!(format_tick(0.1), "0.1");
        assert_eq!(format_tick(100.0), "100");
        assert_eq!(format_tick(2500.0), "2500");
        assert_eq!(format_tick(0.001), "0.001");
        assert_eq!(format_tick(-2.5), "−2.5");
        assert_eq!(format_tick(0.0), "0");
        assert_eq!(format_tick(1e4), "10⁴");
        assert_eq!(superscript(-16), "⁻¹⁶");
        for v in [1e-300, 3e-9, 7.7e12] {
            assert!(!format_tick(v).contains('e'), "{}", format_tick(v));
        }
    }

    #[test]
    fn an_axis_is_labelled_in_one_style() {
        assert_eq!(tick_labels(&[0.1, 1.0, 10.0], None), ["0.1", "1", "10"]);
        assert_eq!(tick_labels(&[100.0, 1e4, 1e6], None), ["10²", "10⁴", "10⁶"]);
        assert_eq!(
            tick_labels(&[-2.0, -1.0, 0.0, 1.0], Some(1.0)),
            ["−2", "−1", "0", "1"]
        );
        assert_eq!(
            tick_labels(&[0.0, 0.5, 1.0, 1.5], Some(0.5)),
            ["0", "0.5", "1", "1.5"]
        );
        assert_eq!(
            tick_labels(&[-2e-5, 0.0, 2e-5, 4e-5], Some(2e-5)),
            ["−2×10⁻⁵", "0", "2×10⁻⁵", "4×10⁻⁵"]
        );
    }

    #[test]
    fn log_axes_have_at_least_two_numbered_ticks() {
        // many decades: the powers of ten, thinned to the room there is
        let t = log_ticks(1e-16, 1e-8, 10);
        assert_eq!(labels(&t).first().unwrap(), "10⁻¹⁶");
        assert_eq!(labels(&t).len(), 9);
        let t = log_ticks(1e-16, 1e-8, 4);
        assert!(
            labels(&t).len() >= 2 && labels(&t).len() <= 4,
            "{:?}",
            labels(&t)
        );
        // less than a decade: 2× and 5×
        assert_eq!(labels(&log_ticks(1.5e-8, 6e-8, 6)), ["2×10⁻⁸", "5×10⁻⁸"]);
        assert_eq!(
            labels(&log_ticks(2e4, 2e5, 6)),
            ["2×10⁴", "5×10⁴", "10⁵", "2×10⁵"]
        );
        // narrower: every multiple, or linear steps
        assert_eq!(labels(&log_ticks(2.1, 4.5, 6)), ["3", "4"]);
        let narrow = labels(&log_ticks(2.11e-8, 2.19e-8, 6));
        assert!(narrow.len() >= 2, "{narrow:?}");
        // two decades with room: 1, 2, 5
        assert_eq!(
            labels(&log_ticks(0.1, 10.0, 8)),
            ["0.1", "0.2", "0.5", "1", "2", "5", "10"]
        );
        // a wide range in few labels still has two
        assert!(labels(&log_ticks(1e-300, 1.0, 2)).len() >= 2);
    }

    #[test]
    fn linear_axes_have_nice_steps() {
        assert_eq!(
            labels(&linear_ticks(-2.6, 2.6, 6)),
            ["−2", "−1", "0", "1", "2"]
        );
        assert_eq!(
            labels(&linear_ticks(0.0, 1.05, 6)),
            ["0", "0.2", "0.4", "0.6", "0.8", "1"]
        );
        assert!(labels(&linear_ticks(0.01, 0.011, 2)).len() >= 2);
    }
}
