//! The legend: its keys (the bars, the shaded area, then the lines), above the plot area in
//! rows that flow across the canvas (carrying the "below …" entry when a curve is cut), or
//! inside the plot area in the corner its lines, bars and texts cross least.

use super::series::Drawn;
use super::{Cx, LegendLayout, PlacedText};
use crate::geometry::{crossings, flow, Rect, Side};
use crate::spec::Legend;

/// The legend's keys and the width of each entry (sample, gap, text).
pub(super) struct Keys<'a> {
    /// The keys' texts: the bars, the shaded area, then the lines.
    labels: Vec<&'a str>,
    /// The width of each entry, device pixels.
    entry_w: Vec<f64>,
    /// The width of an entry's sample.
    sample: f64,
}

impl<'a> Keys<'a> {
    /// The keys of `cx`'s chart, measured.
    pub(super) fn new(cx: &Cx<'a>) -> Self {
        let Cx {
            s,
            d,
            measure,
            font,
            gap,
            ..
        } = *cx;
        let labels: Vec<&str> = s
            .bars
            .iter()
            .map(|b| b.label.as_str())
            .chain(s.fill.iter().map(|f| f.label.as_str()))
            .chain(s.lines.iter().map(|l| l.label.as_str()))
            .collect();
        let sample = 24.0 * d;
        let entry_w = labels
            .iter()
            .map(|k| sample + gap + measure(k, font).0)
            .collect();
        Self {
            labels,
            entry_w,
            sample,
        }
    }

    /// Whether the layout draws a legend at `mode` (where there are two keys at least).
    pub(super) fn shown(&self, cx: &Cx<'_>, mode: Legend) -> bool {
        cx.mode != Legend::None && self.labels.len() > 1 && cx.mode == mode
    }

    /// An entry centred at height `cy` from the left edge `sx`: its sample's box and where its
    /// text starts (left, centre y).
    fn entry(&self, cx: &Cx<'_>, sx: f64, cy: f64) -> (Rect, (f64, f64)) {
        let row_h = cx.row_h;
        (
            Rect::new(sx, cy - row_h / 4.0, self.sample, row_h / 2.0),
            (sx + self.sample + cx.gap, cy),
        )
    }
}

/// The legend above the plot area from `top` down (`top` moves below it), and the "below …"
/// text as its last entry (an arrow and the text) when a curve leaves the range at
/// `first_side`.
pub(super) fn above(
    cx: &Cx<'_>,
    keys: &Keys<'_>,
    first_side: Option<Side>,
    top: &mut f64,
) -> (Option<LegendLayout>, Option<PlacedText>) {
    let Cx {
        w,
        measure,
        font,
        pad,
        gap,
        row_h,
        ..
    } = *cx;
    let sample = keys.sample;
    let mut widths = keys.entry_w.clone();
    let clip_entry = first_side.map(|side| {
        let t = cx.clip_words(side);
        widths.push(sample + gap + measure(&t, font).0);
        t
    });
    let at = flow(&widths, w - 2.0 * pad, 3.0 * gap);
    let rows = at.iter().map(|a| a.1 + 1).max().unwrap_or(0);
    let mut entries: Vec<(Rect, (f64, f64))> = at
        .iter()
        .map(|&(ox, row)| keys.entry(cx, pad + ox, *top + row as f64 * row_h + row_h / 2.0))
        .collect();
    let right = at
        .iter()
        .zip(&widths)
        .map(|(a, ew)| pad + a.0 + ew)
        .fold(0.0, f64::max);
    let mut clip_sample = None;
    let mut clip_in_legend = None;
    if let Some(text) = clip_entry {
        if let Some((sample_box, (tx, cy))) = entries.pop() {
            let (tw, th) = measure(&text, font);
            clip_in_legend = Some(PlacedText {
                text,
                rect: Rect::new(tx, cy - th / 2.0, tw, th),
            });
            clip_sample = Some(sample_box);
        }
    }
    let legend = LegendLayout {
        frame: Rect {
            x0: pad,
            y0: *top,
            x1: right.min(w - pad),
            y1: *top + rows as f64 * row_h,
        },
        inside: false,
        covers: 0,
        entries,
        clip_sample,
    };
    *top += rows as f64 * row_h + gap;
    (Some(legend), clip_in_legend)
}

/// The legend inside the plot area `plot`: the corner the lines, bars and the clip text
/// cross least.
pub(super) fn inside(
    cx: &Cx<'_>,
    keys: &Keys<'_>,
    plot: &Rect,
    drawn: &Drawn,
    clip_text: Option<&PlacedText>,
) -> LegendLayout {
    let Cx { gap, row_h, .. } = *cx;
    let lw = keys.entry_w.iter().copied().fold(0.0, f64::max) + 2.0 * gap;
    let lh = keys.labels.len() as f64 * row_h + gap;
    let m = gap;
    let corners = [
        Rect::new(plot.x1 - m - lw, plot.y0 + m, lw, lh),
        Rect::new(plot.x0 + m, plot.y0 + m, lw, lh),
        Rect::new(plot.x1 - m - lw, plot.y1 - m - lh, lw, lh),
        Rect::new(plot.x0 + m, plot.y1 - m - lh, lw, lh),
    ];
    let covered = |r: &Rect| {
        crossings(&drawn.pieces, r)
            + drawn
                .bars
                .iter()
                .flatten()
                .filter(|b| b.intersects(r))
                .count()
            + clip_text.iter().filter(|t| t.rect.intersects(r)).count()
    };
    let (frame, covers) = corners
        .into_iter()
        .map(|r| (r, covered(&r)))
        .min_by_key(|c| c.1)
        .unwrap_or((corners[0], 0));
    let entries = (0..keys.labels.len())
        .map(|k| {
            let cy = frame.y0 + gap / 2.0 + k as f64 * row_h + row_h / 2.0;
            keys.entry(cx, frame.x0 + gap, cy)
        })
        .collect();
    LegendLayout {
        frame,
        inside: true,
        covers,
        entries,
        clip_sample: None,
    }
}
