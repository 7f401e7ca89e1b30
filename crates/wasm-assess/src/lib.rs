//! # groundvib-wasm-assess
//!
//! The browser module of the explorer's decision and uncertainty panels, loaded when one of
//! them is first opened (the page's first plot does not wait for it):
//!
//! * [`Assess`]: the time statistics of the plotted quantity with the exceedance plot and the
//!   PPV beside DIN 4150-3 ([`Assess::time_stats`], drawn on an `OffscreenCanvas`), and the
//!   content of the one-page summary ([`Assess::report`]), from the main plot's state as drawn;
//! * [`solve_criterion`]: the largest speed, smallest distance or largest flow that meets a
//!   criterion;
//! * [`sensitivities`], [`uncertainty_band`], [`simulate_batch`]: the elasticities, the
//!   percentile band and the realisations of the random traffic process, with
//!   [`draw_simulation`] and [`periodogram_chi2_band`] for the simulation's plots.
//!
//! The page runs the computations in module workers (`web/panels/decide/worker.js`,
//! `web/panels/uncertain/worker.js`). It holds no physics: that is the engine's (`assess::stats`,
//! `assess::din4150`, `assess::solve`, `assess::report`, `assess::uncertainty`,
//! `model::simulation`).
//!
//! ```js
//! const a = new Assess();
//! a.set_state(params, options, frequency_hz, psd, null); // the main plot as drawn (no mix)
//! const stats = a.time_stats(60, new OffscreenCanvas(600, 300));
//! ```

#![forbid(unsafe_code)]

mod area;
mod decide;
mod lesson;
mod uncertain;

use groundvib_engine::model::mix::Mix;
use groundvib_wasm_shared::drawn::Drawn;
use groundvib_wasm_shared::mix::mix_from_js;
use wasm_bindgen::prelude::*;

pub use decide::solve_criterion;
pub use lesson::{judge_answer, lesson_answer, parse_lesson, read_link};
pub use uncertain::{
    draw_simulation, periodogram_chi2_band, sensitivities, simulate_batch, uncertainty_band,
};

/// The decision panels' view of the main plot: its state as drawn ([`Assess::set_state`]),
/// from which the time statistics and the summary are computed.
#[wasm_bindgen]
#[derive(Default)]
pub struct Assess {
    state: Option<Drawn>,
    /// The vehicle mix drawn (road mode), whose total the statistics and the summary are of.
    mix: Option<Mix>,
}

#[wasm_bindgen]
impl Assess {
    /// A view without a state.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Assess {
        console_error_panic_hook::set_once();
        Assess {
            state: None,
            mix: None,
        }
    }

    /// The state to assess: `params` and `options` as drawn on the main plot (as for
    /// the scene's `options`: `{quantity, spectrum, dpr, railway, ...}`) and the main curve as
    /// computed (`frequency_hz`, `psd` in the options' quantity and convention), with the
    /// vehicle mix drawn (`mix`: `[{preset, flow_per_hour, axles, label?, values?}]` as for
    /// the scene's `mix`; `null`, `undefined` or empty: none; ignored in railway mode), whose
    /// total is then what the statistics and the summary describe.
    ///
    /// # Errors
    /// A JS `Error` naming the bad key (a stream's as `streams[i].<field>`), or (key `curve`)
    /// for a curve of fewer than two frequencies or arrays of different lengths; the state
    /// before is kept.
    pub fn set_state(
        &mut self,
        params: JsValue,
        options: JsValue,
        frequency_hz: Vec<f64>,
        psd: Vec<f64>,
        mix: JsValue,
    ) -> Result<(), JsValue> {
        let drawn = Drawn::from_js(&params, &options, frequency_hz, psd)?;
        let mix = match drawn.railway {
            Some(_) => None,
            None => mix_from_js(drawn.model.params(), &mix)?,
        };
        self.state = Some(drawn);
        self.mix = mix;
        Ok(())
    }
}
