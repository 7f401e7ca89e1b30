//! Short-term guide values of DIN 4150-3 for the peak particle velocity (PPV) at the
//! foundation of a building, against the dominant frequency, **as commonly reproduced from
//! DIN 4150-3:1999 ("Erschütterungen im Bauwesen – Teil 3: Einwirkungen auf bauliche
//! Anlagen"), Table 1, columns 2–4** (e.g. in consultants' guidance notes and in BS 7385-2
//! comparisons). These are the values as they are usually quoted, not a copy of the standard:
//! check them against the standard before relying on them.
//!
//! | line | structure | 1–10 Hz | 10–50 Hz | 50–100 Hz |
//! |---|---|---|---|---|
//! | 1 | commercial, industrial and similar buildings | 20 mm/s | 20 → 40 mm/s | 40 → 50 mm/s |
//! | 2 | dwellings and similar buildings | 5 mm/s | 5 → 15 mm/s | 15 → 20 mm/s |
//! | 3 | structures of great intrinsic value, sensitive to vibration | 3 mm/s | 3 → 8 mm/s | 8 → 10 mm/s |
//!
//! Within each frequency range the value is interpolated linearly in frequency (the standard's
//! note: "at frequencies above 100 Hz at least the values for 100 Hz may be used"; here the
//! 100 Hz value is held above 100 Hz, and below 1 Hz there is no guide value).
//!
//! DIN 4150-3 is about short-term vibration (events such as blasting or a pile driver's
//! blows) and the largest velocity component at the foundation; a road's PSD is the
//! long-term average of a random process, so a PPV estimated from it
//! ([`crate::assess::stats::TimeStats::expected_abs_max`]) is only an indication.

use serde::Serialize;

/// The stated source of the table, for labels.
pub const DIN4150_SOURCE: &str =
    "DIN 4150-3:1999 Table 1 (short-term, foundation), as commonly reproduced; check against the standard";

/// One line of the table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DinLine {
    /// Line number of the table (1, 2, 3).
    pub line: u8,
    /// The kind of structure.
    pub structure: &'static str,
    /// Guide PPV at 1, 10, 50 and 100 Hz, mm/s; linear in frequency between them.
    pub knots_mm_s: [f64; 4],
}

/// The knots' frequencies, Hz.
pub const DIN_KNOTS_HZ: [f64; 4] = [1.0, 10.0, 50.0, 100.0];

/// The three lines (see the [module docs](self)).
pub const DIN4150_LINES: [DinLine; 3] = [
    DinLine {
        line: 1,
        structure: "commercial, industrial and similar buildings",
        knots_mm_s: [20.0, 20.0, 40.0, 50.0],
    },
    DinLine {
        line: 2,
        structure: "dwellings and similar buildings",
        knots_mm_s: [5.0, 5.0, 15.0, 20.0],
    },
    DinLine {
        line: 3,
        structure: "structures sensitive to vibration or of great intrinsic value",
        knots_mm_s: [3.0, 3.0, 8.0, 10.0],
    },
];

impl DinLine {
    /// The guide value at the dominant frequency `f_hz`, mm/s: linear interpolation in
    /// frequency between 1, 10, 50 and 100 Hz (DIN 4150-3:1999 Table 1 as reproduced), the
    /// 100 Hz value above 100 Hz; `None` below 1 Hz or for a frequency that is not finite.
    ///
    /// ```
    /// use groundvib_engine::assess::din4150::DIN4150_LINES;
    /// // Dwellings at 30 Hz: halfway from 5 mm/s (10 Hz) to 15 mm/s (50 Hz).
    /// assert_eq!(DIN4150_LINES[1].guide_mm_s(30.0), Some(10.0));
    /// assert_eq!(DIN4150_LINES[1].guide_mm_s(0.5), None);
    /// ```
    pub fn guide_mm_s(&self, f_hz: f64) -> Option<f64> {
        if !(f_hz.is_finite() && f_hz >= DIN_KNOTS_HZ[0]) {
            return None;
        }
        let k = &self.knots_mm_s;
        for i in 0..3 {
            let (f0, f1) = (DIN_KNOTS_HZ[i], DIN_KNOTS_HZ[i + 1]);
            if f_hz <= f1 {
                return Some(k[i] + (k[i + 1] - k[i]) * (f_hz - f0) / (f1 - f0));
            }
        }
        Some(k[3])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_at_the_knots_and_between_them() {
        let want = [
            [20.0, 20.0, 40.0, 50.0],
            [5.0, 5.0, 15.0, 20.0],
            [3.0, 3.0, 8.0, 10.0],
        ];
        for (l, w) in DIN4150_LINES.iter().zip(want) {
            for (f, x) in DIN_KNOTS_HZ.iter().zip(w) {
                assert_eq!(l.guide_mm_s(*f), Some(x), "line {} at {f} Hz", l.line);
            }
            // flat 1–10 Hz, held above 100 Hz
            assert_eq!(l.guide_mm_s(4.0), Some(w[0]));
            assert_eq!(l.guide_mm_s(250.0), Some(w[3]));
        }
        // linear in frequency within the ranges
        assert!((DIN4150_LINES[0].guide_mm_s(20.0).unwrap() - 25.0).abs() < 1e-12);
        assert!((DIN4150_LINES[0].guide_mm_s(75.0).unwrap() - 45.0).abs() < 1e-12);
        assert!((DIN4150_LINES[1].guide_mm_s(60.0).unwrap() - 16.0).abs() < 1e-12);
        assert!((DIN4150_LINES[2].guide_mm_s(30.0).unwrap() - 5.5).abs() < 1e-12);
        assert!((DIN4150_LINES[2].guide_mm_s(90.0).unwrap() - 9.6).abs() < 1e-12);
        for bad in [0.99, 0.0, -5.0, f64::NAN, f64::INFINITY] {
            assert_eq!(DIN4150_LINES[1].guide_mm_s(bad), None, "{bad}");
        }
    }
}
