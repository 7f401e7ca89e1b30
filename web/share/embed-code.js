// groundvib explorer: "Copy embed code" (the share row). It writes the HTML that shows this
// state in a frame on another page: an iframe of the explorer in embed mode (the sliders
// ticked here, the link's fragment, a title, width:100% with an aspect ratio and a minimum
// height that fit at every width, see docs/guide-embed.md) and the script tag of embed.js,
// which sizes the frame to its content (web/share/embed-frame.js posts the height). The code
// is copied, shown in a box, and previewed in a frame of the box's width.

/** The sliders the embed code shows when none was chosen: the speed and the distance. */
export const EMBED_DEFAULT = ["v", "a"];

/** `text` for an HTML attribute in double quotes. */
function attr(text) {
  return String(text).replace(/&/g, "&amp;").replace(/"/g, "&quot;").replace(/</g, "&lt;");
}

/** The URL of the explorer at `page` in embed mode, with the sliders `controls` and the state `fragment`. */
export function embedUrl(page, controls, fragment) {
  const url = new URL(page);
  url.search = `?embed=1&controls=${controls.join(",")}`;
  url.hash = fragment ? `#${fragment}` : "";
  return url;
}

/**
 * The embed code for the explorer at `page` (its URL without query or fragment), showing the
 * slider keys `controls` and the state `fragment` (without "#"): an iframe and the resize
 * script. The frame's minimum height leaves the plot at least ~140 px under the sliders, one
 * per line, at the narrowest width (320 px) when no script sizes it.
 */
export function embedCode(page, controls, fragment) {
  const url = embedUrl(page, controls, fragment);
  const script = new URL("embed.js", url).href;
  const minHeight = 180 + 70 * controls.length;
  return (
    `<iframe src="${attr(url.href)}" title="groundvib: live plot of the ground vibration spectrum beside a road" ` +
    `style="width:100%; aspect-ratio: 16 / 10; min-height: ${minHeight}px; border: 0" loading="lazy"></iframe>\n` +
    `<script src="${attr(script)}" defer></script>`
  );
}

/** Copy `text` with the Clipboard API; false when the browser refuses (the box holds it). */
async function copied(text) {
  try {
    if (!navigator.clipboard || !window.isSecureContext) return false;
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}

/** One checkbox per slider (`sliders`: SLIDERS), ticked for the keys of `ticked`. */
function sliderBoxes(host, sliders, ticked, onChange) {
  const boxes = sliders.map((s) => {
    const label = document.createElement("label");
    label.className = "check";
    const box = Object.assign(document.createElement("input"), { type: "checkbox", value: s.key, checked: ticked.includes(s.key) });
    box.id = `embed-with-${s.key}`;
    box.addEventListener("change", onChange);
    label.append(box, ` ${s.label}`);
    host.appendChild(label);
    return box;
  });
  return () => boxes.filter((b) => b.checked).map((b) => b.value);
}

/**
 * Wire "Copy embed code". `link`: the link writer (web/link/sync.js: write() puts the state
 * in the fragment); `sliders`: SLIDERS; `shown`: the embed mode's slider keys (a Set) or null.
 * Returns {code()} (the embed code for the state now).
 */
export function setupEmbedCode({ link, sliders, shown = null }) {
  const $ = (id) => document.getElementById(id);
  const box = $("embed-box");
  if (!box) return null;
  const chosen = sliderBoxes($("embed-sliders"), sliders, shown ? [...shown] : EMBED_DEFAULT, () => update());
  const page = () => `${location.origin}${location.pathname}`;
  const code = () => {
    link.write();
    return embedCode(page(), chosen(), location.hash.slice(1));
  };
  const preview = $("embed-preview");
  let previewed = "";
  function update() {
    $("embed-code").value = code();
    if (!box.open) return;
    const src = embedUrl(page(), chosen(), location.hash.slice(1)).href;
    if (src !== previewed) {
      previewed = src;
      preview.hidden = false;
      preview.src = src;
    }
  }
  // the preview is sized as embed.js sizes a host's frames: by the height its page posts
  window.addEventListener("message", (e) => {
    const d = e.data;
    if (e.source !== preview.contentWindow || e.origin !== location.origin || !d || d.type !== "groundvib:resize") return;
    if (typeof d.height === "number" && d.height > 0 && d.height < 20000) preview.style.height = `${Math.ceil(d.height)}px`;
  });
  box.addEventListener("toggle", () => box.open && update());
  $("copy-embed").addEventListener("click", async () => {
    const text = code();
    box.open = true;
    update();
    const ok = await copied(text);
    if (!ok) {
      $("embed-code").focus();
      $("embed-code").select();
    }
    $("embed-status").textContent = ok
      ? "Embed code copied: paste it into your page's HTML. The preview below shows what it gives."
      : "The embed code is selected in the box: press Ctrl+C (⌘C) to copy it.";
  });
  return { code };
}
