//! A `plotters` backend on a canvas's 2-D context: a page's `<canvas>` or an `OffscreenCanvas`
//! (in a Web Worker, whose drawing the page shows as an `ImageBitmap`), and a chart drawn on
//! one ([`draw`]).
//!
//! Text is measured with the context's own `measureText` (`plotters`' web font code appends a
//! `<span>` to the page and reads its `offsetHeight`: a forced layout per tick label, and no
//! page at all in a worker). The context's state (colours, line width, font, alignment) is
//! set only when it changes: every setter is a call into JS with a string to decode.

use groundvib_chart::{Chart, Layout};
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontTransform,
};
use std::cell::RefCell;
use std::collections::HashMap;

use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, OffscreenCanvas};

/// Line height of text as a multiple of the font size (CSS `line-height: normal` is about 1.15
/// for sans-serif fonts).
const LINE_HEIGHT: f64 = 1.15;

/// Most text widths remembered (a plot measures its tick labels, titles and legend entries
/// again at every drawing; most are the same texts at the same sizes).
const WIDTHS_KEPT: usize = 4096;

thread_local! {
    /// Widths measured so far, by font string and text.
    static WIDTHS: RefCell<HashMap<(String, String), f64>> = RefCell::new(HashMap::new());
}

/// Something with a 2-D context to draw on.
pub trait Surface {
    /// The 2-D context (an `OffscreenCanvasRenderingContext2D` has the same methods and is
    /// used through the same binding) and the pixel size; `None` without a 2-D context.
    fn context_2d(&self) -> Option<(CanvasRenderingContext2d, u32, u32)>;
}

impl Surface for HtmlCanvasElement {
    fn context_2d(&self) -> Option<(CanvasRenderingContext2d, u32, u32)> {
        let c = self.get_context("2d").ok()??;
        Some((c.unchecked_into(), self.width(), self.height()))
    }
}

impl Surface for OffscreenCanvas {
    fn context_2d(&self) -> Option<(CanvasRenderingContext2d, u32, u32)> {
        let c = self.get_context("2d").ok()??;
        Some((c.unchecked_into(), self.width(), self.height()))
    }
}

/// A drawing area on a canvas.
pub type Area = DrawingArea<Canvas2d, Shift>;

/// Draw `chart` on `canvas` (whose pixel size the caller has set); returns the layout drawn.
pub fn draw(canvas: &impl Surface, chart: &Chart) -> Result<Layout, String> {
    let backend = Canvas2d::new(canvas).ok_or("no 2-D context on the canvas")?;
    groundvib_chart::draw(backend, chart)
}

/// A drawing error: the JS exception's text.
#[derive(Debug)]
pub struct CanvasError(String);

impl std::fmt::Display for CanvasError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "canvas error: {}", self.0)
    }
}

impl std::error::Error for CanvasError {}

type Failure = DrawingErrorKind<CanvasError>;

fn failure(e: JsValue) -> Failure {
    DrawingErrorKind::DrawingError(CanvasError(
        e.as_string().unwrap_or_else(|| format!("{e:?}")),
    ))
}

/// The context's state as last set by this backend.
#[derive(Default, Clone)]
struct Set {
    fill: String,
    stroke: String,
    width: f64,
    /// Also set by `estimate_text_size`, which has `&self` only.
    font: RefCell<String>,
    align: &'static str,
    baseline: &'static str,
}

/// The backend: a 2-D context and its pixel size.
pub struct Canvas2d {
    context: CanvasRenderingContext2d,
    size: (u32, u32),
    set: Set,
}

fn css(color: BackendColor) -> String {
    let (r, g, b) = color.rgb;
    format!("rgba({r},{g},{b},{})", color.alpha)
}

impl Canvas2d {
    /// Bind to a surface; `None` without a 2-D context.
    pub fn new(surface: &impl Surface) -> Option<Self> {
        let (context, w, h) = surface.context_2d()?;
        Some(Self {
            context,
            size: (w, h),
            set: Set::default(),
        })
    }

    /// Whether a shape or text of `color` is painted: not when fully transparent.
    fn paints(color: BackendColor) -> bool {
        color.alpha != 0.0
    }

    fn fill(&mut self, color: BackendColor) {
        let c = css(color);
        if c != self.set.fill {
            self.context.set_fill_style_str(&c);
            self.set.fill = c;
        }
    }

    fn line(&mut self, style: &impl BackendStyle) {
        let c = css(style.color());
        if c != self.set.stroke {
            self.context.set_stroke_style_str(&c);
            self.set.stroke = c;
        }
        let w = f64::from(style.stroke_width());
        if w != self.set.width {
            self.context.set_line_width(w);
            self.set.width = w;
        }
    }

    /// Set the font of `style` (the string `CanvasBackend` of `plotters-canvas` sets).
    fn font(&self, style: &impl BackendTextStyle) {
        self.set_font(font_of(style));
    }

    fn set_font(&self, f: String) {
        let mut set = self.set.font.borrow_mut();
        if f != *set {
            self.context.set_font(&f);
            *set = f;
        }
    }
}

/// The CSS font string of a text style.
fn font_of(style: &impl BackendTextStyle) -> String {
    format!(
        "{} {}px {}",
        style.style().as_str(),
        style.size(),
        style.family().as_str(),
    )
}

