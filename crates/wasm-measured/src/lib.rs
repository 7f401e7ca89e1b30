//! # groundvib-wasm-measured
//!
//! Measured data, a wasm module of its own, loaded with the first file and run in a Web
//! Worker: the user's own records or spectra, read in chunks (the worker reads the file),
//! analysed and fitted with the engine ([`groundvib_engine::measured::table`],
//! [`groundvib_engine::measured::site`], [`groundvib_engine::measured::fit`]), and drawn on `OffscreenCanvas`es
//! (the worker hands the page `ImageBitmap`s). The stations to overlay on the main plot go to
//! the page as data ([`Measured::overlay_stations`], for the main plot's scene, its `stations`).
//!
//! ```js
//! const reader = new MeasuredReader();
//! for (const chunk of chunks) reader.push(chunk);      // Uint8Array; throws Error{line, column}
//! const m = reader.finish();                            // throws Error{line, column}
//! m.set_kind(m.guessed_kind());                         // "records" | "spectra"
//! m.set_distances(m.info().suggested_distances);        // from names like `a18m`
//! const site = m.analyze({ segment: 1024, overlap: 0.5 }); // records only
//! const fit = m.fit(params, { spreading: "line" });
//! explorer.set_measured(m.overlay_stations());          // overlay on the main plot (the page)
//! ```
//!
//! Nothing here is physics: the binding chooses which columns go to the engine, converts
//! PSDs between quantities and conventions with the engine's own factors, and draws.

#![forbid(unsafe_code)]

mod plot;

use groundvib_engine::measured::analysis::WelchOptions;
use groundvib_engine::measured::fit::{fit, FitOptions, FitResult, Spreading, Station};
use groundvib_engine::measured::site::{
    analyze, PairSummary, SiteAnalysis, SiteOptions, StationRecord,
};
use groundvib_engine::measured::table::{Delimiter, SpectrumTable, Table, TableReader, TimeSeries};
use groundvib_engine::params::spec;
use groundvib_engine::{Convention, Error, Params, Quantity};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::OffscreenCanvas;

use groundvib_chart::palette::{hex, station_color};
use groundvib_wasm_shared::convert::{
    canvas_error, option_error, params_from_js, read_settings, state_error, to_js, to_js_error,
};
use groundvib_wasm_shared::limits::clamp_dpr;
use groundvib_wasm_shared::measured_options::{AnalyzeOptions, FitOptionsJs};
use groundvib_wasm_shared::overlay::OverlayStation;

/// What a measured-data file holds (serialized as `"records"`, `"spectra"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum Kind {
    /// Time series: first column time in s, one column per station.
    Records,
    /// Spectra: first column frequency in Hz, one PSD column per station.
    Spectra,
}

impl Kind {
    fn parse(s: &str) -> Option<Self> {
        match s {
            "records" => Some(Kind::Records),
            "spectra" => Some(Kind::Spectra),
            _ => None,
        }
    }
}

/// Guess the kind of a file from the name of its first column: `time…`, `t`, `s` (e.g.
/// `time_s`, `t (s)`) mean records; `freq…`, `f`, `hz` (e.g. `frequency_hz`, `f [Hz]`) mean
/// spectra; otherwise a name mentioning `hz` means spectra, anything else records.
pub(crate) fn guess_kind(first_header: &str) -> Kind {
    let lower = first_header.trim().to_lowercase();
    let token: String = lower.chars().take_while(|c| c.is_alphabetic()).collect();
    if token.starts_with("freq") || token == "f" || token == "hz" {
        Kind::Spectra
    } else if token.starts_with("time") || token == "t" || token == "s" {
        Kind::Records
    } else if lower.contains("hz") {
        Kind::Spectra
    } else {
        Kind::Records
    }
}

