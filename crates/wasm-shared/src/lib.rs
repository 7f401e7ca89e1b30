//! # groundvib-wasm-shared
//!
//! What the three browser modules of groundvib share (each is its own wasm module: the core
//! explorer on the page and in the compute workers, the teaching panels and the measured-data
//! analysis in their workers): the one contract between JS and the engine ([`convert`]: JS
//! values in and out, every error a JS `Error` with a `key`), the main plot's state as drawn
//! handed to a worker ([`drawn`]), the display [`options`], the
//! bounds ([`limits`]), and the plots ([`small`], [`plot`]) drawn through a `plotters` backend
//! on a page's `<canvas>` or on an `OffscreenCanvas` in a worker ([`canvas`]).
//!
//! Nothing here is exported to JS: each module exports its own bindings.

#![forbid(unsafe_code)]

#[cfg(test)]
mod calls;
pub mod canvas;
pub mod convert;
pub mod drawn;
pub mod limits;
pub mod measured_options;
pub mod mix;
pub mod options;
pub mod overlay;
pub mod plot;
pub mod record;
pub mod small;
pub mod stage;

pub use options::Options;