/// Move a horizontal or vertical line by half a pixel, so that a 1-pixel line is sharp.
fn sharp(from: BackendCoord, to: BackendCoord) -> ((f64, f64), (f64, f64)) {
    let mut a = (f64::from(from.0), f64::from(from.1));
    let mut b = (f64::from(to.0), f64::from(to.1));
    if a.0 == b.0 {
        a.0 -= 0.5;
        b.0 -= 0.5;
    }
    if a.1 == b.1 {
        a.1 -= 0.5;
        b.1 -= 0.5;
    }
    (a, b)
}

impl DrawingBackend for Canvas2d {
    type ErrorType = CanvasError;

    fn get_size(&self) -> (u32, u32) {
        self.size
    }

    fn ensure_prepared(&mut self) -> Result<(), Failure> {
        Ok(())
    }

    fn present(&mut self) -> Result<(), Failure> {
        Ok(())
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result<(), Failure> {
        if !Self::paints(color) {
            return Ok(());
        }
        self.fill(color);
        self.context
            .fill_rect(f64::from(point.0), f64::from(point.1), 1.0, 1.0);
        Ok(())
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), Failure> {
        if !Self::paints(style.color()) {
            return Ok(());
        }
        let (a, b) = sharp(from, to);
        self.line(style);
        self.context.begin_path();
        self.context.move_to(a.0, a.1);
        self.context.line_to(b.0, b.1);
        self.context.stroke();
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), Failure> {
        if !Self::paints(style.color()) {
            return Ok(());
        }
        let (x, y) = (f64::from(upper_left.0), f64::from(upper_left.1));
        let w = f64::from(bottom_right.0 - upper_left.0);
        let h = f64::from(bottom_right.1 - upper_left.1);
        if fill {
            self.fill(style.color());
            self.context.fill_rect(x, y, w, h);
        } else {
            self.line(style);
            self.context.stroke_rect(x, y, w, h);
        }
        Ok(())
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), Failure> {
        if !Self::paints(style.color()) {
            return Ok(());
        }
        let mut path = path.into_iter();
        self.context.begin_path();
        if let Some(start) = path.next() {
            self.line(style);
            self.context.move_to(f64::from(start.0), f64::from(start.1));
            for next in path {
                self.context.line_to(f64::from(next.0), f64::from(next.1));
            }
        }
        self.context.stroke();
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), Failure> {
        if !Self::paints(style.color()) {
            return Ok(());
        }
        let mut path = vert.into_iter();
        self.context.begin_path();
        if let Some(start) = path.next() {
            self.fill(style.color());
            self.context.move_to(f64::from(start.0), f64::from(start.1));
            for next in path {
                self.context.line_to(f64::from(next.0), f64::from(next.1));
            }
            self.context.close_path();
        }
        self.context.fill();
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), Failure> {
        if !Self::paints(style.color()) {
            return Ok(());
        }
        if fill {
            self.fill(style.color());
        } else {
            self.line(style);
        }
        self.context.begin_path();
        self.context
            .arc(
                f64::from(center.0),
                f64::from(center.1),
                f64::from(radius),
                0.0,
                std::f64::consts::TAU,
            )
            .map_err(failure)?;
        if fill {
            self.context.fill();
        } else {
            self.context.stroke();
        }
        Ok(())
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), Failure> {
        let color = style.color();
        if !Self::paints(color) {
            return Ok(());
        }
        let (mut x, mut y) = (f64::from(pos.0), f64::from(pos.1));
        let degrees = match style.transform() {
            FontTransform::None => 0.0,
            FontTransform::Rotate90 => 90.0,
            FontTransform::Rotate180 => 180.0,
            FontTransform::Rotate270 => 270.0,
        };
        let saved = (degrees != 0.0).then(|| self.set.clone());
        if degrees != 0.0 {
            self.context.save();
            self.context.translate(x, y).map_err(failure)?;
            self.context
                .rotate(degrees / 180.0 * std::f64::consts::PI)
                .map_err(failure)?;
            (x, y) = (0.0, 0.0);
        }
        let baseline = match style.anchor().v_pos {
            VPos::Top => "top",
            VPos::Center => "middle",
            VPos::Bottom => "bottom",
        };
        if baseline != self.set.baseline {
            self.context.set_text_baseline(baseline);
            self.set.baseline = baseline;
        }
        let align = match style.anchor().h_pos {
            HPos::Left => "start",
            HPos::Right => "end",
            HPos::Center => "center",
        };
        if align != self.set.align {
            self.context.set_text_align(align);
            self.set.align = align;
        }
        self.fill(color);
        self.font(style);
        self.context.fill_text(text, x, y).map_err(failure)?;
        if let Some(saved) = saved {
            // restore() brings back the context's state of save(): so does the record.
            self.context.restore();
            self.set = saved;
        }
        Ok(())
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), Failure> {
        let font = font_of(style);
        let key = (font, text.to_owned());
        let known = WIDTHS.with(|w| w.borrow().get(&key).copied());
        let width = match known {
            Some(w) => w,
            None => {
                self.set_font(key.0.clone());
                let w = self
                    .context
                    .measure_text(text)
                    .map(|m| m.width())
                    .unwrap_or_else(|_| 0.6 * style.size() * text.chars().count() as f64);
                WIDTHS.with(|m| {
                    let mut m = m.borrow_mut();
                    if m.len() >= WIDTHS_KEPT {
                        m.clear();
                    }
                    m.insert(key, w);
                });
                w
            }
        };
        Ok((
            width.max(0.0).ceil() as u32,
            (style.size() * LINE_HEIGHT).ceil() as u32,
        ))
    }
}
