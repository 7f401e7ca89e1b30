//! The layout of a chart on a canvas of a given pixel size, pure (text is measured through a
//! closure, so it is tested natively). [`layout()`] runs its phases in order, each a function
//! over one shared context (the chart, the canvas, the measure, the sizes and scales) in a file
//! of its own: `title`, `legend` (above the plot), `axes` with the `markers`' label rows above
//! them (laid out together until the rows settle), the tick labels and axis descriptions
//! (`axes`), the marker labels (`markers`), the `series` (lines, bars, clip marks and the
//! "below …" text) and last a legend inside the plot area (`legend`).

mod axes;
mod legend;
mod markers;
mod series;
mod title;

use serde::Serialize;

use crate::geometry::{ClipMark, Rect, Scale, Side};
use crate::spec::{Chart, Legend, MIN_FONT_PX};
use crate::ticks::edge_text;

/// A tick as placed: its pixel position along the axis and its label's box.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedTick {
    /// Pixel position along the axis.
    pub px: f64,
    /// A darker grid line.
    pub major: bool,
    /// The label and its box.
    pub label: Option<(String, Rect)>,
}

/// A text as placed: the text and its box.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlacedText {
    /// The text.
    pub text: String,
    #[serde(flatten)]
    /// Its box.
    pub rect: Rect,
}

/// The legend as placed: its frame and per entry the box of its sample and text.
#[derive(Debug, Clone, PartialEq)]
pub struct LegendLayout {
    /// The frame around the entries.
    pub frame: Rect,
    /// Inside the plot area (with a white backing), not above it.
    pub inside: bool,
    /// Samples of lines (and bars, texts) under the frame: 0 for a legend that covers nothing.
    pub covers: usize,
    /// The sample box of the "below …" entry (an arrow), when the legend carries it.
    pub clip_sample: Option<Rect>,
    /// `(sample box, text position (left, centre y))` of each entry, keys' order.
    pub entries: Vec<(Rect, (f64, f64))>,
}

/// A clip mark as placed: the line it belongs to (`None`: the bars), the mark, its pixel x.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedClip {
    /// The line (index in `Chart::lines`) it belongs to; `None`: the bars.
    pub line: Option<usize>,
    /// The crossing.
    pub mark: ClipMark,
    /// Its pixel x.
    pub px: f64,
}

/// Everything a chart draws, in device pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// The whole canvas.
    pub canvas: Rect,
    /// The plot area inside the axes.
    pub plot: Rect,
    /// The x scale.
    pub x: Scale,
    /// The y scale.
    pub y: Scale,
    /// Ticks of the x axis.
    pub x_ticks: Vec<PlacedTick>,
    /// Ticks of the y axis.
    pub y_ticks: Vec<PlacedTick>,
    /// Lines of the title.
    pub title: Vec<PlacedText>,
    /// The x-axis description.
    pub x_desc: PlacedText,
    /// Lines of the y-axis description, each rotated a quarter turn: the box it covers.
    pub y_desc: Vec<PlacedText>,
    /// Marker labels, per marker (`None`: unlabelled or outside the x range).
    pub marker_labels: Vec<Option<PlacedText>>,
    /// The legend, if drawn.
    pub legend: Option<LegendLayout>,
    /// Per line, its pieces inside the axes in pixels.
    pub pieces: Vec<Vec<Vec<(f64, f64)>>>,
    /// Bars as pixel boxes (clipped to the plot area; `None` for a bar below the range).
    pub bars: Vec<Option<Rect>>,
    /// Clip marks where lines leave the y range.
    pub clips: Vec<PlacedClip>,
    /// The "below 10⁻¹⁶" text, once per plot.
    pub clip_text: Option<PlacedText>,
    /// Device pixel sizes: font, title font, pixel ratio.
    pub font: f64,
    /// Title font, device pixels.
    pub title_font: f64,
    /// Device pixel ratio.
    pub dpr: f64,
}

impl Layout {
    /// Every text box of the plot: tick labels, descriptions, title, marker labels, the clip
    /// text (the legend's frame is separate).
    pub fn text_boxes(&self) -> Vec<Rect> {
        let ticks = self
            .x_ticks
            .iter()
            .chain(&self.y_ticks)
            .filter_map(|t| t.label.as_ref().map(|l| l.1));
        ticks
            .chain(self.title.iter().map(|t| t.rect))
            .chain(std::iter::once(self.x_desc.rect))
            .chain(self.y_desc.iter().map(|t| t.rect))
            .chain(self.marker_labels.iter().flatten().map(|t| t.rect))
            .chain(self.clip_text.iter().map(|t| t.rect))
            .collect()
    }

    /// The numbered tick labels of the x and y axes.
    pub fn tick_texts(&self) -> (Vec<String>, Vec<String>) {
        let texts = |t: &[PlacedTick]| -> Vec<String> {
            let mut v: Vec<(f64, String)> = t
                .iter()
                .filter_map(|t| t.label.as_ref().map(|l| (t.px, l.0.clone())))
                .collect();
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
            v.into_iter().map(|x| x.1).collect()
        };
        let mut y = texts(&self.y_ticks);
        y.reverse(); // bottom to top
        (texts(&self.x_ticks), y)
    }
}

/// Measures a text at a font size (device pixels): `(width, height)`.
pub type Measure<'a> = &'a dyn Fn(&str, f64) -> (f64, f64);

