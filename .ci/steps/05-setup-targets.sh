#!/usr/bin/env bash
# Install what the target checks (40-targets.sh) need: rustup targets and llvm-tools,
# QEMU for Arm and RISC-V, Chromium, and the cargo tools defmt-print and cargo-hack.
# Idempotent and quiet when everything is there; apt-get update only when a package is
# missing. Fresh machine: about 4 minutes (see docs/platforms.md).
set -euo pipefail

installed_targets=$(rustup target list --installed)
for t in thumbv6m-none-eabi thumbv7m-none-eabi thumbv7em-none-eabihf \
  riscv32imc-unknown-none-elf wasm32-unknown-unknown; do
  grep -qx "$t" <<<"$installed_targets" || rustup target add "$t" >/dev/null
done
rustup component list --installed | grep -q '^llvm-tools' ||
  rustup component add llvm-tools >/dev/null

missing=()
for pkg in qemu-system-arm qemu-system-misc chromium; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' ||
    missing+=("$pkg")
done
# apt (network and disk bound) runs in the background while cargo compiles the tools.
apt_pid=
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  (apt-get update -qq >/dev/null && apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null) &
  apt_pid=$!
fi

# Pinned versions (known to build with the machine's Rust 1.95); errors stay visible.
for spec in defmt-print@1.2.0 cargo-hack@0.6.46; do
  command -v "${spec%@*}" >/dev/null || cargo install --locked --quiet "$spec"
done
if [ -n "$apt_pid" ]; then
  wait "$apt_pid" || { echo "apt-get install ${missing[*]} failed"; exit 1; }
fi
