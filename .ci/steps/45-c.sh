#!/usr/bin/env bash
# The C library (platforms/c, docs/c.md): the committed header is what the pinned
# cbindgen generates, then bash platforms/c/test.sh builds the library for the host,
# thumbv6m, thumbv7em-eabihf and riscv32imc and runs the C programs on the host and
# under QEMU on mps2-an386 and mps2-an385 (golden vectors, API contracts, the docs
# example, sizes).
# Needs 05-setup-targets.sh. About 2.5 minutes from a clean platforms/c (mostly the four
# release builds of the library); a few seconds when they are current.
set -euo pipefail
bash platforms/c/build.sh --check
bash platforms/c/test.sh