/// What every phase of a layout reads: the chart, the canvas, the text measure, the sizes
/// derived from the pixel ratio and the axis scales.
#[derive(Clone, Copy)]
pub(crate) struct Cx<'a> {
    /// The chart laid out.
    s: &'a Chart,
    /// Where its legend goes in this layout.
    mode: Legend,
    /// Canvas width, device pixels.
    w: f64,
    /// Canvas height, device pixels.
    h: f64,
    /// The text measure.
    measure: Measure<'a>,
    /// Device pixel ratio.
    d: f64,
    /// Font of ticks, descriptions, labels and legends, device pixels.
    font: f64,
    /// Font of the title, device pixels.
    title_font: f64,
    /// Padding at the canvas' edges.
    pad: f64,
    /// Gap between neighbouring items.
    gap: f64,
    /// Length of a tick mark.
    tick_len: f64,
    /// Height of a line of text.
    line_h: f64,
    /// Height of a row of legend entries or marker labels.
    row_h: f64,
    /// The x scale.
    x: Scale,
    /// The y scale.
    y: Scale,
}

impl<'a> Cx<'a> {
    fn new(
        s: &'a Chart,
        mode: Legend,
        w: f64,
        h: f64,
        measure: Measure<'a>,
    ) -> Result<Self, String> {
        let (x0, x1) = s.x_range;
        if !(x0.is_finite() && x1.is_finite() && x1 > x0 && (!s.x_log || x0 > 0.0)) {
            return Err(format!("bad x range {x0}..{x1}"));
        }
        let d = s.dpr;
        let font = s.font_px.max(MIN_FONT_PX) * d;
        let line_h = measure("Mg", font).1;
        let (lo, hi) = s.y_range();
        Ok(Self {
            s,
            mode,
            w,
            h,
            measure,
            d,
            font,
            title_font: font + d,
            pad: 6.0 * d,
            gap: 4.0 * d,
            tick_len: 5.0 * d,
            line_h,
            row_h: line_h + 2.0 * d,
            x: Scale {
                lo: x0,
                hi: x1,
                log: s.x_log,
            },
            y: Scale {
                lo,
                hi,
                log: s.y_log,
            },
        })
    }

    /// The "below …" or "above …" text of a curve leaving the y range at `side`.
    fn clip_words(&self, side: Side) -> String {
        let (word, edge) = if side == Side::Below {
            ("below", self.y.lo)
        } else {
            ("above", self.y.hi)
        };
        format!("{word} {}{}", edge_text(edge, self.y.log), self.s.y_unit)
    }
}

/// Lay out `s` on a `w`×`h` device-pixel canvas. A legend [`Legend::Inside`] goes to the
/// corner of the plot area its lines, bars and texts leave free; when every corner is
/// crossed, above the plot area instead.
pub fn layout(s: &Chart, w: f64, h: f64, measure: Measure<'_>) -> Result<Layout, String> {
    let p = layout_as(s, s.legend, w, h, measure)?;
    if p.legend.as_ref().is_some_and(|l| l.inside && l.covers > 0) {
        return layout_as(s, Legend::Above, w, h, measure);
    }
    Ok(p)
}

fn layout_as(
    s: &Chart,
    mode: Legend,
    w: f64,
    h: f64,
    measure: Measure<'_>,
) -> Result<Layout, String> {
    let cx = Cx::new(s, mode, w, h, measure)?;
    let mut top = cx.pad;
    let title = title::title(&cx, &mut top);
    let keys = legend::Keys::new(&cx);
    let first_side = series::first_side(&cx);
    let (mut legend, clip_in_legend) = if keys.shown(&cx, Legend::Above) {
        legend::above(&cx, &keys, first_side, &mut top)
    } else {
        (None, None)
    };
    let band_top = top; // where marker label rows may start
    let bottom = axes::bottom(&cx);
    let labelled = markers::Labelled::new(&cx);
    let (area, rows) = axes_and_rows(&cx, band_top, bottom, &labelled)?;
    let axes::Area {
        plot,
        x_ticks,
        y_ticks,
        y_lines,
    } = area;
    let (x_ticks, y_ticks) = axes::ticks(&cx, &plot, x_ticks, y_ticks);
    let (x_desc, y_desc) = axes::descriptions(&cx, &plot, band_top, y_lines);
    let marker_labels = markers::labels(&cx, &plot, &labelled, &rows);
    let drawn = series::series(&cx, &plot);
    let clip_text = clip_in_legend.or_else(|| series::clip_text(&cx, &plot, &drawn));
    if keys.shown(&cx, Legend::Inside) {
        legend = Some(legend::inside(
            &cx,
            &keys,
            &plot,
            &drawn,
            clip_text.as_ref(),
        ));
    }
    let series::Drawn {
        pieces,
        bars,
        clips,
    } = drawn;
    Ok(Layout {
        canvas: Rect::new(0.0, 0.0, w, h),
        plot,
        x: cx.x,
        y: cx.y,
        x_ticks,
        y_ticks,
        title,
        x_desc,
        y_desc,
        marker_labels,
        legend,
        pieces,
        bars,
        clips,
        clip_text,
        font: cx.font,
        title_font: cx.title_font,
        dpr: cx.d,
    })
}

/// The plot area, its ticks and y description, and the marker label rows above it: laid out
/// until the number of rows settles (at most three times: the rows and the y labels' width
/// depend on each other only weakly, through the plot's height and left edge).
fn axes_and_rows(
    cx: &Cx<'_>,
    band_top: f64,
    bottom: f64,
    labelled: &markers::Labelled,
) -> Result<(axes::Area, Vec<(f64, usize)>), String> {
    let mut rows = usize::from(!labelled.is_empty());
    let mut result = None;
    for _ in 0..3 {
        let area = axes::area(cx, band_top, bottom, rows);
        let at = markers::rows(cx, &area.plot, labelled);
        let used = at.iter().map(|a| a.1 + 1).max().unwrap_or(0);
        result = Some((area, at));
        if used == rows {
            break;
        }
        rows = used;
    }
    result.ok_or_else(|| "no layout".into())
}

#[cfg(test)]
mod tests;
