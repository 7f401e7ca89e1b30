//! Railway track irregularity: the published vertical track-geometry classes ([`TrackClass`]:
//! FRA classes 1–6, the German low and high spectra) and the rational spectrum each stands for
//! ([`TrackSpectrum`]), in railway mode the spectrum in place of the road's eq. (7)
//! ([`crate::model::road::Road::rail`]).

use crate::error::Error;

/// A rational track-irregularity spectrum of the form used by the US FRA and by Deutsche Bahn,
/// converted to this engine's convention (two-sided, per rad/m, m²/(rad/m)):
///
/// `S_yy(β) = A Ωc² / ((β² + Ωr²)(β² + Ωc²))`
///
/// with `Ωr = 0` for the FRA form, which then falls as `β⁻²` at long wavelengths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackSpectrum {
    /// Level `A`, m²·rad/m (two-sided, already including the FRA factor `k`).
    pub a: f64,
    /// Corner `Ωc`, rad/m.
    pub omega_c: f64,
    /// Long-wavelength corner `Ωr`, rad/m (0 for the FRA form).
    pub omega_r: f64,
}

impl TrackSpectrum {
    /// `S_yy(β)`, m²/(rad/m), either sign of β.
    #[inline]
    pub fn psd(&self, beta: f64) -> f64 {
        let b2 = beta * beta;
        let c2 = self.omega_c * self.omega_c;
        self.a * c2 / ((b2 + self.omega_r * self.omega_r) * (b2 + c2))
    }

    /// `(C, n0)` with `S_yy ≈ C |β|^(−n0)` as `β → 0`.
    pub fn low_wavenumber_asymptote(&self) -> (f64, f64) {
        if self.omega_r > 0.0 {
            (self.a / (self.omega_r * self.omega_r), 0.0)
        } else {
            (self.a, 2.0)
        }
    }

    /// Mean square of the profile over road wavenumbers `lo ≤ |β| ≤ hi` (both signs), m²,
    /// in closed form (partial fractions): a check of the level against its source.
    pub fn mean_square(&self, lo: f64, hi: f64) -> f64 {
        let c = self.omega_c;
        let r = self.omega_r;
        let prim = |x: f64| {
            if r > 0.0 {
                // c²/((x²+r²)(x²+c²)) = c²/(c²−r²) (1/(x²+r²) − 1/(x²+c²))
                c * c / (c * c - r * r) * ((x / r).atan() / r - (x / c).atan() / c)
            } else {
                // c²/(x²(x²+c²)) = 1/x² − 1/(x²+c²)
                -1.0 / x - (x / c).atan() / c
            }
        };
        2.0 * self.a * (prim(hi) - prim(lo))
    }
}

/// Published vertical track-geometry (longitudinal level) classes.
///
/// - FRA classes 1 (worst) to 6 (best): US Federal Railroad Administration spectra as given by
///   Hamid & Yang (1981) and reproduced by Garg & Dukkipati, *Dynamics of Railway Vehicle
///   Systems* (1984): `S_v(Ω) = k A_v Ωc² / (Ω² (Ω² + Ωc²))`, cm²/(rad/m), `k = 0.25`,
///   `Ωc = 0.8245 rad/m`, `A_v` in cm²·rad/m per class.
/// - German low and high irregularity: the spectrum used for high-speed lines (ORE B176 /
///   DB), `S_v(Ω) = A_v Ωc² / ((Ω² + Ωr²)(Ω² + Ωc²))`, m²/(rad/m), `Ωc = 0.8246`,
///   `Ωr = 0.0206 rad/m`, `A_v = 4.032e-7` (low) and `1.080e-6 m·rad` (high).
///
/// Both sources give one-sided spectra over `Ω ≥ 0`; this engine's spectra are two-sided, so
/// the level is halved ([`TrackClass::spectrum`]). They describe track geometry (wavelengths of
/// about 1–300 m); the short-wavelength roughness of rail and wheel (below 1 m, the main cause
/// of ground vibration above about 30–50 Hz at ordinary speeds) is not in them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrackClass {
    /// FRA class 1..=6 (1 worst).
    Fra(u8),
    /// German spectrum, low irregularity.
    GermanLow,
    /// German spectrum, high irregularity.
    GermanHigh,
}

