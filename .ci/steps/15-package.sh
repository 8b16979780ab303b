#!/usr/bin/env bash
# The crate as crates.io would get it: `cargo package` (which also builds the packaged
# crate), then the packaged crate's own tests, run inside target/package/trisample-<ver>
# as a user of the .crate file would run them (no path dependencies, no workspace), and
# its docs.
# About 3 minutes on the shared 2-core VM (dependencies come from the shared target dir).
# --allow-dirty only when the tree has uncommitted changes (a local run before a commit).
set -euo pipefail
target=${CARGO_TARGET_DIR:-$PWD/target}
version=$(cargo metadata --format-version 1 --no-deps |
  python3 -c 'import json, sys; print(next(p["version"] for p in json.load(sys.stdin)["packages"] if p["name"] == "trisample"))')
dirty=()
[ -z "$(git status --porcelain 2>/dev/null)" ] || dirty=(--allow-dirty)
cargo package -p trisample --quiet "${dirty[@]}"
dir="$target/package/trisample-$version"
[ -f "$dir/Cargo.toml" ] || { echo "package: $dir is missing"; exit 1; }
for f in LICENSE-MIT LICENSE-APACHE CHANGELOG.md README.md tests/golden/vectors.txt; do
  [ -f "$dir/$f" ] || { echo "package: $f is not in the packaged crate"; exit 1; }
done
# The unpacked crate is its own workspace root; share the target directory so that the
# dependencies are not built again.
(cd "$dir" && CARGO_TARGET_DIR="$target" cargo test --quiet)
# Its documentation as docs.rs would build it (every feature, Cargo.toml's
# [package.metadata.docs.rs]), with no broken intra-doc link: the crate doc is the
# front page there, with no repository beside it (tools/check_docs.py checks that it
# has no relative links).
(cd "$dir" && RUSTDOCFLAGS="-D warnings" CARGO_TARGET_DIR="$target" \
  cargo doc --quiet --no-deps --all-features)
echo "package: trisample-$version packaged; its tests pass and its docs build in $dir"
