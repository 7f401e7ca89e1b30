// groundvib explorer in embed mode (?embed=1&controls=v,a, inside another page's iframe): the
// height its content wants, posted to the parent window only, as the documented message
//   {type: "groundvib:resize", height}      (CSS px, a whole number)
// so that the host page (with web/embed.js, or its own listener) sets the frame's height. The
// layout (web/style.css, body.embed) fills the frame: the plot takes what the controls leave.
// The height asked for is the controls' and notes' height plus the plot's own, which follows
// the frame's width (16:9, 180 to 720 px), never the frame's current height, so that a frame
// sized by the message asks for the same height again (no loop). A host script that starts
// after the first message asks again with {type: "groundvib:ask"}; nothing is answered to any
// window but the parent.

/** The plot's height for a frame `width` CSS px wide (16:9, between 180 and 720 px). */
export function plotHeightFor(width) {
  return Math.round(Math.min(720, Math.max(180, (width * 9) / 16)));
}

/**
 * The content height the embedded page asks for: the document's height less the plot box's
 * (the one part that stretches) plus the plot's height for this width.
 */
export function wantedHeight(doc = document) {
  const wrap = doc.getElementById("canvas-wrap");
  const root = doc.documentElement;
  const others = root.scrollHeight - wrap.getBoundingClientRect().height;
  return Math.ceil(others + plotHeightFor(root.clientWidth));
}

/**
 * In embed mode, inside a frame: size the plot box for the frame's width, post the wanted
 * height to the parent whenever it changes, and answer the parent's asking again. Does
 * nothing when the page is not framed. Returns a function that posts at once (or null).
 */
export function setupEmbedFrame(win = window) {
  if (win.parent === win) return null;
  const doc = win.document;
  let sent = 0;
  const post = (force = false) => {
    const height = wantedHeight(doc);
    if (!force && height === sent) return;
    sent = height;
    win.parent.postMessage({ type: "groundvib:resize", height }, "*");
  };
  const observer = new ResizeObserver(() => post());
  observer.observe(doc.querySelector("main"));
  observer.observe(doc.documentElement);
  win.addEventListener("message", (e) => {
    if (e.source === win.parent && e.data && e.data.type === "groundvib:ask") post(true);
  });
  post(true);
  return () => post(true);
}
