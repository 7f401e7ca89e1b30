//! The railway in place of the road: its configuration as people give it ([`RailwayConfig`]:
//! track class, train geometry, trains per hour, wheelset ratio; the one set of fields and
//! limits that the page, the link, the JS API and the CLI read) and its validated form
//! ([`Railway`]: the track spectrum, the train stream and the wheelset ratio that
//! [`crate::Model::railway`] takes).
//!
//! [`RailwayConfig::build`] turns a configuration and the parameters into a railway: every
//! field within its range, the bogies inside a car, and the trains far enough apart that they
//! do not overlap (a headway `v·3600/trains_per_hour` of at least one train length).

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::format::sig4;
use crate::model::track::{TrackClass, TrackSpectrum};
use crate::model::train::{Train, TrainStream};
use crate::params::Params;
use crate::presets::MANCHESTER;

// At its old path too (`groundvib_engine::model::railway::track_class`).
pub use crate::model::track::track_class;

/// A railway in place of the road: the track-irregularity spectrum, the train stream and the
/// wheelset mass (the rail vehicle's two degrees of freedom are the `m1, m2, ω1, ω2, ξ1, ξ2`
/// of the parameters: body on the secondary suspension, bogie on the primary; see
/// [`crate::model::vehicle`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Railway {
    /// Track irregularity.
    pub track: TrackSpectrum,
    /// Trains.
    pub stream: TrainStream,
    /// Wheelset mass over the body mass per axle, `μ_w = m_w/m1` (≥ 0).
    pub wheelset_ratio: f64,
}

/// An [`Error::InvalidTrain`] about `railway.<field>`.
fn invalid(field: &str, message: String) -> Error {
    Error::InvalidTrain {
        key: format!("railway.{field}"),
        message,
    }
}

impl Railway {
    /// Validate a railway.
    ///
    /// # Errors
    /// [`Error::InvalidTrain`] naming `railway.wheelset_ratio` unless `0 <= μ_w <= 1000`, or
    /// `railway.track` for a track level or corner that is not finite and positive (`Ωr` may
    /// be 0).
    pub fn new(
        track: TrackSpectrum,
        stream: TrainStream,
        wheelset_ratio: f64,
    ) -> Result<Self, Error> {
        if !(wheelset_ratio.is_finite() && (0.0..=1e3).contains(&wheelset_ratio)) {
            return Err(invalid(
                "wheelset_ratio",
                format!(
                    "railway: wheelset_ratio = {wheelset_ratio} is outside 0 <= wheelset_ratio <= 1000"
                ),
            ));
        }
        for (name, x) in [
            ("track level A", track.a),
            ("track corner omega_c", track.omega_c),
        ] {
            if !(x.is_finite() && x > 0.0) {
                return Err(invalid(
                    "track",
                    format!("railway: {name} = {x} must be finite and > 0"),
                ));
            }
        }
        if !(track.omega_r.is_finite() && track.omega_r >= 0.0 && track.omega_r < track.omega_c) {
            return Err(invalid(
                "track",
                format!(
                    "railway: track corner omega_r = {} must satisfy 0 <= omega_r < omega_c = {}",
                    track.omega_r, track.omega_c
                ),
            ));
        }
        Ok(Self {
            track,
            stream,
            wheelset_ratio,
        })
    }
}

/// One numeric field of a [`RailwayConfig`]: its key, label, unit, range and default.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RailField {
    /// The field's key, as in the JSON object (`"cars"`, `"trains_per_hour"`, …).
    pub key: &'static str,
    /// A label for people.
    pub label: &'static str,
    /// Unit (`"-"` for a pure number).
    pub unit: &'static str,
    /// Smallest allowed value (inclusive).
    pub min: f64,
    /// Largest allowed value (inclusive).
    pub max: f64,
    /// Whole numbers only.
    pub integer: bool,
    /// The default: the Manchester benchmark coach ([`MANCHESTER`]) in 8-car trains, 10 trains
    /// an hour.
    pub default: f64,
}

/// The numeric fields of a [`RailwayConfig`], in order (the track class is the seventh field,
/// [`DEFAULT_TRACK`] by default).
pub const RAILWAY_FIELDS: [RailField; 6] = [
    RailField {
        key: "cars",
        label: "Cars per train",
        unit: "-",
        min: 1.0,
        max: 100.0,
        integer: true,
        default: 8.0,
    },
    RailField {
        key: "car_m",
        label: "Car length",
        unit: "m",
        min: 5.0,
        max: 50.0,
        integer: false,
        default: MANCHESTER.car_m,
    },
    RailField {
        key: "bogie_m",
        label: "Bogie centres",
        unit: "m",
        min: 1.0,
        max: 45.0,
        integer: false,
        default: MANCHESTER.bogie_m,
    },
    RailField {
        key: "axle_m",
        label: "Axle spacing in a bogie",
        unit: "m",
        min: 0.5,
        max: 5.0,
        integer: false,
        default: MANCHESTER.axle_m,
    },
    RailField {
        key: "trains_per_hour",
        label: "Trains per hour",
        unit: "1/h",
        min: 0.1,
        max: 60.0,
        integer: false,
        default: 10.0,
    },
    RailField {
        key: "wheelset_ratio",
        label: "Wheelset mass ratio m_w/m1",
        unit: "-",
        min: 0.0,
        max: 5.0,
        integer: false,
        default: MANCHESTER.wheelset_ratio,
    },
];

