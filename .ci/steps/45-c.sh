#!/usr/bin/env bash
# The C library (platforms/c, docs/c.md): its crate formatted and clippy-clean (it holds
# the FFI glue's unsafe code), the committed header what the pinned cbindgen generates,
# then bash platforms/c/test.sh: builds the library for the host, thumbv6m,
# thumbv7em-eabihf and riscv32imc and runs the C programs on the host and under QEMU on
# mps2-an386 and mps2-an385 (golden vectors, API contracts, the docs example, sizes).
# Needs 05-setup-targets.sh. From a clean platforms/c: 2 to 5 minutes on the shared
# 2-core machine (mostly the four release builds); seconds when they are current.
set -euo pipefail
(
  cd platforms/c
  export CARGO_TARGET_DIR="$PWD/target"
  cargo fmt -- --check
  cargo clippy --quiet --release -- -D warnings
)
bash platforms/c/build.sh --check
bash platforms/c/test.sh
