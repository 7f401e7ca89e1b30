//! A summary for a report: the parameters with their units, the one-third-octave velocity
//! bands with the verdict of each chosen criterion, the overall level, the time statistics of
//! the velocity and the model's caveats, in one serializable [`Report`] (the CLI prints it as
//! JSON or Markdown, the page as one printable page).

use serde::Serialize;

use crate::assess::bands::{
    band_levels, level_why, margin_why, velocity_level_db, BandRms, UNDERFLOW_WHY, V_REF_ISO_M_S,
    V_REF_VDB_M_S,
};
use crate::assess::criteria::Criterion;
use crate::assess::solve::criterion_margin;
use crate::assess::stats::{Moments, TimeStats};
use crate::budget::Budget;
use crate::error::Error;
use crate::format::sig4;
use crate::model::ground::Model;
use crate::model::mix::{Mix, VEHICLE_KEYS};
use crate::model::railway::RailwayConfig;
use crate::params::{Params, SPECS};
use crate::spectrum::Quantity;

/// The caveats every report carries (the parameter set's own warnings come first).
pub const STANDING_CAVEATS: [&str; 3] = [
    "The prediction is a long-term average over the traffic (random process theory). The FTA's and ISO's criteria are stated for events (the FTA's maximum running RMS over 1 s, DIN 4150-3's peak particle velocity), so the margins compare an average level with limits meant for events.",
    "The half-space response (the paper's eq. 13) is the Rayleigh-wave far field of a lightly damped soil: within about one Rayleigh wavelength of the road the body waves it leaves out matter.",
    "The time statistics treat the vibration as a stationary Gaussian process with the predicted PSD; Davenport's expected maximum is an asymptotic form, good for many zero up-crossings in the duration.",
];

/// The railway's standing caveat in a report.
pub const RAILWAY_CAVEAT: &str = "Railway mode: a long-term average PSD of intermittent pass-bys (one train's pass-by is louder while it lasts); the track spectra leave out the short-wavelength roughness of rails and wheels, so levels above about 30–50 Hz are underestimated.";

/// One parameter as reported.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReportParameter {
    /// Canonical key.
    pub key: &'static str,
    /// Symbol.
    pub symbol: &'static str,
    /// Value in `unit`.
    pub value: f64,
    /// Unit (`-`: none).
    pub unit: &'static str,
    /// What it is.
    pub description: &'static str,
}

/// One stream of a vehicle mix, as reported.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReportStream {
    /// The stream's label (its vehicle preset's key, or the label given).
    pub label: String,
    /// Vehicles per hour.
    pub flow_per_hour: f64,
    /// Axles per vehicle.
    pub axles: f64,
    /// Speed, m/s (shared by the streams).
    pub speed_m_s: f64,
    /// Speed, km/h.
    pub speed_km_h: f64,
    /// Mean axle spacing `u0 = v·3600/(flow·axles)`, m.
    pub u0_m: f64,
    /// Mean axle mass `m̄1`, kg.
    pub m1_kg: f64,
    /// Standard deviation of the axle mass `σ_m1`, kg.
    pub sigma_m1_kg: f64,
}

/// One band of the report.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReportBand {
    /// Nominal centre, Hz.
    pub center_hz: f64,
    /// Lower edge, Hz.
    pub lo_hz: f64,
    /// Upper edge, Hz.
    pub hi_hz: f64,
    /// RMS velocity, m/s.
    pub rms: f64,
    /// Level in dB re 1 nm/s (ISO 1683); `None` (JSON `null`) when the RMS underflows, said
    /// in `why`.
    pub level_db_re_1nm_s: Option<f64>,
    /// Level in VdB re 1 µin/s (FTA); `None` as `level_db_re_1nm_s`.
    pub vdb: Option<f64>,
    /// Why the levels are `None` ([`crate::assess::bands::level_why`]); absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub why: Option<&'static str>,
}

/// One criterion's verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReportVerdict {
    /// Criterion id.
    pub id: &'static str,
    /// Its label.
    pub label: &'static str,
    /// Its source.
    pub source: &'static str,
    /// The worst band (band criteria), Hz.
    pub worst_band_hz: Option<f64>,
    /// Predicted minus limit, dB (positive: exceeded); `None` when no band of the report lies
    /// in the criterion's range, or every band's level underflows, said in `why`.
    pub margin_db: Option<f64>,
    /// Whether it is exceeded.
    pub exceeded: bool,
    /// Why `margin_db` is `None` ([`crate::assess::bands::margin_why`]); absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub why: Option<&'static str>,
}

