//! The small plots of the "Measured data" panel, drawn on canvases at device-pixel
//! resolution as the explorer's charts ([`groundvib_chart`]: numbered axes, 12-px fonts and
//! more, legends above the plot area): the records (min/max per pixel column), the
//! cross-correlation of each pair with its picked lag, and the coherence of each pair.

use groundvib_chart::palette::{
    station_color, BLACK_OI, BLUE, GREEN, ORANGE, PURPLE, SKY, VERMILLION,
};
use groundvib_chart::{Bars, Chart, Dash, Legend, Line, Marker};
use groundvib_engine::format::sig4;
use groundvib_engine::measured::site::SiteAnalysis;
use groundvib_engine::measured::table::TimeSeries;
use groundvib_wasm_shared::canvas::{self, Area, Canvas2d};
use plotters::prelude::*;
use web_sys::OffscreenCanvas;

use crate::envelope;

/// Pair colours: the Okabe–Ito palette from blue on.
const PAIR_COLORS: [RGBColor; 6] = [BLUE, VERMILLION, GREEN, PURPLE, ORANGE, SKY];

fn root(canvas: &OffscreenCanvas) -> Result<Area, String> {
    let backend = Canvas2d::new(canvas).ok_or("no 2-D context on the canvas")?;
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    Ok(root)
}

/// A range `lo..hi` made usable for an axis: finite and not empty.
fn usable(lo: f64, hi: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return (-1.0, 1.0);
    }
    if hi > lo {
        (lo, hi)
    } else {
        let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        (lo - d, hi + d)
    }
}

/// A linear plot of the panel.
fn linear(x_desc: &str, y_desc: &str, x: (f64, f64), y: (f64, f64), dpr: f64) -> Chart {
    let mut p = Chart::new("", x_desc, y_desc, x);
    p.x_log = false;
    p.y_log = false;
    p.y_fixed = Some(y);
    p.dpr = dpr;
    p.legend = Legend::Above;
    p
}

/// The records, one strip per column, the time axis numbered under the last; each strip's
/// station and unit in its top-left corner.
pub(crate) fn records(
    canvas: &OffscreenCanvas,
    ts: &TimeSeries,
    unit: &str,
    dpr: f64,
) -> Result<(), String> {
    let root = root(canvas)?;
    let px = |v: f64| (v * dpr).round() as i32;
    let n_ch = ts.channels.len().max(1);
    let (w, h) = root.dim_in_pixel();
    let label_h = px(40.0);
    let strip = ((h as i32 - label_h).max(n_ch as i32) / n_ch as i32).max(1);
    let mut rest = root.clone();
    let fs = ts.sample_rate_hz;
    let t0 = ts.t0_s;
    let n_max = ts
        .channels
        .iter()
        .map(|c| c.record.samples().len())
        .max()
        .unwrap_or(0);
    let (tx0, tx1) = usable(t0, t0 + n_max.saturating_sub(1) as f64 / fs);
    // Lay the strips out twice: first for the widest y labels, then aligned on them.
    let mut strips = Vec::new();
    for (i, ch) in ts.channels.iter().enumerate() {
        let last = i + 1 == ts.channels.len();
        let area = if last {
            rest.clone()
        } else {
            let (top, bottom) = rest.split_vertically(strip);
            rest = bottom;
            top
        };
        let x = ch.record.samples();
        let lo = x.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let pad = 0.08 * (hi - lo);
        let mut p = linear(
            if last { "Time (s)" } else { "" },
            "",
            (tx0, tx1),
            usable(lo - pad, hi + pad),
            dpr,
        );
        p.legend = Legend::None;
        p.x_labels = last;
        let columns = (w as usize).max(1);
        p.lines.push(Line {
            label: ch.name.clone(),
            color: station_color(i),
            dash: Dash::Solid,
            width: 1.0,
            points: envelope(x, columns)
                .iter()
                .flat_map(|&(start, lo, hi)| {
                    let t = t0 + start as f64 / fs;
                    [(t, lo), (t, hi)]
                })
                .collect(),
        });
        strips.push((area, p, ch));
    }
    let left = strips
        .iter()
        .map(|(area, p, _)| groundvib_chart::layout_on(area, p).map(|l| l.plot.x0))
        .collect::<Result<Vec<f64>, String>>()?
        .into_iter()
        .fold(0.0, f64::max);
    for (area, mut p, ch) in strips {
        p.min_left = left;
        let layout = groundvib_chart::draw_on(&area, &p)?;
        // The station's name and unit in the strip's top-left corner, on a light backing.
        let text = format!("{} ({})", ch.name, unit.replace("^2", "²"));
        let style = ("sans-serif", px(12.0))
            .into_font()
            .color(&RGBColor(27, 31, 36));
        let (tw, th) = area.estimate_text_size(&text, &style).unwrap_or((0, 0));
        let (x, y) = (
            layout.plot.x0.round() as i32 + px(4.0),
            layout.plot.y0.round() as i32 + px(2.0),
        );
        area.draw(&Rectangle::new(
            [
                (x - px(2.0), y),
                (x + tw as i32 + px(2.0), y + th as i32 + px(2.0)),
            ],
            WHITE.mix(0.85).filled(),
        ))
        .map_err(|e| e.to_string())?;
        area.draw(&Text::new(text, (x, y + px(1.0)), style))
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())
}

