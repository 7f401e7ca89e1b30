//! The plots of the explorer (the main PSD plot and the small plots of the teaching panels:
//! chain stages, wavenumber integrand, band bars, distance, the random record), drawn on
//! canvases at device-pixel resolution. Linear or log axes; lines in Okabe–Ito colours with
//! distinct dash patterns; vertical markers; bars.
//!
//! A plot is laid out first ([`plan`], pure: text is measured through a closure, so the
//! layout is tested natively) and then rendered with `plotters` elements in pixel
//! coordinates ([`draw`]). The layout guarantees what a reader needs:
//! * numbered ticks on both axes (at least two each, also on a log axis spanning less than a
//!   decade: `2×10⁻⁸`, `5×10⁻⁸`), powers of ten as `10⁻⁸`, every tick label inside the
//!   canvas and none overlapping another;
//! * fonts of [`Small::font_px`] CSS pixels (at least 12) times the device pixel ratio;
//! * marker labels in rows above the plot area whose boxes do not intersect;
//! * a curve that leaves the axis range is cut where it leaves, with an arrow there and the
//!   text "below 10⁻¹⁶" (or "above …") once per plot: never drawn along the axis as a floor;
//! * a legend above the plot area ([`Legend::Above`]: it cannot cover a line or a bar), or
//!   inside it in the corner its lines cross least ([`Legend::Inside`]).

use crate::canvas::{Canvas2d, Surface};
use plotters::coord::Shift;
use plotters::element::{DashedPathElement, Polygon};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontTransform;
use serde::Serialize;

/// The Okabe–Ito palette (yellow left out: hard to see on white).
pub const BLUE: RGBColor = RGBColor(0, 114, 178);
/// Vermillion.
pub const VERMILLION: RGBColor = RGBColor(213, 94, 0);
/// Bluish green.
pub const GREEN: RGBColor = RGBColor(0, 158, 115);
/// Reddish purple.
pub const PURPLE: RGBColor = RGBColor(204, 121, 167);
/// Orange.
pub const ORANGE: RGBColor = RGBColor(230, 159, 0);
/// Sky blue.
pub const SKY: RGBColor = RGBColor(86, 180, 233);
/// Black.
pub const BLACK_OI: RGBColor = RGBColor(0, 0, 0);

/// Colours and dash patterns of the extra lines of a plot (pins, criteria), in order: each
/// colour once, and no two neighbours with the same pattern.
pub const LINE_STYLES: [(RGBColor, Dash); 6] = [
    (VERMILLION, Dash::Dashed),
    (GREEN, Dash::Dotted),
    (PURPLE, Dash::Long),
    (ORANGE, Dash::Dashed),
    (SKY, Dash::Dotted),
    (BLACK_OI, Dash::Long),
];

/// Smallest font of any plot text, CSS pixels.
pub const MIN_FONT_PX: f64 = 12.0;

/// Line pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    /// A solid line.
    Solid,
    /// Dashes.
    Dashed,
    /// Dots.
    Dotted,
    /// Long dashes.
    Long,
}

impl Dash {
    /// `(dash, gap)` in CSS pixels (`None`: solid).
    pub fn pattern(self) -> Option<(f64, f64)> {
        match self {
            Dash::Solid => None,
            Dash::Dashed => Some((6.0, 4.0)),
            Dash::Dotted => Some((2.0, 3.0)),
            Dash::Long => Some((14.0, 4.0)),
        }
    }
}

/// A line of a plot.
pub struct Line {
    /// Legend text.
    pub label: String,
    /// Colour.
    pub color: RGBColor,
    /// Pattern.
    pub dash: Dash,
    /// Width, CSS pixels.
    pub width: f64,
    /// The points `(x, y)` in data units.
    pub points: Vec<(f64, f64)>,
}

/// A vertical marker line at `x`, labelled above the plot area.
pub struct Marker {
    /// Where, in x data units.
    pub x: f64,
    /// Label above the plot area (empty: none).
    pub label: String,
    /// Colour.
    pub color: RGBColor,
    /// Pattern.
    pub dash: Dash,
}

/// Bars `(x_lo, x_hi, value)` drawn up from the bottom of the plot.
pub struct Bars {
    /// Legend text.
    pub label: String,
    /// Fill colour.
    pub color: RGBColor,
    /// The bars `(x_lo, x_hi, value)`.
    pub bars: Vec<(f64, f64, f64)>,
    /// Opacity of the fill; below 0.3 a shading without edges.
    pub alpha: f64,
}

/// A shaded area between two curves `lo` and `hi` (e.g. a percentile band), drawn under
/// the lines; its legend entry is a shading sample.
pub struct Fill {
    /// Legend text.
    pub label: String,
    /// Colour.
    pub color: RGBColor,
    /// Opacity of the shading (0 to 1).
    pub alpha: f64,
    /// The lower edge `(x, y)` in data units, in x order.
    pub lo: Vec<(f64, f64)>,
    /// The upper edge `(x, y)` in data units, at the same x as `lo`.
    pub hi: Vec<(f64, f64)>,
}

/// Where a plot's legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Legend {
    /// No legend.
    None,
    /// Above the plot area, entries flowing in rows: it covers nothing.
    Above,
    /// Inside the plot area, in the corner its lines cross least.
    Inside,
}

/// A plot.
pub struct Small {
    /// Title above the plot (empty: none).
    pub title: String,
    /// Description of the x axis.
    pub x_desc: String,
    /// Description of the y axis.
    pub y_desc: String,
    /// Log x axis.
    pub x_log: bool,
    /// Log y axis.
    pub y_log: bool,
    /// Lowest value shown on a log y axis, relative to the largest (e.g. `1e-8`); lower
    /// values are cut off with a "below" mark.
    pub y_floor: f64,
    /// A fixed y range (values outside are cut off with a mark); `None`: from the data.
    pub y_fixed: Option<(f64, f64)>,
    /// Unit appended to the "below …" text (e.g. `" dB"`).
    pub y_unit: String,
    /// The x range.
    pub x_range: (f64, f64),
    /// Lines, drawn in order.
    pub lines: Vec<Line>,
    /// Vertical markers.
    pub markers: Vec<Marker>,
    /// Bars, drawn under the lines.
    pub bars: Option<Bars>,
    /// A shaded area, drawn over the bars and under the lines.
    pub fill: Option<Fill>,
    /// The legend of the lines and bars (drawn when there are at least two).
    pub legend: Legend,
    /// Device pixel ratio (fonts and line widths scale with it).
    pub dpr: f64,
    /// Tick, axis and label font, CSS pixels (at least [`MIN_FONT_PX`]).
    pub font_px: f64,
    /// Number the x axis and describe it (off for the upper strips of stacked plots).
    pub x_labels: bool,
    /// The plot area's left edge at least this far right, device pixels (to align stacked
    /// plots); `0` to leave it to the y labels.
    pub min_left: f64,
}

impl Small {
    /// An empty plot over `x_range`.
    pub fn new(title: &str, x_desc: &str, y_desc: &str, x_range: (f64, f64)) -> Self {
        Self {
            title: title.into(),
            x_desc: x_desc.into(),
            y_desc: y_desc.into(),
            x_log: true,
            y_log: true,
            y_floor: 1e-8,
            y_fixed: None,
            y_unit: String::new(),
            x_range,
            lines: Vec::new(),
            markers: Vec::new(),
            bars: None,
            fill: None,
            legend: Legend::None,
            dpr: 1.0,
            font_px: MIN_FONT_PX,
            x_labels: true,
            min_left: 0.0,
        }
    }

    /// The y range: positive (log axis) and finite values of the lines and bars, widened to
    /// round numbers (1, 2 or 5 times a power of ten on a log axis).
    pub fn y_range(&self) -> (f64, f64) {
        if let Some(r) = self.y_fixed {
            return r;
        }
        let ys = self
            .lines
            .iter()
            .flat_map(|l| l.points.iter().map(|p| p.1))
            .chain(self.bars.iter().flat_map(|b| b.bars.iter().map(|x| x.2)))
            .chain(
                self.fill
                    .iter()
                    .flat_map(|f| f.lo.iter().chain(&f.hi).map(|p| p.1)),
            )
            .filter(|y| y.is_finite() && (!self.y_log || *y > 0.0));
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for y in ys {
            lo = lo.min(y);
            hi = hi.max(y);
        }
        if !(lo.is_finite() && hi.is_finite()) {
            return if self.y_log { (1e-3, 1.0) } else { (-1.0, 1.0) };
        }
        if self.y_log {
            let top = nice_up((hi * 1.4).min(f64::MAX));
            let bottom = (lo / 1.4).max(hi * self.y_floor).min(top / 4.0);
            let bottom = if top / bottom >= 1e3 {
                10f64.powf(bottom.log10().floor())
            } else {
                nice_down(bottom)
            };
            (bottom.max(f64::MIN_POSITIVE), top)
        } else {
            let pad = if hi > lo {
                0.08 * (hi - lo)
            } else {
                hi.abs().max(1e-30) * 0.5
            };
            (lo - pad, hi + pad)
        }
    }
}

