//! What every kind of chart draws, call by call, on a recording backend: each chart's calls
//! are checked against a digest recorded before the chart module was split (issue 24), so a
//! refactor that moves a pixel fails here. A change meant to draw differently updates the
//! digests: run with `GROUNDVIB_CALLS_DIR=dir` before and after it to see, call by call, what
//! it changed (the files also hold the layout drawn).

use groundvib_chart::palette::*;
use groundvib_chart::record::Record;
use groundvib_chart::*;
use plotters::prelude::{IntoDrawingArea, RGBColor, WHITE};

fn log(name: &str, w: u32, h: u32, s: &Chart) -> Record {
    let (r, layout) = Record::chart(s, w, h).unwrap();
    r.keep(name, &layout).unwrap();
    r
}

fn line(label: &str, color: RGBColor, dash: Dash, width: f64, pts: Vec<(f64, f64)>) -> Line {
    Line {
        label: label.into(),
        color,
        dash,
        width,
        points: pts,
    }
}

fn curve(n: usize, f: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let x = 0.5 * 200f64.powf(i as f64 / (n - 1) as f64);
            (x, f(x))
        })
        .collect()
}

fn samples() -> Vec<(&'static str, u32, u32, Chart)> {
    let mut out = Vec::new();
    // a stage plot cut below the range, at two pixel ratios
    for (name, w, h, dpr) in [("stage1", 380, 240, 1.0), ("stage3", 1050, 660, 3.0)] {
        let mut s = Chart::new(
            "Half-space response |H(a, ω)|² (eq. 13)",
            "Frequency (Hz)",
            "|H|² ((m/N)²)",
            (0.5, 100.0),
        );
        s.y_floor = 1e-10;
        s.dpr = dpr;
        s.lines.push(line(
            "halfspace",
            BLUE,
            Dash::Solid,
            1.8,
            curve(160, |f| {
                if f < 60.0 {
                    4e-20 * (1.0 + 0.2 * (f / 10.0).ln().cos())
                } else {
                    0.0
                }
            }),
        ));
        s.markers.push(Marker {
            x: 8.0,
            label: String::new(),
            color: VERMILLION,
            dash: Dash::Dashed,
        });
        out.push((name, w, h, s));
    }
    // a legend inside in a free corner, then one moved above by a zigzag
    let falling = || -> Vec<Line> {
        [(1.0, BLUE), (2.0, ORANGE)]
            .into_iter()
            .map(|(k, c)| {
                line(
                    "falling",
                    c,
                    Dash::Long,
                    2.0,
                    (1..=100)
                        .map(|f| (f as f64, k * 1e-9 / (f as f64).powi(2)))
                        .collect(),
                )
            })
            .collect()
    };
    let mut s = Chart::new("", "Frequency (Hz)", "PSD", (1.0, 100.0));
    s.legend = Legend::Inside;
    s.lines = falling();
    let mut z = Chart::new("", "Frequency (Hz)", "PSD", (1.0, 100.0));
    z.legend = Legend::Inside;
    z.lines = falling();
    z.lines.push(line(
        "zigzag",
        GREEN,
        Dash::Dotted,
        1.0,
        (1..=100)
            .map(|f| (f as f64, if f % 2 == 0 { 1e-9 } else { 1e-17 }))
            .collect(),
    ));
    out.push(("inside", 760, 480, s));
    out.push(("zigzag", 760, 480, z));
    // marker labels in rows on a linear x axis
    let mut s = Chart::new(
        "Integrand at f = 1.9 Hz",
        "γ (rad/m)",
        "Integrand (log scale)",
        (-2.6, 2.6),
    );
    s.x_log = false;
    s.dpr = 2.0;
    s.lines.push(line(
        "integrand",
        BLUE,
        Dash::Solid,
        1.6,
        (0..200)
            .map(|i| {
                let g = -2.6 + 5.2 * i as f64 / 199.0;
                (g, 1e-13 * (-(g * 10.0).powi(2)).exp())
            })
            .collect(),
    ));
    for (x, l, c) in [
        (-0.0662, "−ω/v_R", GREEN),
        (0.0662, "+ω/v_R", ORANGE),
        (0.0608, "(+Ω1 − ω)/v", SKY),
        (-0.398, "−ω/v", PURPLE),
        (-0.73, "(−Ω1 − ω)/v", BLACK_OI),
    ] {
        s.markers.push(Marker {
            x,
            label: l.into(),
            color: c,
            dash: Dash::Dotted,
        });
    }
    out.push(("markers", 2340, 780, s));
    // bars and criteria, the legend above carrying the "below" entry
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
    for (k, v) in [(0, 3e-3), (1, 1e-4), (2, 2e-6)] {
        b.lines.push(line(
            &format!("criterion {k} (FTA 2018 Table 6-8), 90 VdB"),
            LINE_STYLES[k].0,
            LINE_STYLES[k].1,
            1.6,
            vec![(0.9, v), (90.0, v)],
        ));
    }
    out.push(("bars", 580, 362, b));
    // a linear plot with a faint band, a fill, a line above the range and a wrapped title
    let mut c = Chart::new(
        "Coherence of each pair of stations against frequency, with the analysis band shaded",
        "Frequency (Hz)",
        "Coherence γ² of the pair, a long description that wraps",
        (0.0, 50.0),
    );
    c.x_log = false;
    c.y_log = false;
    c.y_fixed = Some((0.0, 1.05));
    c.legend = Legend::Above;
    c.dpr = 1.5;
    c.font_px = 13.0;
    c.bars = Some(Bars {
        label: "analysis band 5–20 Hz".into(),
        color: BLACK_OI,
        bars: vec![(5.0, 20.0, 1.05)],
        alpha: 0.06,
    });
    c.fill = Some(Fill {
        label: "p10–p90".into(),
        color: SKY,
        alpha: 0.35,
        lo: (0..=50)
            .map(|i| (i as f64, 0.3 + 0.005 * i as f64))
            .collect(),
        hi: (0..=50)
            .map(|i| (i as f64, 0.6 + 0.01 * i as f64))
            .collect(),
    });
    c.lines.push(line(
        "A → B",
        VERMILLION,
        Dash::Solid,
        1.5,
        (0..=50)
            .map(|i| (i as f64, 0.5 + 0.7 * (i as f64 / 8.0).sin()))
            .collect(),
    ));
    c.markers.push(Marker {
        x: 12.0,
        label: "τ".into(),
        color: ORANGE,
        dash: Dash::Long,
    });
    out.push(("linear", 640, 400, c));
    // an empty plot, and a plot too small for its texts
    out.push(("empty", 300, 200, Chart::new("", "x", "y", (1.0, 10.0))));
    let mut t = Chart::new("Tiny", "Frequency (Hz)", "y", (1.0, 1000.0));
    t.lines
        .push(line("a", BLUE, Dash::Dashed, 1.0, curve(20, |f| f)));
    out.push(("tiny", 90, 60, t));
    out
}