/// Cross-correlation coefficient of each pair against the lag, the picked lag dashed; the
/// legend (pairs with their lag and peak) above the plot.
pub(crate) fn correlation(
    canvas: &OffscreenCanvas,
    a: &SiteAnalysis,
    dpr: f64,
) -> Result<(), String> {
    let lo = a
        .curves
        .iter()
        .filter_map(|c| c.lag_s.first())
        .copied()
        .fold(f64::INFINITY, f64::min);
    let hi = a
        .curves
        .iter()
        .filter_map(|c| c.lag_s.last())
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let mut p = linear(
        "Lag τ (s)",
        "Correlation ρ",
        usable(lo, hi),
        (-1.05, 1.05),
        dpr,
    );
    for (k, (curve, pair)) in a.curves.iter().zip(&a.pairs).enumerate() {
        let color = PAIR_COLORS[k % PAIR_COLORS.len()];
        p.lines.push(Line {
            label: format!(
                "{} → {}: τ = {} s, ρ = {}",
                pair.from,
                pair.to,
                sig4(pair.lag_s),
                sig4(pair.peak_correlation)
            ),
            color,
            dash: Dash::Solid,
            width: 1.5,
            points: curve
                .lag_s
                .iter()
                .zip(&curve.correlation)
                .map(|(t, r)| (*t, *r))
                .collect(),
        });
        if pair.lag_s.is_finite() {
            p.markers.push(Marker {
                x: pair.lag_s,
                label: String::new(),
                color,
                dash: Dash::Dashed,
            });
        }
    }
    p.legend = if p.lines.len() > 1 {
        Legend::Above
    } else {
        Legend::None
    };
    draw_alone(canvas, &p)
}

/// Coherence of each pair against frequency, the analysis band shaded; the legend above.
pub(crate) fn coherence(
    canvas: &OffscreenCanvas,
    a: &SiteAnalysis,
    band_hz: (f64, f64),
    dpr: f64,
) -> Result<(), String> {
    let hi = a
        .curves
        .iter()
        .filter_map(|c| c.frequency_hz.last())
        .copied()
        .fold(0.0, f64::max);
    let (x0, x1) = usable(0.0, hi);
    let mut p = linear("Frequency (Hz)", "Coherence γ²", (x0, x1), (0.0, 1.05), dpr);
    let (b0, b1) = (band_hz.0.max(x0), band_hz.1.min(x1));
    if b1 > b0 {
        p.bars = Some(Bars {
            label: format!("analysis band {}–{} Hz", sig4(b0), sig4(b1)),
            color: BLACK_OI,
            bars: vec![(b0, b1, 1.05)],
            alpha: 0.06,
        });
    }
    for (k, (curve, pair)) in a.curves.iter().zip(&a.pairs).enumerate() {
        p.lines.push(Line {
            label: format!(
                "{} → {}: mean γ² = {} in the band",
                pair.from,
                pair.to,
                sig4(pair.coherence_mean),
            ),
            color: PAIR_COLORS[k % PAIR_COLORS.len()],
            dash: Dash::Solid,
            width: 1.5,
            points: curve
                .frequency_hz
                .iter()
                .zip(&curve.coherence)
                .map(|(f, c)| (*f, *c))
                .collect(),
        });
    }
    draw_alone(canvas, &p)
}

fn draw_alone(canvas: &OffscreenCanvas, p: &Chart) -> Result<(), String> {
    canvas::draw(canvas, p).map(|_| ())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_digits() {
        assert_eq!(sig4(0.133333), "0.1333");
        assert_eq!(sig4(150.0), "150");
        assert_eq!(sig4(149.96), "150");
        assert_eq!(sig4(0.0), "0");
        assert_eq!(sig4(1.5e-6), "1.500e-6");
        assert_eq!(usable(1.0, 1.0), (0.9, 1.1));
    }
}
