// The embedding API's npm package (issue 28, part 4), offline: `npm pack` of dist-package/groundvib
// (scripts/build.sh writes it: scripts/package.mjs), the tarball installed into a scratch host
// project, the host's script bundled with esbuild (the repository's), the package's versioned
// folder served as the guide says (docs/guide-embed.md), and the bundle mounting a plot that
// draws and redraws. Also the package's shape: name, the crates' version, the exports, files,
// license, README, every file under the version's folder.
import { test, after } from "node:test";
import assert from "node:assert/strict";
import { cp, mkdir, mkdtemp, readFile, readdir, rm, writeFile } from "node:fs/promises";
import { execFileSync } from "node:child_process";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { build } from "esbuild";
import { ROOT, openPage } from "./helpers.mjs";
import { snippet } from "./guide-snippets.mjs";

const PKG = `${ROOT}dist-package/groundvib`;
let scratch = null;
let session = null;

after(async () => {
  await session?.close();
  if (scratch) await rm(scratch, { recursive: true, force: true });
});

/** The workspace version of Cargo.toml. */
async function cargoVersion() {
  const toml = await readFile(`${ROOT}Cargo.toml`, "utf8");
  return /\[workspace\.package\][^[]*?^version\s*=\s*"([^"]+)"/ms.exec(toml)[1];
}

test("the package: name, the crates' version, exports for ./api ./element ./embed, files, license, README", async () => {
  const pkg = JSON.parse(await readFile(`${PKG}/package.json`, "utf8"));
  const version = await cargoVersion();
  assert.equal(pkg.name, "groundvib");
  assert.equal(pkg.version, version);
  assert.equal(pkg.license, "MIT OR Apache-2.0");
  assert.deepEqual(Object.keys(pkg.exports).sort(), ["./api", "./element", "./embed", "./package.json"]);
  for (const [name, path] of Object.entries(pkg.exports)) {
    if (name !== "./package.json") assert.ok(path.startsWith(`./${version}/`), `${name}: ${path} is under the version's folder`);
  }
  assert.deepEqual(pkg.files, [`${version}/`, "README.md"]);
  assert.match(await readFile(`${PKG}/README.md`, "utf8"), new RegExp(`# groundvib ${version.replace(/\./g, "\\.")}`));
  assert.deepEqual((await readdir(PKG)).sort(), [version, "README.md", "package.json"].sort());
  const api = await readFile(`${PKG}/${version}/api/version.js`, "utf8");
  assert.match(api, new RegExp(`VERSION = "${version}"`), "the API's version is the crates'");
});

test("npm pack, install into a scratch host project, bundle with esbuild, serve and mount (offline)", async () => {
  scratch = await mkdtemp(join(tmpdir(), "groundvib-host-"));
  const out = execFileSync("npm", ["pack", "--pack-destination", scratch, "--json"], { cwd: PKG, env: { ...process.env, npm_config_offline: "true" } }).toString();
  const [{ filename, version }] = JSON.parse(out);
  const app = join(scratch, "host");
  await mkdir(join(app, "src"), { recursive: true });
  await writeFile(join(app, "package.json"), JSON.stringify({ name: "tram-line-site", private: true, type: "module" }, null, 1));
  execFileSync("npm", ["install", "--offline", "--no-audit", "--no-fund", join(scratch, filename)], { cwd: app, stdio: "pipe" });
  // the host's own script: the guide's npm snippet, as it is
  await writeFile(join(app, "src", "main.js"), await snippet("npm"));
  const site = join(app, "public");
  await mkdir(site, { recursive: true });
  await build({ entryPoints: [join(app, "src", "main.js")], bundle: true, format: "esm", outfile: join(site, "main.js"), absWorkingDir: app, logLevel: "warning" });
  // the package's versioned folder, served as it is
  await cp(join(app, "node_modules", "groundvib", version), join(site, "vendor", "groundvib", version), { recursive: true });
  await writeFile(
    join(site, "index.html"),
    `<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>Tram line</title><link rel="icon" href="data:,">
<meta http-equiv="Content-Security-Policy" content="default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'">
</head><body><div id="here"></div><script type="module" src="main.js"></script></body></html>`,
  );
  session = await openPage({ root: site, path: "index.html", ready: false });
  const p = session.page;
  await p.waitForFunction(() => window.groundvibView || document.querySelector("#here [role=alert]"));
  assert.equal(await p.evaluate(() => window.groundvibView && window.groundvibView.version), version);
  const r = await p.evaluate(async () => {
    const view = window.groundvibView;
    const before = view.getCurve().psd.slice();
    view.setParams({ a: 100 });
    await view.idle();
    return { n: before.length, changed: view.getCurve().psd.some((x, i) => x !== before[i]), a: view.getParams().a };
  });
  assert.equal(r.n, 512);
  assert.ok(r.changed);
  assert.equal(r.a, 100);
  assert.deepEqual(session.consoleErrors, []);
  assert.deepEqual(session.consoleWarnings.filter((w) => w.startsWith("groundvib:")), [], "the workers started from the package's folder");
  assert.deepEqual(session.failed, []);
  assert.deepEqual(session.offOrigin, []);
});
