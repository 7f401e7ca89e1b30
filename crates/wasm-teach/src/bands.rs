//! The bands panel: one-third-octave band RMS acceleration and velocity, with criteria.

use groundvib_chart::palette::{self, hex};
use groundvib_chart::{Bars, Chart, Dash, Legend, Line};
use groundvib_engine::assess::bands::{
    model_band_rms_metered, over_bands, velocity_level_db, BandRms, V_REF_ISO_M_S, V_REF_VDB_M_S,
};
use groundvib_engine::assess::criteria::{Criterion, Shape};
use groundvib_engine::assess::solve::criterion_margin;
use groundvib_engine::budget::{Budget, Meter};
use groundvib_engine::format::sig4;
use groundvib_engine::model::mix::Mix;
use groundvib_engine::spectrum::F_MAX_HZ;
use groundvib_engine::{Curve, Error, Model, Quantity};
use groundvib_wasm_shared::canvas;
use groundvib_wasm_shared::convert::{self, canvas_error, to_js_error};
use groundvib_wasm_shared::psd_plot::SwatchStyle;
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::OffscreenCanvas;

use crate::{AxesJs, Teach};

#[derive(Serialize)]
struct BandRowJs {
    nominal_hz: f64,
    centre_hz: f64,
    lower_hz: f64,
    upper_hz: f64,
    acceleration_rms: f64,
    velocity_rms: f64,
    level_db: f64,
    vdb: f64,
}

#[derive(Serialize)]
struct CriterionResultJs {
    id: &'static str,
    label: &'static str,
    source: &'static str,
    shape: Shape,
    vdb: f64,
    /// Level minus limit, dB: positive exceeds (band curves: the worst band).
    margin_db: f64,
    /// The worst band's nominal frequency (band curves), Hz.
    at_hz: Option<f64>,
    color: String,
    /// The line style on the velocity plot (band curves; `null` for overall levels).
    dash: Option<SwatchStyle>,
}

#[derive(Serialize)]
struct BandsJs {
    rows: Vec<BandRowJs>,
    /// Edges of the bands' union, Hz.
    covered_hz: [f64; 2],
    /// RMS over `covered_hz`, the root of the bands' summed mean squares (acceleration m/s²,
    /// velocity m/s).
    covered_acceleration_rms: f64,
    covered_velocity_rms: f64,
    /// Overall velocity over the plotted band.
    band_hz: [f64; 2],
    overall_velocity_rms: f64,
    overall_db: f64,
    overall_vdb: f64,
    criteria: Vec<CriterionResultJs>,
    aria_acceleration: String,
    aria_velocity: String,
    /// The two plots' axes as drawn (filled in after drawing).
    axes_acceleration: Option<AxesJs>,
    axes_velocity: Option<AxesJs>,
}

/// The velocity chart's unit: µm/s, as vibration criteria are quoted (the numbers stay in m/s).
const UM_PER_M: f64 = 1e6;

/// Criterion line colours and patterns, in the order the page lists the checked ones.
const CRITERION_STYLE: [(plotters::style::RGBColor, Dash); 6] = palette::LINE_STYLES;

/// What the bands are computed from: the model of the drawn state, or its vehicle mix.
#[derive(Clone, Copy)]
pub(crate) enum Source<'a> {
    /// One stream (or the railway).
    One(&'a Model),
    /// A vehicle mix: its total.
    Mix(&'a Mix),
}

impl Source<'_> {
    /// The streams whose independent mean squares add to the bands' (one for a single model).
    fn models(self) -> Vec<Model> {
        match self {
            Source::One(m) => vec![m.clone()],
            Source::Mix(m) => m.models(),
        }
    }
}

/// The page's work budget for the bands panel: half the default (the command line's), so that
/// the panel's worker, slower than native code, answers or refuses within several seconds
/// (1e8 integrand evaluations; a fifth refused the soil damping slider at its end, 1e-15 s,
/// whose acceleration and velocity bands take about 8e7).
const PAGE_BAND_BUDGET: f64 = 0.5;