/// FRA `A_v` per class 1..=6, cm²·rad/m (Hamid & Yang 1981).
pub const FRA_A_V_CM2: [f64; 6] = [1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339];
/// FRA corner `Ωc`, rad/m.
pub const FRA_OMEGA_C: f64 = 0.8245;
/// FRA factor `k`.
pub const FRA_K: f64 = 0.25;
/// German spectrum corner `Ωc`, rad/m.
pub const GERMAN_OMEGA_C: f64 = 0.8246;
/// German spectrum corner `Ωr`, rad/m.
pub const GERMAN_OMEGA_R: f64 = 0.0206;
/// German `A_v` for low and high irregularity, m·rad.
pub const GERMAN_A_V: [f64; 2] = [4.032e-7, 1.080e-6];

/// Serialized as its key (`"fra4"`, `"german-low"`).
impl serde::Serialize for TrackClass {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.key())
    }
}

/// Read from its key, either case; an unknown key names the known ones.
impl<'de> serde::Deserialize<'de> for TrackClass {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        track_class(&name).map_err(serde::de::Error::custom)
    }
}

impl TrackClass {
    /// Every class, FRA 6 (best) to 1, then German low and high.
    pub const ALL: [TrackClass; 8] = [
        TrackClass::Fra(6),
        TrackClass::Fra(5),
        TrackClass::Fra(4),
        TrackClass::Fra(3),
        TrackClass::Fra(2),
        TrackClass::Fra(1),
        TrackClass::GermanLow,
        TrackClass::GermanHigh,
    ];

    /// Parse `fra1`..`fra6`, `german-low`, `german-high` (either case).
    pub fn parse(s: &str) -> Option<Self> {
        let s = s.trim().to_ascii_lowercase();
        match s.as_str() {
            "german-low" => Some(Self::GermanLow),
            "german-high" => Some(Self::GermanHigh),
            _ => {
                let k: u8 = s.strip_prefix("fra")?.parse().ok()?;
                (1..=6).contains(&k).then_some(Self::Fra(k))
            }
        }
    }

    /// The key that [`TrackClass::parse`] reads.
    pub fn key(self) -> String {
        match self {
            Self::Fra(k) => format!("fra{k}"),
            Self::GermanLow => "german-low".into(),
            Self::GermanHigh => "german-high".into(),
        }
    }

    /// A label with the source.
    pub fn label(self) -> String {
        match self {
            Self::Fra(k) => format!("FRA class {k} (Hamid & Yang 1981)"),
            Self::GermanLow => "German, low irregularity (ORE B176)".into(),
            Self::GermanHigh => "German, high irregularity (ORE B176)".into(),
        }
    }

    /// The spectrum in this engine's convention (two-sided, m²/(rad/m)): half the published
    /// one-sided level, FRA levels from cm² to m².
    ///
    /// ```
    /// use groundvib_engine::model::track::TrackClass;
    /// let s = TrackClass::Fra(4).spectrum();
    /// // 0.5 × 0.25 × 0.5376e-4 × 0.8245² / (1 × (1 + 0.8245²)) at Ω = 1 rad/m
    /// assert!((s.psd(1.0) - 2.71952e-6).abs() < 1e-11);
    /// ```
    pub fn spectrum(self) -> TrackSpectrum {
        match self {
            Self::Fra(k) => TrackSpectrum {
                a: 0.5 * FRA_K * FRA_A_V_CM2[usize::from(k.clamp(1, 6)) - 1] * 1e-4,
                omega_c: FRA_OMEGA_C,
                omega_r: 0.0,
            },
            Self::GermanLow | Self::GermanHigh => TrackSpectrum {
                a: 0.5 * GERMAN_A_V[usize::from(self == Self::GermanHigh)],
                omega_c: GERMAN_OMEGA_C,
                omega_r: GERMAN_OMEGA_R,
            },
        }
    }
}

/// The track class of a key.
///
/// # Errors
/// [`Error::UnknownName`] (key `railway.track`) naming the known classes.
pub fn track_class(name: &str) -> Result<TrackClass, Error> {
    TrackClass::parse(name).ok_or_else(|| Error::UnknownName {
        key: "railway.track".into(),
        what: "track class",
        name: name.to_owned(),
        known: TrackClass::ALL.iter().map(|c| c.key()).collect(),
    })
}
