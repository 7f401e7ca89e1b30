#!/usr/bin/env node
// Write the npm package of the embedding API from a built site (issue 28, part 4):
//
//   node scripts/package.mjs DIST_DIR OUT_DIR      (scripts/build.sh: dist -> dist-package)
//
// OUT_DIR/groundvib/ is the package: package.json (name, the crates' workspace version,
// `exports` for ./api, ./element and ./embed, `files`, the license), README.md, and the files
// under a folder named by the version, <version>/: what the JS API (api.js), the element
// (api/element.js, and its loader groundvib.js) and the frame sizer (embed.js) load, found by
// following their imports and their `new URL("…", import.meta.url)` references (the compute
// worker, the wasm module, the bundled chunks, whose names carry a content hash) from the
// built site. A host that serves that folder serves every file under the version's path, so
// that its caches never mix two versions. `npm pack` in OUT_DIR/groundvib makes the tarball.
// The version in web/api/version.js must be the crates' (Cargo.toml): the script stops if not.
import { copyFile, mkdir, readFile, rm, writeFile } from "node:fs/promises";
import { dirname, join, posix } from "node:path";

/** The files a host loads first: the package's entries (paths in the site). */
export const ENTRIES = ["api.js", "api/element.js", "groundvib.js", "embed.js"];

const IMPORT = /(?:\bfrom\s*|\bimport\s*\(?\s*)"(\.{1,2}\/[^"]+)"/g;
const URL_REF = /new URL\(\s*"(\.{0,2}\/?[\w.-][\w./-]*)"\s*,\s*import\.meta\.url\s*\)/g;

/** The workspace version of Cargo.toml ([workspace.package] version). */
async function cargoVersion(root) {
  const toml = await readFile(join(root, "Cargo.toml"), "utf8");
  const section = toml.split(/^\[workspace\.package\]\s*$/m)[1] || "";
  const m = /^version\s*=\s*"([^"]+)"/m.exec(section.split(/^\[/m)[0]);
  if (!m) throw new Error("Cargo.toml: no [workspace.package] version");
  return m[1];
}

/** Every file of `site` that the entries reach (imports and import.meta.url references). */
async function closure(site) {
  const seen = new Set();
  const todo = [...ENTRIES];
  while (todo.length) {
    const f = todo.pop();
    if (seen.has(f)) continue;
    seen.add(f);
    if (!f.endsWith(".js")) continue;
    // the code only: not the comments' examples (lines that start a // or a /* … */ comment line)
    const text = (await readFile(join(site, f), "utf8"))
      .split("\n")
      .filter((line) => !/^\s*(\/\/|\/?\*)/.test(line))
      .join("\n");
    for (const re of [IMPORT, URL_REF]) {
      for (const m of text.matchAll(re)) {
        const target = posix.normalize(posix.join(posix.dirname(f), m[1]));
        if (target.startsWith("..")) throw new Error(`${f}: ${m[1]} is outside the site`);
        if (!m[1].endsWith("/")) todo.push(target); // a folder (a base URL) is not a file
      }
    }
  }
  return [...seen].sort();
}

function readme(version) {
  return `# groundvib ${version}

The live ground-vibration plot of the groundvib explorer, to put on your own pages: the JS API
(\`mount\`), the \`<groundvib-plot>\` element and \`embed.js\`, which sizes the explorer's frames.

\`\`\`js
import { mount, version } from "groundvib/api";
const view = await mount(document.getElementById("here"), {
  params: { v: 25, a: 40 },
  controls: ["v", "a"],
  base: "/vendor/groundvib/${version}/", // where you serve this package's ${version}/ folder
});
\`\`\`

\`import "groundvib/element"\` defines \`<groundvib-plot v="25" a="40" controls="v,a">\` (give it
\`base="/vendor/groundvib/${version}/"\`). Serve the folder \`${version}/\` of this package as it is
(the compute workers and the wasm module are loaded from there, at run time). The embedding
guide of the project (docs/guide-embed.md) has the headers and the Content-Security-Policy a
page needs.

License: MIT OR Apache-2.0.
`;
}

async function main(dist, out) {
  const root = join(dirname(new URL(import.meta.url).pathname), "..");
  const version = await cargoVersion(root);
  const api = await readFile(join(root, "web/api/version.js"), "utf8");
  const said = /VERSION = "([^"]+)"/.exec(api);
  if (!said || said[1] !== version) throw new Error(`web/api/version.js says ${said && said[1]}, Cargo.toml ${version}: make them the same`);
  const pkg = join(out, "groundvib");
  await rm(pkg, { recursive: true, force: true });
  const files = await closure(dist);
  for (const f of files) {
    await mkdir(dirname(join(pkg, version, f)), { recursive: true });
    await copyFile(join(dist, f), join(pkg, version, f));
  }
  const manifest = {
    name: "groundvib",
    version,
    description: "The live ground-vibration plot of groundvib (road and railway traffic, random process theory) for your own pages: a JS API, a custom element, an iframe sizer.",
    license: "MIT OR Apache-2.0",
    type: "module",
    exports: {
      "./api": `./${version}/api.js`,
      "./element": `./${version}/api/element.js`,
      "./embed": `./${version}/embed.js`,
      "./package.json": "./package.json",
    },
    files: [`${version}/`, "README.md"],
    sideEffects: [`./${version}/api/element.js`, `./${version}/embed.js`, `./${version}/groundvib.js`],
  };
  await writeFile(join(pkg, "package.json"), `${JSON.stringify(manifest, null, 2)}\n`);
  await writeFile(join(pkg, "README.md"), readme(version));
  console.log(`package: groundvib ${version}, ${files.length} files under ${pkg}/${version}/`);
}

const [dist, out] = process.argv.slice(2);
if (!dist || !out) {
  console.error("usage: node scripts/package.mjs DIST_DIR OUT_DIR");
  process.exit(2);
}
await main(dist, out);
