// groundvib explorer: a student's progress through the lessons, kept in this browser's
// localStorage only (nothing leaves the browser): per lesson, the last step seen and the
// questions answered right. Storage may be off (private windows, a host's sandboxed frame):
// then progress lasts as long as the page.

const KEY = "groundvib.lessons.v1";
let memory = {};

function readAll() {
  try {
    const text = localStorage.getItem(KEY);
    const all = text ? JSON.parse(text) : {};
    return all && typeof all === "object" && !Array.isArray(all) ? all : {};
  } catch {
    return memory;
  }
}

function writeAll(all) {
  memory = all;
  try {
    localStorage.setItem(KEY, JSON.stringify(all));
  } catch {
    // storage off or full: kept in memory for this page
  }
}

/** The progress of lesson `id`: {step (from 1, or 0), right: [step numbers answered right]}. */
export function progressOf(id) {
  const p = readAll()[id];
  const step = p && Number.isInteger(p.step) && p.step > 0 ? p.step : 0;
  const right = p && Array.isArray(p.right) ? p.right.filter((n) => Number.isInteger(n) && n > 0) : [];
  return { step, right };
}

/** Note that lesson `id` is at step `step`; `right`: a step whose question was answered right. */
export function saveProgress(id, { step, right = null }) {
  const all = readAll();
  const p = progressOf(id);
  p.step = step;
  if (right && !p.right.includes(right)) p.right.push(right);
  all[id] = p;
  writeAll(all);
}

/** Forget the progress of lesson `id`. */
export function forget(id) {
  const all = readAll();
  delete all[id];
  writeAll(all);
}
