/*
 * groundvib: defines the <groundvib-plot> element on a host page, with one script tag:
 *   <script src="https://where.the.explorer.is/groundvib.js" defer></script>
 *   (or type="module": it works as either)
 * It loads the element's module (web/api/element.js) from beside itself. It is a classic
 * script (no import statement) so that it runs even when that module cannot be loaded (a
 * server of another origin that does not send Access-Control-Allow-Origin, a CSP that does
 * not allow it): then each <groundvib-plot> says so in words, instead of staying empty.
 */
(function () {
  "use strict";
  if (!window.customElements || customElements.get("groundvib-plot")) return;

  function scriptUrl() {
    if (document.currentScript && document.currentScript.src) return document.currentScript.src;
    var scripts = document.querySelectorAll("script[src]"); // a module script has no currentScript
    for (var i = scripts.length - 1; i >= 0; i--) if (/\/groundvib\.js([?#].*)?$/.test(scripts[i].src)) return scripts[i].src;
    return location.href;
  }

  function failed(base, e) {
    var cross = base.origin !== location.origin;
    var text =
      "The plot could not load its script from " + base.href + " (" + ((e && e.message) || e) + "). " +
      (cross
        ? "The server at " + base.origin + " must send the header Access-Control-Allow-Origin, and this page's Content-Security-Policy must allow " + base.origin + " in script-src."
        : "Check that the explorer's files are served there.");
    customElements.define(
      "groundvib-plot",
      class extends HTMLElement {
        connectedCallback() {
          var p = document.createElement("p");
          p.setAttribute("role", "alert");
          p.textContent = text;
          (this.shadowRoot || this.attachShadow({ mode: "open" })).replaceChildren(p);
        }
      },
    );
  }

  var base = new URL(".", scriptUrl());
  import(new URL("api/element.js", base).href).catch(function (e) {
    failed(base, e);
  });
})();
