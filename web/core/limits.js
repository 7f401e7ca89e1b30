// groundvib: what the page derives from the binding's limits() (every bound and default the
// engine enforces lives once, in Rust; the page reads them, it does not copy them), and the
// sizing of a canvas at the device's resolution.

/** The browser's device pixel ratio brought into the binding's range (`limits.dpr`). */
export function pixelRatio(limits) {
  // presenting (web/player/: body.present), lines and text are drawn twice as thick for a projector
  const present = typeof document !== "undefined" && document.body && document.body.classList.contains("present") ? 2 : 1;
  const ratio = (window.devicePixelRatio || 1) * present;
  return Math.min(limits.dpr.max, Math.max(limits.dpr.min, ratio));
}

/** Size a canvas to its CSS box at device resolution; false when it has no box. */
export function fit(canvas) {
  const r = canvas.getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  if (r.width < 2 || r.height < 2) return false;
  const w = Math.round(r.width * dpr);
  const h = Math.round(r.height * dpr);
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  return true;
}
