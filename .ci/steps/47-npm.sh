#!/usr/bin/env bash
# The npm package (platforms/npm): lint its wasm crate, then pack it, install it into an
# empty project and test it there (golden vectors under node --test, tsc on a consumer,
# the docs' example). Needs node and npm (on the machine) and the wasm32 target
# (05-setup-targets.sh); npm fetches typescript for the consumer project.
set -euo pipefail
(cd platforms/npm/wasm &&
  cargo fmt -- --check &&
  cargo clippy --quiet --release --target wasm32-unknown-unknown -- -D warnings &&
  cargo clippy --quiet --release --target wasm32-unknown-unknown --no-default-features -- -D warnings &&
  # The full module's SIMD kernel (src/simd.rs) compiles only with simd128, as build.sh
  # builds it; its own target dir keeps the flag from rebuilding the others.
  CARGO_TARGET_DIR=target/simd RUSTFLAGS="-C target-feature=+simd128" \
    cargo clippy --quiet --release --target wasm32-unknown-unknown -- -D warnings)
bash platforms/npm/test.sh
