//! The layout's guarantees, with text measured as a sans-serif font's.

use super::*;
use crate::fixtures::{band_bars, falling, halfspace, integrand, measure, stage, zigzag};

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
    let pts = halfspace();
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
    // two lines falling from the top left: the lower right corner is free
    let mut s = falling();
    let p = layout(&s, 760.0, 480.0, &measure).unwrap();
    let lg = p.legend.as_ref().unwrap();
    assert!(lg.inside && lg.covers == 0, "{lg:?}");
    assert!(lg.frame.x0 > p.plot.x0 + p.plot.w() / 2.0, "{lg:?}");
    // a line through every corner: the legend goes above the plot area
    s.lines.push(zigzag());
    let p = layout(&s, 760.0, 480.0, &measure).unwrap();
    let lg = p.legend.as_ref().unwrap();
    assert!(!lg.inside && lg.frame.y1 <= p.plot.y0, "{lg:?}");
    check_inside_and_apart(&p);
}

#[test]
fn marker_labels_go_above_the_plot_and_the_legend_above_covers_nothing() {
    let s = integrand();
    for (w, h) in [(2340.0, 780.0), (1050.0, 600.0)] {
        let p = layout(&s, w, h, &measure).unwrap();
        check_inside_and_apart(&p);
        for l in p.marker_labels.iter().flatten() {
            assert!(l.rect.y1 <= p.plot.y0, "{l:?} above {:?}", p.plot);
        }
    }
    // bars and two criteria with a legend above the plot area
    let b = band_bars();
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
