#!/usr/bin/env bash
# The MSRV (rust-version in Cargo.toml): the library type-checks with that toolchain,
# without and with all features. Installs the toolchain if it is missing (idempotent;
# about 30 s the first time). Rust 1.93 is what fixed 1.31 declares; 1.92 fails on it.
set -euo pipefail
msrv=$(sed -n 's/^rust-version = "\(.*\)"/\1/p' Cargo.toml | head -1)
[ -n "$msrv" ] || { echo "msrv: no rust-version in Cargo.toml"; exit 1; }
rustup toolchain list | grep -q "^$msrv-" ||
  rustup toolchain install "$msrv" --profile minimal >/dev/null
cargo "+$msrv" check --quiet -p trisample --lib
cargo "+$msrv" check --quiet -p trisample --lib --all-features
echo "msrv: the library checks with Rust $msrv (no features, all features)"
