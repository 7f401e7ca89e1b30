//! What every kind of chart draws, call by call, on a recording backend (temporary check of
//! the chart module's refactor: the logs are written to `$GROUNDVIB_CALLS_DIR`).

use crate::plot::{self, Band, Role, Series};
use crate::record::Record;
use crate::small::*;
use crate::Options;
use groundvib_engine::{Convention, Curve, Quantity};
use plotters::prelude::{IntoDrawingArea, RGBColor, WHITE};

fn log(name: &str, w: u32, h: u32, s: &Small) -> Record {
    let r = Record::new(w, h);
    let root = r.clone().into_drawing_area();
    root.fill(&WHITE).unwrap();
    let p = draw_on(&root, s).unwrap();
    root.present().unwrap();
    r.push(format!("{p:?}"));
    if let Ok(dir) = std::env::var("GROUNDVIB_CALLS_DIR") {
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(format!("{dir}/{name}.txt"), r.text()).unwrap();
    }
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

fn samples() -> Vec<(&'static str, u32, u32, Small)> {
    let mut out = Vec::new();
    // a stage plot cut below the range, at two pixel ratios
    for (name, w, h, dpr) in [("stage1", 380, 240, 1.0), ("stage3", 1050, 660, 3.0)] {
        let mut s = Small::new(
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
    let mut s = Small::new("", "Frequency (Hz)", "PSD", (1.0, 100.0));
    s.legend = Legend::Inside;
    for (k, c) in [(1.0, BLUE), (2.0, ORANGE)] {
        s.lines.push(line(
            "falling",
            c,
            Dash::Long,
            2.0,
            (1..=100)
                .map(|f| (f as f64, k * 1e-9 / (f as f64).powi(2)))
                .collect(),
        ));
    }
    let mut z = Small::new("", "Frequency (Hz)", "PSD", (1.0, 100.0));
    z.legend = Legend::Inside;
    z.lines = std::mem::take(&mut s.lines);
    s.lines = z
        .lines
        .iter()
        .map(|l| line(&l.label, l.color, l.dash, l.width, l.points.clone()))
        .collect();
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
    let mut s = Small::new(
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
    let mut b = Small::new(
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
    let mut c = Small::new(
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
    out.push(("empty", 300, 200, Small::new("", "x", "y", (1.0, 10.0))));
    let mut t = Small::new("Tiny", "Frequency (Hz)", "y", (1.0, 1000.0));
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
        let mut p = Small::new("", if k == 1 { "Time (s)" } else { "" }, "", (0.0, 10.0));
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
    let mut plans = Vec::new();
    for (area, mut p) in plots {
        p.min_left = left;
        plans.push(draw_on(&area, &p).unwrap());
    }
    root.present().unwrap();
    r.push(format!("{plans:?}"));
    if let Ok(dir) = std::env::var("GROUNDVIB_CALLS_DIR") {
        std::fs::write(format!("{dir}/strips.txt"), r.text()).unwrap();
    }
    r
}

fn psd(db: bool, stale: bool) -> Small {
    let pts = curve(300, |f| 1e-9 / (1.0 + (f / 8.0).powi(4)));
    let c = Curve {
        frequency_hz: pts.iter().map(|p| p.0).collect(),
        psd: pts.iter().map(|p| p.1).collect(),
        unit: "(m/s^2)^2/Hz".into(),
        quantity: Quantity::Acceleration,
        convention: Convention::OneSidedHz,
        evaluations: vec![0; pts.len()],
        converged: true,
        cell_averaged: false,
    };
    let extra = vec![
        Series {
            label: "station 1".into(),
            color: plot::station_color(0),
            dash: Dash::Solid,
            role: Role::Measured,
            distance_m: 10.0,
            points: pts.iter().map(|p| (p.0, p.1 * 0.7)).collect(),
        },
        Series {
            label: "pin 1".into(),
            color: LINE_STYLES[2].0,
            dash: LINE_STYLES[2].1,
            role: Role::Pin,
            distance_m: 10.0,
            points: pts.iter().map(|p| (p.0, p.1 * 3.0)).collect(),
        },
    ];
    let band = Band {
        label: "p10–p90".into(),
        p50_label: "p50".into(),
        stale,
        points: pts
            .iter()
            .map(|p| (p.0, p.1 * 0.5, p.1 * 1.1, p.1 * 2.0))
            .collect(),
    };
    let o = Options {
        db,
        dpr: 2.0,
        ..Options::default()
    };
    plot::chart(&c, "model at a = 10 m", &extra, Some(&band), &o).unwrap()
}

#[test]
fn every_kind_of_chart_draws_as_recorded() {
    let mut digests = Vec::new();
    let mut all = samples();
    all.push(("psd_log", 1400, 800, psd(false, false)));
    all.push(("psd_db", 1400, 800, psd(true, true)));
    for (name, w, h, s) in &all {
        digests.push((name.to_string(), log(name, *w, *h, s).digest()));
    }
    digests.push(("strips".into(), strips().digest()));
    for (n, d) in &digests {
        println!("{n} {d:#018x}");
    }
}
