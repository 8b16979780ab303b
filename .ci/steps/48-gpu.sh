#!/usr/bin/env bash
# The GPU library (platforms/gpu, docs/gpu.md): its two crates formatted and
# clippy-clean, the committed translations what naga generates (generate.sh --check),
# then the checks through wgpu on lavapipe: every function of trisample.wgsl against the
# crate on the golden vectors and on 2^24 inputs each, the shipped GLSL and SPIR-V run
# and validated, the contract suite's GPU cases, and the renderer example. No adapter
# is a failure, not a skip. Needs 07-setup-gpu.sh. Cold (wgpu and naga built):
# about 8 minutes on the shared 2-core machine (measured while other builds ran); 61 s warm.
set -euo pipefail
bash .ci/steps/07-setup-gpu.sh
cd platforms/gpu
export CARGO_TARGET_DIR="$PWD/target"
cargo fmt -p trisample-gpu -p trisample-gpu-check -- --check
cargo clippy --quiet --release --locked --workspace --all-targets -- -D warnings
bash generate.sh --check
cargo test --release --locked --workspace -- --nocapture
cargo run --quiet --release --locked -p trisample-gpu-check --example light_samples -- 16384 16
