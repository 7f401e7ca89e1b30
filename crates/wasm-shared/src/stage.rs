//! The stages of the chain panel: their names (the page reads them from `limits()`), titles,
//! axis texts and explanations in road mode.

use serde::Serialize;

/// The stages of the chain panel, in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    /// Road roughness, or the track irregularity (eq. 7).
    Road,
    /// The vehicle's response (Fig. 2).
    Vehicle,
    /// The axle-mass spectrum (eq. 9), or the trains'.
    Mass,
    /// The load at one road point (eq. 10 at γ = 0).
    Load,
    /// The half-space response (eq. 13).
    Halfspace,
}

impl Stage {
    /// Every stage, in the order of the panel (and of the canvases of `draw_chain`).
    pub const ALL: [Stage; 5] = [
        Stage::Road,
        Stage::Vehicle,
        Stage::Mass,
        Stage::Load,
        Stage::Halfspace,
    ];

    /// `(title, y axis, explanation)` in road mode.
    pub fn texts(self) -> (&'static str, &'static str, &'static str) {
        match self {
            Stage::Road => (
                "Road roughness S_{yy}(β), β = ω/v (eq. 7)",
                "S_yy (m³/rad)",
                "The road profile's spectrum S_yy(β) = S_y0 (β/γ0)^(−n), read at the wavenumber β = ω/v that a vehicle at speed v turns into the frequency ω.",
            ),
            Stage::Vehicle => (
                "Vehicle response |H_{z̈y}(ω)|² (Fig. 2)",
                "|H|² (1/s⁴)",
                "How strongly the two-mass vehicle turns road height into axle acceleration; the peaks are its coupled modes (body bounce and wheel hop, marked).",
            ),
            Stage::Mass => (
                "Axle-mass spectrum S_{mm}(β), β = ω/v (eq. 9)",
                "S_mm (kg²/m)",
                "The random Poisson stream of axles of mean spacing u0: its spectrum of mass along the road, with the tyre-patch sinc roll-off.",
            ),
            Stage::Load => (
                "Load spectrum S_{pp}(0, ω) = S_{mm}(ω/v) S_{z̈z̈}(ω/v)/v (eq. 10)",
                "S_pp (N²·s/m)",
                "The dynamic force of the moving axles seen at one road point (wavenumber γ = 0): axle masses times vehicle accelerations.",
            ),
            Stage::Halfspace => (
                "Half-space response |H(a, ω)|² (eq. 13)",
                "|H|² ((m/N)²)",
                "Displacement at the receiver distance a per unit harmonic point force on the damped half-space (Rayleigh waves only).",
            ),
        }
    }

    /// Whether the stage carries the trains' lines (mass and load), which need the fine grid.
    pub fn has_lines(self) -> bool {
        matches!(self, Stage::Mass | Stage::Load)
    }
}
