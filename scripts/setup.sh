#!/usr/bin/env bash
# Idempotent installer of everything the build and the tests need; fast when all is present.
# Called by scripts/test.sh, serve.sh and build.sh (and so by CI); safe to run by hand.
#
# Installs: rustfmt and clippy; the wasm32 target; wasm-bindgen-cli at exactly the version in
# Cargo.lock; Trunk 0.21.14 (the newest that builds with this machine's rustc); Debian's
# Chromium and ChromeDriver; the npm tools in package.json (binaryen's wasm-opt, esbuild,
# playwright-core, axe-core).
set -euo pipefail
cd "$(dirname "$0")/.."

log() { printf 'setup: %s\n' "$*"; }
TRUNK_VERSION=0.21.14

if ! command -v cargo >/dev/null 2>&1; then
    echo "setup: cargo not found: install Rust (rustup) first" >&2
    exit 1
fi
for comp in rustfmt clippy; do
    if ! rustup component list --installed 2>/dev/null | grep -q "^${comp}"; then
        log "adding rustup component ${comp}"
        rustup component add "${comp}"
    fi
done
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    log "adding target wasm32-unknown-unknown"
    rustup target add wasm32-unknown-unknown
fi

# wasm-bindgen-cli must equal the wasm-bindgen crate in Cargo.lock. Both tools are built
# without their default features, which are only TLS (and Trunk's update check): the build
# downloads nothing (Trunk.toml: offline) and the test runner talks to ChromeDriver over plain
# HTTP on loopback. That leaves out rustls, ring and aws-lc: on a fresh 2-core machine the two
# installs took 5.2 and 13.3 minutes, against 6.3 and 16.1 with the defaults (other builds ran
# beside both).
WB_VERSION=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "${WB_VERSION}" ]; then
    log "installing wasm-bindgen-cli ${WB_VERSION} (a few minutes)"
    cargo install wasm-bindgen-cli --version "${WB_VERSION}" --no-default-features --force
fi
if [ "$(trunk --version 2>/dev/null | awk '{print $2}')" != "${TRUNK_VERSION}" ]; then
    log "installing trunk ${TRUNK_VERSION} (several minutes)"
    cargo install trunk --version "${TRUNK_VERSION}" --locked --no-default-features --force
fi

# Browser and driver for the wasm tests and the end-to-end test.
if ! command -v chromium >/dev/null 2>&1 || ! command -v chromedriver >/dev/null 2>&1; then
    log "installing chromium and chromium-driver"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq chromium chromium-driver >/dev/null
fi

# npm tools, reinstalled when package-lock.json changes.
stamp=node_modules/.groundvib-lock
if [ ! -f "${stamp}" ] || ! cmp -s package-lock.json "${stamp}"; then
    log "installing npm tools"
    npm ci --no-audit --no-fund --loglevel=error
    cp package-lock.json "${stamp}"
fi

# Fetch all crates once: Trunk runs cargo offline.
cargo fetch --locked >/dev/null
log "ok"
