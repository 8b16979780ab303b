#!/usr/bin/env bash
# Regenerates platforms/gpu/generated/ (trisample.glsl, .hlsl, .metal and
# trisample_check.spv) from trisample.wgsl with naga, the version pinned in
# platforms/gpu/Cargo.lock. `--check`: fail (exit 1) if a committed file differs.
set -euo pipefail
cd "$(dirname "$0")"
export CARGO_TARGET_DIR="$PWD/target"
cargo run --quiet --release --locked -p trisample-gpu-check --bin generate -- "$@"
