#!/usr/bin/env bash
# Builds the npm package's two wasm modules into platforms/npm/package/ (the full one,
# trisample.wasm, and the core one, trisample-core.wasm) and prints their sizes.
set -euo pipefail
cd "$(dirname "$0")"
export CARGO_TARGET_DIR="$PWD/wasm/target"
wasm=$CARGO_TARGET_DIR/wasm32-unknown-unknown/release/trisample_npm_wasm.wasm
(cd wasm && cargo build --quiet --release --target wasm32-unknown-unknown --no-default-features)
cp "$wasm" package/trisample-core.wasm
(cd wasm && cargo build --quiet --release --target wasm32-unknown-unknown)
cp "$wasm" package/trisample.wasm
echo "npm: wasm modules: core $(wc -c <package/trisample-core.wasm) bytes, full $(wc -c <package/trisample.wasm) bytes"