/// The overall velocity over the band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReportOverall {
    /// RMS velocity, m/s.
    pub velocity_rms: f64,
    /// dB re 1 nm/s; `None` when the RMS underflows, said in `why`.
    pub level_db_re_1nm_s: Option<f64>,
    /// VdB re 1 µin/s; `None` as `level_db_re_1nm_s`.
    pub vdb: Option<f64>,
    /// Why the levels are `None`; absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub why: Option<&'static str>,
}

/// A level in dB of the RMS `v_rms` re `v_ref`, `None` where it is not finite (an RMS that
/// underflows to 0; [`level_why`] says so).
fn level(v_rms: f64, v_ref: f64) -> Option<f64> {
    let l = velocity_level_db(v_rms, v_ref);
    l.is_finite().then_some(l)
}

/// A summary for a report (see the [module docs](self)).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// The engine's version.
    pub version: &'static str,
    /// `"road"` or `"rail"`.
    pub mode: &'static str,
    /// Every parameter (with a vehicle mix, the shared ones: not the vehicle keys or `u0`,
    /// which are each stream's).
    pub parameters: Vec<ReportParameter>,
    /// The streams of a vehicle mix (empty: one stream, whose vehicle is in `parameters`).
    pub streams: Vec<ReportStream>,
    /// The railway (railway mode).
    pub railway: Option<RailwayConfig>,
    /// The assessed band, Hz.
    pub band_hz: (f64, f64),
    /// One-third-octave velocity bands.
    pub bands: Vec<ReportBand>,
    /// The overall velocity over the band.
    pub overall: ReportOverall,
    /// The criteria's verdicts.
    pub criteria: Vec<ReportVerdict>,
    /// The time statistics of the velocity over the band.
    pub time_statistics: TimeStats,
    /// What to keep in mind: the parameter set's warnings, then the standing caveats.
    pub caveats: Vec<String>,
}

impl Report {
    /// The report of `model` (built from `params`, with `railway` in railway mode) over the
    /// band `[f_lo, f_hi]` Hz, for `criteria`, with time statistics over `duration_s`.
    ///
    /// # Errors
    /// [`Error::InvalidFrequencies`] for a bad band; the errors of [`TimeStats::new`] for a bad
    /// duration; [`Error::OverBudget`] (key `fmax`) when the band levels would take more than
    /// the default budget's integrand evaluations ([`band_levels`]).
    pub fn build(
        model: &Model,
        params: &Params,
        railway: Option<&RailwayConfig>,
        criteria: &[&Criterion],
        band: (f64, f64),
        duration_s: f64,
    ) -> Result<Self, Error> {
        // The bands and the overall level on one work meter (`band_levels`).
        let (bands, overall) = band_levels(
            std::slice::from_ref(model),
            Quantity::Velocity,
            band.0,
            band.1,
            &Budget::default(),
        )?;
        let moments = model.moments(Quantity::Velocity, band.0, band.1)?;
        Self::assemble(
            params,
            railway,
            criteria,
            band,
            duration_s,
            (bands, overall, moments),
            None,
        )
    }

    /// The report of a vehicle mix's total (on the road, soil, speed and receiver of `params`):
    /// its bands, overall level and moments are the sums over the independent streams
    /// ([`Mix::third_octave_rms`], [`Mix::band_rms`], [`Mix::moments`]); the caveats name the
    /// streams.
    ///
    /// # Errors
    /// As [`Report::build`].
    pub fn build_mix(
        mix: &Mix,
        params: &Params,
        criteria: &[&Criterion],
        band: (f64, f64),
        duration_s: f64,
    ) -> Result<Self, Error> {
        let (bands, overall) = band_levels(
            &mix.models(),
            Quantity::Velocity,
            band.0,
            band.1,
            &Budget::default(),
        )?;
        let moments = mix.moments(Quantity::Velocity, band.0, band.1)?;
        let names: Vec<&str> = mix.streams().iter().map(|s| s.label.as_str()).collect();
        let note = format!(
            "A vehicle mix of {} independent streams ({}): the bands, the verdicts and the statistics are of their total; the parameters listed are the shared ones (road, soil, speed, receiver), and each stream's vehicle and flow are in the table of streams.",
            names.len(),
            names.join(", ")
        );
        let mut report = Self::assemble(
            params,
            None,
            criteria,
            band,
            duration_s,
            (bands, overall, moments),
            Some(note),
        )?;
        report
            .parameters
            .retain(|p| p.key != "u0" && !VEHICLE_KEYS.contains(&p.key));
        report.streams = mix
            .streams()
            .iter()
            .map(|s| {
                let v = s.params.values();
                ReportStream {
                    label: s.label.clone(),
                    flow_per_hour: s.flow_per_hour(),
                    axles: s.axles,
                    speed_m_s: v.v,
                    speed_km_h: v.v * 3.6,
                    u0_m: v.u0,
                    m1_kg: v.m1,
                    sigma_m1_kg: v.sigma_m1,
                }
            })
            .collect();
        // The a < u0 note is about all the streams' axles together.
        let own: Vec<String> = params.warnings().iter().map(ToString::to_string).collect();
        report.caveats.retain(|c| !own.contains(c));
        for (i, w) in mix.warnings().iter().enumerate() {
            report.caveats.insert(i, w.to_string());
        }
        Ok(report)
    }