// ---- numbers ----------------------------------------------------------------------------

/// `e` in superscript digits, with a superscript minus: `-8` → `⁻⁸`.
pub fn superscript(e: i32) -> String {
    e.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            '9' => '⁹',
            c => c,
        })
        .collect()
}

/// `s` without trailing zeros after a decimal point (and without the point then).
fn trim_zeros(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A negative sign as the typographic minus `−`.
fn signed(negative: bool, body: String) -> String {
    if negative {
        format!("−{body}")
    } else {
        body
    }
}

/// `v` as `m×10ᵉ` with at most `decimals` decimals in `m` (trailing zeros dropped), `10ᵉ`
/// alone when `m` is 1.
fn scientific(v: f64, decimals: usize) -> String {
    let a = v.abs();
    let mut e = a.log10().floor() as i32;
    let mut m = trim_zeros(format!("{:.*}", decimals, a / 10f64.powi(e)));
    if m.starts_with("10") {
        e += 1;
        m = trim_zeros(format!("{:.*}", decimals, a / 10f64.powi(e)));
    }
    let body = if m == "1" {
        format!("10{}", superscript(e))
    } else {
        format!("{m}×10{}", superscript(e))
    };
    signed(v < 0.0, body)
}

/// `v` in plain decimals with `decimals` decimals, trailing zeros dropped.
fn plain(v: f64, decimals: usize) -> String {
    let s = trim_zeros(format!("{:.*}", decimals, v.abs()));
    signed(v < 0.0 && s != "0", s)
}

/// Values written in plain decimals: `0.001 ≤ |v| < 10⁴`.
fn is_plain(v: f64) -> bool {
    let a = v.abs();
    a == 0.0 || (1e-3..1e4).contains(&a)
}

/// One number as a tick label: plain decimals (up to four significant digits) for
/// `0.001 ≤ |v| < 10⁴`, otherwise `10⁻⁸`, `2×10⁻⁸`, `1.5×10⁵` (Unicode superscripts and
/// minus signs, never `1e-8`).
pub fn format_tick(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if !v.is_finite() {
        "–".into()
    } else if is_plain(v) {
        let d = (3 - v.abs().log10().floor() as i32).clamp(0, 7) as usize;
        plain(v, d)
    } else {
        scientific(v, 3)
    }
}

/// The labels of the ticks `values` of one axis, in one style: plain decimals when every
/// value is between 0.001 and 10⁴, otherwise every value as a power of ten (`10²`, `10⁰`,
/// `5×10⁻³`). `step` is a linear axis' tick step (sets the decimals), `None` on a log axis.
pub fn tick_labels(values: &[f64], step: Option<f64>) -> Vec<String> {
    let all_plain = values.iter().all(|v| is_plain(*v));
    let exp = |v: f64| v.abs().log10().floor() as i32;
    values
        .iter()
        .map(|&v| {
            if v == 0.0 || step.is_some_and(|s| v.abs() < s * 1e-6) {
                return "0".into();
            }
            match (all_plain, step) {
                (true, Some(s)) => plain(v, (-exp(s)).clamp(0, 7) as usize),
                (true, None) => format_tick(v),
                (false, Some(s)) => scientific(v, (exp(v) - exp(s)).clamp(0, 6) as usize),
                (false, None) => scientific(v, 2),
            }
        })
        .collect()
}

/// The smallest 1, 2 or 5 times a power of ten at or above `v > 0`.
pub fn nice_up(v: f64) -> f64 {
    let p = 10f64.powf(v.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|x| *x >= v * (1.0 - 1e-12))
        .unwrap_or(10.0 * p)
}

/// The largest 1, 2 or 5 times a power of ten at or below `v > 0`.
pub fn nice_down(v: f64) -> f64 {
    let p = 10f64.powf(v.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * p)
        .find(|x| *x <= v * (1.0 + 1e-12))
        .unwrap_or(p)
}

/// A tick of an axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Tick {
    /// Where, in data units.
    pub value: f64,
    /// A grid line drawn darker (and, with a label, a numbered tick).
    pub major: bool,
    /// The number written at the tick, if any.
    pub label: Option<String>,
}

/// Ticks of a linear axis `lo..hi`: steps of 1, 2 or 5 times a power of ten, at most
/// `max_labels` of them (at least two).
pub fn linear_ticks(lo: f64, hi: f64, max_labels: usize) -> Vec<Tick> {
    let span = hi - lo;
    if !(span > 0.0 && span.is_finite()) {
        return Vec::new();
    }
    let target = max_labels.max(2);
    let mut step = nice_up(span / target as f64);
    let values = |step: f64| -> Vec<f64> {
        let k0 = (lo / step - 1e-9).ceil() as i64;
        let k1 = (hi / step + 1e-9).floor() as i64;
        (k0..=k1).map(|k| k as f64 * step).collect()
    };
    let mut v = values(step);
    while v.len() > target && v.len() > 2 {
        step = nice_up(step * 1.01);
        v = values(step);
    }
    while v.len() < 2 {
        step = nice_down(step * 0.99);
        v = values(step);
    }
    let labels = tick_labels(&v, Some(step));
    let mut ticks: Vec<Tick> = v
        .into_iter()
        .zip(labels)
        .map(|(value, label)| Tick {
            value,
            major: true,
            label: Some(label),
        })
        .collect();
    // light lines halfway between the numbered ones
    let half: Vec<Tick> = ticks
        .windows(2)
        .map(|w| Tick {
            value: 0.5 * (w[0].value + w[1].value),
            major: false,
            label: None,
        })
        .collect();
    ticks.extend(half);
    ticks
}

/// Ticks of a log axis `lo..hi` (`0 < lo < hi`), at most `max_labels` numbered (at least two,
/// however narrow the range): the powers of ten, every `k`-th numbered when there are many;
/// on less than two decades also 2× and 5×; on a range holding fewer than two of those, every
/// integer multiple of the power of ten; narrower still, linear steps.
pub fn log_ticks(lo: f64, hi: f64, max_labels: usize) -> Vec<Tick> {
    if !(lo > 0.0 && hi > lo && hi.is_finite()) {
        return Vec::new();
    }
    let max_labels = max_labels.max(2);
    let inside = |v: f64| v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9);
    let d0 = (lo.log10() - 1e-9).ceil() as i32;
    let d1 = (hi.log10() + 1e-9).floor() as i32;
    let decades = d1 - d0 + 1;
    // the multiples m·10^e in range
    let multiples = |ms: &[f64]| -> Vec<f64> {
        let mut out = Vec::new();
        for e in (d0 - 1)..=(d1 + 1) {
            for m in ms {
                let v = m * 10f64.powi(e);
                if inside(v) {
                    out.push(v);
                }
            }
        }
        out
    };
    let with = |labelled: Vec<f64>, grid: Vec<f64>| -> Vec<Tick> {
        let labels = tick_labels(&labelled, None);
        let mut t: Vec<Tick> = labelled
            .iter()
            .zip(labels)
            .map(|(v, l)| Tick {
                value: *v,
                major: true,
                label: Some(l),
            })
            .collect();
        for g in grid {
            if !labelled.iter().any(|v| (v / g - 1.0).abs() < 1e-9) {
                t.push(Tick {
                    value: g,
                    major: false,
                    label: None,
                });
            }
        }
        t
    };
    let all: Vec<f64> = (1..10).map(f64::from).collect();
    if decades >= 2 {
        let k = (decades as usize).div_ceil(max_labels).max(1) as i32;
        let powers: Vec<f64> = (d0..=d1).map(|e| 10f64.powi(e)).collect();
        let labelled: Vec<f64> = (d0..=d1)
            .filter(|e| (e - d0) % k == 0)
            .map(|e| 10f64.powi(e))
            .collect();
        let fives = multiples(&[1.0, 2.0, 5.0]);
        if k == 1 && fives.len() <= max_labels && decades <= 3 {
            return with(fives, multiples(&all));
        }
        // grid lines at every power of ten, unless there are very many
        let grid = if decades > 40 {
            labelled.clone()
        } else {
            powers
        };
        let mut t = with(labelled, grid);
        for tick in t.iter_mut() {
            tick.major = true;
        }
        if decades <= 6 {
            let minor: Vec<Tick> = multiples(&all[1..])
                .into_iter()
                .map(|value| Tick {
                    value,
                    major: false,
                    label: None,
                })
                .collect();
            t.extend(minor);
        }
        return t;
    }
    for ms in [&[1.0, 2.0, 5.0][..], &[1.0, 2.0, 3.0, 5.0][..], &all[..]] {
        let v = multiples(ms);
        if v.len() >= 2 {
            let v = if v.len() > max_labels {
                // keep every other one, still at least two
                v.iter().step_by(2).copied().collect()
            } else {
                v
            };
            return with(v, multiples(&all));
        }
    }
    linear_ticks(lo, hi, max_labels.min(4))
}

