//! The layout's guarantees, with text measured as a sans-serif font's.

use super::*;
use crate::palette::{BLUE, GREEN, LINE_STYLES, SKY, VERMILLION};
use crate::spec::{Bars, Dash, Line, Marker};

/// A text measure like a sans-serif font's: 0.58 em per character, 1.15 em high.
fn measure(t: &str, size: f64) -> (f64, f64) {
    (0.58 * size * t.chars().count() as f64, 1.15 * size)
}

fn stage(points: Vec<(f64, f64)>) -> Chart {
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

fn check_inside_and_apart(p: &Layout) {
    let boxes = p.text_boxes();
    for (i, a) in boxes.iter().enumerate() {
        assert!(a.within(&p.canvas), "{a:?} outside {:?}", p.canvas);
        for b in &boxes[i + 1..] {
            assert!(!a.intersects(b), "{a:?} meets {b:?}");
        }
    }
    let (xt, yt) = p.tick_texts();
    assert!(xt.len() >= 2 && yt.len() >= 2, "{xt:?} {yt:?}");
    for t in xt.iter().chain(&yt) {
        assert!(!t.contains('e'), "{t}");
    }
}

#[test]
fn a_stage_plot_has_numbers_on_both_axes_inside_the_canvas() {
    // a half-space-like response: nearly flat, then falling to zero above 60 Hz
    let pts: Vec<(f64, f64)> = (0..160)
        .map(|i| {
            let f = 0.5 * 200f64.powf(i as f64 / 159.0);
            let v = if f < 60.0 {
                4e-20 * (1.0 + 0.2 * (f / 10.0).ln().cos())
            } else {
                0.0
            };
            (f, v)
        })
        .collect();
    for (w, h, dpr) in [(380.0, 240.0, 1.0), (1050.0, 660.0, 3.0)] {
        let mut s = stage(pts.clone());
        s.dpr = dpr;
        let p = layout(&s, w, h, &measure).unwrap();
        check_inside_and_apart(&p);
        assert!(p.font >= 12.0 * dpr);
        // cut at about 60 Hz with one mark and the text
        assert_eq!(p.clips.len(), 1);
        assert!(p.clip_text.as_ref().unwrap().text.starts_with("below "));
        assert!(p.clip_text.as_ref().unwrap().rect.within(&p.plot));
    }
    // a flat curve spans less than a decade and still has two numbered y ticks
    let flat: Vec<(f64, f64)> = (0..50).map(|i| (0.5 + i as f64, 1.2e5)).collect();
    let p = layout(&stage(flat), 380.0, 240.0, &measure).unwrap();
    check_inside_and_apart(&p);
    assert!(p.clips.is_empty() && p.clip_text.is_none());
}

#[test]
fn an_inside_legend_takes_a_free_corner_or_moves_above() {
    let line = |label: &str, pts: Vec<(f64, f64)>| Line {
        label: label.into(),
        color: BLUE,
        dash: Dash::Solid,
        width: 2.0,
        points: pts,
    };
    let mut s = Chart::new("", "Frequency (Hz)", "PSD", (1.0, 100.0));
    s.legend = Legend::Inside;
    // two lines falling from the top left: the lower right corner is free
    for k in [1.0, 2.0] {
        s.lines.push(line(
            "falling",
            (1..=100)
                .map(|f| (f as f64, k * 1e-9 / (f as f64).powi(2)))
                .collect(),
        ));
    }
    let p = layout(&s, 760.0, 480.0, &measure).unwrap();
    let lg = p.legend.as_ref().unwrap();
    assert!(lg.inside && lg.covers == 0, "{lg:?}");
    assert!(lg.frame.x0 > p.plot.x0 + p.plot.w() / 2.0, "{lg:?}");
    // a line through every corner: the legend goes above the plot area
    s.lines.push(line(
        "zigzag",
        (1..=100)
            .map(|f| (f as f64, if f % 2 == 0 { 1e-9 } else { 1e-17 }))
            .collect(),
    ));
    let p = layout(&s, 760.0, 480.0, &measure).unwrap();
    let lg = p.legend.as_ref().unwrap();
    assert!(!lg.inside && lg.frame.y1 <= p.plot.y0, "{lg:?}");
    check_inside_and_apart(&p);
}

#[test]
fn marker_labels_go_above_the_plot_and_the_legend_above_covers_nothing() {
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
    for (w, h) in [(2340.0, 780.0), (1050.0, 600.0)] {
        let p = layout(&s, w, h, &measure).unwrap();
        check_inside_and_apart(&p);
        for l in p.marker_labels.iter().flatten() {
            assert!(l.rect.y1 <= p.plot.y0, "{l:?} above {:?}", p.plot);
        }
    }
    // bars and two criteria with a legend above the plot area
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
    let p = layout(&b, 580.0, 362.0, &measure).unwrap();
    check_inside_and_apart(&p);
    let lg = p.legend.as_ref().unwrap();
    assert!(!lg.inside && lg.frame.y1 <= p.plot.y0);
    assert!(lg.frame.within(&p.canvas));
    // the bar below the range is marked, not drawn along the axis, and the legend says so
    assert_eq!(p.bars.iter().filter(|b| b.is_none()).count(), 1);
    assert_eq!(p.clips.len(), 1);
    let t = p.clip_text.as_ref().unwrap();
    assert_eq!(t.text, "below 10⁻¹¹");
    assert!(
        lg.clip_sample.is_some() && t.rect.within(&lg.frame),
        "{t:?} {lg:?}"
    );
}
