// groundvib explorer: the main plot's two canvases (the plot and the crosshair overlay above
// it), kept at device resolution, and the crosshair that reads frequency and PSD under the
// pointer (or where a phone's plot is tapped), and the picked frequency's dashed line. Each
// drawing (the model's "shown") clears the crosshair and draws the picked line again.
import { fmt, prettyUnit } from "../core/format.js";
import { pixelRatio } from "../core/limits.js";

/** The crosshair's colour (Okabe–Ito vermillion). */
const COLOR = [213, 94, 0];
/** The picked frequency's line (Okabe–Ito bluish green), as the teaching panels' dashed line. */
const PICK_COLOR = [0, 158, 115];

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
    drawPick();
  };
  /**
   * The picked frequency (the model's pick, the teaching panels' and the link's f=) as a
   * dashed vertical line with its value: the frame's frequency axis is logarithmic from
   * f_range[0] at pixel column x_px[0] to f_range[1] at x_px[1].
   */
  function drawPick() {
    const l = explorer.layout();
    const f = model.get().pick;
    if (!l || !l.frame || !(f > 0)) return;
    const { x_px: [x0, x1], y_px: [y0, y1], f_range: [f0, f1] } = l.frame;
    if (!(f >= f0 && f <= f1)) return;
    const x = x0 + (Math.log(f / f0) / Math.log(f1 / f0)) * (x1 - x0);
    marked = true;
    octx.strokeStyle = `rgba(${PICK_COLOR.join(", ")}, 0.9)`;
    octx.lineWidth = Math.max(1, dpr);
    octx.setLineDash([6 * dpr, 4 * dpr]);
    octx.beginPath();
    octx.moveTo(x, y0);
    octx.lineTo(x, y1);
    octx.stroke();
    octx.setLineDash([]);
    octx.fillStyle = `rgb(${PICK_COLOR.join(", ")})`;
    octx.font = `${Math.round(11 * dpr)}px sans-serif`;
    const label = `picked ${fmt(f)} Hz`;
    const w = octx.measureText(label).width;
    octx.fillText(label, x + 4 * dpr + w > x1 ? x - 4 * dpr - w : x + 4 * dpr, y0 + 12 * dpr);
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
      if (!marked || !touchRead) clear();
      return;
    }
    if (!changed.has("shown")) return;
    touchRead = false;
    clear();
    cross.textContent = PROMPT; // the units may have changed
  });

  return { size };
}