// ---- geometry -----------------------------------------------------------------------------

/// A rectangle in device pixels (`x0 < x1`, `y0 < y1`, y down).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Rect {
    /// Left.
    pub x0: f64,
    /// Top.
    pub y0: f64,
    /// Right.
    pub x1: f64,
    /// Bottom.
    pub y1: f64,
}

impl Rect {
    /// The rectangle at `(x0, y0)` of width `w` and height `h`.
    pub fn new(x0: f64, y0: f64, w: f64, h: f64) -> Self {
        Self {
            x0,
            y0,
            x1: x0 + w,
            y1: y0 + h,
        }
    }
    /// Width.
    pub fn w(&self) -> f64 {
        self.x1 - self.x0
    }
    /// Height.
    pub fn h(&self) -> f64 {
        self.y1 - self.y0
    }
    /// Whether the interiors of `self` and `o` meet.
    pub fn intersects(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
    /// Whether `self` lies within `o` (a half-pixel of rounding allowed).
    pub fn within(&self, o: &Rect) -> bool {
        self.x0 >= o.x0 - 0.5
            && self.x1 <= o.x1 + 0.5
            && self.y0 >= o.y0 - 0.5
            && self.y1 <= o.y1 + 0.5
    }
    fn grown(&self, d: f64) -> Rect {
        Rect {
            x0: self.x0 - d,
            y0: self.y0 - d,
            x1: self.x1 + d,
            y1: self.y1 + d,
        }
    }
    fn corners(&self) -> [(i32, i32); 2] {
        [
            (self.x0.round() as i32, self.y0.round() as i32),
            (self.x1.round() as i32, self.y1.round() as i32),
        ]
    }
}

/// A linear or log axis scale `lo..hi`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    /// Low end.
    pub lo: f64,
    /// High end.
    pub hi: f64,
    /// Logarithmic.
    pub log: bool,
}

impl Scale {
    /// Position of `v` as a fraction of the axis (0 at `lo`, 1 at `hi`; `-∞` for a
    /// non-positive value on a log axis).
    pub fn t(&self, v: f64) -> f64 {
        if self.log {
            if v > 0.0 {
                (v / self.lo).ln() / (self.hi / self.lo).ln()
            } else {
                f64::NEG_INFINITY
            }
        } else {
            (v - self.lo) / (self.hi - self.lo)
        }
    }
    /// The value at fraction `t`.
    pub fn at(&self, t: f64) -> f64 {
        if self.log {
            self.lo * (self.hi / self.lo).powf(t)
        } else {
            self.lo + t * (self.hi - self.lo)
        }
    }
}

/// Which edge of the axis range a curve crosses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// Below the range.
    Below,
    /// Above the range.
    Above,
}

/// Where a curve crosses the edge of the y range: at `x`, leaving it (going right) or
/// entering it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ClipMark {
    /// Where, in x data units.
    pub x: f64,
    /// The edge crossed.
    pub side: Side,
    /// Leaving the range (going right), else entering it.
    pub leaving: bool,
}

