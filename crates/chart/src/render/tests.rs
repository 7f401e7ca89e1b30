//! What every kind of chart draws, call by call, on a recording backend: each chart's calls
//! are checked against a digest recorded before the chart module was split (issue 24), so a
//! refactor that moves a pixel fails here. A change meant to draw differently updates the
//! digests: run with `GROUNDVIB_CALLS_DIR=dir` before and after it to see, call by call, what
//! it changed (the files also hold the layout drawn).

use plotters::prelude::{IntoDrawingArea, WHITE};

use super::{draw_on, layout_on};
use crate::fixtures::{band_bars, falling, halfspace, integrand, stage, zigzag};
use crate::palette::{BLACK_OI, BLUE, LINE_STYLES, ORANGE, SKY, VERMILLION};
use crate::record::Record;
use crate::spec::{Bars, Chart, Dash, Fill, Legend, Line, Marker};

/// The digest of each chart's calls, as drawn before the split.
const DIGESTS: [(&str, u64); 10] = [
    ("stage1", 0x7a98_2caa_d167_18af),
    ("stage3", 0x71c6_0f57_e09a_0356),
    ("inside", 0x44b7_ebd2_fa7e_97c4),
    ("zigzag", 0x7be8_6ab9_9486_91d3),
    ("markers", 0x5f6e_d69e_121a_3c9d),
    ("bars", 0x937e_d28f_fd17_2be0),
    ("linear", 0x9e22_eb1b_8551_6629),
    ("empty", 0xa82b_7f55_912d_480b),
    ("tiny", 0x86ce_8153_fa23_af64),
    ("strips", 0x4ff3_d312_6842_bc93),
];

/// A linear plot with a faint band, a shaded area, a line above the range and a marker,
/// its title and y description wrapped.
fn linear() -> Chart {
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
    let ramp = |a: f64, b: f64| (0..=50).map(|i| (i as f64, a + b * i as f64)).collect();
    c.fill = Some(Fill {
        label: "p10–p90".into(),
        color: SKY,
        alpha: 0.35,
        lo: ramp(0.3, 0.005),
        hi: ramp(0.6, 0.01),
    });
    c.lines.push(Line {
        label: "A → B".into(),
        color: VERMILLION,
        dash: Dash::Solid,
        width: 1.5,
        points: (0..=50)
            .map(|i| (i as f64, 0.5 + 0.7 * (i as f64 / 8.0).sin()))
            .collect(),
    });
    c.markers.push(Marker {
        x: 12.0,
        label: "τ".into(),
        color: ORANGE,
        dash: Dash::Long,
    });
    c
}

/// Each chart, its name and canvas size.
fn charts() -> Vec<(&'static str, u32, u32, Chart)> {
    let mut stage3 = stage(halfspace());
    stage3.dpr = 3.0;
    let mut crossed = falling();
    crossed.lines.push(zigzag());
    let mut tiny = Chart::new("Tiny", "Frequency (Hz)", "y", (1.0, 1000.0));
    tiny.lines.push(Line {
        label: "a".into(),
        color: BLUE,
        dash: Dash::Dashed,
        width: 1.0,
        points: (0..20)
            .map(|i| 10f64.powf(i as f64 / 6.0))
            .map(|f| (f, f))
            .collect(),
    });
    vec![
        ("stage1", 380, 240, stage(halfspace())),
        ("stage3", 1050, 660, stage3),
        ("inside", 760, 480, falling()),
        ("zigzag", 760, 480, crossed),
        ("markers", 2340, 780, integrand()),
        ("bars", 580, 362, band_bars()),
        ("linear", 640, 400, linear()),
        ("empty", 300, 200, Chart::new("", "x", "y", (1.0, 10.0))),
        ("tiny", 90, 60, tiny),
    ]
}

/// Two stacked strips aligned on the wider y labels (as the measured records are).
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
        p.lines.push(Line {
            label: "s".into(),
            color: LINE_STYLES[k].0,
            dash: Dash::Solid,
            width: 1.0,
            points: (0..100)
                .map(|i| (i as f64 / 10.0, 2e-3 * (i as f64).sin()))
                .collect(),
        });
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

#[test]
fn every_kind_of_chart_draws_as_recorded() {
    let mut drawn: Vec<(String, u64)> = charts()
        .iter()
        .map(|(name, w, h, s)| {
            let (r, layout) = Record::chart(s, *w, *h).unwrap();
            r.keep(name, &layout).unwrap();
            (name.to_string(), r.digest())
        })
        .collect();
    drawn.push(("strips".into(), strips().digest()));
    let shown = |v: &mut dyn Iterator<Item = (String, u64)>| -> Vec<String> {
        v.map(|(n, d)| format!("(\"{n}\", {d:#018x})")).collect()
    };
    assert_eq!(
        shown(&mut drawn.into_iter()),
        shown(&mut DIGESTS.iter().map(|(n, d)| (n.to_string(), *d)))
    );
}

/// A title's `_{…}` runs are drawn as subscripts: smaller, lower and after the text before
/// them; the layout's title box is as wide as the runs drawn.
#[test]
fn a_title_draws_its_subscripts_smaller_and_lower() {
    let mut c = Chart::new("Road S_{yy}(β)", "Frequency (Hz)", "PSD", (1.0, 100.0));
    c.lines.push(crate::spec::Line {
        label: "road".into(),
        color: crate::palette::BLUE,
        dash: crate::spec::Dash::Solid,
        width: 1.5,
        points: vec![(1.0, 1e-6), (100.0, 1e-8)],
    });
    let (r, layout) = Record::chart(&c, 400, 300).unwrap();
    let text = r.text();
    let at = |run: &str| {
        text.lines()
            .find(|l| l.starts_with("text ") && l.contains(&format!("\"{run}\"")))
            .unwrap_or_else(|| panic!("{run} is drawn: {text}"))
            .to_owned()
    };
    // "text \"yy\" at x,y … 12px …": the position and the size of a run
    let place = |line: &str| -> (f64, f64, f64) {
        let mut words = line.split_whitespace();
        let xy = words
            .by_ref()
            .skip_while(|w| *w != "at")
            .nth(1)
            .unwrap()
            .to_owned();
        let (x, y) = xy.split_once(',').unwrap();
        let px = line.split_whitespace().find(|w| w.ends_with("px")).unwrap();
        (
            x.parse().unwrap(),
            y.parse().unwrap(),
            px.trim_end_matches("px").parse().unwrap(),
        )
    };
    let (road, yy, beta) = (place(&at("Road S")), place(&at("yy")), place(&at("(β)")));
    assert!(!text.contains("S_{yy}"), "the markup is not drawn");
    assert_eq!(layout.title.len(), 1);
    assert!(
        road.0 < yy.0 && yy.0 < beta.0,
        "in order: {road:?} {yy:?} {beta:?}"
    );
    assert!(
        yy.1 > road.1 && (beta.1 - road.1).abs() < 0.5,
        "the subscript lower"
    );
    assert!(
        yy.2 < road.2 && (beta.2 - road.2).abs() < 1e-9,
        "the subscript smaller"
    );
    // the title box is the plain text's width or less (the subscript is smaller)
    let plain = Record::chart(
        &Chart::new("Road Syy(β)", "Frequency (Hz)", "PSD", (1.0, 100.0)),
        400,
        300,
    )
    .unwrap()
    .1;
    assert!(
        layout.title[0].rect.x1 - layout.title[0].rect.x0
            <= plain.title[0].rect.x1 - plain.title[0].rect.x0 + 0.5
    );
}