/// A station distance read from a column name: the first number directly followed by `m`
/// (optionally after one space or `_`) that is not the start of a longer word, e.g. `a18m` →
/// 18, `north 30.5 m` → 30.5, `ch2_70m` → 70; `5mm`, `a18` or `m18` give nothing.
pub fn distance_from_name(name: &str) -> Option<f64> {
    let chars: Vec<char> = name.chars().collect();
    let n = chars.len();
    let mut i = 0;
    while i < n {
        if !chars[i].is_ascii_digit()
            || (i > 0 && (chars[i - 1].is_ascii_digit() || chars[i - 1] == '.'))
        {
            i += 1;
            continue;
        }
        let start = i;
        let mut j = i;
        while j < n && chars[j].is_ascii_digit() {
            j += 1;
        }
        if j + 1 < n && chars[j] == '.' && chars[j + 1].is_ascii_digit() {
            j += 1;
            while j < n && chars[j].is_ascii_digit() {
                j += 1;
            }
        }
        let number: String = chars[start..j].iter().collect();
        let mut k = j;
        if k < n && (chars[k] == ' ' || chars[k] == '_') {
            k += 1;
        }
        let is_m = k < n && chars[k] == 'm';
        let ends_word = k + 1 >= n || !chars[k + 1].is_alphanumeric();
        if is_m && ends_word {
            if let Ok(x) = number.parse::<f64>() {
                if x.is_finite() && x > 0.0 {
                    return Some(x);
                }
            }
        }
        i = j.max(i + 1);
    }
    None
}

/// Min and max of `samples` over each of `columns` consecutive, (nearly) equal runs: the
/// envelope of a record drawn one pixel column per run. `(first index, min, max)` per run;
/// fewer runs than `columns` when there are fewer samples.
pub(crate) fn envelope(samples: &[f64], columns: usize) -> Vec<(usize, f64, f64)> {
    let n = samples.len();
    let columns = columns.clamp(1, n.max(1));
    let mut out = Vec::with_capacity(columns);
    for c in 0..columns {
        let (a, b) = (c * n / columns, ((c + 1) * n / columns).min(n));
        if a >= b {
            continue;
        }
        let run = &samples[a..b];
        let lo = run.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = run.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        out.push((a, lo, hi));
    }
    out
}

/// Incremental reader of a measured-data file: push the file in chunks of any size (split
/// anywhere), then [`MeasuredReader::finish`].
#[wasm_bindgen]
pub struct MeasuredReader {
    reader: Option<TableReader>,
}

/// Progress of a [`MeasuredReader`].
#[derive(Debug, Clone, Copy, Serialize)]
struct Progress {
    bytes: f64,
    rows: f64,
}

impl Default for MeasuredReader {
    fn default() -> Self {
        Self::new()
    }
}

#[wasm_bindgen]
impl MeasuredReader {
    /// A reader that has seen nothing.
    #[wasm_bindgen(constructor)]
    pub fn new() -> MeasuredReader {
        console_error_panic_hook::set_once();
        MeasuredReader {
            reader: Some(TableReader::new()),
        }
    }

    /// Read the next chunk (`Uint8Array`); returns `{bytes, rows}` read so far.
    ///
    /// # Errors
    /// A JS `Error` with `line` and `column` properties (1-based) for the first bad line the
    /// chunk completes; the same error on every later call. An `Error` after `finish`.
    pub fn push(&mut self, chunk: &[u8]) -> Result<JsValue, JsValue> {
        let r = self
            .reader
            .as_mut()
            .ok_or_else(|| state_error("the reader has finished; start a new one"))?;
        r.push(chunk).map_err(to_js_error)?;
        Ok(to_js(&Progress {
            bytes: r.bytes_read() as f64,
            rows: r.rows_read() as f64,
        }))
    }

    /// End of the file: the table as a [`Measured`] (kind not yet chosen: call
    /// [`Measured::set_kind`]).
    ///
    /// # Errors
    /// A JS `Error` with `line` and `column` for a bad last line or an empty file (then
    /// `column` is 0); an `Error` if called twice.
    pub fn finish(&mut self) -> Result<Measured, JsValue> {
        let r = self
            .reader
            .take()
            .ok_or_else(|| state_error("the reader has finished already"))?;
        let table = r.finish().map_err(to_js_error)?;
        Ok(Measured::from_table(table))
    }
}

/// The data of a file read as one kind.
enum Data {
    Records(TimeSeries),
    Spectra(SpectrumTable),
}

