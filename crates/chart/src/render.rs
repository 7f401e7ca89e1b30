//! Drawing a chart: laid out on a drawing area (text measured there), then rendered with
//! `plotters` elements in pixel coordinates, in layers: the grid, the bars, the shaded area,
//! the markers, the lines, the clip marks and text, the axes, the texts, the legend. Any
//! `plotters` backend will do: a canvas's in the browser, a recording one in the tests.

use plotters::coord::Shift;
use plotters::element::{DashedPathElement, Polygon};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontTransform;

use crate::geometry::{Rect, Side};
use crate::layout::{layout, Layout, LegendLayout, PlacedText};
use crate::spec::{Chart, Dash};

/// Texts, and marks of more than one source.
const INK: RGBColor = RGBColor(33, 37, 41);
/// Grid lines between the numbered ticks.
const GRID_LIGHT: RGBColor = RGBColor(238, 238, 238);
/// Grid lines at the numbered ticks.
const GRID_BOLD: RGBColor = RGBColor(205, 205, 205);
/// The axes and their tick marks.
const AXIS: RGBColor = RGBColor(120, 120, 120);
/// The frame of a legend inside the plot area.
const LEGEND_FRAME: RGBColor = RGBColor(160, 160, 160);

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

/// Draw `s` on a whole backend (white first, presented at the end); returns the layout drawn.
pub fn draw<DB: DrawingBackend>(backend: DB, s: &Chart) -> Result<Layout, String> {
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let p = draw_on(&root, s)?;
    root.present().map_err(err)?;
    Ok(p)
}

/// Draw `s` on a drawing area (e.g. one strip of a canvas; not presented): the layout drawn,
/// in the area's pixels.
pub fn draw_on<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Chart,
) -> Result<Layout, String> {
    let p = layout_on(root, s)?;
    render(root, s, &p)?;
    Ok(p)
}

/// The layout of `s` on a drawing area, text measured there, without drawing.
pub fn layout_on<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Chart,
) -> Result<Layout, String> {
    let (w, h) = root.dim_in_pixel();
    let measure = |t: &str, size: f64| -> (f64, f64) {
        let style = TextStyle::from(("sans-serif", size).into_font());
        root.estimate_text_size(t, &style)
            .map(|(a, b)| (f64::from(a), f64::from(b)))
            .unwrap_or((0.6 * size * t.chars().count() as f64, 1.15 * size))
    };
    layout(s, f64::from(w), f64::from(h), &measure)
}

fn ipt(p: (f64, f64)) -> (i32, i32) {
    (p.0.round() as i32, p.1.round() as i32)
}

fn stroke(color: RGBColor, w: f64, d: f64) -> ShapeStyle {
    ShapeStyle {
        color: color.to_rgba(),
        filled: false,
        stroke_width: ((w * d).round() as u32).max(1),
    }
}

fn text_style(size: f64, color: &RGBColor) -> TextStyle<'_> {
    TextStyle::from(("sans-serif", size).into_font())
        .color(color)
        .pos(Pos::new(HPos::Left, VPos::Center))
}

/// A colour darkened for text on white (Okabe–Ito orange and sky blue are light).
fn darker(c: RGBColor) -> RGBColor {
    let f = |v: u8| (f64::from(v) * 0.78) as u8;
    RGBColor(f(c.0), f(c.1), f(c.2))
}

/// What every layer draws with: the area, the chart and its layout.
struct Pen<'a, DB: DrawingBackend> {
    root: &'a DrawingArea<DB, Shift>,
    s: &'a Chart,
    p: &'a Layout,
    /// Device pixel ratio.
    d: f64,
    /// The plot area.
    plot: Rect,
}

fn render<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Chart,
    p: &Layout,
) -> Result<(), String> {
    let pen = Pen {
        root,
        s,
        p,
        d: p.dpr,
        plot: p.plot,
    };
    pen.grid()?;
    pen.bars()?;
    pen.fill()?;
    pen.markers()?;
    pen.lines()?;
    pen.clip_marks()?;
    pen.axes()?;
    pen.texts()?;
    if let Some(lg) = &p.legend {
        pen.legend(lg)?;
    }
    Ok(())
}

