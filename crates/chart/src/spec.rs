//! What a chart is: its axes, lines, markers, bars, shaded area and legend, in data units
//! ([`Chart`]); laid out by [`crate::layout()`], drawn by [`crate::render`].

use plotters::style::RGBColor;

use crate::ticks::{nice_down, nice_up};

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

/// A chart: a plot of lines, markers, bars and a shaded area over two axes.
pub struct Chart {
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

impl Chart {
    /// An empty chart over `x_range`.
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