    /// The report from the velocity's bands, overall RMS and moments over `band`.
    fn assemble(
        params: &Params,
        railway: Option<&RailwayConfig>,
        criteria: &[&Criterion],
        band: (f64, f64),
        duration_s: f64,
        (bands, overall, moments): (Vec<BandRms>, f64, Moments),
        note: Option<String>,
    ) -> Result<Self, Error> {
        let stats = TimeStats::new(&moments, duration_s)?;
        let values = params.values();
        let parameters = SPECS
            .iter()
            .map(|s| ReportParameter {
                key: s.key,
                symbol: s.symbol,
                value: values.get(s.key).unwrap_or(f64::NAN),
                unit: s.unit,
                description: s.description,
            })
            .collect();
        let verdicts = criteria
            .iter()
            .map(|c| {
                let m = criterion_margin(c, &bands, overall);
                ReportVerdict {
                    id: c.id,
                    label: c.label,
                    source: c.source,
                    worst_band_hz: m.worst_band_hz,
                    margin_db: m.margin_db.is_finite().then_some(m.margin_db),
                    exceeded: m.exceeded(),
                    why: margin_why(m.margin_db),
                }
            })
            .collect();
        let mut caveats: Vec<String> = params
            .warnings()
            .iter()
            .filter(|w| {
                railway.is_none()
                    || !matches!(w, crate::params::Warning::DistanceBelowSpacing { .. })
            })
            .map(ToString::to_string)
            .collect();
        if railway.is_some() {
            caveats.push(RAILWAY_CAVEAT.to_owned());
        }
        caveats.extend(note);
        caveats.extend(STANDING_CAVEATS.iter().map(|s| (*s).to_owned()));
        Ok(Self {
            version: env!("CARGO_PKG_VERSION"),
            mode: if railway.is_some() { "rail" } else { "road" },
            parameters,
            streams: Vec::new(),
            railway: railway.copied(),
            band_hz: band,
            bands: bands
                .iter()
                .map(|b| ReportBand {
                    center_hz: b.band.nominal_hz,
                    lo_hz: b.band.lower_hz,
                    hi_hz: b.band.upper_hz,
                    rms: b.rms,
                    level_db_re_1nm_s: level(b.rms, V_REF_ISO_M_S),
                    vdb: level(b.rms, V_REF_VDB_M_S),
                    why: level_why(b.rms),
                })
                .collect(),
            overall: ReportOverall {
                velocity_rms: overall,
                level_db_re_1nm_s: level(overall, V_REF_ISO_M_S),
                vdb: level(overall, V_REF_VDB_M_S),
                why: level_why(overall),
            },
            criteria: verdicts,
            time_statistics: stats,
            caveats,
        })
    }

    /// Whether a criterion of the report is American (FTA or vibration criteria), whose
    /// levels are also quoted in µin/s.
    fn american(&self) -> bool {
        self.criteria
            .iter()
            .any(|c| c.id.starts_with("fta-") || c.id.starts_with("vc-"))
    }

