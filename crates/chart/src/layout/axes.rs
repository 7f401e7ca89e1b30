//! The axes: the room below the plot for the x axis, the plot area from the widths of the y
//! tick labels and description and the x tick labels' count, the tick labels placed (inside
//! the canvas, none meeting another) and the axis descriptions.

use super::{Cx, PlacedText, PlacedTick};
use crate::geometry::{wrap, Rect, Scale};
use crate::ticks::{linear_ticks, log_ticks, Tick};

/// The plot area and what was laid out to find it.
pub(super) struct Area {
    /// The plot area inside the axes.
    pub(super) plot: Rect,
    /// The x axis' ticks, not yet placed.
    pub(super) x_ticks: Vec<Tick>,
    /// The y axis' ticks, not yet placed.
    pub(super) y_ticks: Vec<Tick>,
    /// The y description's lines.
    pub(super) y_lines: Vec<String>,
}

/// The ticks of an axis with at most `n` numbered.
fn ticks_of(a: Scale, n: usize) -> Vec<Tick> {
    if a.log {
        log_ticks(a.lo, a.hi, n)
    } else {
        linear_ticks(a.lo, a.hi, n)
    }
}

/// The room below the plot area: the x tick labels and the x description (a half padding
/// for a plot without them).
pub(super) fn bottom(cx: &Cx<'_>) -> f64 {
    let (s, pad, gap) = (cx.s, cx.pad, cx.gap);
    let x_desc_h = (cx.measure)(&s.x_desc, cx.font).1;
    // the same sums in the same order as ever (a float sum depends on its order)
    if !s.x_labels {
        pad / 2.0
    } else if s.x_desc.is_empty() {
        pad + cx.line_h + cx.tick_len + gap
    } else {
        pad + x_desc_h + gap + cx.line_h + cx.tick_len + gap
    }
}

/// The plot area below `band_top` and `rows` rows of marker labels, `bottom` above the
/// canvas' lower edge, with its ticks: the left edge from the y labels and description, the
/// number of x labels from the widest.
pub(super) fn area(cx: &Cx<'_>, band_top: f64, bottom: f64, rows: usize) -> Area {
    let Cx {
        s,
        w,
        h,
        measure,
        d,
        font,
        pad,
        gap,
        tick_len,
        line_h,
        row_h,
        ..
    } = *cx;
    let plot_top = band_top + rows as f64 * row_h + if rows > 0 { gap } else { 0.0 };
    // room for the top y label's upper half
    let plot_top = plot_top.max(band_top + line_h / 2.0);
    let plot_h = (h - bottom - plot_top).max(4.0 * d);
    // y ticks
    let max_y = ((plot_h / (line_h * 1.8)).floor() as usize).max(2);
    let yt = ticks_of(cx.y, max_y);
    let y_label_w = yt
        .iter()
        .filter_map(|t| t.label.as_ref())
        .map(|l| measure(l, font).0)
        .fold(0.0, f64::max);
    // y description, wrapped to the height below the title
    let col = |t: &str| measure(t, font).0;
    let y_lines = wrap(&s.y_desc, (h - band_top - pad).max(10.0 * d), &col);
    let left =
        (pad + y_lines.len() as f64 * line_h + gap + y_label_w + tick_len + gap).max(s.min_left);
    // x ticks, with the count from the widest label
    let first = ticks_of(cx.x, 8);
    let widest = |t: &[Tick]| {
        t.iter()
            .filter_map(|t| t.label.as_ref())
            .map(|l| measure(l, font).0)
            .fold(0.0, f64::max)
    };
    let right = pad + widest(&first) / 2.0;
    let plot_w = (w - left - right).max(4.0 * d);
    let room = |t: &[Tick]| ((plot_w / (1.6 * widest(t) + 3.0 * gap)).floor() as usize).max(2);
    let mut xt = ticks_of(cx.x, room(&first));
    // finer steps may need more digits: fewer labels then
    let numbered = |t: &[Tick]| t.iter().filter(|t| t.label.is_some()).count();
    if numbered(&xt) > room(&xt) {
        xt = ticks_of(cx.x, room(&xt));
    }
    Area {
        plot: Rect {
            x0: left,
            y0: plot_top,
            x1: left + plot_w,
            y1: plot_top + plot_h,
        },
        x_ticks: xt,
        y_ticks: yt,
        y_lines,
    }
}