/// A measured-data file read into memory (see the [module docs](self)): its table, the kind
/// it is read as, each column's distance, what the data are, and the last site analysis.
#[wasm_bindgen]
pub struct Measured {
    table: Table,
    data: Option<Data>,
    distances: Vec<Option<f64>>,
    quantity: Quantity,
    convention: Convention,
    analysis: Option<SiteAnalysis>,
    band_hz: (f64, f64),
}

/// Summary of the file for the page.
#[derive(Serialize)]
struct Info<'a> {
    kind: Option<Kind>,
    guessed_kind: Kind,
    first_header: &'a str,
    columns: &'a [String],
    rows: usize,
    delimiter: Delimiter,
    header_line: usize,
    first_data_line: usize,
    sample_rate_hz: Option<f64>,
    t0_s: Option<f64>,
    duration_s: Option<f64>,
    frequency_range_hz: Option<[f64; 2]>,
    suggested_distances: Vec<Option<f64>>,
    distances: &'a [Option<f64>],
    colors: Vec<String>,
    quantity: Quantity,
    convention: Convention,
}

/// A station row of the analysis for the page.
#[derive(Serialize)]
struct ChannelJs<'a> {
    name: &'a str,
    column: usize,
    color: String,
    distance_m: f64,
    rms: f64,
}

/// [`SiteAnalysis`] for the page, without the spectra themselves.
#[derive(Serialize)]
struct AnalysisJs<'a> {
    sample_rate_hz: f64,
    samples: usize,
    segment: usize,
    averages: usize,
    frequency_resolution_hz: f64,
    unit: &'static str,
    band_hz: [f64; 2],
    rho: f64,
    f_re: f64,
    channels: Vec<ChannelJs<'a>>,
    pairs: &'a [PairSummary],
    warnings: &'a [String],
}

/// [`FitResult`] for the page, with what was fitted.
#[derive(Serialize)]
struct FitJs<'a> {
    #[serde(flatten)]
    result: &'a FitResult,
    stations: Vec<String>,
    spreading: Spreading,
    band_hz: [f64; 2],
}

#[wasm_bindgen]
impl Measured {
    /// The file's summary: `{kind, guessed_kind, first_header, columns, rows, delimiter,
    /// header_line, first_data_line, sample_rate_hz, t0_s, duration_s, frequency_range_hz,
    /// suggested_distances, distances, colors, quantity, convention}` (`columns` are the data
    /// columns, after the first; `colors` their `#rrggbb` line colours).
    pub fn info(&self) -> JsValue {
        let columns = &self.table.headers()[1..];
        let (sample_rate_hz, t0_s, duration_s, frequency_range_hz) = match &self.data {
            Some(Data::Records(ts)) => (
                Some(ts.sample_rate_hz),
                Some(ts.t0_s),
                Some(self.table.n_rows() as f64 / ts.sample_rate_hz),
                None,
            ),
            Some(Data::Spectra(sp)) => (
                None,
                None,
                None,
                sp.frequency_hz
                    .first()
                    .zip(sp.frequency_hz.last())
                    .map(|(a, b)| [*a, *b]),
            ),
            None => (None, None, None, None),
        };
        to_js(&Info {
            kind: self.kind(),
            guessed_kind: self.guess(),
            first_header: &self.table.headers()[0],
            columns,
            rows: self.table.n_rows(),
            delimiter: self.table.delimiter(),
            header_line: self.table.header_line(),
            first_data_line: self.table.first_data_line(),
            sample_rate_hz,
            t0_s,
            duration_s,
            frequency_range_hz,
            suggested_distances: columns.iter().map(|c| distance_from_name(c)).collect(),
            distances: &self.distances,
            colors: (0..columns.len()).map(|i| hex(station_color(i))).collect(),
            quantity: self.quantity,
            convention: self.convention,
        })
    }

    /// The kind guessed from the first column's name (`time…`/`t`/`s`: records;
    /// `freq…`/`f`/`hz`: spectra): `"records"` or `"spectra"`.
    pub fn guessed_kind(&self) -> JsValue {
        to_js(&self.guess())
    }