impl<DB: DrawingBackend> Pen<'_, DB> {
    /// A polyline in pixels with a dash pattern.
    fn path(&self, pts: Vec<(f64, f64)>, st: ShapeStyle, dash: Dash) -> Result<(), String> {
        let (root, d) = (self.root, self.d);
        let pts: Vec<(i32, i32)> = pts.into_iter().map(ipt).collect();
        match dash.pattern() {
            None => root.draw(&PathElement::new(pts, st)).map_err(err),
            Some((a, b)) => {
                let (a, b) = (
                    ((a * d).round() as i32).max(1),
                    ((b * d).round() as i32).max(1),
                );
                root.draw(&DashedPathElement::new(pts, a, b, st))
                    .map_err(err)
            }
        }
    }

    /// A filled or outlined rectangle.
    fn rect(&self, r: &Rect, st: ShapeStyle) -> Result<(), String> {
        self.root
            .draw(&Rectangle::new(r.corners(), st))
            .map_err(err)
    }

    /// An arrow pointing at `(x, tip)`, `len` long, coming from above (`dir` −1) or below
    /// (+1).
    fn arrow(&self, x: f64, tip: f64, dir: f64, len: f64, color: RGBColor) -> Result<(), String> {
        let d = self.d;
        let (head, half) = (len / 2.0, 4.0 * d);
        self.path(
            vec![(x, tip + dir * len), (x, tip + dir * head)],
            stroke(color, 1.5, d),
            Dash::Solid,
        )?;
        let tri = vec![
            ipt((x - half, tip + dir * head)),
            ipt((x + half, tip + dir * head)),
            ipt((x, tip)),
        ];
        self.root
            .draw(&Polygon::new(tri, color.filled()))
            .map_err(err)
    }

    /// A white backing behind a text box.
    fn backing(&self, r: &Rect) -> Result<(), String> {
        self.rect(&r.grown(self.d), WHITE.mix(0.9).filled())
    }

    /// A text drawn at the left of its box, vertically centred.
    fn label(&self, t: &PlacedText, size: f64, color: RGBColor) -> Result<(), String> {
        self.root
            .draw_text(
                &t.text,
                &text_style(size, &color),
                ipt((t.rect.x0, 0.5 * (t.rect.y0 + t.rect.y1))),
            )
            .map_err(err)
    }

    /// A title line with its subscripts (`S_{yy}`, crate::rich): each run from the left
    /// edge of its box, a subscript smaller and lowered.
    fn rich_label(&self, t: &PlacedText, size: f64, color: RGBColor) -> Result<(), String> {
        let runs = crate::rich::runs(&t.text);
        if runs.len() == 1 {
            return self.label(t, size, color);
        }
        let mid = 0.5 * (t.rect.y0 + t.rect.y1);
        let mut x = t.rect.x0;
        for (run, sub) in runs {
            let (sz, y) = if sub {
                (
                    size * crate::rich::SUB_SCALE,
                    mid + crate::rich::SUB_DROP * size,
                )
            } else {
                (size, mid)
            };
            let style = text_style(sz, &color);
            self.root
                .draw_text(&run, &style, ipt((x, y)))
                .map_err(err)?;
            let w = self
                .root
                .estimate_text_size(&run, &style)
                .map_or(0.6 * sz * run.chars().count() as f64, |(a, _)| f64::from(a));
            x += w;
        }
        Ok(())
    }

    /// The grid: the light lines, then the darker ones at the numbered ticks.
    fn grid(&self) -> Result<(), String> {
        let (p, plot) = (self.p, self.plot);
        for major in [false, true] {
            let st = stroke(if major { GRID_BOLD } else { GRID_LIGHT }, 1.0, 1.0);
            for t in p.x_ticks.iter().filter(|t| t.major == major) {
                self.path(vec![(t.px, plot.y0), (t.px, plot.y1)], st, Dash::Solid)?;
            }
            for t in p.y_ticks.iter().filter(|t| t.major == major) {
                self.path(vec![(plot.x0, t.px), (plot.x1, t.px)], st, Dash::Solid)?;
            }
        }
        Ok(())
    }

    /// The bars, edged unless they are a faint shading.
    fn bars(&self) -> Result<(), String> {
        if let Some(b) = &self.s.bars {
            let fill = b.color.mix(b.alpha).filled();
            let edge = stroke(b.color, 1.0, self.d);
            for r in self.p.bars.iter().flatten() {
                self.rect(r, fill)?;
                if b.alpha >= 0.3 {
                    self.rect(r, edge)?;
                }
            }
        }
        Ok(())
    }

    /// The shaded area, its edges clamped to the plot area.
    fn fill(&self) -> Result<(), String> {
        let (p, plot) = (self.p, self.plot);
        if let Some(f) = &self.s.fill {
            let px = |&(xv, yv): &(f64, f64)| {
                let ty = p.y.t(yv);
                let ty = if ty.is_finite() {
                    ty.clamp(0.0, 1.0)
                } else {
                    0.0
                };
                ipt((
                    plot.x0 + p.x.t(xv).clamp(0.0, 1.0) * plot.w(),
                    plot.y1 - ty * plot.h(),
                ))
            };
            let ring: Vec<(i32, i32)> =
                f.lo.iter()
                    .map(px)
                    .chain(f.hi.iter().rev().map(px))
                    .collect();
            if ring.len() >= 3 {
                self.root
                    .draw(&Polygon::new(ring, f.color.mix(f.alpha).filled()))
                    .map_err(err)?;
            }
        }
        Ok(())
    }

    /// The markers, with a connector up to a label above the plot.
    fn markers(&self) -> Result<(), String> {
        let (s, p, plot, d) = (self.s, self.p, self.plot, self.d);
        for (m, label) in s.markers.iter().zip(&p.marker_labels) {
            if !(m.x > s.x_range.0 && m.x < s.x_range.1) {
                continue;
            }
            let x = plot.x0 + p.x.t(m.x) * plot.w();
            let st = stroke(m.color, 1.3, d);
            self.path(vec![(x, plot.y0), (x, plot.y1)], st, m.dash)?;
            if let Some(l) = label {
                let tx = x.clamp(l.rect.x0, l.rect.x1);
                self.path(
                    vec![(x, plot.y0), (tx, l.rect.y1)],
                    stroke(m.color, 1.2, d),
                    Dash::Solid,
                )?;
            }
        }
        Ok(())
    }

    /// The lines' pieces inside the axes.
    fn lines(&self) -> Result<(), String> {
        for (l, pieces) in self.s.lines.iter().zip(&self.p.pieces) {
            let st = stroke(l.color, l.width, self.d);
            for piece in pieces {
                self.path(piece.clone(), st, l.dash)?;
            }
        }
        Ok(())
    }

    /// A short arrow at the edge where a curve leaves the range, and the clip text (in the
    /// colour of the one line cut, unless the legend carries it).
    fn clip_marks(&self) -> Result<(), String> {
        let (s, p, plot, d) = (self.s, self.p, self.plot, self.d);
        for c in &p.clips {
            let color = c.line.map_or_else(
                || s.bars.as_ref().map_or(INK, |b| b.color),
                |i| s.lines[i].color,
            );
            let (ay, dir) = if c.mark.side == Side::Below {
                (plot.y1, -1.0)
            } else {
                (plot.y0, 1.0)
            };
            self.arrow(c.px, ay, dir, 12.0 * d, color)?;
        }
        if let Some(t) = &p.clip_text {
            let in_legend = p.legend.as_ref().is_some_and(|l| l.clip_sample.is_some());
            let one = p
                .clips
                .iter()
                .all(|k| Some(k.line) == p.clips.first().map(|c| c.line));
            let color = match p.clips.first().and_then(|c| c.line) {
                Some(i) if one && !in_legend => s.lines[i].color,
                _ => INK,
            };
            self.backing(&t.rect)?;
            self.label(t, p.font, color)?;
        }
        Ok(())
    }

    /// The axes and the tick marks of the numbered ticks.
    fn axes(&self) -> Result<(), String> {
        let (p, plot) = (self.p, self.plot);
        let axis = stroke(AXIS, 1.0, 1.0);
        self.path(
            vec![(plot.x0, plot.y0), (plot.x0, plot.y1), (plot.x1, plot.y1)],
            axis,
            Dash::Solid,
        )?;
        let tick_len = 5.0 * self.d;
        for t in p.x_ticks.iter().filter(|t| t.label.is_some()) {
            self.path(
                vec![(t.px, plot.y1), (t.px, plot.y1 + tick_len)],
                axis,
                Dash::Solid,
            )?;
        }
        for t in p.y_ticks.iter().filter(|t| t.label.is_some()) {
            self.path(
                vec![(plot.x0 - tick_len, t.px), (plot.x0, t.px)],
                axis,
                Dash::Solid,
            )?;
        }
        Ok(())
    }

    /// The tick labels, the axis descriptions (the y one a quarter turn), the title and the
    /// marker labels (on a backing, in their marker's colour darkened).
    fn texts(&self) -> Result<(), String> {
        let (s, p, root) = (self.s, self.p, self.root);
        for t in p.x_ticks.iter().chain(&p.y_ticks) {
            if let Some((text, r)) = &t.label {
                root.draw_text(
                    text,
                    &text_style(p.font, &INK),
                    ipt((r.x0, 0.5 * (r.y0 + r.y1))),
                )
                .map_err(err)?;
            }
        }
        self.label(&p.x_desc, p.font, INK)?;
        for t in &p.y_desc {
            let style = TextStyle::from(("sans-serif", p.font).into_font())
                .color(&INK)
                .pos(Pos::new(HPos::Center, VPos::Center))
                .transform(FontTransform::Rotate270);
            root.draw_text(
                &t.text,
                &style,
                ipt((0.5 * (t.rect.x0 + t.rect.x1), 0.5 * (t.rect.y0 + t.rect.y1))),
            )
            .map_err(err)?;
        }
        for t in &p.title {
            self.rich_label(t, p.title_font, INK)?;
        }
        for (m, l) in s.markers.iter().zip(&p.marker_labels) {
            if let Some(l) = l {
                self.backing(&l.rect)?;
                self.label(l, p.font, darker(m.color))?;
            }
        }
        Ok(())
    }

    /// The legend: a backed frame when inside the plot area, a sample and a text per key,
    /// and the arrow of the "below …" entry.
    fn legend(&self, lg: &LegendLayout) -> Result<(), String> {
        let (s, p, d) = (self.s, self.p, self.d);
        if lg.inside {
            self.rect(&lg.frame, WHITE.mix(0.9).filled())?;
            self.rect(&lg.frame, stroke(LEGEND_FRAME, 1.0, 1.0))?;
        }
        let keys = s
            .bars
            .iter()
            .map(|b| (b.label.as_str(), b.color, None, b.alpha))
            .chain(
                s.fill
                    .iter()
                    .map(|f| (f.label.as_str(), f.color, None, f.alpha)),
            )
            .chain(
                s.lines
                    .iter()
                    .map(|l| (l.label.as_str(), l.color, Some((l.dash, l.width)), 1.0)),
            );
        for ((text, color, line, alpha), (sample, at)) in keys.zip(&lg.entries) {
            match line {
                None => {
                    // a shading's sample a little darker than the shading, to be seen
                    let a = if alpha < 0.3 {
                        (alpha * 2.5).min(0.5)
                    } else {
                        alpha
                    };
                    self.rect(sample, color.mix(a).filled())?;
                    self.rect(sample, stroke(color, 1.0, d))?;
                }
                Some((dash, width)) => {
                    let cy = 0.5 * (sample.y0 + sample.y1);
                    self.path(
                        vec![(sample.x0, cy), (sample.x1, cy)],
                        stroke(color, width.max(1.5), d),
                        dash,
                    )?;
                }
            }
            self.root
                .draw_text(text, &text_style(p.font, &INK), ipt(*at))
                .map_err(err)?;
        }
        if let (Some(sb), Some(c)) = (&lg.clip_sample, p.clips.first()) {
            // the source's colour when one line (or the bars) is cut, else neutral
            let one = p.clips.iter().all(|k| k.line == c.line);
            let color = match (one, c.line) {
                (true, Some(i)) => s.lines[i].color,
                (true, None) => s.bars.as_ref().map_or(INK, |b| b.color),
                (false, _) => INK,
            };
            let (cy, reach) = (0.5 * (sb.y0 + sb.y1), sb.h() * 1.4);
            let (tip, dir) = if c.mark.side == Side::Below {
                (cy + reach / 2.0, -1.0)
            } else {
                (cy - reach / 2.0, 1.0)
            };
            self.arrow(0.5 * (sb.x0 + sb.x1), tip, dir, reach, color)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