/// The one-third-octave band RMS of `q` in the bands of `[lo, hi]` of the streams' total by the
/// engine's accurate band quadrature on `meter` (`model_band_rms_metered`, per band `√Σ rms²`
/// as `Mix::third_octave_rms`): the same numbers as the summary's report and `groundvib bands`.
fn bands_of(
    models: &[Model],
    q: Quantity,
    (lo, hi): (f64, f64),
    meter: &mut Meter,
) -> Result<Vec<BandRms>, Error> {
    let mut out: Vec<BandRms> = Vec::new();
    for (i, m) in models.iter().enumerate() {
        let b = model_band_rms_metered(m, q, lo, hi, meter)?;
        if i == 0 {
            out = b;
        } else {
            for (a, x) in out.iter_mut().zip(&b) {
                a.rms = a.rms.hypot(x.rms);
            }
        }
    }
    Ok(out)
}

/// The RMS of `q` over `[lo, hi]` of the streams' total on `meter` (`Model::band_rms`,
/// `Mix::band_rms`).
fn overall_of(
    models: &[Model],
    q: Quantity,
    (lo, hi): (f64, f64),
    meter: &mut Meter,
) -> Result<f64, Error> {
    let mut ms = 0.0;
    for m in models {
        let Some(rms) = m.band_rms_metered(q, lo, hi, meter)? else {
            return Err(over_bands(meter, lo, hi));
        };
        ms += rms * rms;
    }
    Ok(ms.sqrt())
}

/// The bands panel's numbers for the plotted range of `curve`: the bands whose centres lie in
/// it, the overall velocity over it and the criteria's margins, all from `source` by the
/// accurate quadrature, so that they are the summary's (one computation, the same range).
fn bands(source: Source<'_>, curve: &Curve, ids: &[String]) -> Result<BandsJs, Error> {
    let f = &curve.frequency_hz;
    let band_hz = [f[0], f[f.len() - 1].min(F_MAX_HZ)];
    let models = source.models();
    let budget = Budget::scaled(PAGE_BAND_BUDGET).unwrap_or_default();
    let mut meter = Meter::new(&budget);
    let range = (band_hz[0], band_hz[1]);
    let ba = bands_of(&models, Quantity::Acceleration, range, &mut meter)?;
    let bv = bands_of(&models, Quantity::Velocity, range, &mut meter)?;
    if ba.is_empty() {
        return Err(Error::InvalidFrequencies {
            message: "no one-third-octave band fits in the plotted frequency range".into(),
        });
    }
    let rows: Vec<BandRowJs> = ba
        .iter()
        .zip(&bv)
        .map(|(a, v)| BandRowJs {
            nominal_hz: a.band.nominal_hz,
            centre_hz: a.band.centre_hz,
            lower_hz: a.band.lower_hz,
            upper_hz: a.band.upper_hz,
            acceleration_rms: a.rms,
            velocity_rms: v.rms,
            level_db: velocity_level_db(v.rms, V_REF_ISO_M_S),
            vdb: velocity_level_db(v.rms, V_REF_VDB_M_S),
        })
        .collect();
    let covered_hz = [rows[0].lower_hz, rows[rows.len() - 1].upper_hz];
    let overall = overall_of(&models, Quantity::Velocity, range, &mut meter)?;
    let overall_vdb = velocity_level_db(overall, V_REF_VDB_M_S);
    let mut results = Vec::new();
    let mut k = 0;
    for c in ids.iter().filter_map(|id| Criterion::by_id(id)) {
        let margin = criterion_margin(c, &bv, overall);
        let style = if c.shape == Shape::Overall {
            None
        } else {
            let st = CRITERION_STYLE[k % CRITERION_STYLE.len()];
            k += 1;
            Some(st)
        };
        results.push(CriterionResultJs {
            id: c.id,
            label: c.label,
            source: c.source,
            shape: c.shape,
            vdb: c.vdb,
            margin_db: margin.margin_db,
            at_hz: margin.worst_band_hz,
            color: style.map_or_else(String::new, |s| hex(s.0)),
            dash: style.map(|s| s.1.into()),
        });
    }
    let describe = |name: &str, unit: &str, pick: &dyn Fn(&BandRowJs) -> f64| {
        let max = rows
            .iter()
            .max_by(|a, b| pick(a).total_cmp(&pick(b)))
            .map(|r| (r.nominal_hz, pick(r)));
        format!(
            "Bar chart of one-third-octave band RMS {name}, {} bands from {} to {} Hz, log-log axes; largest {} {unit} in the {} Hz band",
            rows.len(),
            sig4(rows[0].nominal_hz),
            sig4(rows[rows.len() - 1].nominal_hz),
            sig4(max.map_or(0.0, |m| m.1)),
            sig4(max.map_or(0.0, |m| m.0)),
        )
    };
    let aria_acceleration = describe("acceleration", "m/s²", &|r| r.acceleration_rms);
    let mut aria_velocity = describe("velocity", "µm/s", &|r| r.velocity_rms * UM_PER_M);
    let drawn: Vec<&str> = results
        .iter()
        .filter(|r| r.shape != Shape::Overall)
        .map(|r| r.label)
        .collect();
    if !drawn.is_empty() {
        aria_velocity.push_str(&format!("; criteria drawn: {}", drawn.join(", ")));
    }
    Ok(BandsJs {
        // the bands' union: their mean squares add
        covered_acceleration_rms: rows
            .iter()
            .map(|r| r.acceleration_rms.powi(2))
            .sum::<f64>()
            .sqrt(),
        covered_velocity_rms: rows
            .iter()
            .map(|r| r.velocity_rms.powi(2))
            .sum::<f64>()
            .sqrt(),
        rows,
        covered_hz,
        band_hz,
        overall_velocity_rms: overall,
        overall_db: velocity_level_db(overall, V_REF_ISO_M_S),
        overall_vdb,
        criteria: results,
        aria_acceleration,
        aria_velocity,
        axes_acceleration: None,
        axes_velocity: None,
    })
}

