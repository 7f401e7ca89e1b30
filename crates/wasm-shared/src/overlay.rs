//! A measured station as overlaid on the main plot: what the measured-data module (in its
//! worker) hands to the explorer (on the page) through JS.

use groundvib_engine::{Convention, Quantity};
use serde::{Deserialize, Serialize};

/// One station: its PSD as in the data and its distance from the road.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OverlayStation {
    /// The column's name.
    pub name: String,
    /// The data column (0-based, after the first column): its colour.
    pub column: usize,
    /// Distance from the road, m.
    pub distance_m: f64,
    /// Frequencies of the PSD, Hz.
    pub frequency_hz: Vec<f64>,
    /// The PSD in `quantity` and `convention`.
    pub psd: Vec<f64>,
    /// What the PSD is of.
    pub quantity: Quantity,
    /// Its convention.
    pub convention: Convention,
}
