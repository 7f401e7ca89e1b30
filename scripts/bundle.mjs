#!/usr/bin/env node
// Bundle the explorer's page and worker scripts in a built site (issue 13: a lighter first
// load). Trunk copies the page's ES modules one by one (web/*.js), about thirty files that the
// page would fetch before its first plot; esbuild joins each entry below with what it imports
// (code shared by several entries goes to common chunks, and the panels' modules, imported on
// demand, to their own), and the entries replace Trunk's copies under the same names, so every
// `new Worker(new URL("./x-worker.js", import.meta.url))` still finds its script. The
// unbundled modules stay in the site for the JS API (api.js), which other pages import.
// index.html's module preloads of the unbundled files are replaced by preloads of app.js and the
// chunks it imports, at the end of the head. Nothing is minified (the code stays readable in
// the browser's tools).
//
//   node scripts/bundle.mjs DIST_DIR      (scripts/build.sh runs it after each trunk build)
import { build } from "esbuild";
import { mkdtemp, readdir, readFile, rm, copyFile, writeFile } from "node:fs/promises";
import { join, basename } from "node:path";
import { tmpdir } from "node:os";

/** The scripts a browser starts: the page's module and each worker's. */
export const ENTRIES = ["app.js", "boot.js", "compute-worker.js", "plot-worker.js", "teach-worker.js", "measured-worker.js", "decide-worker.js", "uncertain-worker.js"];

const dist = process.argv[2];
if (!dist) {
  console.error("usage: node scripts/bundle.mjs DIST_DIR");
  process.exit(2);
}
const out = await mkdtemp(join(tmpdir(), "groundvib-bundle-"));
try {
  const result = await build({
    entryPoints: ENTRIES.map((f) => join(dist, f)),
    bundle: true,
    format: "esm",
    splitting: true,
    outdir: out,
    entryNames: "[name]",
    chunkNames: "[name]-[hash]",
    metafile: true,
    logLevel: "warning",
  });
  const written = await readdir(out);
  for (const f of written) await copyFile(join(out, f), join(dist, f));
  // The chunks app.js imports statically: preloaded with it.
  const app = Object.entries(result.metafile.outputs).find(([, o]) => o.entryPoint && basename(o.entryPoint) === "app.js");
  const chunks = app[1].imports.filter((i) => i.kind === "import-statement").map((i) => basename(i.path));
  const page = join(dist, "index.html");
  let html = await readFile(page, "utf8");
  const before = html.length;
  html = html.replace(/[ \t]*<link rel="modulepreload" href="(?:\.\/)?[\w.-]+\.js"[^>]*>\n?/g, "");
  if (html.length === before || !html.includes("</head>")) throw new Error(`${page}: no module preloads to replace`);
  // after Trunk's preload of the core wasm module (the end of the head), which is wanted first
  // app.js too: its tag is at the end of the body, and Chromium asks for it only when the
  // parser gets there (measured: up to 230 ms after the navigation, against 60 ms preloaded)
  const links = ["app.js", ...chunks].map((c) => `<link rel="modulepreload" href="${c}">`).join("");
  html = html.replace("</head>", `${links}</head>`);
  await writeFile(page, html);
  console.log(`bundle: ${ENTRIES.length} entries and ${written.length - ENTRIES.length} chunks in ${dist}; index.html preloads app.js, ${chunks.join(", ")}`);
} finally {
  await rm(out, { recursive: true, force: true });
}
