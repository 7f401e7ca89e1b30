#!/usr/bin/env node
// Bundle the explorer's page and worker scripts in a built site (issue 13: a lighter first
// load). Trunk copies web/'s folders whole (copy-dir: core/, link/, controls/, plot/, panels/,
// share/, api/, rpc/, player/), about fifty modules that the page would fetch level by level before its
// first plot; esbuild joins each entry below with what it imports (code shared by several
// entries goes to common chunks at the site's root, and the panels' modules, imported on
// demand, to their own), and the entries replace Trunk's copies under the same paths, so the
// site is laid out as web/ is, bundled or not (`trunk serve`). The unbundled modules stay in
// the site for the JS API (api.js), which other pages import.
//
// A `new URL("./x", import.meta.url)` (a worker's script, a wasm module) is relative to the
// file it is written in; once bundled, that code may sit in a chunk elsewhere, so each such
// URL is made relative to the output file that holds it. index.html gets the module preloads
// of app.js and the chunks it imports, at the end of the head, in place of Trunk's preload of
// the core module's glue (bundled in a chunk). Nothing is minified (the code
// stays readable in the browser's tools).
//
//   node scripts/bundle.mjs DIST_DIR      (scripts/build.sh runs it after each trunk build)
import { build } from "esbuild";
import { mkdtemp, readdir, readFile, rm, mkdir, writeFile } from "node:fs/promises";
import { join, dirname, relative, resolve, posix, sep } from "node:path";
import { tmpdir } from "node:os";

/** The scripts a browser starts (paths in the site): the page's module and each worker's. */
export const ENTRIES = [
  "app.js",
  "core/boot.js",
  "core/compute-worker.js",
  "plot/worker.js",
  "panels/teach/worker.js",
  "panels/measured/worker.js",
  "panels/decide/worker.js",
  "panels/uncertain/worker.js",
  "player/worker.js",
];

const URL_OF = /new URL\(\s*(["'])([\w.-][\w./-]*)\1\s*,\s*import\.meta\.url\s*\)/g;
const MARK = /"@groundvib-site:([^"]+)"/g;
const toPosix = (p) => p.split(sep).join("/");

/** Every file under `dir`, as paths relative to it. */
async function files(dir, at = "") {
  const out = [];
  for (const e of await readdir(join(dir, at), { withFileTypes: true })) {
    const p = at ? `${at}/${e.name}` : e.name;
    if (e.isDirectory()) out.push(...(await files(dir, p)));
    else out.push(p);
  }
  return out;
}

/** Rewrite each import.meta.url-relative URL of a site's module to a mark naming its target. */
function siteUrls(dist) {
  return {
    name: "groundvib-site-urls",
    setup(b) {
      b.onLoad({ filter: /\.js$/ }, async (args) => {
        const from = dirname(args.path);
        const source = await readFile(args.path, "utf8");
        const contents = source.replace(URL_OF, (_, quote, rel) => {
          const target = toPosix(relative(dist, resolve(from, rel)));
          if (target.startsWith("..")) throw new Error(`${args.path}: ${rel} is outside the site`);
          return `new URL("@groundvib-site:${target}", import.meta.url)`;
        });
        return { contents, loader: "js" };
      });
    },
  };
}

async function main(dist) {
  const site = resolve(dist);
  const out = await mkdtemp(join(tmpdir(), "groundvib-bundle-"));
  try {
    const result = await build({
      entryPoints: ENTRIES.map((f) => join(site, f)),
      bundle: true,
      format: "esm",
      splitting: true,
      outdir: out,
      outbase: site,
      entryNames: "[dir]/[name]",
      chunkNames: "[name]-[hash]",
      metafile: true,
      logLevel: "warning",
      plugins: [siteUrls(site)],
    });
    const written = await files(out);
    for (const f of written) {
      let text = await readFile(join(out, f), "utf8");
      // the mark becomes the target's path relative to this output file
      text = text.replace(MARK, (_, target) => {
        let r = posix.relative(posix.dirname(f), target);
        if (!r.startsWith(".")) r = `./${r}`;
        return JSON.stringify(r);
      });
      await mkdir(dirname(join(site, f)), { recursive: true });
      await writeFile(join(site, f), text);
    }
    // The chunks app.js imports statically: preloaded with it.
    const app = Object.entries(result.metafile.outputs).find(([, o]) => o.entryPoint && toPosix(relative(site, resolve(o.entryPoint))) === "app.js");
    const chunks = app[1].imports.filter((i) => i.kind === "import-statement").map((i) => toPosix(relative(out, resolve(i.path))));
    const page = join(site, "index.html");
    let html = await readFile(page, "utf8");
    if (html.includes(`<link rel="modulepreload" href="app.js">`) || !html.includes("</head>")) throw new Error(`${page}: already bundled, or no head`);
    // Trunk's preload of the core module's glue goes: the glue is in one of the chunks
    html = html.replace(/[ \t]*<link rel="modulepreload" href="(?:\.\/)?[\w.-]+\.js"[^>]*>\n?/g, "");
    // after Trunk's preload of the core wasm module (the end of the head), which is wanted first;
    // app.js too: its tag is at the end of the body, and Chromium asks for it only when the
    // parser gets there (measured: up to 230 ms after the navigation, against 60 ms preloaded)
    const links = ["app.js", ...chunks].map((c) => `<link rel="modulepreload" href="${c}">`).join("");
    html = html.replace("</head>", `${links}</head>`);
    await writeFile(page, html);
    console.log(`bundle: ${ENTRIES.length} entries and ${written.length - ENTRIES.length} chunks in ${dist}; index.html preloads app.js, ${chunks.join(", ")}`);
  } finally {
    await rm(out, { recursive: true, force: true });
  }
}

const dist = process.argv[2];
if (!dist) {
  console.error("usage: node scripts/bundle.mjs DIST_DIR");
  process.exit(2);
}
await main(dist);