    /// Read the table as `"records"` or `"spectra"` (any other text: the guess); returns
    /// [`Measured::info`]. Clears the analysis; keeps the distances.
    ///
    /// # Errors
    /// A JS `Error` with `line` and `column` where the file does not fit the kind (a time that
    /// does not increase, a negative PSD, ...); the table stays, so another kind can be tried.
    pub fn set_kind(&mut self, kind: &str) -> Result<JsValue, JsValue> {
        let kind = Kind::parse(kind).unwrap_or_else(|| guess_kind(&self.table.headers()[0]));
        self.data = None;
        self.analysis = None;
        let data = match kind {
            Kind::Records => TimeSeries::from_table(&self.table).map(Data::Records),
            Kind::Spectra => SpectrumTable::from_table(&self.table).map(Data::Spectra),
        }
        .map_err(to_js_error)?;
        self.data = Some(data);
        Ok(self.info())
    }

    /// Set the distance of every data column from the road, m: an array with one entry per
    /// column, a number or `null` (no distance: the column is left out).
    ///
    /// # Errors
    /// A JS `Error` naming the column for a value that is not a finite number > 0, or for an
    /// array of the wrong length; the previous distances stay.
    pub fn set_distances(&mut self, distances: JsValue) -> Result<(), JsValue> {
        self.distances = self.read_distances(distances).map_err(to_js_error)?;
        self.analysis = None;
        Ok(())
    }

    /// State what the data are: `"acceleration"` (the default), `"velocity"` or
    /// `"displacement"`, in SI units; and, for spectrum files, their convention:
    /// `"one-sided-hz"` (the default) or `"two-sided-rad"` (records' Welch PSDs are always
    /// one-sided per Hz).
    ///
    /// # Errors
    /// A JS `Error` for an unknown choice.
    pub fn set_data_units(&mut self, quantity: &str, convention: &str) -> Result<(), JsValue> {
        let unknown = |key: &str, what, name: &str, known: Vec<&str>| Error::UnknownName {
            key: key.into(),
            what,
            name: name.into(),
            known: known.into_iter().map(str::to_owned).collect(),
        };
        self.quantity = Quantity::parse(quantity)
            .ok_or_else(|| {
                let known = Quantity::ALL.iter().map(|q| q.name()).collect();
                unknown("data.quantity", "quantity", quantity, known)
            })
            .map_err(to_js_error)?;
        self.convention = Convention::parse(convention)
            .ok_or_else(|| {
                let known = Convention::ALL.iter().map(|c| c.name()).collect();
                unknown("data.convention", "convention", convention, known)
            })
            .map_err(to_js_error)?;
        Ok(())
    }