#[wasm_bindgen]
impl Teach {
    /// One-third-octave band RMS (IEC 61260 nominal centres, the bands whose centres lie in
    /// the plotted range) of acceleration and velocity by the engine's accurate quadrature of
    /// the drawn state (its vehicle mix's total, when it has one: the summary's bands), as
    /// bars on two canvases; the velocity plot overlays the
    /// band-shaped criteria among `criteria` (ids). Returns `{rows: [{nominal_hz, centre_hz,
    /// lower_hz, upper_hz, acceleration_rms, velocity_rms, level_db, vdb}], covered_hz,
    /// covered_acceleration_rms, covered_velocity_rms, band_hz, overall_velocity_rms,
    /// overall_db, overall_vdb, criteria: [{id, label, source, shape, vdb, margin_db, at_hz,
    /// color, dash}], aria_acceleration, aria_velocity, axes_acceleration, axes_velocity}`.
    /// The velocity plot's legend stands above its plot area, covering no bar or line.
    ///
    /// # Errors
    /// A JS `Error` without a curve, when no band fits in the plotted range, or if a canvas
    /// cannot be drawn on.
    pub fn draw_bands(
        &self,
        acceleration: OffscreenCanvas,
        velocity: OffscreenCanvas,
        criteria: js_sys::Array,
    ) -> Result<JsValue, JsValue> {
        let s = self.state()?;
        let ids: Vec<String> = criteria.iter().filter_map(|x| x.as_string()).collect();
        let source = match &self.mix {
            Some(m) => Source::Mix(m),
            None => Source::One(&s.model),
        };
        let mut b = bands(source, &s.curve, &ids).map_err(to_js_error)?;
        let x_range = (b.covered_hz[0], b.covered_hz[1]);
        let mut pa = Chart::new(
            "One-third-octave band RMS acceleration",
            "Band centre frequency (Hz)",
            "RMS (m/s²)",
            x_range,
        );
        pa.dpr = s.options.dpr;
        pa.bars = Some(Bars {
            label: "band RMS".into(),
            color: palette::BLUE,
            bars: b
                .rows
                .iter()
                .map(|r| (r.lower_hz, r.upper_hz, r.acceleration_rms))
                .collect(),
            alpha: 0.55,
        });
        let drawn_a = canvas::draw(&acceleration, &pa).map_err(canvas_error)?;
        let mut pv = Chart::new(
            "One-third-octave band RMS velocity, with criteria",
            "Band centre frequency (Hz)",
            "RMS (µm/s)",
            x_range,
        );
        pv.dpr = s.options.dpr;
        pv.legend = Legend::Above;
        pv.bars = Some(Bars {
            label: "band RMS velocity".into(),
            color: palette::SKY,
            bars: b
                .rows
                .iter()
                .map(|r| (r.lower_hz, r.upper_hz, r.velocity_rms * UM_PER_M))
                .collect(),
            alpha: 0.55,
        });
        let mut k = 0;
        for c in ids.iter().filter_map(|id| Criterion::by_id(id)) {
            if c.shape == Shape::Overall {
                continue;
            }
            let (color, dash) = CRITERION_STYLE[k % CRITERION_STYLE.len()];
            k += 1;
            let mut points = Vec::new();
            for r in &b.rows {
                if let Some(l) = c.band_velocity_m_s(r.centre_hz) {
                    points.push((r.lower_hz, l * UM_PER_M));
                    points.push((r.upper_hz, l * UM_PER_M));
                }
            }
            pv.lines.push(Line {
                label: c.label.into(),
                color,
                dash,
                width: 1.6,
                points,
            });
        }
        let drawn_v = canvas::draw(&velocity, &pv).map_err(canvas_error)?;
        b.axes_acceleration = Some(AxesJs::of(&drawn_a));
        b.axes_velocity = Some(AxesJs::of(&drawn_v));
        Ok(convert::to_js(&b))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper_curve;
    use groundvib_engine::Convention;

    #[test]
    fn bands_do_not_depend_on_the_plotted_quantity_or_convention() {
        let (m, a) = paper_curve(Quantity::Acceleration, Convention::OneSidedHz);
        let (_, d) = paper_curve(Quantity::Displacement, Convention::TwoSidedRad);
        let ids = vec!["fta-cat1".to_string(), "vc-a".to_string()];
        let one = Source::One(&m);
        let (ba, bd) = (bands(one, &a, &ids).unwrap(), bands(one, &d, &ids).unwrap());
        assert_eq!(ba.rows.len(), bd.rows.len());
        for (x, y) in ba.rows.iter().zip(&bd.rows) {
            assert!((x.velocity_rms / y.velocity_rms - 1.0).abs() < 1e-9);
            assert!((x.vdb - 20.0 * (x.velocity_rms / 2.54e-8).log10()).abs() < 1e-9);
        }
        // the bands add up to the RMS over their union
        let sum: f64 = ba.rows.iter().map(|r| r.acceleration_rms.powi(2)).sum();
        assert!((sum.sqrt() / ba.covered_acceleration_rms - 1.0).abs() < 1e-9);
        assert_eq!(ba.criteria.len(), 2);
        assert!(ba.criteria[0].at_hz.is_none() && ba.criteria[1].at_hz.is_some());
        assert!((ba.criteria[0].margin_db - (ba.overall_vdb - 65.0)).abs() < 1e-12);
    }

    #[test]
    fn the_panel_s_bands_are_the_summary_s() {
        use groundvib_engine::assess::criteria::Criterion;
        use groundvib_engine::assess::report::Report;
        use groundvib_engine::model::mix::StreamSpec;
        use groundvib_engine::Params;
        let (m, a) = paper_curve(Quantity::Acceleration, Convention::OneSidedHz);
        let ids = vec!["vc-a".to_string()];
        let c = [Criterion::by_id("vc-a").unwrap()];
        let band = (0.5, 100.0);
        let p = Params::paper();
        let r = Report::build(&m, &p, None, &c, band, 60.0).unwrap();
        let b = bands(Source::One(&m), &a, &ids).unwrap();
        let mix = Mix::new(
            &p,
            &[
                StreamSpec::of_preset("car", 1200.0, 2.0),
                StreamSpec::of_preset("truck", 150.0, 5.0),
            ],
        )
        .unwrap();
        let rm = Report::build_mix(&mix, &p, &c, band, 60.0).unwrap();
        let bm = bands(Source::Mix(&mix), &a, &ids).unwrap();
        for (report, panel) in [(&r, &b), (&rm, &bm)] {
            assert_eq!(report.bands.len(), panel.rows.len());
            for (x, y) in report.bands.iter().zip(&panel.rows) {
                assert_eq!((x.center_hz, x.rms), (y.nominal_hz, y.velocity_rms));
            }
            assert_eq!(
                report.criteria[0].margin_db,
                Some(panel.criteria[0].margin_db)
            );
            assert_eq!(report.overall.velocity_rms, panel.overall_velocity_rms);
        }
        assert!(bm.overall_velocity_rms != b.overall_velocity_rms);
    }
}
