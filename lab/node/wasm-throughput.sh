#!/usr/bin/env bash
# Builds the npm package's full wasm module (platforms/npm/wasm, with simd128 as
# platforms/npm/build.sh builds it) and times it in node against JS baselines:
# lab/node/wasm_throughput.mjs; the last table is issue 24's goals as ratios of the run.
# Needs node and the wasm32 target.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$PWD/target}/npm-wasm-simd
(cd platforms/npm/wasm && RUSTFLAGS="-C target-feature=+simd128" \
  cargo build --quiet --release --target wasm32-unknown-unknown)
node lab/node/wasm_throughput.mjs "$CARGO_TARGET_DIR/wasm32-unknown-unknown/release/trisample_npm_wasm.wasm"
