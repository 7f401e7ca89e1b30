/*
 * groundvib: resize a host page's groundvib frames. One script tag on the host page, anywhere:
 *   <script src="https://where.the.explorer.is/embed.js" defer></script>
 * Each frame showing the explorer in embed mode (index.html?embed=1...) posts its content's
 * height as {type: "groundvib:resize", height}; this script sets that frame's height, for a
 * message whose source is one of this page's iframes and whose origin is that frame's own.
 * It asks the frames already loaded to post again ({type: "groundvib:ask"}), so it may load
 * after them. A classic script (no module, no import): it works on any page.
 */
(function () {
  "use strict";
  var MOST = 20000; // CSS px: a height beyond any real layout is not applied

  function frameOf(source) {
    var frames = document.getElementsByTagName("iframe");
    for (var i = 0; i < frames.length; i++) if (frames[i].contentWindow === source) return frames[i];
    return null;
  }

  function originOf(frame) {
    try {
      return new URL(frame.src, location.href).origin;
    } catch (e) {
      return null;
    }
  }

  window.addEventListener("message", function (e) {
    var d = e.data;
    if (!d || d.type !== "groundvib:resize" || typeof d.height !== "number") return;
    if (!(d.height > 0 && d.height <= MOST)) return;
    var frame = frameOf(e.source);
    if (!frame || originOf(frame) !== e.origin) return;
    frame.style.height = Math.ceil(d.height) + "px";
    frame.style.aspectRatio = "auto"; // the documented fallback's aspect ratio no longer applies
    frame.style.minHeight = "0";
  });

  function ask() {
    var frames = document.getElementsByTagName("iframe");
    for (var i = 0; i < frames.length; i++) {
      // "*": a frame not loaded yet is at another origin, and the message says nothing
      if (frames[i].contentWindow) frames[i].contentWindow.postMessage({ type: "groundvib:ask" }, "*");
    }
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", ask);
  else ask();
})();
