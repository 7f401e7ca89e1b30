//! # groundvib-chart
//!
//! The charts of the groundvib explorer (the main PSD plot and the small plots of the
//! teaching, measured-data and decision panels: chain stages, wavenumber integrand, band
//! bars, distance, the random record, records, correlations), drawn at device-pixel
//! resolution through any `plotters` backend (in the browser, a canvas's: see
//! `groundvib-wasm-shared`). Linear or log axes; lines in Okabe–Ito colours ([`palette`]) with
//! distinct dash patterns; vertical markers; bars; a shaded area.
//!
//! A chart ([`spec`]: [`Chart`]) is laid out first ([`layout()`], pure: text is measured
//! through a closure, so the layout is tested natively) and then rendered with `plotters`
//! elements in pixel coordinates ([`render`]: [`draw`], [`draw_on`]). The layout guarantees
//! what a reader needs:
//! * numbered ticks on both axes (at least two each, also on a log axis spanning less than a
//!   decade: `2×10⁻⁸`, `5×10⁻⁸`), powers of ten as `10⁻⁸` ([`ticks`]), every tick label
//!   inside the canvas and none overlapping another;
//! * fonts of [`Chart::font_px`] CSS pixels (at least 12) times the device pixel ratio;
//! * marker labels in rows above the plot area whose boxes do not intersect
//!   ([`geometry::layout_rows`]);
//! * a curve that leaves the axis range is cut where it leaves ([`geometry::clip`]), with an
//!   arrow there and the text "below 10⁻¹⁶" (or "above …") once per plot: never drawn along
//!   the axis as a floor;
//! * a legend above the plot area ([`Legend::Above`]: it cannot cover a line or a bar), or
//!   inside it in the corner its lines cross least ([`Legend::Inside`]).
//!
//! [`record`] is a backend that records what a chart draws, for native tests.

#![forbid(unsafe_code)]

#[cfg(test)]
mod fixtures;
pub mod geometry;
pub mod layout;
pub mod palette;
pub mod record;
pub mod render;
pub mod rich;
pub mod spec;
pub mod ticks;

pub use layout::{layout, Layout, Measure};
pub use render::{draw, draw_on, layout_on};
pub use spec::{Bars, Chart, Dash, Fill, Legend, Line, Marker};