/// The ticks placed: y labels right-aligned left of the axis, x labels centred below it,
/// each kept inside the canvas; a label meeting an earlier one is left out (numbered ticks
/// first, from the bottom: the lowest and highest keep their labels). `(x, y)` ticks.
pub(super) fn ticks(
    cx: &Cx<'_>,
    plot: &Rect,
    xt: Vec<Tick>,
    yt: Vec<Tick>,
) -> (Vec<PlacedTick>, Vec<PlacedTick>) {
    let Cx {
        s,
        w,
        h,
        measure,
        d,
        font,
        gap,
        tick_len,
        x,
        y,
        ..
    } = *cx;
    let mut taken: Vec<Rect> = Vec::new();
    let place = |text: &str, r: Rect, taken: &mut Vec<Rect>| -> Option<(String, Rect)> {
        let dx = (-r.x0).max(0.0) - (r.x1 - w).max(0.0);
        let dy = (-r.y0).max(0.0) - (r.y1 - h).max(0.0);
        let r = Rect {
            x0: r.x0 + dx,
            x1: r.x1 + dx,
            y0: r.y0 + dy,
            y1: r.y1 + dy,
        };
        if taken.iter().any(|o| o.intersects(&r.grown(d))) {
            return None;
        }
        taken.push(r);
        Some((text.to_string(), r))
    };
    let mut place_all = |ticks: &mut Vec<PlacedTick>| {
        for t in ticks.iter_mut() {
            if let Some((l, r)) = t.label.take() {
                t.label = place(&l, r, &mut taken);
            }
        }
    };
    let inside = |a: Scale, t: &Tick| (-1e-9..=1.0 + 1e-9).contains(&a.t(t.value));
    let mut y_ticks: Vec<PlacedTick> = yt
        .into_iter()
        .filter(|t| inside(y, t))
        .map(|t| (plot.y1 - y.t(t.value) * plot.h(), t))
        .map(|(py, t)| PlacedTick {
            px: py,
            major: t.major,
            label: t.label.map(|l| {
                let (tw, th) = measure(&l, font);
                (
                    l,
                    Rect::new(plot.x0 - tick_len - gap - tw, py - th / 2.0, tw, th),
                )
            }),
        })
        .collect();
    place_all(&mut y_ticks);
    let mut x_ticks: Vec<PlacedTick> = xt
        .into_iter()
        .filter(|t| inside(x, t))
        .map(|t| (plot.x0 + x.t(t.value) * plot.w(), t))
        .map(|(px, t)| PlacedTick {
            px,
            major: t.major,
            label: t.label.map(|l| {
                let (tw, th) = measure(&l, font);
                (
                    l,
                    Rect::new(px - tw / 2.0, plot.y1 + tick_len + gap, tw, th),
                )
            }),
        })
        .collect();
    x_ticks.sort_by(|a, b| a.px.total_cmp(&b.px));
    if !s.x_labels {
        for t in x_ticks.iter_mut() {
            t.label = None;
        }
    }
    place_all(&mut x_ticks);
    (x_ticks, y_ticks)
}

/// The x description centred below the plot area, and the lines `y_lines` of the y
/// description (each a quarter turn, centred on the plot area's height below `band_top`).
pub(super) fn descriptions(
    cx: &Cx<'_>,
    plot: &Rect,
    band_top: f64,
    y_lines: Vec<String>,
) -> (PlacedText, Vec<PlacedText>) {
    let Cx {
        s,
        w,
        h,
        measure,
        font,
        pad,
        line_h,
        ..
    } = *cx;
    let (xw, xh) = if s.x_labels && !s.x_desc.is_empty() {
        measure(&s.x_desc, font)
    } else {
        (0.0, 0.0)
    };
    let x_desc = PlacedText {
        text: s.x_desc.clone(),
        rect: Rect::new(
            (plot.x0 + plot.w() / 2.0 - xw / 2.0).clamp(0.0, (w - xw).max(0.0)),
            h - pad - xh,
            xw.min(w),
            xh,
        ),
    };
    let y_desc: Vec<PlacedText> = y_lines
        .into_iter()
        .enumerate()
        .map(|(i, t)| {
            let len = measure(&t, font).0;
            let lo = band_top + len / 2.0;
            let cy = (plot.y0 + plot.h() / 2.0).clamp(lo, (h - len / 2.0 - pad).max(lo));
            let x = pad + i as f64 * line_h;
            PlacedText {
                text: t,
                rect: Rect::new(x, cy - len / 2.0, line_h, len),
            }
        })
        .collect();
    (x_desc, y_desc)
}
