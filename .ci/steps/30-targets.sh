#!/usr/bin/env bash
# The library builds (release) for two Cortex-M cores, RISC-V and wasm, with no
# features and with all of them, and every feature combination type-checks on the host
# and on each target (cargo hack). The `std` feature is for hosts only: the bare-metal
# targets build every feature but it (wasm32-unknown-unknown has std and keeps it).
# Needs 05-setup-targets.sh.
set -euo pipefail
targets=(thumbv6m-none-eabi thumbv7em-none-eabihf riscv32imc-unknown-none-elf wasm32-unknown-unknown)
# The features other than std, comma-separated (from cargo metadata, so a new feature is
# picked up without editing this script).
no_std_features=$(cargo metadata --no-deps --format-version 1 |
  python3 -c 'import json,sys; p=[p for p in json.load(sys.stdin)["packages"] if p["name"]=="trisample"][0]; print(",".join(f for f in p["features"] if f not in ("default","std")))')
for t in "${targets[@]}"; do
  if [[ $t == wasm32-unknown-unknown ]]; then all=(--all-features); else all=(--features "$no_std_features"); fi
  cargo build --quiet --release --lib --target "$t"
  cargo build --quiet --release --lib --target "$t" "${all[@]}"
done
cargo hack --quiet --feature-powerset check --lib
for t in "${targets[@]}"; do
  if [[ $t == wasm32-unknown-unknown ]]; then skip=(); else skip=(--exclude-features std); fi
  cargo hack --quiet --feature-powerset check --lib --target "$t" "${skip[@]}"
done
echo "library builds: ${#targets[@]} targets x {no features, all features}, feature powerset checked"