    /// Site analysis of a record file (every column with a distance): per station the RMS
    /// and Welch PSD, per neighbouring pair the lag, velocity, attenuation, coherence and the
    /// soil values. `options`: `{segment, overlap, window, band_lo_hz, band_hi_hz, rho, f_re,
    /// max_lag_s}`. Returns `{sample_rate_hz, samples, segment, averages,
    /// frequency_resolution_hz, unit, band_hz, rho, f_re, channels: [{name, column, color,
    /// distance_m, rms}], pairs: [{from, to, separation_m, lag_s, peak_correlation,
    /// velocity_m_s, attenuation_per_m, coherence_mean, dominant_hz, shear_modulus_pa,
    /// wavelength_m, loss_factor, damping_s}], warnings}` (undefined values are `undefined`).
    ///
    /// # Errors
    /// A JS `Error` for a spectrum file, no column with a distance, a bad setting (the message
    /// names it) or two stations at one distance.
    pub fn analyze(&mut self, options: JsValue) -> Result<JsValue, JsValue> {
        let o: AnalyzeOptions = read_settings("analysis", options).map_err(to_js_error)?;
        let Some(Data::Records(ts)) = &self.data else {
            return Err(state_error(
                "analysis: the file is not read as records (time series)",
            ));
        };
        let stations: Vec<StationRecord<'_>> = ts
            .channels
            .iter()
            .zip(&self.distances)
            .filter_map(|(c, d)| {
                d.map(|distance_m| StationRecord {
                    name: &c.name,
                    distance_m,
                    record: &c.record,
                })
            })
            .collect();
        let opts = SiteOptions {
            welch: WelchOptions {
                segment: o.segment,
                overlap: o.overlap,
                window: o.window,
            },
            band_hz: (o.band_lo_hz, o.band_hi_hz),
            max_lag_s: o.max_lag_s,
            rho: o.rho,
            f_re: o.f_re,
            wavelength_m: None,
        };
        self.analysis = None;
        let a = analyze(&stations, &opts).map_err(to_js_error)?;
        self.band_hz = (o.band_lo_hz, o.band_hi_hz.min(ts.sample_rate_hz / 2.0));
        let columns = &self.table.headers()[1..];
        let channels = a
            .channels
            .iter()
            .map(|c| {
                let column = columns.iter().position(|h| *h == c.name).unwrap_or(0);
                ChannelJs {
                    name: &c.name,
                    column,
                    color: hex(station_color(column)),
                    distance_m: c.distance_m,
                    rms: c.rms,
                }
            })
            .collect();
        let out = to_js(&AnalysisJs {
            sample_rate_hz: a.sample_rate_hz,
            samples: a.samples,
            segment: a.segment,
            averages: a.averages,
            frequency_resolution_hz: a.sample_rate_hz / a.segment.max(1) as f64,
            unit: self.quantity.unit(),
            band_hz: [self.band_hz.0, self.band_hz.1],
            rho: o.rho,
            f_re: o.f_re,
            channels,
            pairs: &a.pairs,
            warnings: &a.warnings,
        });
        self.analysis = Some(a);
        Ok(out)
    }

    /// Fit `v_r` and `damping` (by default) of the model `params` (a JS parameter object, as
    /// for the main plot's scene; the start of the fit and the fixed values) to the PSDs of the
    /// stations with a distance: the Welch PSDs of the last analysis for records, the columns
    /// for spectra. `options`: `{spreading: "line" | "point", absolute, vary, f_lo_hz,
    /// f_hi_hz, max_bins}`. Returns `{estimates: [{key, value, std_error}], correlation,
    /// rms_residual_db, bins, residuals, iterations, converged, warnings, stations,
    /// spreading, band_hz}`.
    ///
    /// # Errors
    /// A JS `Error`: a bad parameter (with `key`), a bad option, records not analysed yet, too
    /// few stations or frequencies (the engine's message).
    pub fn fit(&self, params: JsValue, options: JsValue) -> Result<JsValue, JsValue> {
        let base = params_from_js(&params)?;
        let o: FitOptionsJs = read_settings("fit", options).map_err(to_js_error)?;
        let stations = self.stations();
        if stations.is_empty() {
            return Err(state_error(match &self.data {
                Some(Data::Records(_)) => {
                    "fit: analyse the records first (give the stations distances)"
                }
                _ => "fit: give at least two columns a distance",
            }));
        }
        let frequency_hz = stations[0].frequency_hz.clone();
        let fit_stations: Vec<Station> = stations
            .iter()
            .map(|s| Station {
                name: s.name.clone(),
                distance_m: s.distance_m,
                psd: s.psd.clone(),
            })
            .collect();
        let defaults = FitOptions::default();
        let opts = FitOptions {
            spreading: o.spreading,
            absolute: o.absolute,
            vary: o.vary.unwrap_or(defaults.vary),
            quantity: stations[0].quantity,
            convention: stations[0].convention,
            f_lo_hz: o.f_lo_hz,
            f_hi_hz: o.f_hi_hz,
            max_bins: o.max_bins,
        };
        let r = fit(&base, &frequency_hz, &fit_stations, &opts).map_err(to_js_error)?;
        Ok(to_js(&FitJs {
            result: &r,
            stations: fit_stations.into_iter().map(|s| s.name).collect(),
            spreading: o.spreading,
            band_hz: [o.f_lo_hz, o.f_hi_hz],
        }))
    }

