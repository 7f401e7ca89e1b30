// groundvib: the <groundvib-plot> custom element (issue 28), defined by web/groundvib.js:
//   <script src="https://where.the.explorer.is/groundvib.js" defer></script>
//   <groundvib-plot v="25" a="40" controls="v,a" quantity="velocity"></groundvib-plot>
// Its attributes are the link's keys (web/api/keys.js: the parameters, quantity, spectrum,
// scale, mode and the railway's fields, mix, criteria), read and judged as a link's are,
// and watched: a change redraws the plot. Besides them: `controls` (the sliders, as in
// embed mode's controls=v,a) and `base` (the URL of the explorer's files, by default where
// this module is). A bad attribute is said in the element, in words. The plot is mount()'s
// (web/api/mount.js), in the element's shadow DOM, so that the host page's styles and its
// own do not meet. The element has the view's methods (getParams, setParams, set, getRailway,
// setRailway, getMix, getCriteria, getSummary, getCurve, idle, pixels) and `version`, `view` (null
// until drawn) and `ready` (a promise of the view); it fires `change` (a CustomEvent whose
// `detail` is mount's change event) after each redraw caused by a change.
import { SLIDERS, mount } from "./mount.js";
import { VERSION } from "./version.js";
import { messageOf } from "../core/format.js";

/** Attributes that are not the link's keys: the element's own and HTML's global ones. */
const NOT_KEYS = new Set(["controls", "base", "id", "class", "style", "title", "lang", "dir", "hidden", "slot", "tabindex", "part", "role", "is", "nonce"]);

/** The view's methods that the element has too. */
const METHODS = ["getParams", "setParams", "set", "getRailway", "setRailway", "getMix", "getCriteria", "getSummary", "getCurve", "idle", "pixels"];

/** The element's own style sheet (a constructed sheet: no inline style for a host's CSP). */
function sheet() {
  const s = new CSSStyleSheet();
  s.replaceSync(":host { display: block; } .gv-message { color: #7a2600; background: #fff1e6; border-left: 4px solid #a34700; padding: 0.35rem 0.6rem; margin: 0.4rem 0; }");
  return s;
}

/** The link's keys among the attributes of `el`: {name: value}. */
function keysOf(el) {
  const keys = {};
  for (const a of el.attributes) if (!NOT_KEYS.has(a.name) && !a.name.startsWith("aria-") && !a.name.startsWith("data-")) keys[a.name] = a.value;
  return keys;
}

/** The `controls` attribute as slider keys. */
const controlsOf = (el) => (el.getAttribute("controls") || "").split(",").map((k) => k.trim()).filter(Boolean);

/** The live plot of groundvib as an HTML element. */
export class GroundvibPlot extends HTMLElement {
  constructor() {
    super();
    this.attachShadow({ mode: "open" });
    this.shadowRoot.adoptedStyleSheets = [sheet()];
    this.view = null;
    this.ready = null;
    this.message = document.createElement("p");
    this.message.className = "gv-message";
    this.message.setAttribute("role", "alert");
    this.message.hidden = true;
    this.holder = document.createElement("div");
    this.shadowRoot.append(this.message, this.holder);
    this.watch = new MutationObserver((list) => this.changed(list));
  }

  /** The version of groundvib. */
  get version() {
    return VERSION;
  }

  connectedCallback() {
    this.watch.observe(this, { attributes: true });
    if (!this.ready) this.start();
  }

  disconnectedCallback() {
    this.watch.disconnect();
    if (this.view) this.view.destroy();
    this.view = null;
    this.ready = null;
  }

  /** Say `e` (a bad attribute, or files that could not load) in the element; null: nothing. */
  say(e, what = "") {
    this.message.hidden = !e;
    this.message.textContent = e ? `${what}${messageOf(e)}` : "";
  }

  /** Mount the plot with the attributes now. */
  start() {
    if (this.view) this.view.destroy();
    this.view = null;
    this.holder.replaceChildren();
    const base = this.getAttribute("base") || undefined;
    const controls = controlsOf(this);
    const notSlider = controls.find((k) => !SLIDERS.some((s) => s.key === k));
    if (notSlider !== undefined) {
      const e = new Error(`the attribute “controls” lists “${notSlider}”, which is not a slider; the sliders are ${SLIDERS.map((s) => s.key).join(", ")}`);
      this.say(e, "The plot is not drawn: ");
      this.ready = Promise.resolve(null);
      return this.ready;
    }
    this.ready = mount(this.holder, { controls, base, keys: keysOf(this) }).then(
      (view) => {
        this.view = view;
        this.say(null);
        view.on("change", (detail) => this.dispatchEvent(new CustomEvent("change", { detail })));
        return view;
      },
      (e) => {
        this.holder.replaceChildren();
        const what = e.key && e.key !== "load" ? `The plot is not drawn: the attribute “${e.key}” is not usable: ` : e.key ? "" : "The plot is not drawn: ";
        this.say(e, what);
        return null;
      },
    );
    return this.ready;
  }

  /** Attributes changed: the controls mount the plot again; the keys are set on the view. */
  changed(list) {
    if (!this.ready) return;
    const names = new Set(list.map((m) => m.attributeName));
    this.ready.then((view) => {
      if (!view || names.has("controls") || names.has("base")) {
        this.start();
        return;
      }
      try {
        view.set(keysOf(this), { fresh: true });
        this.say(null);
      } catch (e) {
        this.say(e, `The plot shows the last good attributes: “${e.key}” is not usable: `);
      }
    });
  }
}

for (const name of METHODS) {
  Object.defineProperty(GroundvibPlot.prototype, name, {
    value(...args) {
      if (!this.view) throw new Error(`${name}: the plot is not drawn yet (await element.ready)`);
      return this.view[name](...args);
    },
  });
}

if (!customElements.get("groundvib-plot")) customElements.define("groundvib-plot", GroundvibPlot);
