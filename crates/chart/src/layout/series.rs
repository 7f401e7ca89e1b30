//! The series: the lines cut to the axis range (with a clip mark where one leaves it), the
//! bars (a bar below the range is marked, not drawn along the axis), and the "below …" text
//! once per chart, beside a mark where it covers no line and no bar.

use super::{Cx, PlacedClip, PlacedText};
use crate::geometry::{clip, crossings, ClipMark, Rect, Side};

/// The lines, bars and clip marks in pixels.
pub(super) struct Drawn {
    /// Per line, its pieces inside the axes.
    pub(super) pieces: Vec<Vec<Vec<(f64, f64)>>>,
    /// Per bar, its box (`None`: outside the x range or below the y range).
    pub(super) bars: Vec<Option<Rect>>,
    /// Where lines (then bars) leave the y range.
    pub(super) clips: Vec<PlacedClip>,
}

/// The side of the first crossing of the y range's edge: of the first line that leaves it,
/// else below when a bar is below the range.
pub(super) fn first_side(cx: &Cx<'_>) -> Option<Side> {
    let Cx { s, x, y, .. } = *cx;
    s.lines
        .iter()
        .find_map(|l| clip(&l.points, x, y).1.first().map(|m| m.side))
        .or_else(|| {
            s.bars.as_ref().and_then(|b| {
                b.bars
                    .iter()
                    .any(|&(lo, hi, v)| {
                        x.t(hi).min(1.0) > x.t(lo).max(0.0) && {
                            let t = y.t(v);
                            t < 0.0 || !t.is_finite()
                        }
                    })
                    .then_some(Side::Below)
            })
        })
}

/// The lines and bars of `cx`'s chart in the plot area `plot`.
pub(super) fn series(cx: &Cx<'_>, plot: &Rect) -> Drawn {
    let Cx { s, x, y, .. } = *cx;
    let px_of = |p: (f64, f64)| {
        (
            plot.x0 + x.t(p.0) * plot.w(),
            plot.y1 - y.t(p.1).clamp(0.0, 1.0) * plot.h(),
        )
    };
    let mut clips = Vec::new();
    let mut pieces = Vec::new();
    for (i, l) in s.lines.iter().enumerate() {
        let (parts, marks) = clip(&l.points, x, y);
        pieces.push(
            parts
                .into_iter()
                .map(|p| p.into_iter().map(px_of).collect())
                .collect(),
        );
        clips.extend(marks.into_iter().map(|m| PlacedClip {
            line: Some(i),
            mark: m,
            px: plot.x0 + x.t(m.x) * plot.w(),
        }));
    }
    let mut bars = Vec::new();
    if let Some(b) = &s.bars {
        for &(lo, hi, v) in &b.bars {
            let (l, r) = (x.t(lo).max(0.0), x.t(hi).min(1.0));
            if r <= l {
                bars.push(None);
                continue;
            }
            let t = y.t(v);
            let (bx0, bx1) = (plot.x0 + l * plot.w(), plot.x0 + r * plot.w());
            if t < 0.0 || !t.is_finite() {
                bars.push(None);
                clips.push(PlacedClip {
                    line: None,
                    mark: ClipMark {
                        x: x.at(0.5 * (l + r)),
                        side: Side::Below,
                        leaving: true,
                    },
                    px: 0.5 * (bx0 + bx1),
                });
            } else {
                let top = plot.y1 - t.min(1.0) * plot.h();
                bars.push(Some(Rect {
                    x0: bx0,
                    y0: top,
                    x1: bx1,
                    y1: plot.y1,
                }));
            }
        }
    }
    Drawn {
        pieces,
        bars,
        clips,
    }
}

/// The clip text, once, beside a mark on the side where the curve is outside, where it
/// covers no line and no bar (`None`: no curve leaves the range).
pub(super) fn clip_text(cx: &Cx<'_>, plot: &Rect, drawn: &Drawn) -> Option<PlacedText> {
    let Cx {
        measure, d, font, ..
    } = *cx;
    let Drawn {
        pieces,
        bars,
        clips,
    } = drawn;
    clips.first().map(|c| {
        let text = cx.clip_words(c.mark.side);
        let (tw, th) = measure(&text, font);
        let off = 12.0 * d;
        let free = |r: &Rect| {
            r.within(plot)
                && crossings(pieces, &r.grown(d)) == 0
                && !bars.iter().flatten().any(|b| b.intersects(r))
        };
        let mut candidates = Vec::new();
        for k in 0..6 {
            let lift = k as f64 * (th + 2.0 * d);
            for m in clips {
                let ty = if m.mark.side == Side::Below {
                    plot.y1 - th - 2.0 * d - lift
                } else {
                    plot.y0 + 2.0 * d + lift
                };
                let right = Rect::new(m.px + off, ty, tw, th);
                let left = Rect::new(m.px - off - tw, ty, tw, th);
                if m.mark.leaving {
                    candidates.extend([right, left]);
                } else {
                    candidates.extend([left, right]);
                }
            }
        }
        let fallback = {
            let ty = if c.mark.side == Side::Below {
                plot.y1 - th - 2.0 * d
            } else {
                plot.y0 + 2.0 * d
            };
            let x0 = (c.px - tw / 2.0).clamp(plot.x0, (plot.x1 - tw).max(plot.x0));
            Rect::new(x0, ty, tw, th)
        };
        let rect = candidates
            .iter()
            .copied()
            .find(|r| free(r))
            .or_else(|| candidates.iter().copied().find(|r| r.within(plot)))
            .unwrap_or(fallback);
        PlacedText { text, rect }
    })
}
