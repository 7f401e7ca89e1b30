// The core wasm module's compute_curve (the default state's 512-point curve, as a compute worker
// runs it) in Node, for two or more builds side by side:
//
//     node scripts/bench-wasm.mjs ROUNDS DIST...
//
// Loads each DIST's core module (dist/groundvib-wasm.js and its _bg.wasm, the web-target
// bindings, with initSync), warms each with 20 curves, then alternates: each round times 5 curves
// per build. Prints the best and the median round per build, in ms per curve. Node's V8 is
// Chromium's engine without the page around it. Not used by the build or the tests.
import fs from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";
const [rounds, ...dists] = process.argv.slice(2);
const mods = [];
for (const d of dists) {
  const js = fs.readdirSync(d).find((f) => /^groundvib-wasm(-[0-9a-f]+)?\.js$/.test(f));
  const wasmf = fs.readdirSync(d).find((f) => /^groundvib-wasm(-[0-9a-f]+)?_bg\.wasm$/.test(f));
  const m = await import(pathToFileURL(path.join(d, js)));
  m.initSync({ module: fs.readFileSync(path.join(d, wasmf)) });
  mods.push({ d, m, t: [] });
}
const opts = { quantity: "acceleration", spectrum: "one-sided-hz", fmin: 0.5, fmax: 100, points: 512 };
for (const x of mods) for (let i = 0; i < 20; i++) x.m.compute_curve({}, opts, 0, 512);
for (let r = 0; r < +rounds; r++)
  for (const x of mods) {
    const t0 = performance.now();
    for (let i = 0; i < 5; i++) x.m.compute_curve({}, opts, 0, 512);
    x.t.push((performance.now() - t0) / 5);
  }
for (const x of mods) {
  const s = [...x.t].sort((a, b) => a - b);
  console.log(`${x.d}: best ${s[0].toFixed(3)} ms, median ${s[s.length >> 1].toFixed(3)} ms`);
}
