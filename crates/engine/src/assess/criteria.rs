//! Published vibration criteria, as RMS velocity limits in one-third-octave bands or as
//! overall levels, each with its source.
//!
//! * Band curves (FTA, *Transit Noise and Vibration Impact Assessment Manual*, FTA Report
//!   0123, 2018, Table 6-8, "interpretation of vibration criteria for detailed analysis"): the
//!   ISO 2631-2 building curves (workshop 90, office 84, residential day 78, residential night
//!   and operating rooms 72 VdB) and the vibration-sensitive-equipment curves VC-A to VC-E of
//!   C. G. Gordon (1991, *Proc. SPIE* 1619) and IEST-RP-CC012 (66, 60, 54, 48, 42 VdB). The
//!   levels apply flat from 8 to 80 Hz; the ISO curves rise below 8 Hz with the shape of the
//!   ISO 2631-2:1989 vertical base curve (constant acceleration 4–8 Hz, acceleration
//!   `∝ f^(−1/2)` 1–4 Hz). The VC curves are given over 8–80 Hz only here, where every source
//!   agrees.
//! * Overall levels (FTA 2018, Table 6-3, general assessment): category 1, buildings where
//!   vibration would interfere with interior operations, 65 VdB; category 2, residences, 72 /
//!   75 / 80 VdB for frequent (> 70 events a day) / occasional / infrequent (< 30) events;
//!   category 3, institutional daytime use, 75 / 78 / 83 VdB. The FTA gives 65 VdB as the
//!   approximate threshold of perception of many people.
//! * Human perception: the ISO 2631-2:1989 vertical base curve itself (about 0.1 mm/s RMS,
//!   i.e. 72 VdB, from 8 to 80 Hz), the standard's approximation of the threshold of
//!   perception.

use serde::Serialize;

use crate::assess::bands::{velocity_of_level, V_REF_VDB_M_S};

/// Shape of a criterion curve against frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    /// ISO 2631-2 base-curve shape: flat velocity 8–80 Hz, rising below 8 Hz, defined 1–80 Hz.
    Iso2631,
    /// Flat velocity, defined 8–80 Hz.
    Flat,
    /// A single overall level (no frequency dependence): compare with the overall RMS.
    Overall,
}

/// One criterion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Criterion {
    /// Short identifier, e.g. `"fta-residential-night"`.
    pub id: &'static str,
    /// Label for plots.
    pub label: &'static str,
    /// Level in VdB re 1 µin/s (on the flat part for band curves).
    pub vdb: f64,
    /// Shape.
    pub shape: Shape,
    /// Where it comes from.
    pub source: &'static str,
    /// The heading a list of criteria puts it under: [`GROUP_BANDS`], [`GROUP_VC`] or
    /// [`GROUP_OVERALL`].
    pub group: &'static str,
}

/// Group of the band curves for people in buildings (FTA 2018 Table 6-8, with the ISO
/// 2631-2 shape, and the ISO perception threshold).
pub const GROUP_BANDS: &str = "Band criteria (FTA 2018 Table 6-8 and ISO 2631-2)";
/// Group of the vibration-sensitive-equipment curves VC-A to VC-E.
pub const GROUP_VC: &str = "Vibration-sensitive equipment (VC curves, FTA 2018 Table 6-8)";
/// Group of the overall levels of the general assessment.
pub const GROUP_OVERALL: &str = "Overall levels (FTA 2018 Table 6-3)";

const FTA_DETAILED: &str =
    "FTA Transit Noise and Vibration Impact Assessment Manual (2018), Table 6-8";
const FTA_GENERAL: &str =
    "FTA Transit Noise and Vibration Impact Assessment Manual (2018), Table 6-3";
const ISO_BASE: &str = "ISO 2631-2:1989 vertical base curve (threshold of perception)";