    /// The stations to overlay on the main plot (the scene's `stations`): records'
    /// analysed channels (nearest first) or the spectrum columns with a distance (file
    /// order), `[{name, column, distance_m, frequency_hz, psd, quantity, convention}]`, PSDs
    /// as in the data.
    pub fn overlay_stations(&self) -> JsValue {
        to_js(&self.stations())
    }

    /// Draw the records, one strip per column, decimated to the min and max of the samples
    /// under each pixel column (`dpr`: device pixel ratio).
    ///
    /// # Errors
    /// A JS `Error` if the file is not read as records or the canvas cannot be drawn on.
    pub fn draw_records(&self, canvas: &OffscreenCanvas, dpr: f64) -> Result<(), JsValue> {
        let Some(Data::Records(ts)) = &self.data else {
            return Err(state_error("the file is not read as records"));
        };
        plot::records(canvas, ts, self.quantity.unit(), clamp_dpr(dpr)).map_err(canvas_error)
    }

    /// Draw the cross-correlation of every analysed pair against the lag, with the picked
    /// lag marked.
    ///
    /// # Errors
    /// A JS `Error` if there is no analysis with a pair, or the canvas cannot be drawn on.
    pub fn draw_correlation(&self, canvas: &OffscreenCanvas, dpr: f64) -> Result<(), JsValue> {
        let a = self.pairs_analysis()?;
        plot::correlation(canvas, a, clamp_dpr(dpr)).map_err(canvas_error)
    }

    /// Draw the coherence of every analysed pair against frequency, with the analysis band
    /// shaded.
    ///
    /// # Errors
    /// A JS `Error` if there is no analysis with a pair, or the canvas cannot be drawn on.
    pub fn draw_coherence(&self, canvas: &OffscreenCanvas, dpr: f64) -> Result<(), JsValue> {
        let a = self.pairs_analysis()?;
        plot::coherence(canvas, a, self.band_hz, clamp_dpr(dpr)).map_err(canvas_error)
    }
}

impl Measured {
    pub(crate) fn from_table(table: Table) -> Self {
        let n = table.n_columns().saturating_sub(1);
        Self {
            table,
            data: None,
            distances: vec![None; n],
            quantity: Quantity::Acceleration,
            convention: Convention::OneSidedHz,
            analysis: None,
            band_hz: SiteOptions::default().band_hz,
        }
    }

    /// The kind the table is read as, once [`Measured::set_kind`] succeeded.
    fn kind(&self) -> Option<Kind> {
        self.data.as_ref().map(|d| match d {
            Data::Records(_) => Kind::Records,
            Data::Spectra(_) => Kind::Spectra,
        })
    }

    fn guess(&self) -> Kind {
        guess_kind(&self.table.headers()[0])
    }

    /// One distance per data column, each a number in the range of `a` or `null`.
    fn read_distances(&self, distances: JsValue) -> Result<Vec<Option<f64>>, Error> {
        let list: Vec<Option<f64>> = serde_wasm_bindgen::from_value(distances)
            .map_err(|e| option_error("distances", e.to_string()))?;
        let columns = &self.table.headers()[1..];
        if list.len() != columns.len() {
            return Err(option_error(
                "distances",
                format!("{} given for {} data columns", list.len(), columns.len()),
            ));
        }
        for (d, name) in list.iter().zip(columns) {
            if let Some(x) = d {
                // The model's own range of the receiver distance `a`.
                if Params::paper().with("a", *x).is_err() {
                    return Err(option_error(
                        "distances",
                        format!(
                            "distance of `{name}` = {x} m: expected a number {}",
                            spec("a").map_or("> 0 m", |s| s.allowed)
                        ),
                    ));
                }
            }
        }
        Ok(list)
    }

    fn pairs_analysis(&self) -> Result<&SiteAnalysis, JsValue> {
        self.analysis
            .as_ref()
            .filter(|a| !a.pairs.is_empty())
            .ok_or_else(|| state_error("no analysed pair of stations: give two columns a distance"))
    }

