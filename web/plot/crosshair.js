// groundvib explorer: the main plot's two canvases (the plot and the crosshair overlay above
// it), kept at device resolution, and the crosshair that reads frequency and PSD under the
// pointer (or where a phone's plot is tapped), and the picked frequency's dashed line. Each
// drawing (the model's "shown") clears the crosshair and draws the picked line again.
import { fmt, prettyUnit } from "../core/format.js";
import { pixelRatio } from "../core/limits.js";

/** The crosshair's colour (Okabe–Ito vermillion). */
const COLOR = [213, 94, 0];

/**
 * Wire the plot. `explorer.probe(x)` reads the curve under device pixel x; `limits`: the
 * binding's limits() (the pixel ratios it draws at); `onResize()` is called when the plot's
 * box changes size. Returns {size()}: give both canvases the plot's
 * CSS box at device resolution (no layout read: a ResizeObserver keeps the box) and return
 * the pixel ratio to draw at.
 */
export function setupPlot({ model, canvas, overlay, explorer, limits, onResize }) {
  const cross = document.getElementById("crosshair");
  const PROMPT = cross.textContent;
  const octx = overlay.getContext("2d");
  let box = null; // the canvas's CSS box
  let dpr = 1; // the pixel ratio of the last sizing

  new ResizeObserver((entries) => {
    for (const e of entries) {
      if (e.target !== canvas) continue;
      const b = e.borderBoxSize && e.borderBoxSize[0];
      box = b ? [b.inlineSize, b.blockSize] : [e.contentRect.width, e.contentRect.height];
    }
    onResize();
  }).observe(canvas);

  function size() {
    const ratio = window.devicePixelRatio || 1;
    if (!box) {
      const r = canvas.getBoundingClientRect();
      box = [r.width, r.height];
    }
    const w = Math.max(1, Math.round(box[0] * ratio));
    const h = Math.max(1, Math.round(box[1] * ratio));
    for (const c of [canvas, overlay]) {
      if (c.width !== w || c.height !== h) {
        c.width = w;
        c.height = h;
      }
    }
    dpr = pixelRatio(limits);
    return dpr;
  }

  let marked = false; // something is drawn on the overlay
  let touchRead = false; // a tap's reading stays until the next tap or drawing
  const clear = () => {
    // (a cleared canvas is sent to the compositor again at the next frame: only when needed)
    if (marked) octx.clearRect(0, 0, overlay.width, overlay.height);
    marked = false;
  };
  /**
   * The picked frequency (the model's pick, the teaching panels' and the link's f=) as a
   * dashed vertical line with its value: a positioned element over the plot (web/style.css
   * .pick-line), moved with a transform, so that a redraw does not repaint and re-upload a
   * canvas of the plot's size (drawn on the overlay it cost 1.6 ms a redraw). The frame's
   * frequency axis is logarithmic from f_range[0] at device column x_px[0] to f_range[1] at
   * x_px[1]; device pixels are turned into CSS pixels by the box the ResizeObserver keeps.
   */
  const pickLine = document.createElement("div");
  pickLine.className = "pick-line";
  pickLine.setAttribute("aria-hidden", "true");
  pickLine.hidden = true;
  const pickLabel = document.createElement("span");
  pickLine.append(pickLabel);
  overlay.after(pickLine);
  let pickShown = "";
  function drawPick() {
    const l = explorer.layout();
    const f = model.get().pick;
    const off = () => {
      if (!pickLine.hidden) pickLine.hidden = true;
      pickShown = "";
    };
    if (!l || !l.frame || !(f > 0) || !box || !overlay.width) return off();
    const { x_px: [x0, x1], y_px: [y0, y1], f_range: [f0, f1] } = l.frame;
    if (!(f >= f0 && f <= f1)) return off();
    const css = box[0] / overlay.width; // CSS px per device px
    const x = (x0 + (Math.log(f / f0) / Math.log(f1 / f0)) * (x1 - x0)) * css;
    const flip = x > 0.7 * box[0];
    const key = `${x.toFixed(1)}|${(y0 * css).toFixed(1)}|${(y1 * css).toFixed(1)}|${f}|${flip}`;
    if (key === pickShown) return;
    pickShown = key;
    pickLine.style.transform = `translate(${x.toFixed(1)}px, ${(y0 * css).toFixed(1)}px)`;
    pickLine.style.height = `${((y1 - y0) * css).toFixed(1)}px`;
    pickLine.classList.toggle("flip", flip);
    pickLabel.textContent = `picked ${fmt(f)} Hz`;
    pickLine.dataset.hz = String(f);
    pickLine.dataset.x = String(x / css); // the device column, for the tests
    pickLine.hidden = false;
  }
  function read(e) {
    const rect = overlay.getBoundingClientRect();
    const p = explorer.probe((e.clientX - rect.left) * (overlay.width / rect.width));
    clear();
    if (!p) return;
    marked = true;
    octx.strokeStyle = `rgba(${COLOR.join(", ")}, 0.9)`;
    octx.lineWidth = Math.max(1, dpr);
    octx.setLineDash([4 * dpr, 3 * dpr]);
    octx.beginPath();
    octx.moveTo(p.x, 0);
    octx.lineTo(p.x, overlay.height);
    octx.moveTo(0, p.y);
    octx.lineTo(overlay.width, p.y);
    octx.stroke();
    octx.setLineDash([]);
    octx.fillStyle = `rgb(${COLOR.join(", ")})`;
    octx.beginPath();
    octx.arc(p.x, p.y, 4 * dpr, 0, 2 * Math.PI);
    octx.fill();
    cross.textContent = `f = ${fmt(p.frequency_hz)} Hz, PSD = ${psdText(p.psd)}`;
  }
  overlay.addEventListener("pointermove", (e) => e.pointerType !== "touch" && read(e));
  // a tap on a phone reads the curve there, and the reading stays
  overlay.addEventListener("pointerdown", (e) => {
    touchRead = e.pointerType === "touch";
    read(e);
  });
  overlay.addEventListener("pointerleave", () => touchRead || clear());

  /** The probed PSD as the axis reads it: in dB (10·log10, re 1 unit) on a dB axis. */
  function psdText(psd) {
    const shown = model.shown;
    const unit = shown ? prettyUnit(shown.summary.unit) : "";
    if (!(shown && shown.state.db)) return `${fmt(psd)} ${unit}`;
    const db = psd > 0 ? (10 * Math.log10(psd)).toFixed(1).replace("-", "−") : "−∞";
    return `${db} dB re 1 ${unit}`;
  }

  model.onChange(({ changed }) => {
    if (changed.has("pick") && !changed.has("shown")) {
      drawPick();
      return;
    }
    if (!changed.has("shown")) return;
    touchRead = false;
    clear();
    drawPick();
    cross.textContent = PROMPT; // the units may have changed
  });

  return { size };
}
