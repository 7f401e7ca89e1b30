// The teaching panels' worker: the groundvib-wasm-teach wasm module (crates/wasm-teach), loaded
// when a panel is first opened. It draws each panel on OffscreenCanvases and hands the page
// ImageBitmaps (transferred, not copied), so that neither the panels' computing (the
// integrand, the band RMS against distance, the random record and its Welch PSD) nor their
// drawing runs on the page's thread. Every call carries the state it draws (the parameters,
// the options and the main curve as drawn), so calls may come in any order.
import init, { Teach } from "../../groundvib-wasm-teach.js";
import { serve, withTransfer } from "../../rpc/worker-serve.js";

const ready = init({ module_or_path: new URL("../../groundvib-wasm-teach_bg.wasm", import.meta.url) });
let teach = null;

function setState(s) {
  if (!teach) teach = new Teach();
  teach.set_state(s.params, s.options, s.frequency_hz, s.psd, s.mix || null);
  teach.set_pins(s.pins || null); // the road pins, drawn on the stages and the distance plot
}

/** Draw on a new OffscreenCanvas of `size` [w, h]; returns {out, bitmap}. */
function drawn(size, draw) {
  const canvas = new OffscreenCanvas(size[0], size[1]);
  const out = draw(canvas);
  return { out, bitmap: canvas.transferToImageBitmap() };
}

function failure(e) {
  return { error: e && e.message ? e.message : String(e), key: e && e.key };
}

serve(ready, {
  /** The chain (five stages and the integrand) and the bands, for the panels that are open. */
  panels({ state, chain, bands }) {
    setState(state);
    const result = {};
    const transfer = [];
    if (chain) {
      const canvases = chain.sizes.map((s) => new OffscreenCanvas(s[0], s[1]));
      try {
        result.chain = { info: teach.draw_chain(canvases, chain.picked), bitmaps: canvases.map((c) => c.transferToImageBitmap()) };
        transfer.push(...result.chain.bitmaps);
      } catch (e) {
        result.chain = failure(e);
      }
      try {
        const r = drawn(chain.integrand, (c) => teach.draw_integrand(c, chain.picked));
        result.integrand = { info: r.out, bitmap: r.bitmap };
        transfer.push(r.bitmap);
      } catch (e) {
        result.integrand = failure(e);
      }
    }
    if (bands) {
      const canvases = bands.sizes.map((s) => new OffscreenCanvas(s[0], s[1]));
      try {
        result.bands = { info: teach.draw_bands(canvases[0], canvases[1], bands.criteria), bitmaps: canvases.map((c) => c.transferToImageBitmap()) };
        transfer.push(...result.bands.bitmaps);
      } catch (e) {
        result.bands = failure(e);
      }
    }
    return withTransfer(result, transfer);
  },
  /** The band RMS against distance (14 curves of 48 frequencies). */
  distance({ state, size }) {
    setState(state);
    const r = drawn(size, (c) => teach.draw_distance(c));
    return withTransfer({ info: r.out, bitmap: r.bitmap }, [r.bitmap]);
  },
  /**
   * A random record of the state's curve: its plot, its summary and its Welch PSD; with
   * `peaksSize`, also its maxima and up-crossings beside the predictions and the histogram of
   * its peak heights (`peaks`: {info, bitmap} or {error}).
   */
  synthesize({ state, seed, duration, rate, segment = 0, size, peaksSize }) {
    setState(state);
    const r = drawn(size, (c) => teach.synthesize(seed, duration, rate, segment, c));
    const out = { info: r.out, bitmap: r.bitmap, welch: teach.record_welch() };
    const transfer = [r.bitmap];
    if (peaksSize) {
      try {
        const p = drawn(peaksSize, (c) => teach.draw_peaks(c));
        out.peaks = { info: p.out, bitmap: p.bitmap };
        transfer.push(p.bitmap);
      } catch (e) {
        out.peaks = failure(e);
      }
    }
    return withTransfer(out, transfer);
  },
  csv() {
    return teach ? teach.record_csv() : null;
  },
  samples() {
    const s = teach ? teach.record_samples() : null;
    return s ? withTransfer(s, [s.samples.buffer]) : null;
  },
});
