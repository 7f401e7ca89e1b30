//! The title: wrapped to the canvas' width, centred, at the top.

use super::{Cx, PlacedText};
use crate::geometry::{wrap, Rect};

/// The title's lines from `top` down; `top` moves below them (and a gap, when there is a
/// title).
pub(super) fn title(cx: &Cx<'_>, top: &mut f64) -> Vec<PlacedText> {
    let Cx {
        s,
        w,
        measure,
        title_font,
        pad,
        gap,
        ..
    } = *cx;
    let title: Vec<PlacedText> = if s.title.is_empty() {
        Vec::new()
    } else {
        // widths with the title's subscripts (crate::rich: `S_{yy}`) as drawn
        let tw = |t: &str| crate::rich::width(t, title_font, measure);
        wrap(&s.title, w - 2.0 * pad, &tw)
            .into_iter()
            .map(|t| {
                let (tw, th) = if t.contains("_{") {
                    (tw(&t), measure(&crate::rich::plain(&t), title_font).1)
                } else {
                    measure(&t, title_font)
                };
                let r = Rect::new((w - tw).max(0.0) / 2.0, *top, tw.min(w), th);
                *top += th;
                PlacedText { text: t, rect: r }
            })
            .collect()
    };
    if !title.is_empty() {
        *top += gap;
    }
    title
}