/// Cut `points` to the y range of `y` (and drop points outside the x range of `x`): the
/// pieces inside, each ending exactly where the curve crosses the edge (interpolated on the
/// axes' scales), and a mark at every crossing. A non-positive value on a log axis is below
/// the range; a non-finite point breaks the line without a mark.
pub fn clip(points: &[(f64, f64)], x: Scale, y: Scale) -> (Vec<Vec<(f64, f64)>>, Vec<ClipMark>) {
    #[derive(Clone, Copy, PartialEq)]
    enum Z {
        In,
        Out(Side),
    }
    let zone = |t: f64| {
        if t < -1e-9 {
            Z::Out(Side::Below)
        } else if t > 1.0 + 1e-9 {
            Z::Out(Side::Above)
        } else {
            Z::In
        }
    };
    let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut marks = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    let mut prev: Option<((f64, f64), f64, Z)> = None;
    let (xlo, xhi) = (x.lo.min(x.hi), x.lo.max(x.hi));
    // The x where the segment p→q (y fractions tp, tq) crosses the edge at fraction `edge`.
    let cross = |p: (f64, f64), tp: f64, q: (f64, f64), tq: f64, edge: f64| -> f64 {
        if !(tp.is_finite() && tq.is_finite()) || tp == tq {
            return if tp.is_finite() { p.0 } else { q.0 };
        }
        let s = ((edge - tp) / (tq - tp)).clamp(0.0, 1.0);
        let (xp, xq) = (x.t(p.0), x.t(q.0));
        x.at(xp + s * (xq - xp))
    };
    let edge = |s: Side| if s == Side::Below { 0.0 } else { 1.0 };
    for &p in points {
        if !(p.0.is_finite() && p.0 >= xlo && p.0 <= xhi) || p.1.is_nan() {
            if cur.len() > 1 {
                pieces.push(std::mem::take(&mut cur));
            }
            cur.clear();
            prev = None;
            continue;
        }
        let tp = y.t(p.1);
        let z = zone(tp);
        let clamp = |v: f64| y.at(y.t(v).clamp(0.0, 1.0));
        match prev {
            None => {
                if z == Z::In {
                    cur.push(p);
                }
            }
            Some((q, tq, zq)) => match (zq, z) {
                (Z::In, Z::In) => cur.push(p),
                (Z::In, Z::Out(s)) => {
                    let xc = cross(q, tq, p, tp, edge(s));
                    cur.push((xc, y.at(edge(s))));
                    if cur.len() > 1 {
                        pieces.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                    marks.push(ClipMark {
                        x: xc,
                        side: s,
                        leaving: true,
                    });
                }
                (Z::Out(s), Z::In) => {
                    let xc = cross(q, tq, p, tp, edge(s));
                    cur = vec![(xc, y.at(edge(s))), p];
                    marks.push(ClipMark {
                        x: xc,
                        side: s,
                        leaving: false,
                    });
                }
                (Z::Out(a), Z::Out(b)) if a != b => {
                    // straight across the range
                    let x1 = cross(q, tq, p, tp, edge(a));
                    let x2 = cross(q, tq, p, tp, edge(b));
                    pieces.push(vec![(x1, clamp(q.1)), (x2, clamp(p.1))]);
                    marks.push(ClipMark {
                        x: x1,
                        side: a,
                        leaving: false,
                    });
                    marks.push(ClipMark {
                        x: x2,
                        side: b,
                        leaving: true,
                    });
                }
                (Z::Out(_), Z::Out(_)) => {}
            },
        }
        prev = Some((p, tp, z));
    }
    if cur.len() > 1 {
        pieces.push(cur);
    }
    (pieces, marks)
}

/// Lay out labels of sizes `(w, h)` (all of one row height) near the x positions `anchors`,
/// in rows above a plot: each label goes right of its anchor, left of it, or slid up to the
/// row's last label while still over its anchor, in the lowest row where its box (widened by
/// `gap`) meets no other label's, stays within `x0..x1`, and lets every connector from a line
/// up to its label pass free (no label over the anchor of a label in a higher row). Returns,
/// per label, its left edge and its row (0 is the lowest).
pub fn layout_rows(
    anchors: &[f64],
    sizes: &[(f64, f64)],
    (x0, x1): (f64, f64),
    gap: f64,
) -> Vec<(f64, usize)> {
    struct Placed {
        left: f64,
        right: f64,
        row: usize,
        anchor: f64,
    }
    let mut order: Vec<usize> = (0..anchors.len()).collect();
    order.sort_by(|a, b| anchors[*a].total_cmp(&anchors[*b]));
    let mut placed: Vec<Placed> = Vec::new();
    let mut out = vec![(0.0, 0); anchors.len()];
    let n = anchors.len();
    for (k, &i) in order.iter().enumerate() {
        let (w, _) = sizes[i];
        let a = anchors[i];
        let fit = |left: f64| left.min(x1 - w).max(x0);
        let over = |l: f64, r: f64, x: f64| x >= l - gap && x <= r + gap;
        // lines whose connectors a label must leave free: the lines still to label, and
        // those labelled in higher rows (not the lines at this one's own position)
        let waiting: Vec<f64> = order[k + 1..]
            .iter()
            .map(|&j| anchors[j])
            .filter(|x| (x - a).abs() > gap)
            .collect();
        let pick = |strict: bool| -> Option<(f64, usize)> {
            for row in 0..=n {
                let last = placed
                    .iter()
                    .filter(|p| p.row == row)
                    .map(|p| p.right + gap)
                    .fold(f64::NEG_INFINITY, f64::max);
                let mut candidates = vec![fit(a + gap), fit(a - gap - w)];
                if last > a - w && last <= a {
                    candidates.push(fit(last));
                }
                // this label's connector passes the lower rows' labels
                let column_free = placed.iter().all(|p| {
                    p.row >= row || !over(p.left, p.right, a) || (p.anchor - a).abs() <= gap
                });
                if strict && !column_free {
                    continue;
                }
                let ok = |left: f64| {
                    let right = left + w;
                    let apart = placed
                        .iter()
                        .all(|p| p.row != row || right + gap <= p.left || left >= p.right + gap);
                    let clears = !strict
                        || (placed.iter().all(|p| {
                            p.row <= row
                                || (p.anchor - a).abs() <= gap
                                || !over(left, right, p.anchor)
                        }) && waiting.iter().all(|x| !over(left, right, *x)));
                    apart && clears
                };
                if let Some(left) = candidates.into_iter().find(|l| ok(*l)) {
                    return Some((left, row));
                }
            }
            None
        };
        let (left, row) = pick(true)
            .or_else(|| pick(false))
            .unwrap_or((fit(a + gap), n));
        placed.push(Placed {
            left,
            right: left + w,
            row,
            anchor: a,
        });
        out[i] = (left, row);
    }
    out
}

/// Entries of widths `widths` flowing left to right in rows of width `avail`: per entry its
/// left offset and its row.
pub fn flow(widths: &[f64], avail: f64, gap: f64) -> Vec<(f64, usize)> {
    let (mut x, mut row) = (0.0, 0);
    widths
        .iter()
        .map(|&w| {
            if x > 0.0 && x + w > avail {
                x = 0.0;
                row += 1;
            }
            let at = (x, row);
            x += w + gap;
            at
        })
        .collect()
}

/// `text` broken at spaces into lines no wider than `max_w` (a word wider than that stands
/// alone on its line).
fn wrap(text: &str, max_w: f64, width: &dyn Fn(&str) -> f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut cur = String::new();
    for word in text.split(' ') {
        let trial = if cur.is_empty() {
            word.to_string()
        } else {
            format!("{cur} {word}")
        };
        if !cur.is_empty() && width(&trial) > max_w {
            lines.push(std::mem::replace(&mut cur, word.to_string()));
        } else {
            cur = trial;
        }
    }
    if !cur.is_empty() {
        lines.push(cur);
    }
    lines
}

// ---- layout -------------------------------------------------------------------------------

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
pub struct LegendPlan {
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
    /// The line (index in `Small::lines`) it belongs to; `None`: the bars.
    pub line: Option<usize>,
    /// The crossing.
    pub mark: ClipMark,
    /// Its pixel x.
    pub px: f64,
}

/// Everything a plot draws, in device pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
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
    pub legend: Option<LegendPlan>,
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

impl Plan {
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

/// Lay out `s` on a `w`×`h` device-pixel canvas. A legend [`Legend::Inside`] goes to the
/// corner of the plot area its lines, bars and texts leave free; when every corner is
/// crossed, above the plot area instead.
pub fn plan(s: &Small, w: f64, h: f64, measure: Measure<'_>) -> Result<Plan, String> {
    let p = plan_as(s, s.legend, w, h, measure)?;
    if p.legend.as_ref().is_some_and(|l| l.inside && l.covers > 0) {
        return plan_as(s, Legend::Above, w, h, measure);
    }
    Ok(p)
}

fn plan_as(s: &Small, mode: Legend, w: f64, h: f64, measure: Measure<'_>) -> Result<Plan, String> {
    let (x0, x1) = s.x_range;
    if !(x0.is_finite() && x1.is_finite() && x1 > x0 && (!s.x_log || x0 > 0.0)) {
        return Err(format!("bad x range {x0}..{x1}"));
    }
    let d = s.dpr;
    let font = s.font_px.max(MIN_FONT_PX) * d;
    let title_font = font + d;
    let (pad, gap, tick_len) = (6.0 * d, 4.0 * d, 5.0 * d);
    let line_h = measure("Mg", font).1;
    let row_h = line_h + 2.0 * d;
    let canvas = Rect::new(0.0, 0.0, w, h);
    let x = Scale {
        lo: x0,
        hi: x1,
        log: s.x_log,
    };
    let (ylo, yhi) = s.y_range();
    let y = Scale {
        lo: ylo,
        hi: yhi,
        log: s.y_log,
    };
    // Title, wrapped to the width.
    let mut top = pad;
    let title: Vec<PlacedText> = if s.title.is_empty() {
        Vec::new()
    } else {
        let tw = |t: &str| measure(t, title_font).0;
        wrap(&s.title, w - 2.0 * pad, &tw)
            .into_iter()
            .map(|t| {
                let (tw, th) = measure(&t, title_font);
                let r = Rect::new((w - tw).max(0.0) / 2.0, top, tw.min(w), th);
                top += th;
                PlacedText { text: t, rect: r }
            })
            .collect()
    };
    if !title.is_empty() {
        top += gap;
    }
    // Legend keys: the bars, the shaded area, then the lines.
    let keys: Vec<&str> = s
        .bars
        .iter()
        .map(|b| b.label.as_str())
        .chain(s.fill.iter().map(|f| f.label.as_str()))
        .chain(s.lines.iter().map(|l| l.label.as_str()))
        .collect();
    let with_legend = mode != Legend::None && keys.len() > 1;
    let sample = 24.0 * d;
    let entry_w: Vec<f64> = keys
        .iter()
        .map(|k| sample + gap + measure(k, font).0)
        .collect();
    let mut legend = None;
    // The "below …" text: with a legend above the plot, it is the legend's last entry (an
    // arrow and the text); otherwise it goes beside a mark inside the plot (below).
    let clip_words = |side: Side| {
        let (word, edge) = if side == Side::Below {
            ("below", y.lo)
        } else {
            ("above", y.hi)
        };
        format!("{word} {}{}", edge_text(edge, y.log), s.y_unit)
    };
    let first_side = s
        .lines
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
        });
    let mut clip_in_legend: Option<PlacedText> = None;
    if with_legend && mode == Legend::Above {
        let mut widths = entry_w.clone();
        let clip_entry = first_side.map(|side| {
            let t = clip_words(side);
            widths.push(sample + gap + measure(&t, font).0);
            t
        });
        let at = flow(&widths, w - 2.0 * pad, 3.0 * gap);
        let rows = at.iter().map(|a| a.1 + 1).max().unwrap_or(0);
        let mut entries: Vec<(Rect, (f64, f64))> = at
            .iter()
            .map(|&(ox, row)| {
                let cy = top + row as f64 * row_h + row_h / 2.0;
                let sx = pad + ox;
                (
                    Rect::new(sx, cy - row_h / 4.0, sample, row_h / 2.0),
                    (sx + sample + gap, cy),
                )
            })
            .collect();
        let right = at
            .iter()
            .zip(&widths)
            .map(|(a, ew)| pad + a.0 + ew)
            .fold(0.0, f64::max);
        let mut clip_sample = None;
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
        legend = Some(LegendPlan {
            frame: Rect {
                x0: pad,
                y0: top,
                x1: right.min(w - pad),
                y1: top + rows as f64 * row_h,
            },
            inside: false,
            covers: 0,
            entries,
            clip_sample,
        });
        top += rows as f64 * row_h + gap;
    }
    let band_top = top; // where marker label rows may start
                        // The x axis below: tick labels and the description.
    let x_desc_h = measure(&s.x_desc, font).1;
    let bottom = if !s.x_labels {
        pad / 2.0
    } else if s.x_desc.is_empty() {
        pad + line_h + tick_len + gap
    } else {
        pad + x_desc_h + gap + line_h + tick_len + gap
    };
    // Lay the axes out twice: the marker rows and the y labels' width depend on each other
    // only weakly (through the plot's height and left edge).
    let labelled: Vec<usize> = s
        .markers
        .iter()
        .enumerate()
        .filter(|(_, m)| !m.label.is_empty() && m.x > x0 && m.x < x1)
        .map(|(i, _)| i)
        .collect();
    let sizes: Vec<(f64, f64)> = labelled
        .iter()
        .map(|&i| measure(&s.markers[i].label, font))
        .collect();
    let mut rows = usize::from(!labelled.is_empty());
    let mut result = None;
    for _ in 0..3 {
        let plot_top = band_top + rows as f64 * row_h + if rows > 0 { gap } else { 0.0 };
        // room for the top y label's upper half
        let plot_top = plot_top.max(band_top + line_h / 2.0);
        let plot_h = (h - bottom - plot_top).max(4.0 * d);
        // y ticks
        let max_y = ((plot_h / (line_h * 1.8)).floor() as usize).max(2);
        let yt = if s.y_log {
            log_ticks(ylo, yhi, max_y)
        } else {
            linear_ticks(ylo, yhi, max_y)
        };
        let y_label_w = yt
            .iter()
            .filter_map(|t| t.label.as_ref())
            .map(|l| measure(l, font).0)
            .fold(0.0, f64::max);
        // y description, wrapped to the height below the title
        let col = |t: &str| measure(t, font).0;
        let y_lines = wrap(&s.y_desc, (h - band_top - pad).max(10.0 * d), &col);
        let left = (pad + y_lines.len() as f64 * line_h + gap + y_label_w + tick_len + gap)
            .max(s.min_left);
        // x ticks, with the count from the widest label
        let first = if s.x_log {
            log_ticks(x0, x1, 8)
        } else {
            linear_ticks(x0, x1, 8)
        };
        let widest = |t: &[Tick]| {
            t.iter()
                .filter_map(|t| t.label.as_ref())
                .map(|l| measure(l, font).0)
                .fold(0.0, f64::max)
        };
        let right = pad + widest(&first) / 2.0;
        let plot_w = (w - left - right).max(4.0 * d);
        let ticks = |n: usize| {
            if s.x_log {
                log_ticks(x0, x1, n)
            } else {
                linear_ticks(x0, x1, n)
            }
        };
        let room = |t: &[Tick]| ((plot_w / (1.6 * widest(t) + 3.0 * gap)).floor() as usize).max(2);
        let mut xt = ticks(room(&first));
        // finer steps may need more digits: fewer labels then
        let numbered = |t: &[Tick]| t.iter().filter(|t| t.label.is_some()).count();
        if numbered(&xt) > room(&xt) {
            xt = ticks(room(&xt));
        }
        let plot = Rect {
            x0: left,
            y0: plot_top,
            x1: left + plot_w,
            y1: plot_top + plot_h,
        };
        // marker labels
        let anchors: Vec<f64> = labelled
            .iter()
            .map(|&i| plot.x0 + x.t(s.markers[i].x) * plot.w())
            .collect();
        let at = layout_rows(&anchors, &sizes, (plot.x0, w - pad), gap);
        let used = at.iter().map(|a| a.1 + 1).max().unwrap_or(0);
        result = Some((plot, xt, yt, y_lines, at));
        if used == rows {
            break;
        }
        rows = used;
    }
    let Some((plot, xt, yt, y_lines, at)) = result else {
        return Err("no layout".into());
    };
    // Place the tick labels: y right-aligned left of the axis, x centred below it, each kept
    // inside the canvas; a label meeting an earlier one is left out.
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
    let mut y_ticks: Vec<PlacedTick> = yt
        .into_iter()
        .filter(|t| (-1e-9..=1.0 + 1e-9).contains(&y.t(t.value)))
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
    // numbered ticks first, from the bottom: the lowest and highest keep their labels
    for t in y_ticks.iter_mut() {
        if let Some((l, r)) = t.label.take() {
            t.label = place(&l, r, &mut taken);
        }
    }
    let mut x_ticks: Vec<PlacedTick> = xt
        .into_iter()
        .filter(|t| (-1e-9..=1.0 + 1e-9).contains(&x.t(t.value)))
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
    for t in x_ticks.iter_mut() {
        if let Some((l, r)) = t.label.take() {
            t.label = place(&l, r, &mut taken);
        }
    }
    // descriptions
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
    // marker labels, in rows above the plot area
    let mut marker_labels: Vec<Option<PlacedText>> = vec![None; s.markers.len()];
    for (k, &i) in labelled.iter().enumerate() {
        let (left, row) = at[k];
        let (lw, lh) = sizes[k];
        let y1 = plot.y0 - gap / 2.0 - row as f64 * row_h;
        marker_labels[i] = Some(PlacedText {
            text: s.markers[i].label.clone(),
            rect: Rect::new(left, y1 - lh, lw, lh),
        });
    }
    // lines and bars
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
    // the clip text, once, beside a mark on the side where the curve is outside, where it
    // covers no line and no bar
    let clip_text = clip_in_legend.or_else(|| {
        clips.first().map(|c| {
            let text = clip_words(c.mark.side);
            let (tw, th) = measure(&text, font);
            let off = 12.0 * d;
            let free = |r: &Rect| {
                r.within(&plot)
                    && crossings(&pieces, &r.grown(d)) == 0
                    && !bars.iter().flatten().any(|b| b.intersects(r))
            };
            let mut candidates = Vec::new();
            for k in 0..6 {
                let lift = k as f64 * (th + 2.0 * d);
                for m in &clips {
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
                .or_else(|| candidates.iter().copied().find(|r| r.within(&plot)))
                .unwrap_or(fallback);
            PlacedText { text, rect }
        })
    });
    // a legend inside the plot: the corner its lines cross least
    if with_legend && mode == Legend::Inside {
        let lw = entry_w.iter().copied().fold(0.0, f64::max) + 2.0 * gap;
        let lh = keys.len() as f64 * row_h + gap;
        let m = gap;
        let corners = [
            Rect::new(plot.x1 - m - lw, plot.y0 + m, lw, lh),
            Rect::new(plot.x0 + m, plot.y0 + m, lw, lh),
            Rect::new(plot.x1 - m - lw, plot.y1 - m - lh, lw, lh),
            Rect::new(plot.x0 + m, plot.y1 - m - lh, lw, lh),
        ];
        let covered = |r: &Rect| {
            crossings(&pieces, r)
                + bars.iter().flatten().filter(|b| b.intersects(r)).count()
                + clip_text.iter().filter(|t| t.rect.intersects(r)).count()
        };
        let (frame, covers) = corners
            .into_iter()
            .map(|r| (r, covered(&r)))
            .min_by_key(|c| c.1)
            .unwrap_or((corners[0], 0));
        let entries = (0..keys.len())
            .map(|k| {
                let cy = frame.y0 + gap / 2.0 + k as f64 * row_h + row_h / 2.0;
                let sx = frame.x0 + gap;
                (
                    Rect::new(sx, cy - row_h / 4.0, sample, row_h / 2.0),
                    (sx + sample + gap, cy),
                )
            })
            .collect();
        legend = Some(LegendPlan {
            frame,
            inside: true,
            covers,
            entries,
            clip_sample: None,
        });
    }
    Ok(Plan {
        canvas,
        plot,
        x,
        y,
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
        font,
        title_font,
        dpr: d,
    })
}

/// The edge value of an axis for the "below …" text.
fn edge_text(v: f64, log: bool) -> String {
    if log {
        tick_labels(&[v], None).remove(0)
    } else {
        format_tick(v)
    }
}

/// Number of sample points of the line pieces (every 2 px along them) that fall in `r`.
fn crossings(pieces: &[Vec<Vec<(f64, f64)>>], r: &Rect) -> usize {
    let mut n = 0;
    for piece in pieces.iter().flatten() {
        for s in piece.windows(2) {
            let (a, b) = (s[0], s[1]);
            let steps = ((b.0 - a.0).abs().max((b.1 - a.1).abs()) / 2.0)
                .ceil()
                .min(2000.0) as usize;
            for k in 0..=steps {
                let t = if steps == 0 {
                    0.0
                } else {
                    k as f64 / steps as f64
                };
                let (px, py) = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
                if px >= r.x0 && px <= r.x1 && py >= r.y0 && py <= r.y1 {
                    n += 1;
                }
            }
        }
    }
    n
}

// ---- drawing ------------------------------------------------------------------------------

/// A drawing area on a canvas.
pub type Area = DrawingArea<Canvas2d, Shift>;

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

/// Draw `s` on `canvas` (whose pixel size the caller has set); returns the layout drawn.
pub fn draw(canvas: &impl Surface, s: &Small) -> Result<Plan, String> {
    let backend = Canvas2d::new(canvas).ok_or("no 2-D context on the canvas")?;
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
    s: &Small,
) -> Result<Plan, String> {
    let p = layout_on(root, s)?;
    render(root, s, &p)?;
    Ok(p)
}

/// The layout of `s` on a drawing area, text measured there, without drawing.
pub fn layout_on<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Small,
) -> Result<Plan, String> {
    let (w, h) = root.dim_in_pixel();
    let measure = |t: &str, size: f64| -> (f64, f64) {
        let style = TextStyle::from(("sans-serif", size).into_font());
        root.estimate_text_size(t, &style)
            .map(|(a, b)| (f64::from(a), f64::from(b)))
            .unwrap_or((0.6 * size * t.chars().count() as f64, 1.15 * size))
    };
    plan(s, f64::from(w), f64::from(h), &measure)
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

/// A polyline in pixels with a dash pattern.
fn path<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    pts: Vec<(f64, f64)>,
    st: ShapeStyle,
    dash: Dash,
    d: f64,
) -> Result<(), String> {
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

fn text_style(size: f64, color: &RGBColor) -> TextStyle<'_> {
    TextStyle::from(("sans-serif", size).into_font())
        .color(color)
        .pos(Pos::new(HPos::Left, VPos::Center))
}

fn render<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Small,
    p: &Plan,
) -> Result<(), String> {
    let d = p.dpr;
    let plot = p.plot;
    let ink = RGBColor(33, 37, 41);
    // grid
    let light = RGBColor(238, 238, 238);
    let bold = RGBColor(205, 205, 205);
    for major in [false, true] {
        let st = stroke(if major { bold } else { light }, 1.0, 1.0);
        for t in p.x_ticks.iter().filter(|t| t.major == major) {
            path(
                root,
                vec![(t.px, plot.y0), (t.px, plot.y1)],
                st,
                Dash::Solid,
                d,
            )?;
        }
        for t in p.y_ticks.iter().filter(|t| t.major == major) {
            path(
                root,
                vec![(plot.x0, t.px), (plot.x1, t.px)],
                st,
                Dash::Solid,
                d,
            )?;
        }
    }
    // bars
    if let Some(b) = &s.bars {
        let fill = b.color.mix(b.alpha).filled();
        let edge = stroke(b.color, 1.0, d);
        for r in p.bars.iter().flatten() {
            root.draw(&Rectangle::new(r.corners(), fill)).map_err(err)?;
            if b.alpha >= 0.3 {
                root.draw(&Rectangle::new(r.corners(), edge)).map_err(err)?;
            }
        }
    }
    // the shaded area, its edges clamped to the plot area
    if let Some(f) = &s.fill {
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
            root.draw(&Polygon::new(ring, f.color.mix(f.alpha).filled()))
                .map_err(err)?;
        }
    }
    // markers, with a connector up to a label above the plot
    for (m, label) in s.markers.iter().zip(&p.marker_labels) {
        if !(m.x > s.x_range.0 && m.x < s.x_range.1) {
            continue;
        }
        let x = plot.x0 + p.x.t(m.x) * plot.w();
        let st = stroke(m.color, 1.3, d);
        path(root, vec![(x, plot.y0), (x, plot.y1)], st, m.dash, d)?;
        if let Some(l) = label {
            let tx = x.clamp(l.rect.x0, l.rect.x1);
            path(
                root,
                vec![(x, plot.y0), (tx, l.rect.y1)],
                stroke(m.color, 1.2, d),
                Dash::Solid,
                d,
            )?;
        }
    }
    // lines
    for (l, pieces) in s.lines.iter().zip(&p.pieces) {
        let st = stroke(l.color, l.width, d);
        for piece in pieces {
            path(root, piece.clone(), st, l.dash, d)?;
        }
    }
    // clip marks: a short arrow at the edge where a curve leaves the range
    for c in &p.clips {
        let color = c.line.map_or_else(
            || s.bars.as_ref().map_or(ink, |b| b.color),
            |i| s.lines[i].color,
        );
        let (ay, dir) = if c.mark.side == Side::Below {
            (plot.y1, -1.0)
        } else {
            (plot.y0, 1.0)
        };
        arrow(root, c.px, ay, dir, 12.0 * d, color, d)?;
    }
    if let Some(t) = &p.clip_text {
        let in_legend = p.legend.as_ref().is_some_and(|l| l.clip_sample.is_some());
        let one = p
            .clips
            .iter()
            .all(|k| Some(k.line) == p.clips.first().map(|c| c.line));
        let color = match p.clips.first().and_then(|c| c.line) {
            Some(i) if one && !in_legend => s.lines[i].color,
            _ => ink,
        };
        backing(root, &t.rect, d)?;
        label(root, t, p.font, color)?;
    }
    // axes
    let axis = stroke(RGBColor(120, 120, 120), 1.0, 1.0);
    path(
        root,
        vec![(plot.x0, plot.y0), (plot.x0, plot.y1), (plot.x1, plot.y1)],
        axis,
        Dash::Solid,
        d,
    )?;
    let tick_len = 5.0 * d;
    for t in p.x_ticks.iter().filter(|t| t.label.is_some()) {
        path(
            root,
            vec![(t.px, plot.y1), (t.px, plot.y1 + tick_len)],
            axis,
            Dash::Solid,
            d,
        )?;
    }
    for t in p.y_ticks.iter().filter(|t| t.label.is_some()) {
        path(
            root,
            vec![(plot.x0 - tick_len, t.px), (plot.x0, t.px)],
            axis,
            Dash::Solid,
            d,
        )?;
    }
    for t in p.x_ticks.iter().chain(&p.y_ticks) {
        if let Some((text, r)) = &t.label {
            root.draw_text(
                text,
                &text_style(p.font, &ink),
                ipt((r.x0, 0.5 * (r.y0 + r.y1))),
            )
            .map_err(err)?;
        }
    }
    label(root, &p.x_desc, p.font, ink)?;
    for t in &p.y_desc {
        let style = TextStyle::from(("sans-serif", p.font).into_font())
            .color(&ink)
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
        label(root, t, p.title_font, ink)?;
    }
    for (m, l) in s.markers.iter().zip(&p.marker_labels) {
        if let Some(l) = l {
            backing(root, &l.rect, d)?;
            label(root, l, p.font, darker(m.color))?;
        }
    }
    // legend
    if let Some(lg) = &p.legend {
        if lg.inside {
            root.draw(&Rectangle::new(lg.frame.corners(), WHITE.mix(0.9).filled()))
                .map_err(err)?;
            root.draw(&Rectangle::new(
                lg.frame.corners(),
                stroke(RGBColor(160, 160, 160), 1.0, 1.0),
            ))
            .map_err(err)?;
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
                    root.draw(&Rectangle::new(sample.corners(), color.mix(a).filled()))
                        .map_err(err)?;
                    root.draw(&Rectangle::new(sample.corners(), stroke(color, 1.0, d)))
                        .map_err(err)?;
                }
                Some((dash, width)) => {
                    let cy = 0.5 * (sample.y0 + sample.y1);
                    path(
                        root,
                        vec![(sample.x0, cy), (sample.x1, cy)],
                        stroke(color, width.max(1.5), d),
                        dash,
                        d,
                    )?;
                }
            }
            root.draw_text(text, &text_style(p.font, &ink), ipt(*at))
                .map_err(err)?;
        }
        if let (Some(sb), Some(c)) = (&lg.clip_sample, p.clips.first()) {
            // the source's colour when one line (or the bars) is cut, else neutral
            let one = p.clips.iter().all(|k| k.line == c.line);
            let color = match (one, c.line) {
                (true, Some(i)) => s.lines[i].color,
                (true, None) => s.bars.as_ref().map_or(ink, |b| b.color),
                (false, _) => ink,
            };
            let (cy, reach) = (0.5 * (sb.y0 + sb.y1), sb.h() * 1.4);
            let (tip, dir) = if c.mark.side == Side::Below {
                (cy + reach / 2.0, -1.0)
            } else {
                (cy - reach / 2.0, 1.0)
            };
            arrow(root, 0.5 * (sb.x0 + sb.x1), tip, dir, reach, color, d)?;
        }
    }
    Ok(())
}