/// The default track class of a [`RailwayConfig`].
pub const DEFAULT_TRACK: TrackClass = TrackClass::Fra(4);

/// The railway as people configure it: a track class and trains of identical cars (two
/// two-axle bogies per car, every axle of the parameters' mass `m1` spread over `w0`) at
/// `trains_per_hour`, with the wheelset ratio `m_w/m1`. Read from JSON (`{"track": "fra4",
/// "cars": 8, ...}`; missing fields take the defaults, unknown ones are refused) or field by
/// field ([`RailwayConfig::set`], [`RailwayConfig::assign`]); [`RailwayConfig::build`]
/// validates it with the parameters.
///
/// ```
/// use groundvib_engine::model::railway::RailwayConfig;
/// use groundvib_engine::{Model, Params};
/// let mut cfg = RailwayConfig::default();
/// cfg.assign("track=german-high").unwrap();
/// cfg.assign("trains_per_hour=12").unwrap();
/// let p = Params::paper();
/// let railway = cfg.build(&p).unwrap();
/// // 30 m/s · 3600 s/h / 12 trains per hour: one train every 9 km.
/// assert!((railway.stream.headway_m() - 9000.0).abs() < 1e-9);
/// let _model = Model::railway(&p, &railway);
/// // 100 cars of 25 m at 60 trains an hour would overlap at 30 m/s:
/// cfg.set("cars", 100.0).unwrap();
/// cfg.set("trains_per_hour", 60.0).unwrap();
/// assert_eq!(cfg.build(&p).unwrap_err().key(), Some("railway.trains_per_hour"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RailwayConfig {
    /// Track irregularity class.
    pub track: TrackClass,
    /// Cars per train (a whole number).
    pub cars: f64,
    /// Car length, m.
    pub car_m: f64,
    /// Bogie centres, m.
    pub bogie_m: f64,
    /// Axle spacing in a bogie, m.
    pub axle_m: f64,
    /// Trains per hour, 1/h.
    pub trains_per_hour: f64,
    /// Wheelset mass over the body mass per axle, `m_w/m1`.
    pub wheelset_ratio: f64,
}

impl Default for RailwayConfig {
    fn default() -> Self {
        let mut c = Self {
            track: DEFAULT_TRACK,
            cars: 0.0,
            car_m: 0.0,
            bogie_m: 0.0,
            axle_m: 0.0,
            trains_per_hour: 0.0,
            wheelset_ratio: 0.0,
        };
        for f in &RAILWAY_FIELDS {
            *c.slot(f.key).expect("every field has a slot") = f.default;
        }
        c
    }
}

impl RailwayConfig {
    /// The known field keys, the track first.
    pub fn keys() -> Vec<String> {
        std::iter::once("track")
            .chain(RAILWAY_FIELDS.iter().map(|f| f.key))
            .map(str::to_owned)
            .collect()
    }

    fn slot(&mut self, key: &str) -> Option<&mut f64> {
        Some(match key {
            "cars" => &mut self.cars,
            "car_m" => &mut self.car_m,
            "bogie_m" => &mut self.bogie_m,
            "axle_m" => &mut self.axle_m,
            "trains_per_hour" => &mut self.trains_per_hour,
            "wheelset_ratio" => &mut self.wheelset_ratio,
            _ => return None,
        })
    }