/// Every criterion the explorer can overlay.
pub const CRITERIA: [Criterion; 16] = [
    Criterion {
        id: "iso-perception",
        label: "Perception threshold (ISO 2631-2 base curve)",
        vdb: 71.86,
        shape: Shape::Iso2631,
        source: ISO_BASE,
        group: GROUP_BANDS,
    },
    Criterion {
        id: "fta-workshop",
        label: "Workshop (FTA 2018 Table 6-8), 90 VdB",
        vdb: 90.0,
        shape: Shape::Iso2631,
        source: FTA_DETAILED,
        group: GROUP_BANDS,
    },
    Criterion {
        id: "fta-office",
        label: "Office (FTA 2018 Table 6-8), 84 VdB",
        vdb: 84.0,
        shape: Shape::Iso2631,
        source: FTA_DETAILED,
        group: GROUP_BANDS,
    },
    Criterion {
        id: "fta-residential-day",
        label: "Residential day (FTA 2018 Table 6-8), 78 VdB",
        vdb: 78.0,
        shape: Shape::Iso2631,
        source: FTA_DETAILED,
        group: GROUP_BANDS,
    },
    Criterion {
        id: "fta-residential-night",
        label: "Residential night, operating rooms (FTA 2018 Table 6-8), 72 VdB",
        vdb: 72.0,
        shape: Shape::Iso2631,
        source: FTA_DETAILED,
        group: GROUP_BANDS,
    },
    Criterion {
        id: "vc-a",
        label: "VC-A, 66 VdB",
        vdb: 66.0,
        shape: Shape::Flat,
        source: FTA_DETAILED,
        group: GROUP_VC,
    },
    Criterion {
        id: "vc-b",
        label: "VC-B, 60 VdB",
        vdb: 60.0,
        shape: Shape::Flat,
        source: FTA_DETAILED,
        group: GROUP_VC,
    },
    Criterion {
        id: "vc-c",
        label: "VC-C, 54 VdB",
        vdb: 54.0,
        shape: Shape::Flat,
        source: FTA_DETAILED,
        group: GROUP_VC,
    },
    Criterion {
        id: "vc-d",
        label: "VC-D, 48 VdB",
        vdb: 48.0,
        shape: Shape::Flat,
        source: FTA_DETAILED,
        group: GROUP_VC,
    },
    Criterion {
        id: "vc-e",
        label: "VC-E, 42 VdB",
        vdb: 42.0,
        shape: Shape::Flat,
        source: FTA_DETAILED,
        group: GROUP_VC,
    },
    Criterion {
        id: "fta-cat1",
        label: "Category 1 (sensitive), 65 VdB",
        vdb: 65.0,
        shape: Shape::Overall,
        source: FTA_GENERAL,
        group: GROUP_OVERALL,
    },
    Criterion {
        id: "fta-residential-frequent",
        label: "Residential, frequent events, 72 VdB",
        vdb: 72.0,
        shape: Shape::Overall,
        source: FTA_GENERAL,
        group: GROUP_OVERALL,
    },
    Criterion {
        id: "fta-residential-occasional",
        label: "Residential, occasional events, 75 VdB",
        vdb: 75.0,
        shape: Shape::Overall,
        source: FTA_GENERAL,
        group: GROUP_OVERALL,
    },
    Criterion {
        id: "fta-residential-infrequent",
        label: "Residential, infrequent events, 80 VdB",
        vdb: 80.0,
        shape: Shape::Overall,
        source: FTA_GENERAL,
        group: GROUP_OVERALL,
    },
    Criterion {
        id: "fta-institutional-frequent",
        label: "Institutional, frequent events, 75 VdB",
        vdb: 75.0,
        shape: Shape::Overall,
        source: FTA_GENERAL,
        group: GROUP_OVERALL,
    },
    Criterion {
        id: "fta-institutional-infrequent",
        label: "Institutional, infrequent events, 83 VdB",
        vdb: 83.0,
        shape: Shape::Overall,
        source: FTA_GENERAL,
        group: GROUP_OVERALL,
    },
];

impl Criterion {
    /// The criterion with identifier `id`.
    pub fn by_id(id: &str) -> Option<&'static Criterion> {
        CRITERIA.iter().find(|c| c.id == id)
    }

    /// The RMS velocity limit (m/s) in the one-third-octave band centred at `f_hz`, or `None`
    /// outside the curve's frequency range (and always for [`Shape::Overall`]).
    ///
    /// ```
    /// use groundvib_engine::assess::criteria::Criterion;
    /// let c = Criterion::by_id("fta-residential-night").unwrap();
    /// let flat = c.band_velocity_m_s(16.0).unwrap();
    /// assert!((flat - 1.01119e-4).abs() < 1e-9);                      // 72 VdB
    /// assert!((c.band_velocity_m_s(4.0).unwrap() / flat - 2.0).abs() < 1e-12); // 8/f below 8 Hz
    /// assert!(c.band_velocity_m_s(100.0).is_none());
    /// ```
    pub fn band_velocity_m_s(&self, f_hz: f64) -> Option<f64> {
        let flat = velocity_of_level(self.vdb, V_REF_VDB_M_S);
        // Tolerate the exact band centres next to the nominal 1, 8 and 80 Hz ends.
        let (lo, hi) = (1.0 / 1.013, 80.0 * 1.013);
        match self.shape {
            Shape::Overall => None,
            Shape::Flat => (f_hz >= 8.0 / 1.013 && f_hz <= hi).then_some(flat),
            Shape::Iso2631 => {
                if !(f_hz >= lo && f_hz <= hi) {
                    None
                } else if f_hz >= 8.0 {
                    Some(flat)
                } else if f_hz >= 4.0 {
                    Some(flat * 8.0 / f_hz)
                } else {
                    Some(flat * (8.0 / f_hz) * (4.0 / f_hz).sqrt())
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_name_their_source_and_every_criterion_has_a_group() {
        for c in &CRITERIA {
            assert!(
                [GROUP_BANDS, GROUP_VC, GROUP_OVERALL].contains(&c.group),
                "{}: {}",
                c.id,
                c.group
            );
            if c.source == FTA_DETAILED {
                assert!(!c.label.contains("ISO"), "{}: {}", c.id, c.label);
            }
            if c.shape == Shape::Overall {
                assert_eq!(c.group, GROUP_OVERALL, "{}", c.id);
            }
        }
        for id in [
            "fta-workshop",
            "fta-office",
            "fta-residential-day",
            "fta-residential-night",
        ] {
            let c = Criterion::by_id(id).unwrap();
            assert!(c.label.contains("(FTA 2018 Table 6-8)"), "{}", c.label);
            assert_eq!(c.group, GROUP_BANDS);
        }
        assert_eq!(
            Criterion::by_id("fta-workshop").unwrap().label,
            "Workshop (FTA 2018 Table 6-8), 90 VdB"
        );
        assert_eq!(Criterion::by_id("vc-c").unwrap().group, GROUP_VC);
        assert_eq!(
            Criterion::by_id("iso-perception").unwrap().group,
            GROUP_BANDS
        );
    }
}
