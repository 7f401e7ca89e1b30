//! # groundvib-wasm-shared
//!
//! What the four browser modules of groundvib share (each is its own wasm module: the core
//! explorer on the page and in the compute workers, the teaching panels, the measured-data
//! analysis and the decision panels in their workers): the one contract between JS and the engine ([`convert`]: JS
//! values in and out, every error a JS `Error` with a `key`), the main plot's state as drawn
//! handed to a worker ([`drawn`]), the display [`options`], the
//! bounds ([`limits`]); and, over the charts of `groundvib-chart` (laid out and drawn through
//! any `plotters` backend), the canvas backend ([`canvas`]: a page's `<canvas>` or an
//! `OffscreenCanvas` in a worker) and the main PSD plot ([`psd_plot`]).
//!
//! Nothing here is exported to JS: each module exports its own bindings.

#![forbid(unsafe_code)]

pub mod canvas;
pub mod convert;
pub mod drawn;
pub mod limits;
pub mod measured_options;
pub mod mix;
pub mod options;
pub mod overlay;
pub mod psd_plot;
pub mod stage;

pub use options::Options;
