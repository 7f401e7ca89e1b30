// groundvib explorer: how the page reads a number a person typed or a link holds, shared by
// the link codec (web/state.js and its parts, web/mix-link.js, web/sim-link.js,
// web/vary-link.js) and the number boxes (web/commit.js), so that none of them imports another
// for it.

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** A strictly numeric text as a finite number, else NaN ("", "1x", "NaN", "Infinity", "1e400": NaN). */
export function parseNumber(text) {
  const t = String(text).trim();
  const x = NUMBER.test(t) ? Number(t) : NaN;
  return Number.isFinite(x) ? x : NaN;
}
