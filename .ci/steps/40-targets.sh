#!/usr/bin/env bash
# Proof on real targets: firmware under QEMU (Cortex-M text and defmt, RISC-V) and the
# web page (on the npm package) in headless Chromium, each compared with
# tests/golden/vectors.txt; then the Cortex-M size table. Fails on any difference. (The
# wasm modules' golden check is the npm package's, 47-npm.sh.)
# About 6 minutes on a fresh 2-core machine (mostly compiling). Needs 05-setup-targets.sh.
set -euo pipefail
bash platforms/firmware.sh
bash platforms/web/test.sh
bash platforms/size-report.sh
