//! A drawing backend that paints nothing and records every call made to it, one line a call
//! (shapes with their pixel coordinates, colours and widths; texts with their font, anchor and
//! position; the texts measured), with text measured as a sans-serif font's: what a chart draws, checked natively.

use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontTransform,
};
use std::cell::RefCell;
use std::fmt::Write;
use std::rc::Rc;

use crate::{Chart, Layout};

/// The recording backend: its pixel size and the calls so far, shared by its clones (a
/// drawing area takes the backend it draws on: a clone kept outside reads the calls).
#[derive(Debug, Clone, Default)]
pub struct Record {
    size: (u32, u32),
    calls: Rc<RefCell<Vec<String>>>,
}

/// A recording backend never fails; its error type has no value.
#[derive(Debug)]
pub enum Never {}

impl std::fmt::Display for Never {
    fn fmt(&self, _: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {}
    }
}

impl std::error::Error for Never {}

type Failure = DrawingErrorKind<Never>;

impl Record {
    /// An empty record of a `w`×`h` pixel canvas.
    pub fn new(w: u32, h: u32) -> Self {
        Self {
            size: (w, h),
            calls: Rc::default(),
        }
    }

    /// What `chart` draws on a whole `w`×`h` canvas ([`crate::draw`]), and the layout drawn.
    pub fn chart(chart: &Chart, w: u32, h: u32) -> Result<(Self, Layout), String> {
        let r = Self::new(w, h);
        let p = crate::draw(r.clone(), chart)?;
        Ok((r, p))
    }

    /// Write the calls and then `layout` (its `Debug` text) to `$GROUNDVIB_CALLS_DIR/name.txt`
    /// when that variable is set: to compare what a change draws, line by line, with what was
    /// drawn before it.
    pub fn keep(&self, name: &str, layout: &impl std::fmt::Debug) -> std::io::Result<()> {
        if let Some(dir) = std::env::var_os("GROUNDVIB_CALLS_DIR") {
            let dir = std::path::PathBuf::from(dir);
            std::fs::create_dir_all(&dir)?;
            std::fs::write(
                dir.join(format!("{name}.txt")),
                format!("{}\n{layout:?}", self.text()),
            )?;
        }
        Ok(())
    }

    /// The calls as one text, a line each.
    pub fn text(&self) -> String {
        self.calls.borrow().join("\n")
    }

    /// A 64-bit FNV-1a digest of [`Record::text`] (pixel positions are whole numbers: it
    /// changes only when what is drawn changes, unless a position rounds the other way on a
    /// platform whose `ln` and `powf` differ in the last bit).
    pub fn digest(&self) -> u64 {
        self.text().bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
        })
    }

    fn push(&self, call: String) {
        self.calls.borrow_mut().push(call);
    }
}

fn color(c: BackendColor) -> String {
    format!("rgba({},{},{},{})", c.rgb.0, c.rgb.1, c.rgb.2, c.alpha)
}

fn style(s: &impl BackendStyle) -> String {
    format!("{} w{}", color(s.color()), s.stroke_width())
}

fn points(pts: impl IntoIterator<Item = BackendCoord>) -> String {
    let mut out = String::new();
    for (x, y) in pts {
        let _ = write!(out, " {x},{y}");
    }
    out
}

impl DrawingBackend for Record {
    type ErrorType = Never;

    fn get_size(&self) -> (u32, u32) {
        self.size
    }

    fn ensure_prepared(&mut self) -> Result<(), Failure> {
        Ok(())
    }

    fn present(&mut self) -> Result<(), Failure> {
        self.push("present".into());
        Ok(())
    }

    fn draw_pixel(&mut self, p: BackendCoord, c: BackendColor) -> Result<(), Failure> {
        self.push(format!("pixel {},{} {}", p.0, p.1, color(c)));
        Ok(())
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        s: &S,
    ) -> Result<(), Failure> {
        self.push(format!("line{} {}", points([from, to]), style(s)));
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        a: BackendCoord,
        b: BackendCoord,
        s: &S,
        fill: bool,
    ) -> Result<(), Failure> {
        self.push(format!("rect{} {} fill={fill}", points([a, b]), style(s)));
        Ok(())
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        s: &S,
    ) -> Result<(), Failure> {
        self.push(format!("path{} {}", points(path), style(s)));
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        s: &S,
    ) -> Result<(), Failure> {
        self.push(format!("polygon{} {}", points(vert), style(s)));
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        c: BackendCoord,
        r: u32,
        s: &S,
        fill: bool,
    ) -> Result<(), Failure> {
        self.push(format!(
            "circle{} r{r} {} fill={fill}",
            points([c]),
            style(s)
        ));
        Ok(())
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        s: &S,
        pos: BackendCoord,
    ) -> Result<(), Failure> {
        let a = s.anchor();
        let h = match a.h_pos {
            HPos::Left => "left",
            HPos::Right => "right",
            HPos::Center => "center",
        };
        let v = match a.v_pos {
            VPos::Top => "top",
            VPos::Center => "middle",
            VPos::Bottom => "bottom",
        };
        let turn = match s.transform() {
            FontTransform::None => 0,
            FontTransform::Rotate90 => 90,
            FontTransform::Rotate180 => 180,
            FontTransform::Rotate270 => 270,
        };
        self.push(format!(
            "text {text:?} at{} {} {}px {} {h}/{v} turn{turn} {}",
            points([pos]),
            s.style().as_str(),
            s.size(),
            s.family().as_str(),
            color(s.color()),
        ));
        Ok(())
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        s: &S,
    ) -> Result<(u32, u32), Failure> {
        let w = 0.58 * s.size() * text.chars().count() as f64;
        self.push(format!("measure {text:?} {}px", s.size()));
        Ok((w.ceil() as u32, (s.size() * 1.15).ceil() as u32))
    }
}
