//! Charts as the explorer draws them, for the tests of what a layout guarantees
//! (`layout/tests.rs`) and of what a chart draws (`render/tests.rs`).

use crate::palette::{BLUE, GREEN, LINE_STYLES, SKY, VERMILLION};
use crate::spec::{Bars, Chart, Dash, Legend, Line, Marker};

/// A text measure like a sans-serif font's: 0.58 em per character, 1.15 em high.
pub(crate) fn measure(t: &str, size: f64) -> (f64, f64) {
    (0.58 * size * t.chars().count() as f64, 1.15 * size)
}

/// A stage plot of the chain panel with one unlabelled marker.
pub(crate) fn stage(points: Vec<(f64, f64)>) -> Chart {
    let mut p = Chart::new(
        "Half-space response |H(a, ω)|² (eq. 13)",
        "Frequency (Hz)",
        "|H|² ((m/N)²)",
        (0.5, 100.0),
    );
    p.y_floor = 1e-10;
    p.lines.push(Line {
        label: "halfspace".into(),
        color: BLUE,
        dash: Dash::Solid,
        width: 1.8,
        points,
    });
    p.markers.push(Marker {
        x: 8.0,
        label: String::new(),
        color: VERMILLION,
        dash: Dash::Dashed,
    });
    p
}

/// A half-space-like response: nearly flat, then falling to zero above 60 Hz.
pub(crate) fn halfspace() -> Vec<(f64, f64)> {
    (0..160)
        .map(|i| {
            let f = 0.5 * 200f64.powf(i as f64 / 159.0);
            let v = if f < 60.0 {
                4e-20 * (1.0 + 0.2 * (f / 10.0).ln().cos())
            } else {
                0.0
            };
            (f, v)
        })
        .collect()
}

/// A solid blue line.
fn blue(label: &str, pts: Vec<(f64, f64)>) -> Line {
    Line {
        label: label.into(),
        color: BLUE,
        dash: Dash::Solid,
        width: 2.0,
        points: pts,
    }
}

/// Two lines falling from the top left, the legend inside: the lower right corner is free.
pub(crate) fn falling() -> Chart {
    let mut s = Chart::new("", "Frequency (Hz)", "PSD", (1.0, 100.0));
    s.legend = Legend::Inside;
    for k in [1.0, 2.0] {
        s.lines.push(blue(
            "falling",
            (1..=100)
                .map(|f| (f as f64, k * 1e-9 / (f as f64).powi(2)))
                .collect(),
        ));
    }
    s
}

/// A line through every corner of [`falling`]'s plot area.
pub(crate) fn zigzag() -> Line {
    blue(
        "zigzag",
        (1..=100)
            .map(|f| (f as f64, if f % 2 == 0 { 1e-9 } else { 1e-17 }))
            .collect(),
    )
}

/// The integrand at 1.9 Hz (paper parameters) with its labelled markers, some close
/// together, at 2 device pixels per CSS pixel.
pub(crate) fn integrand() -> Chart {
    let mut s = Chart::new(
        "Integrand at f = 1.9 Hz",
        "γ (rad/m)",
        "Integrand (log scale)",
        (-2.6, 2.6),
    );
    s.x_log = false;
    s.dpr = 2.0;
    s.lines.push(Line {
        label: "integrand".into(),
        color: BLUE,
        dash: Dash::Solid,
        width: 1.6,
        points: (0..200)
            .map(|i| {
                let g = -2.6 + 5.2 * i as f64 / 199.0;
                (g, 1e-13 * (-(g * 10.0).powi(2)).exp())
            })
            .collect(),
    });
    for (x, l) in [
        (-0.0662, "−ω/v_R"),
        (0.0662, "+ω/v_R"),
        (0.0608, "(+Ω1 − ω)/v"),
        (-0.398, "−ω/v"),
        (-0.73, "(−Ω1 − ω)/v"),
    ] {
        s.markers.push(Marker {
            x,
            label: l.into(),
            color: GREEN,
            dash: Dash::Dotted,
        });
    }
    s
}

/// Band bars (one below the range) and two criteria, the legend above the plot area.
pub(crate) fn band_bars() -> Chart {
    let mut b = Chart::new(
        "Band RMS velocity",
        "Band centre frequency (Hz)",
        "RMS (m/s)",
        (0.56, 90.0),
    );
    b.legend = Legend::Above;
    b.bars = Some(Bars {
        label: "band RMS velocity".into(),
        color: SKY,
        bars: vec![(0.56, 0.7, 1e-7), (0.7, 0.9, 2e-7), (70.0, 90.0, 1e-30)],
        alpha: 0.55,
    });
    for (k, v) in [(0, 3e-3), (1, 1e-4)] {
        b.lines.push(Line {
            label: format!("criterion {k} (FTA 2018 Table 6-8), 90 VdB"),
            color: LINE_STYLES[k].0,
            dash: LINE_STYLES[k].1,
            width: 1.6,
            points: vec![(0.9, v), (90.0, v)],
        });
    }
    b
}
