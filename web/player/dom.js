// groundvib explorer: the lesson player's one DOM helper (web/player/).

/** A new `tag` element with `props` (assigned) and, if given, `text` as its textContent (never HTML). */
export function el(tag, props = {}, text) {
  const e = Object.assign(document.createElement(tag), props);
  if (text !== undefined) e.textContent = text;
  return e;
}
