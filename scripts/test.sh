#!/usr/bin/env bash
# The one command that runs every check: formatting, lints, native tests (unit, integration,
# property, doc), the engine's checks and the binding tests compiled to wasm32 and run in
# headless Chromium, the release site build, and the end-to-end test of dist/ in Chromium.
# CI runs exactly this (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/node_modules/.bin:$PATH"
export CHROMEDRIVER="${CHROMEDRIVER:-/usr/bin/chromedriver}"

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy --all-targets -- -D warnings (native, and the browser modules for wasm32)"
cargo clippy --locked --workspace --all-targets -- -D warnings
# The browser modules: the core (crates/wasm), the teaching panels' (crates/wasm-teach), the
# measured data's (crates/wasm-measured) and the decision panels' (crates/wasm-assess), over
# what they share (crates/wasm-shared) and the charts (crates/chart).
cargo clippy --locked -p groundvib-chart -p groundvib-wasm-shared -p groundvib-wasm -p groundvib-wasm-teach -p groundvib-wasm-measured -p groundvib-wasm-assess --target wasm32-unknown-unknown --all-targets -- -D warnings
echo "== cargo test (native)"
cargo test --locked --workspace --all-targets
cargo test --locked --workspace --doc
echo "== wasm-bindgen tests in headless Chromium"
cargo test --locked --target wasm32-unknown-unknown -p groundvib-engine --test checks
cargo test --locked --target wasm32-unknown-unknown -p groundvib-wasm --test web
cargo test --locked --target wasm32-unknown-unknown -p groundvib-wasm-teach --test web
cargo test --locked --target wasm32-unknown-unknown -p groundvib-wasm-measured --test web
cargo test --locked --target wasm32-unknown-unknown -p groundvib-wasm-assess --test web
echo "== release site build"
bash scripts/build.sh
echo "== end-to-end test of dist/ in headless Chromium (desktop 1280x800, then phone 390x844 dpr 3)"
node --test tests/e2e/
GROUNDVIB_E2E_VIEWPORT=phone node --test tests/e2e/
echo "== all checks passed"
