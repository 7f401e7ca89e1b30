// groundvib explorer: the way into the lessons (issue 27), loaded with the page and kept
// small: the "Lessons" button, the link's lesson place (lesson=ID or lesson-url=URL, step=N),
// the "hide the numbers until revealed" flag (reveal=0) and "Copy as a lesson step". The
// player itself (web/player/player.js) and its worker are fetched when a lesson is first
// opened; until then the place the link named is kept and written back unchanged.
import { PANELS, PLACE_NAMES, fragmentEntries } from "../link/demo.js";

/**
 * `ctx`: what the player needs of the page ({model, applyLink(hash) → the link read,
 * writeLink(), idle(), plotImage(), panels (promise), fmt}). Returns {place() (the demo's
 * lesson entries: {reveal?, lesson?, lessonUrl?, step?}), fromLink(demo) (a link's
 * demonstration, on load or pasted), stepJson() (the state now as a lesson step)}.
 */
export function lessonEntry(ctx) {
  let player = null;
  let loading = null;
  let pending = null; // the link's place, until the player has opened it
  let revealed = true;
  const byId = (id) => document.getElementById(id);
  const load = () =>
    (loading ||= import("./player.js").then((m) => (player = m.createPlayer({ ...ctx, reveal: setRevealed }))));

  function setRevealed(yes) {
    revealed = yes;
    document.body.classList.toggle("numbers-hidden", !yes);
    byId("reveal-box").hidden = yes;
  }
  byId("reveal-numbers").addEventListener("click", () => {
    setRevealed(true);
    ctx.writeLink();
  });

  function fail(e) {
    const status = byId("lesson-status");
    byId("lesson").hidden = false;
    status.textContent = `The lesson player did not start: ${e && e.message ? e.message : e}`;
  }
  byId("lessons-open").addEventListener("click", () => load().then((p) => p.showCourse(), fail));

  function fromLink(demo = {}) {
    setRevealed(demo.reveal !== false);
    if (!demo.lesson && !demo.lessonUrl) return;
    pending = { lesson: demo.lesson, lessonUrl: demo.lessonUrl, step: demo.step };
    const place = pending;
    load()
      .then((p) => p.openFromLink(place))
      .then(() => pending === place && (pending = null), fail);
  }

  byId("copy-step").addEventListener("click", () => copyStep(stepJson()));

  /** The state now as a lesson step: {text, state (the link's fragment, without the lesson's place), open}. */
  function stepJson() {
    ctx.writeLink();
    const state = fragmentEntries(location.hash)
      .filter((e) => !PLACE_NAMES.includes(e.name))
      .map((e) => e.entry)
      .join("&");
    const open = PANELS.filter((id) => byId(id) && byId(id).open);
    return { text: "", state, open };
  }

  return {
    place() {
      const p = player ? player.place() : pending || {};
      return { ...p, ...(revealed ? {} : { reveal: false }) };
    },
    fromLink,
    stepJson,
  };
}

/** Show the step's JSON to copy, and copy it where the browser allows. */
function copyStep(step) {
  const box = document.getElementById("copy-step-box");
  const text = document.getElementById("copy-step-text");
  const status = document.getElementById("copy-step-status");
  text.value = JSON.stringify(step, null, 2);
  box.hidden = false;
  text.select();
  const done = () => (status.textContent = "Copied: paste it into a lesson file's \"steps\" and write its text.");
  const manual = () => (status.textContent = "Select the text and copy it: paste it into a lesson file's \"steps\" and write its text.");
  if (navigator.clipboard && navigator.clipboard.writeText) navigator.clipboard.writeText(text.value).then(done, manual);
  else manual();
}