    /// The stations to overlay and fit: records' analysed channels (nearest first) or the
    /// spectrum columns with a distance (file order); PSDs as in the data.
    fn stations(&self) -> Vec<OverlayStation> {
        let columns = &self.table.headers()[1..];
        match &self.data {
            Some(Data::Records(_)) => self
                .analysis
                .iter()
                .flat_map(|a| a.channels.iter())
                .map(|c| OverlayStation {
                    name: c.name.clone(),
                    column: columns.iter().position(|h| *h == c.name).unwrap_or(0),
                    distance_m: c.distance_m,
                    frequency_hz: c.frequency_hz.clone(),
                    psd: c.psd.clone(),
                    quantity: self.quantity,
                    convention: Convention::OneSidedHz,
                })
                .collect(),
            Some(Data::Spectra(sp)) => sp
                .columns
                .iter()
                .enumerate()
                .zip(&self.distances)
                .filter_map(|((column, (name, psd)), d)| {
                    d.map(|distance_m| OverlayStation {
                        name: name.clone(),
                        column,
                        distance_m,
                        frequency_hz: sp.frequency_hz.clone(),
                        psd: psd.clone(),
                        quantity: self.quantity,
                        convention: self.convention,
                    })
                })
                .collect(),
            None => Vec::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_from_column_names() {
        for (name, want) in [
            ("a18m", Some(18.0)),
            ("a10m", Some(10.0)),
            ("north 30.5 m", Some(30.5)),
            ("ch2_70m", Some(70.0)),
            ("st1 at 118m (z)", Some(118.0)),
            ("5mm", None),
            ("a18", None),
            ("m18", None),
            ("time_s", None),
            ("0m", None),
            ("é12m", Some(12.0)),
        ] {
            assert_eq!(distance_from_name(name), want, "{name}");
        }
    }

    #[test]
    fn kinds_from_first_header() {
        for h in ["time_s", "t", "T (s)", "s", "Time [s]", "x"] {
            assert_eq!(guess_kind(h), Kind::Records, "{h}");
        }
        for h in ["frequency_hz", "f", "F [Hz]", "freq", "Hz", "band_hz"] {
            assert_eq!(guess_kind(h), Kind::Spectra, "{h}");
        }
    }

    #[test]
    fn envelope_keeps_the_extremes_of_each_column() {
        let x: Vec<f64> = (0..100)
            .map(|i| if i == 37 { 50.0 } else { (i % 7) as f64 })
            .collect();
        let e = envelope(&x, 10);
        assert_eq!(e.len(), 10);
        assert_eq!(e[3], (30, 0.0, 50.0));
        assert_eq!(envelope(&x[..3], 10).len(), 3);
        assert!(envelope(&[], 10).is_empty());
    }

    fn fixture(name: &str) -> Measured {
        let path = format!(
            "{}/../../tests/data/records/{name}",
            env!("CARGO_MANIFEST_DIR")
        );
        let bytes = std::fs::read(path).expect("fixture");
        let mut r = TableReader::new();
        for chunk in bytes.chunks(1 << 16) {
            r.push(chunk).expect("push");
        }
        Measured::from_table(r.finish().expect("table"))
    }

    #[test]
    fn synthetic_site_velocity_and_attenuation() {
        let mut m = fixture("site_synthetic.csv");
        assert_eq!(guess_kind(&m.table.headers()[0]), Kind::Records);
        m.data = Some(Data::Records(TimeSeries::from_table(&m.table).unwrap()));
        m.distances = m.table.headers()[1..]
            .iter()
            .map(|c| distance_from_name(c))
            .collect();
        assert_eq!(m.distances, [Some(10.0), Some(30.0), Some(70.0)]);
        let Some(Data::Records(ts)) = &m.data else {
            unreachable!()
        };
        let st: Vec<StationRecord<'_>> = ts
            .channels
            .iter()
            .zip(&m.distances)
            .map(|(c, d)| StationRecord {
                name: &c.name,
                distance_m: d.unwrap(),
                record: &c.record,
            })
            .collect();
        let a = analyze(&st, &SiteOptions::default()).unwrap();
        for p in &a.pairs {
            let v = p.velocity_m_s.unwrap();
            assert!((v / 150.0 - 1.0).abs() < 0.01, "{p:?}");
            assert!((p.attenuation_per_m / 0.02 - 1.0).abs() < 0.05, "{p:?}");
        }
    }
}
