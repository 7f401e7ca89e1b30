// The page's ES modules import one another without a circle (issue 24): every static or
// dynamic `./x.js` import of web/*.js, followed depth first. Static, no browser.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readdir, readFile } from "node:fs/promises";

const WEB = new URL("../../web/", import.meta.url);

/** Each module's imports of other modules of web/ (by file name). */
async function graph() {
  const g = new Map();
  for (const f of (await readdir(WEB)).filter((x) => x.endsWith(".js"))) {
    const s = await readFile(new URL(f, WEB), "utf8");
    const deps = new Set();
    for (const m of s.matchAll(/^\s*(?:import|export)\b[^;]*?\bfrom\s+"\.\/([\w.-]+\.js)"/gms)) deps.add(m[1]);
    for (const m of s.matchAll(/\bimport\(\s*"\.\/([\w.-]+\.js)"\s*\)/g)) deps.add(m[1]);
    g.set(f, deps);
  }
  return g;
}

test("no import circle between the page's modules", async () => {
  const g = await graph();
  assert.ok(g.size > 30, `read ${g.size} modules`);
  assert.ok(g.get("state.js").has("numbers.js"), "the graph sees the link codec's imports");
  const circles = [];
  const done = new Set();
  const visit = (node, path) => {
    for (const d of g.get(node) || []) {
      const at = path.indexOf(d);
      if (at >= 0) circles.push([...path.slice(at), d].join(" -> "));
      else if (!done.has(d)) visit(d, [...path, d]);
    }
    done.add(node);
  };
  for (const f of g.keys()) if (!done.has(f)) visit(f, [f]);
  assert.deepEqual(circles, []);
});