/// A strip of stacked plots, aligned on the widest y labels (as the measured records are).
fn strips() -> Record {
    let r = Record::new(600, 420);
    let root = r.clone().into_drawing_area();
    root.fill(&WHITE).unwrap();
    let (top, bottom) = root.split_vertically(200);
    let mut plots = Vec::new();
    for (k, area) in [top, bottom].into_iter().enumerate() {
        let mut p = Chart::new("", if k == 1 { "Time (s)" } else { "" }, "", (0.0, 10.0));
        p.x_log = false;
        p.y_log = false;
        p.y_fixed = Some((-1e-3 * (k + 1) as f64, 1e-3 * (k + 1) as f64));
        p.x_labels = k == 1;
        p.lines.push(line(
            "s",
            LINE_STYLES[k].0,
            Dash::Solid,
            1.0,
            (0..100)
                .map(|i| (i as f64 / 10.0, 2e-3 * (i as f64).sin()))
                .collect(),
        ));
        plots.push((area, p));
    }
    let left = plots
        .iter()
        .map(|(a, p)| layout_on(a, p).unwrap().plot.x0)
        .fold(0.0, f64::max);
    let mut layouts = Vec::new();
    for (area, mut p) in plots {
        p.min_left = left;
        layouts.push(draw_on(&area, &p).unwrap());
    }
    root.present().unwrap();
    r.keep("strips", &layouts).unwrap();
    r
}

/// The digest of each chart's calls, as drawn before the split.
const DIGESTS: [(&str, u64); 10] = [
    ("stage1", 0x7a98_2caa_d167_18af),
    ("stage3", 0x71c6_0f57_e09a_0356),
    ("inside", 0x2f32_bc24_137a_9313),
    ("zigzag", 0x885a_a4ae_26f8_e6ca),
    ("markers", 0x1fc5_9259_57b8_9a69),
    ("bars", 0xbc7f_c354_d69a_1efd),
    ("linear", 0x9e22_eb1b_8551_6629),
    ("empty", 0xa82b_7f55_912d_480b),
    ("tiny", 0xa209_d56d_ca89_f44a),
    ("strips", 0x4ff3_d312_6842_bc93),
];

#[test]
fn every_kind_of_chart_draws_as_recorded() {
    let mut drawn: Vec<(String, u64)> = samples()
        .iter()
        .map(|(name, w, h, s)| (name.to_string(), log(name, *w, *h, s).digest()))
        .collect();
    drawn.push(("strips".into(), strips().digest()));
    let expected: Vec<(String, u64)> = DIGESTS.iter().map(|(n, d)| (n.to_string(), *d)).collect();
    let shown = |v: &[(String, u64)]| -> Vec<String> {
        v.iter()
            .map(|(n, d)| format!("(\"{n}\", {d:#018x})"))
            .collect()
    };
    assert_eq!(shown(&drawn), shown(&expected));
}