/// An arrow pointing at `(x, tip)`, `len` long, coming from above (`dir` −1) or below (+1).
fn arrow<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    x: f64,
    tip: f64,
    dir: f64,
    len: f64,
    color: RGBColor,
    d: f64,
) -> Result<(), String> {
    let (head, half) = (len / 2.0, 4.0 * d);
    path(
        root,
        vec![(x, tip + dir * len), (x, tip + dir * head)],
        stroke(color, 1.5, d),
        Dash::Solid,
        d,
    )?;
    let tri = vec![
        ipt((x - half, tip + dir * head)),
        ipt((x + half, tip + dir * head)),
        ipt((x, tip)),
    ];
    root.draw(&Polygon::new(tri, color.filled())).map_err(err)
}

/// A colour darkened for text on white (Okabe–Ito orange and sky blue are light).
fn darker(c: RGBColor) -> RGBColor {
    let f = |v: u8| (f64::from(v) * 0.78) as u8;
    RGBColor(f(c.0), f(c.1), f(c.2))
}

/// A white backing behind a text box.
fn backing<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    r: &Rect,
    d: f64,
) -> Result<(), String> {
    root.draw(&Rectangle::new(
        r.grown(d).corners(),
        WHITE.mix(0.9).filled(),
    ))
    .map_err(err)
}

