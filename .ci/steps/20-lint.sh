#!/usr/bin/env bash
# Format, clippy and rustdoc over the workspace: the library and lab/ (the benches and
# the report, package trisample-lab).
set -euo pipefail
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --all-features -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --all-features
python3 tools/check_docs.py
