#!/usr/bin/env bash
# Builds the npm package's two wasm modules into platforms/npm/package/ (the full one,
# trisample.wasm, with simd128; and the core one, trisample-core.wasm, without: its
# scalar loop keeps it under 1 KiB and loads on engines without SIMD) and prints their
# sizes. Each build has its own target directory (their RUSTFLAGS differ).
set -euo pipefail
cd "$(dirname "$0")"
target=${NPM_WASM_TARGET_DIR:-$PWD/wasm/target}
wasm=wasm32-unknown-unknown/release/trisample_npm_wasm.wasm
(cd wasm && CARGO_TARGET_DIR="$target/core" RUSTFLAGS= \
  cargo build --quiet --release --target wasm32-unknown-unknown --no-default-features)
cp "$target/core/$wasm" package/trisample-core.wasm
(cd wasm && CARGO_TARGET_DIR="$target/full" RUSTFLAGS="-C target-feature=+simd128" \
  cargo build --quiet --release --target wasm32-unknown-unknown)
cp "$target/full/$wasm" package/trisample.wasm
echo "npm: wasm modules: core $(wc -c <package/trisample-core.wasm) bytes, full $(wc -c <package/trisample.wasm) bytes (simd128)"
