#!/usr/bin/env bash
# Build the release site into dist/ (static files: index.html, the wasm module, JS, CSS), its
# page and worker scripts bundled by scripts/bundle.mjs (esbuild, from package.json), and the
# embedding API's npm package into dist-package/ (scripts/package.mjs).
# Extra arguments go to `trunk build`, e.g. `scripts/build.sh --public-url /tools/groundvib/`.
# Then a second build with absolute URLs under /sub/path/ into target/dist-sub, for the
# end-to-end sub-path test (tests/e2e/share.test.mjs); cargo's output is reused, so it costs
# only wasm-bindgen and wasm-opt again (about 15 s on the 2-core test machine). Set
# GROUNDVIB_NO_SUBPATH_BUILD=1 to skip it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/node_modules/.bin:$PATH"   # binaryen's wasm-opt
trunk --skip-version-check build --release "$@"
node scripts/bundle.mjs dist   # the page's and the workers' scripts bundled (esbuild)
echo "build: dist/ ready"
# The npm package of the embedding API (dist-package/groundvib: package.json, README, the
# files under <version>/; tests/e2e/package.test.mjs packs, installs and bundles it).
node scripts/package.mjs dist dist-package
if [ -z "${GROUNDVIB_NO_SUBPATH_BUILD:-}" ]; then
    trunk --skip-version-check build --release --public-url /sub/path/ --dist target/dist-sub
    node scripts/bundle.mjs target/dist-sub
    echo "build: target/dist-sub/ ready (public URL /sub/path/, for the sub-path test)"
fi