    /// The report as Markdown: a title, the overall level, the verdicts, the parameters (and
    /// the streams of a mix), the bands, the time statistics and the caveats. Velocities are
    /// in µm/s beside VdB re 1 µin/s and dB re 1 nm/s (and in µin/s with an American
    /// criterion); every margin says its side of the limit.
    pub fn to_markdown(&self) -> String {
        use std::fmt::Write as _;
        let um = |x: f64| sig4(x * 1e6);
        let mut s = String::new();
        let _ = writeln!(
            s,
            "# Ground vibration beside a {} (groundvib {})\n",
            if self.mode == "rail" {
                "railway"
            } else {
                "road"
            },
            self.version
        );
        let levels = match (self.overall.level_db_re_1nm_s, self.overall.vdb) {
            (Some(l), Some(v)) => format!("{v:.1} VdB re 1 µin/s, {l:.1} dB re 1 nm/s"),
            _ => format!(
                "no level in dB ({})",
                self.overall.why.unwrap_or(UNDERFLOW_WHY)
            ),
        };
        let _ = writeln!(
            s,
            "Overall velocity {}–{} Hz: **{} µm/s RMS**, {levels}.\n",
            sig4(self.band_hz.0),
            sig4(self.band_hz.1),
            um(self.overall.velocity_rms),
        );
        if !self.criteria.is_empty() {
            let _ = writeln!(
                s,
                "## Criteria\n\n| criterion | worst band | margin | verdict |\n|---|---|---|---|"
            );
            for c in &self.criteria {
                let _ = writeln!(
                    s,
                    "| {} ({}) | {} | {} | {} |",
                    c.label,
                    c.source,
                    c.worst_band_hz
                        .map_or("overall".to_owned(), |f| format!("{} Hz", sig4(f))),
                    c.margin_db
                        .map_or("–".to_owned(), crate::format::margin_words),
                    if c.exceeded { "**exceeded**" } else { "met" }
                );
            }
            let whys: Vec<&str> = self.criteria.iter().filter_map(|c| c.why).collect();
            if let Some(why) = whys.first() {
                let _ = writeln!(s, "\n“–”: {why}.");
            }
            let _ = writeln!(s);
        }
        if !self.streams.is_empty() {
            let _ = writeln!(
                s,
                "## Traffic: a mix of {} streams\n\n| vehicle | flow (vehicles/h) | axles | speed (km/h) | speed (m/s) | axle spacing u0 (m) | axle mass m1 (kg) | σ_m1 (kg) |\n|---|---|---|---|---|---|---|---|",
                self.streams.len()
            );
            for t in &self.streams {
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {} | {} | {} | {} | {} |",
                    t.label,
                    sig4(t.flow_per_hour),
                    sig4(t.axles),
                    sig4(t.speed_km_h),
                    sig4(t.speed_m_s),
                    sig4(t.u0_m),
                    sig4(t.m1_kg),
                    sig4(t.sigma_m1_kg)
                );
            }
            let total: f64 = self.streams.iter().map(|t| t.flow_per_hour).sum();
            let _ = writeln!(s, "| all | {} | | | | | | |\n", sig4(total));
        }
        let _ = writeln!(
            s,
            "## Parameters\n\n| parameter | symbol | value | unit |\n|---|---|---|---|"
        );
        for p in &self.parameters {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} |",
                p.description,
                p.symbol,
                sig4(p.value),
                p.unit
            );
        }
        if let Some(r) = &self.railway {
            let _ = writeln!(
                s,
                "\nRailway: {}; trains of {} cars of {} m (bogies {} m apart, axles {} m), {} an hour; wheelset ratio {}.",
                r.track.label(),
                r.cars,
                sig4(r.car_m),
                sig4(r.bogie_m),
                sig4(r.axle_m),
                sig4(r.trains_per_hour),
                sig4(r.wheelset_ratio)
            );
        }
        let american = self.american();
        let _ = writeln!(
            s,
            "\n## One-third-octave bands (velocity)\n\n| band (Hz) | RMS (µm/s) | VdB re 1 µin/s | dB re 1 nm/s |{}\n|---|---|---|---|{}",
            if american { " RMS (µin/s) |" } else { "" },
            if american { "---|" } else { "" }
        );
        let cell = |x: Option<f64>| x.map_or("–".to_owned(), |x| format!("{x:.1}"));
        for b in &self.bands {
            let _ = write!(
                s,
                "| {} | {} | {} | {} |",
                sig4(b.center_hz),
                um(b.rms),
                cell(b.vdb),
                cell(b.level_db_re_1nm_s)
            );
            if american {
                let _ = write!(s, " {} |", sig4(b.rms / V_REF_VDB_M_S));
            }
            let _ = writeln!(s);
        }
        if let Some(why) = self.bands.iter().find_map(|b| b.why) {
            let _ = writeln!(s, "\n“–”: {why}.");
        }
        let t = &self.time_statistics;
        let _ = writeln!(
            s,
            "\n## Time statistics (velocity, {}–{} Hz, over {} s)\n\nRMS {} µm/s; mean zero up-crossing rate {} Hz; expected maximum {} µm/s (± {} µm/s), peak factor {}; irregularity factor {}, Vanmarcke bandwidth {}.",
            sig4(self.band_hz.0),
            sig4(self.band_hz.1),
            sig4(t.duration_s),
            um(t.rms),
            sig4(t.zero_upcrossing_rate_hz),
            um(t.expected_max),
            um(t.expected_max_sd),
            sig4(t.peak_factor),
            sig4(t.irregularity_factor),
            sig4(t.bandwidth_vanmarcke)
        );
        let _ = writeln!(s, "\n## Caveats\n");
        for c in &self.caveats {
            let _ = writeln!(s, "* {c}");
        }
        s
    }
}
