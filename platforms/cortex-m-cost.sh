#!/usr/bin/env bash
# Executed instructions per call of the spherical sampler on Cortex-M (QEMU, -icount):
#   bash platforms/cortex-m-cost.sh
# Builds platforms/cortex-m's `cost` binary for thumbv7em-none-eabihf (mps2-an386,
# Cortex-M4F) and thumbv6m-none-eabi (microbit, Cortex-M0) and prints a markdown table.
# With -icount shift=0 QEMU's virtual clock advances 1 ns per executed instruction and
# SysTick runs from the 25 MHz (mps2) / 16 MHz (microbit) system clock, so one tick is
# 40 / 62.5 instructions; the empty loop's ticks are subtracted. QEMU does not model
# cycles: these are instruction counts, not timings. Needs .ci/steps/05-setup-targets.sh.
set -euo pipefail
cd "$(dirname "$0")"
export CARGO_TARGET_DIR="$PWD/target"
run() { # target machine instructions-per-tick
  (cd cortex-m && cargo build --quiet --release --target "$1" --bin cost)
  timeout 300 qemu-system-arm -machine "$2" -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -bios none -icount shift=0 \
    -kernel "$CARGO_TARGET_DIR/$1/release/cost" 2>/dev/null |
    awk -v per="$3" -v t="$1" '$1 == "empty" { e = $3; next }
      { printf "| %s | `%s` | %.0f |\n", t, $1, ($3 - e) * per / $2 }'
}
echo "| target | function | instructions per call |"
echo "|---|---|---:|"
run thumbv7em-none-eabihf mps2-an386 40
run thumbv6m-none-eabi microbit 62.5