/// A text drawn at the left of its box, vertically centred.
fn label<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    t: &PlacedText,
    size: f64,
    color: RGBColor,
) -> Result<(), String> {
    root.draw_text(
        &t.text,
        &text_style(size, &color),
        ipt((t.rect.x0, 0.5 * (t.rect.y0 + t.rect.y1))),
    )
    .map_err(err)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A text measure like a sans-serif font's: 0.58 em per character, 1.15 em high.
    fn measure(t: &str, size: f64) -> (f64, f64) {
        (0.58 * size * t.chars().count() as f64, 1.15 * size)
    }

    fn labels(t: &[Tick]) -> Vec<String> {
        let mut v: Vec<(f64, String)> = t
            .iter()
            .filter_map(|t| t.label.clone().map(|l| (t.value, l)))
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v.into_iter().map(|x| x.1).collect()
    }

    #[test]
    fn tick_numbers_are_plain_or_powers_of_ten_in_superscript() {
        assert_eq!(format_tick(1e-8), "10⁻⁸");
        assert_eq!(format_tick(2e-8), "2×10⁻⁸");
        assert_eq!(format_tick(1.5e5), "1.5×10⁵");
        assert_eq!(format_tick(0.1), "0.1");
        assert_eq!(format_tick(100.0), "100");
        assert_eq!(format_tick(2500.0), "2500");
        assert_eq!(format_tick(0.001), "0.001");
        assert_eq!(format_tick(-2.5), "−2.5");
        assert_eq!(format_tick(0.0), "0");
        assert_eq!(format_tick(1e4), "10⁴");
        assert_eq!(superscript(-16), "⁻¹⁶");
        for v in [1e-300, 3e-9, 7.7e12] {
            assert!(!format_tick(v).contains('e'), "{}", format_tick(v));
        }
    }

    #[test]
    fn an_axis_is_labelled_in_one_style() {
        assert_eq!(tick_labels(&[0.1, 1.0, 10.0], None), ["0.1", "1", "10"]);
        assert_eq!(tick_labels(&[100.0, 1e4, 1e6], None), ["10²", "10⁴", "10⁶"]);
        assert_eq!(
            tick_labels(&[-2.0, -1.0, 0.0, 1.0], Some(1.0)),
            ["−2", "−1", "0", "1"]
        );
        assert_eq!(
            tick_labels(&[0.0, 0.5, 1.0, 1.5], Some(0.5)),
            ["0", "0.5", "1", "1.5"]
        );
        assert_eq!(
            tick_labels(&[-2e-5, 0.0, 2e-5, 4e-5], Some(2e-5)),
            ["−2×10⁻⁵", "0", "2×10⁻⁵", "4×10⁻⁵"]
        );
    }

    #[test]
    fn log_axes_have_at_least_two_numbered_ticks() {
        // many decades: the powers of ten, thinned to the room there is
        let t = log_ticks(1e-16, 1e-8, 10);
        assert_eq!(labels(&t).first().unwrap(), "10⁻¹⁶");
        assert_eq!(labels(&t).len(), 9);
        let t = log_ticks(1e-16, 1e-8, 4);
        assert!(
            labels(&t).len() >= 2 && labels(&t).len() <= 4,
            "{:?}",
            labels(&t)
        );
        // less than a decade: 2× and 5×
        assert_eq!(labels(&log_ticks(1.5e-8, 6e-8, 6)), ["2×10⁻⁸", "5×10⁻⁸"]);
        assert_eq!(
            labels(&log_ticks(2e4, 2e5, 6)),
            ["2×10⁴", "5×10⁴", "10⁵", "2×10⁵"]
        );
        // narrower: every multiple, or linear steps
        assert_eq!(labels(&log_ticks(2.1, 4.5, 6)), ["3", "4"]);
        let narrow = labels(&log_ticks(2.11e-8, 2.19e-8, 6));
        assert!(narrow.len() >= 2, "{narrow:?}");
        // two decades with room: 1, 2, 5
        assert_eq!(
            labels(&log_ticks(0.1, 10.0, 8)),
            ["0.1", "0.2", "0.5", "1", "2", "5", "10"]
        );
        // a wide range in few labels still has two
        assert!(labels(&log_ticks(1e-300, 1.0, 2)).len() >= 2);
    }

    #[test]
    fn linear_axes_have_nice_steps() {
        assert_eq!(
            labels(&linear_ticks(-2.6, 2.6, 6)),
            ["−2", "−1", "0", "1", "2"]
        );
        assert_eq!(
            labels(&linear_ticks(0.0, 1.05, 6)),
            ["0", "0.2", "0.4", "0.6", "0.8", "1"]
        );
        assert!(labels(&linear_ticks(0.01, 0.011, 2)).len() >= 2);
    }

    #[test]
    fn close_marker_labels_do_not_overlap_and_stay_inside() {
        // the integrand at 1.9 Hz (paper parameters): the (+Ω1 − ω)/v line 1 px from the
        // +ω/v_R peak, on a desktop canvas and on a phone's at 3 device pixels per CSS pixel
        let gammas = [-2.15, -0.73, -0.398, -0.0662, 0.0662, 0.0608, 1.36];
        let texts = [
            "(−Ω2 − ω)/v",
            "(−Ω1 − ω)/v",
            "−ω/v",
            "−ω/v_R",
            "+ω/v_R",
            "(+Ω1 − ω)/v",
            "(+Ω2 − ω)/v",
        ];
        for (x0, x1, font, gap) in [(60.0, 1160.0, 12.0, 4.0), (180.0, 1280.0, 36.0, 12.0)] {
            let anchors: Vec<f64> = gammas
                .iter()
                .map(|g| x0 + (g + 2.6) / 5.2 * (x1 - x0))
                .collect();
            let sizes: Vec<(f64, f64)> = texts.iter().map(|t| measure(t, font)).collect();
            let at = layout_rows(&anchors, &sizes, (x0, x1), gap);
            let row_h = sizes[0].1 + 2.0;
            let boxes: Vec<Rect> = at
                .iter()
                .zip(&sizes)
                .map(|(&(x, row), &(w, h))| Rect::new(x, 400.0 - (row as f64 + 1.0) * row_h, w, h))
                .collect();
            for (i, a) in boxes.iter().enumerate() {
                assert!(a.x0 >= x0 && a.x1 <= x1, "{a:?}");
                for b in &boxes[i + 1..] {
                    assert!(!a.intersects(b), "{a:?} meets {b:?}");
                }
            }
            // the connector from each line up to its label crosses no label of a lower row
            // (lines closer than the gap count as one)
            for (i, &(_, row)) in at.iter().enumerate() {
                for (j, b) in boxes.iter().enumerate() {
                    if at[j].1 < row && (anchors[i] - anchors[j]).abs() > gap {
                        assert!(
                            anchors[i] < b.x0 - gap || anchors[i] > b.x1 + gap,
                            "{} covers the line of {}",
                            texts[j],
                            texts[i]
                        );
                    }
                }
            }
            // the two lines far from the others are labelled right of themselves, in row 0
            assert_eq!(at[0], (anchors[0] + gap, 0));
            assert_eq!(at[6].1, 0);
        }
    }

    #[test]
    fn curves_below_the_range_are_cut_with_a_mark() {
        let x = Scale {
            lo: 1.0,
            hi: 100.0,
            log: true,
        };
        let y = Scale {
            lo: 1e-16,
            hi: 1e-8,
            log: true,
        };
        let inside: Vec<(f64, f64)> = (1..=100).map(|f| (f as f64, 1e-10)).collect();
        let (pieces, marks) = clip(&inside, x, y);
        assert!(marks.is_empty());
        assert_eq!(pieces.len(), 1);
        assert_eq!(pieces[0].len(), 100);
        // falling from 1e-10 at 30 Hz to 1e-20 at 50 Hz, then zero
        let falling: Vec<(f64, f64)> = (1..=100)
            .map(|f| {
                let f = f as f64;
                let v = if f <= 30.0 {
                    1e-10
                } else if f <= 50.0 {
                    1e-10 * 10f64.powf(-10.0 * (f - 30.0) / 20.0)
                } else {
                    0.0
                };
                (f, v)
            })
            .collect();
        let (pieces, marks) = clip(&falling, x, y);
        assert_eq!(marks.len(), 1, "{marks:?}");
        assert_eq!(marks[0].side, Side::Below);
        assert!(marks[0].leaving);
        // 1e-16 is reached at 30 + 20·6/10 = 42 Hz
        assert!((marks[0].x - 42.0).abs() < 0.6, "{}", marks[0].x);
        let last = *pieces[0].last().unwrap();
        assert!((last.1 / 1e-16 - 1.0).abs() < 1e-9);
        assert!(pieces.iter().flatten().all(|p| p.1 >= 1e-16 * 0.999));
        // rising out of the floor and falling again: two marks
        let bump: Vec<(f64, f64)> = (1..=100)
            .map(|f| (f as f64, if (40..=60).contains(&f) { 1e-9 } else { 1e-20 }))
            .collect();
        let (pieces, marks) = clip(&bump, x, y);
        assert_eq!(pieces.len(), 1);
        assert_eq!(marks.len(), 2);
        assert!(!marks[0].leaving && marks[1].leaving);
    }

    fn stage(points: Vec<(f64, f64)>) -> Small {
        let mut p = Small::new(
            "Half-space response |H(a, ω)|² (eq. 13)",
            "Frequency (Hz)",
            "|H|² ((m/N)²)",
            (0.5, 100.0),
        );
        p.y_floor = 1e-10;
        p.lines.push(Line {
            label: "halfspace".into(),
            color: BLUE,
            dash: Dash::Solid,
            width: 1.8,
            points,
        });
        p.markers.push(Marker {
            x: 8.0,
            label: String::new(),
            color: VERMILLION,
            dash: Dash::Dashed,
        });
        p
    }

    fn check_inside_and_apart(p: &Plan) {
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
        let pts: Vec<(f64, f64)> = (0..160)
            .map(|i| {
                let f = 0.5 * 200f64.powf(i as f64 / 159.0);
                let v = if f < 60.0 {
                    4e-20 * (1.0 + 0.2 * (f / 10.0).ln().cos())
                } else {
                    0.0
                };
                (f, v)
            })
            .collect();
        for (w, h, dpr) in [(380.0, 240.0, 1.0), (1050.0, 660.0, 3.0)] {
            let mut s = stage(pts.clone());
            s.dpr = dpr;
            let p = plan(&s, w, h, &measure).unwrap();
            check_inside_and_apart(&p);
            assert!(p.font >= 12.0 * dpr);
            // cut at about 60 Hz with one mark and the text
            assert_eq!(p.clips.len(), 1);
            assert!(p.clip_text.as_ref().unwrap().text.starts_with("below "));
            assert!(p.clip_text.as_ref().unwrap().rect.within(&p.plot));
        }
        // a flat curve spans less than a decade and still has two numbered y ticks
        let flat: Vec<(f64, f64)> = (0..50).map(|i| (0.5 + i as f64, 1.2e5)).collect();
        let p = plan(&stage(flat), 380.0, 240.0, &measure).unwrap();
        check_inside_and_apart(&p);
        assert!(p.clips.is_empty() && p.clip_text.is_none());
    }

    #[test]
    fn an_inside_legend_takes_a_free_corner_or_moves_above() {
        let line = |label: &str, pts: Vec<(f64, f64)>| Line {
            label: label.into(),
            color: BLUE,
            dash: Dash::Solid,
            width: 2.0,
            points: pts,
        };
        let mut s = Small::new("", "Frequency (Hz)", "PSD", (1.0, 100.0));
        s.legend = Legend::Inside;
        // two lines falling from the top left: the lower right corner is free
        for k in [1.0, 2.0] {
            s.lines.push(line(
                "falling",
                (1..=100)
                    .map(|f| (f as f64, k * 1e-9 / (f as f64).powi(2)))
                    .collect(),
            ));
        }
        let p = plan(&s, 760.0, 480.0, &measure).unwrap();
        let lg = p.legend.as_ref().unwrap();
        assert!(lg.inside && lg.covers == 0, "{lg:?}");
        assert!(lg.frame.x0 > p.plot.x0 + p.plot.w() / 2.0, "{lg:?}");
        // a line through every corner: the legend goes above the plot area
        s.lines.push(line(
            "zigzag",
            (1..=100)
                .map(|f| (f as f64, if f % 2 == 0 { 1e-9 } else { 1e-17 }))
                .collect(),
        ));
        let p = plan(&s, 760.0, 480.0, &measure).unwrap();
        let lg = p.legend.as_ref().unwrap();
        assert!(!lg.inside && lg.frame.y1 <= p.plot.y0, "{lg:?}");
        check_inside_and_apart(&p);
    }

    #[test]
    fn marker_labels_go_above_the_plot_and_the_legend_above_covers_nothing() {
        let mut s = Small::new(
            "Integrand at f = 1.9 Hz",
            "γ (rad/m)",
            "Integrand (log scale)",
            (-2.6, 2.6),
        );
        s.x_log = false;
        s.dpr = 2.0;
        s.lines.push(Line {
            label: "integrand".into(),
            color: BLUE,
            dash: Dash::Solid,
            width: 1.6,
            points: (0..200)
                .map(|i| {
                    let g = -2.6 + 5.2 * i as f64 / 199.0;
                    (g, 1e-13 * (-(g * 10.0).powi(2)).exp())
                })
                .collect(),
        });
        for (x, l) in [
            (-0.0662, "−ω/v_R"),
            (0.0662, "+ω/v_R"),
            (0.0608, "(+Ω1 − ω)/v"),
            (-0.398, "−ω/v"),
            (-0.73, "(−Ω1 − ω)/v"),
        ] {
            s.markers.push(Marker {
                x,
                label: l.into(),
                color: GREEN,
                dash: Dash::Dotted,
            });
        }
        for (w, h) in [(2340.0, 780.0), (1050.0, 600.0)] {
            let p = plan(&s, w, h, &measure).unwrap();
            check_inside_and_apart(&p);
            for l in p.marker_labels.iter().flatten() {
                assert!(l.rect.y1 <= p.plot.y0, "{l:?} above {:?}", p.plot);
            }
        }
        // bars and two criteria with a legend above the plot area
        let mut b = Small::new(
            "Band RMS velocity",
            "Band centre frequency (Hz)",
            "RMS (m/s)",
            (0.56, 90.0),
        );
        b.legend = Legend::Above;
        b.bars = Some(Bars {
            label: "band RMS velocity".into(),
            color: SKY,
            bars: vec![(0.56, 0.7, 1e-7), (0.7, 0.9, 2e-7), (70.0, 90.0, 1e-30)],
            alpha: 0.55,
        });
        for (k, v) in [(0, 3e-3), (1, 1e-4)] {
            b.lines.push(Line {
                label: format!("criterion {k} (FTA 2018 Table 6-8), 90 VdB"),
                color: LINE_STYLES[k].0,
                dash: LINE_STYLES[k].1,
                width: 1.6,
                points: vec![(0.9, v), (90.0, v)],
            });
        }
        let p = plan(&b, 580.0, 362.0, &measure).unwrap();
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
}