    /// The field of a numeric key ([`RAILWAY_FIELDS`]).
    ///
    /// # Errors
    /// [`Error::UnknownField`] (key `railway`) for any other key.
    pub fn field(key: &str) -> Result<&'static RailField, Error> {
        RAILWAY_FIELDS
            .iter()
            .find(|f| f.key == key)
            .ok_or_else(|| Error::UnknownField {
                key: "railway".into(),
                name: key.to_owned(),
                known: Self::keys(),
            })
    }

    /// The value of a numeric field.
    pub fn get(&self, key: &str) -> Option<f64> {
        let mut c = *self;
        c.slot(key).map(|x| *x)
    }

    /// Set a numeric field, checking its range (and that `cars` is whole).
    ///
    /// # Errors
    /// [`Error::UnknownField`] for a key that is not a numeric field; [`Error::InvalidTrain`]
    /// naming `railway.<key>`, the value and the allowed range.
    pub fn set(&mut self, key: &str, x: f64) -> Result<(), Error> {
        let f = Self::field(key)?;
        check_field(f, x)?;
        *self.slot(key).expect("a known field") = x;
        Ok(())
    }

    /// Set the track class from its key (`fra1`..`fra6`, `german-low`, `german-high`).
    ///
    /// # Errors
    /// [`Error::UnknownName`] (key `railway.track`) naming the known classes.
    pub fn set_track(&mut self, name: &str) -> Result<(), Error> {
        self.track = track_class(name)?;
        Ok(())
    }

    /// Apply `KEY=VALUE` (`track=fra2`, `cars=4`, …), as the CLI's `--railway` gives them.
    ///
    /// # Errors
    /// As [`RailwayConfig::set`] and [`RailwayConfig::set_track`]; a value that is not a
    /// number is an [`Error::InvalidTrain`] naming the field.
    pub fn assign(&mut self, assignment: &str) -> Result<(), Error> {
        let (key, text) = assignment.split_once('=').unwrap_or((assignment, ""));
        let (key, text) = (key.trim(), text.trim());
        if key == "track" {
            return self.set_track(text);
        }
        let f = Self::field(key)?;
        let x: f64 = text.parse().map_err(|_| not_a_number(f, text))?;
        self.set(key, x)
    }

    /// Every field in its range and the bogies inside a car.
    ///
    /// # Errors
    /// [`Error::InvalidTrain`] naming the first bad field.
    pub fn validate(&self) -> Result<(), Error> {
        for f in &RAILWAY_FIELDS {
            check_field(f, self.get(f.key).unwrap_or(f64::NAN))?;
        }
        if self.bogie_m + self.axle_m > self.car_m {
            return Err(invalid(
                "bogie_m",
                format!(
                    "railway.bogie_m = {} m plus railway.axle_m = {} m exceed railway.car_m = {} m: the bogies must fit inside a car",
                    self.bogie_m, self.axle_m, self.car_m
                ),
            ));
        }
        Ok(())
    }

    /// A train's length `cars · car_m`, m.
    pub fn train_length_m(&self) -> f64 {
        self.cars * self.car_m
    }

    /// The mean headway at speed `v` (m/s): `v · 3600 / trains_per_hour`, m.
    pub fn headway_m(&self, v: f64) -> f64 {
        v * 3600.0 / self.trains_per_hour
    }

    /// The railway for parameters `p`: the track class's spectrum, trains of axles of mass
    /// `m1` with contact patch `w0` at the headway of [`RailwayConfig::headway_m`] at `v`.
    ///
    /// # Errors
    /// As [`RailwayConfig::validate`]; [`Error::InvalidTrain`] naming
    /// `railway.trains_per_hour` when the trains would overlap (headway shorter than a train),
    /// with the most trains per hour that fit at this speed.
    pub fn build(&self, p: &Params) -> Result<Railway, Error> {
        self.validate()?;
        let v = p.values();
        let length = self.train_length_m();
        let headway = self.headway_m(v.v);
        if headway.is_nan() || headway < length {
            let most = (v.v * 3600.0 / length * 100.0).floor() / 100.0;
            return Err(invalid(
                "trains_per_hour",
                format!(
                    "railway.trains_per_hour = {}: too many trains per hour for this speed and train length: at v = {} m/s the trains would be {} m apart, less than the {} m train ({} cars of {} m); at most {} trains per hour at this speed",
                    self.trains_per_hour,
                    v.v,
                    sig4(headway),
                    sig4(length),
                    self.cars,
                    self.car_m,
                    most
                ),
            ));
        }
        let train = Train::uniform(
            self.cars as usize,
            self.car_m,
            self.bogie_m,
            self.axle_m,
            v.m1,
            v.w0,
        )?;
        let stream = TrainStream::new(train, headway)?;
        Railway::new(self.track.spectrum(), stream, self.wheelset_ratio)
    }

    /// What differs from `other`, for people: `["track = FRA class 6 (…)", "cars = 4",
    /// "car_m = 20 m"]`.
    pub fn difference(&self, other: &RailwayConfig) -> Vec<String> {
        let mut out = Vec::new();
        if self.track != other.track {
            out.push(format!("track = {}", self.track.label()));
        }
        for f in &RAILWAY_FIELDS {
            let (a, b) = (
                self.get(f.key).unwrap_or(0.0),
                other.get(f.key).unwrap_or(0.0),
            );
            if (a - b).abs() > 1e-12 * a.abs().max(b.abs()) {
                let unit = if f.unit == "-" {
                    String::new()
                } else {
                    format!(" {}", f.unit)
                };
                out.push(format!("{} = {}{unit}", f.key, sig4(a)));
            }
        }
        out
    }
}

/// The range and whole-number rule of one field.
fn check_field(f: &RailField, x: f64) -> Result<(), Error> {
    let allowed = format!("{} <= {} <= {}", f.min, f.key, f.max);
    if !(x.is_finite() && x >= f.min && x <= f.max) {
        return Err(invalid(
            f.key,
            format!("railway.{} = {x} is outside {allowed}", f.key),
        ));
    }
    if f.integer && x.fract() != 0.0 {
        return Err(invalid(
            f.key,
            format!(
                "railway.{} = {x} is not a whole number; allowed {allowed}",
                f.key
            ),
        ));
    }
    Ok(())
}

/// The error for a value of field `f` that is not a number (`shown`: the value as given).
pub fn not_a_number(f: &RailField, shown: &str) -> Error {
    invalid(
        f.key,
        format!(
            "railway.{} = \"{shown}\" is not a number; allowed {} <= {} <= {}",
            f.key, f.min, f.key, f.max
        ),
    )
}
