#!/usr/bin/env bash
# The Python package (platforms/python): rustfmt and clippy on its crate, the abi3 wheel
# built with maturin (from PyPI, in a venv of its own), installed into a fresh venv with
# pytest and numpy from PyPI, and its tests run there (the golden vectors, the contract
# suite, Mesh.sample against the CLI, the stubs and the docstrings' examples). trimesh
# and Open3D are not needed. Measured on the 2-core VM: 50 s with warm build caches; in
# a fresh clone (everything cold, the CLI included) 2 min 26 s of CPU, 7 min 44 s of
# wall time with the machine at load 8 (other builds).
set -euo pipefail
repo=$(pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd platforms/python &&
  cargo fmt -- --check &&
  cargo clippy --quiet --release -- -D warnings)
python3 -m venv "$work/build"
"$work/build/bin/pip" install --quiet --disable-pip-version-check "maturin>=1.5,<2"
(cd platforms/python &&
  "$work/build/bin/maturin" build --release --quiet --out "$work/dist")
wheel=$(ls "$work"/dist/trisample-*-cp39-abi3-*.whl)
python3 -m venv "$work/test"
"$work/test/bin/pip" install --quiet --disable-pip-version-check "$wheel" pytest numpy
# The CLI the mesh tests compare with (10-test.sh's cargo test built it already): the
# `trisample` binary of cli/, or the `sample` example of the older examples/sample/.
if cargo build --quiet -p trisample-cli --bin trisample 2>/dev/null; then
  export TRISAMPLE_CLI="$repo/target/debug/trisample"
else
  cargo build --quiet -p trisample-cli --example sample
  export TRISAMPLE_CLI="$repo/target/debug/examples/sample"
fi
# From outside the source tree, so that the installed package is the one imported.
cd "$work"
"$work/test/bin/python" -m pytest -q -p no:cacheprovider "$repo/platforms/python/tests"
