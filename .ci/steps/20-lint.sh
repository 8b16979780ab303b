#!/usr/bin/env bash
# Format, clippy and rustdoc over the workspace: the library and lab/ (the benches and
# the report, package trisample-lab).
set -euo pipefail
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --all-features -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --all-features
# The list of public items (tests/public_api.txt) is what rustdoc JSON says (nightly, from
# 06-setup-robust.sh): every API change shows in review.
python3 tools/public_api.py --check
python3 tools/check_docs.py
