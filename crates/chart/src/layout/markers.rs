//! The markers' labels: in rows above the plot area, near their lines, none meeting another
//! ([`layout_rows`]).

use super::{Cx, PlacedText};
use crate::geometry::{layout_rows, Rect};

/// The labelled markers inside the x range and the sizes of their labels.
pub(super) struct Labelled {
    /// Indexes in `Chart::markers`.
    index: Vec<usize>,
    /// The size of each one's label, `(w, h)`.
    sizes: Vec<(f64, f64)>,
}

impl Labelled {
    /// The labelled markers of `cx`'s chart, their labels measured.
    pub(super) fn new(cx: &Cx<'_>) -> Self {
        let Cx {
            s, measure, font, ..
        } = *cx;
        let (x0, x1) = s.x_range;
        let index: Vec<usize> = s
            .markers
            .iter()
            .enumerate()
            .filter(|(_, m)| !m.label.is_empty() && m.x > x0 && m.x < x1)
            .map(|(i, _)| i)
            .collect();
        let sizes = index
            .iter()
            .map(|&i| measure(&s.markers[i].label, font))
            .collect();
        Self { index, sizes }
    }

    /// No labelled marker.
    pub(super) fn is_empty(&self) -> bool {
        self.index.is_empty()
    }
}

/// Per labelled marker, its label's left edge and row (0 is the lowest) above `plot`.
pub(super) fn rows(cx: &Cx<'_>, plot: &Rect, labelled: &Labelled) -> Vec<(f64, usize)> {
    let Cx {
        s, w, pad, gap, x, ..
    } = *cx;
    let anchors: Vec<f64> = labelled
        .index
        .iter()
        .map(|&i| plot.x0 + x.t(s.markers[i].x) * plot.w())
        .collect();
    layout_rows(&anchors, &labelled.sizes, (plot.x0, w - pad), gap)
}

/// The marker labels in their rows `at` above `plot`, per marker (`None`: unlabelled or
/// outside the x range).
pub(super) fn labels(
    cx: &Cx<'_>,
    plot: &Rect,
    labelled: &Labelled,
    at: &[(f64, usize)],
) -> Vec<Option<PlacedText>> {
    let Cx { s, gap, row_h, .. } = *cx;
    let mut marker_labels: Vec<Option<PlacedText>> = vec![None; s.markers.len()];
    for (k, &i) in labelled.index.iter().enumerate() {
        let (left, row) = at[k];
        let (lw, lh) = labelled.sizes[k];
        let y1 = plot.y0 - gap / 2.0 - row as f64 * row_h;
        marker_labels[i] = Some(PlacedText {
            text: s.markers[i].label.clone(),
            rect: Rect::new(left, y1 - lh, lw, lh),
        });
    }
    marker_labels
}
