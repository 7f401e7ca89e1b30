// groundvib explorer: the link. The URL fragment follows the page model (web/state.js
// writes it): after each drawing, and when the picked frequency changes. replaceState, so
// that dragging a slider adds no history entries. A fragment put into the address bar of a
// tab already showing the explorer (a `hashchange`) is read as on load.
import { encodeState } from "./state.js";

/**
 * Keep the fragment up to date. `keys`: the canonical parameter keys; `defaults`,
 * `railDefaults` and `limits` (the binding's limits()): what is left out of the fragment. The drawn parameters, mode and railway
 * are written (a refused value never reaches the link); the display switches, the picked
 * frequency and the pins as they are in the model. `onPasted(hash)`: a fragment that the page
 * did not write arrived (the page's own replaceState writes fire no `hashchange`, and one
 * equal to the last written is ignored). Returns {write(), forget()} (forget: the fragment
 * was cleared, e.g. by Reset).
 */
export function setupLink({ model, keys, defaults, railDefaults, limits, onPasted = () => {} }) {
  let written = location.hash;
  function write() {
    const shown = model.shown;
    if (!shown) return;
    const s = model.get();
    const text = encodeState(
      {
        params: shown.state.params,
        quantity: s.quantity,
        spectrum: s.spectrum,
        scale: s.db ? "db" : "linear",
        pick: s.pick,
        axles: s.axles,
        vary: s.vary,
        mix: shown.state.mix,
        pins: s.pins.map((p) => p.params),
        pinRails: s.pins.map((p) => p.railway),
        mode: shown.state.mode,
        railway: shown.state.mode === "rail" ? shown.state.railway : null,
      },
      keys,
      defaults,
      railDefaults,
      limits,
    );
    const want = text ? `#${text}` : "";
    written = want;
    if (location.hash === want) return;
    history.replaceState(history.state, "", `${location.pathname}${location.search}${want}`);
  }
  model.onChange(({ changed }) => {
    if (changed.has("shown") || changed.has("pick") || changed.has("axles") || changed.has("vary")) write();
  });
  window.addEventListener("hashchange", () => {
    if (location.hash === written) return;
    written = location.hash;
    onPasted(location.hash);
  });
  return {
    write,
    forget() {
      written = "";
    },
  };
}
