// Starts the core wasm module once, for the explorer (app.js) and for the JS API (api.js).
// A module file rather than Trunk's inline loader, so that the Content-Security-Policy needs
// no 'unsafe-inline' (script-src 'self' 'wasm-unsafe-eval'). Trunk.toml sets filehash = false,
// so the names are fixed; the URLs are relative to this file, so any sub-path works.
//
// The module is compiled here and the compiled WebAssembly.Module is kept: the page's compute
// workers (web/core/pool.js) instantiate the same module from it, so it is fetched and compiled
// once for the page and all its workers.
import init, * as bindings from "../groundvib-wasm.js";

let ready = null;
let compiled = null;

/** Compile the module at `url` (streaming when the server says application/wasm). */
async function compile(url) {
  if (typeof WebAssembly.compileStreaming === "function") {
    try {
      return await WebAssembly.compileStreaming(fetch(url));
    } catch {
      // a server that does not say application/wasm: compile the bytes instead
    }
  }
  const response = await fetch(url);
  if (!response.ok) throw new Error(`failed to fetch ${url}: ${response.status} ${response.statusText}`);
  return WebAssembly.compile(await response.arrayBuffer());
}

/**
 * Resolves to the wasm bindings (`plan()`, `draw()`, `specs()`, `compute_curve()`, ...), started
 * once. `url`: the wasm module's (by default the one at the site's root, beside this folder;
 * the JS API passes the one of the site it loads from); only the first call's is used.
 */
export function loadWasm(url = new URL("../groundvib-wasm_bg.wasm", import.meta.url)) {
  if (!ready) {
    ready = (async () => {
      compiled = await compile(url);
      await init({ module_or_path: compiled });
      return bindings;
    })();
  }
  return ready;
}

/** The compiled core module (after loadWasm() resolved), for the compute workers. */
export function coreModule() {
  return compiled;
}
