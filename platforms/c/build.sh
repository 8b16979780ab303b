#!/usr/bin/env bash
# Builds the C library of trisample: the static library libtrisample.a for the host,
# copied to platforms/c/lib/<target>/, beside the committed header include/trisample.h.
# Prints the host library's path as its last line.
#
#   bash platforms/c/build.sh            host library (needs only cargo)
#   bash platforms/c/build.sh --all      also thumbv6m-none-eabi, thumbv7em-none-eabihf
#                                        and riscv32imc-unknown-none-elf
#   bash platforms/c/build.sh --header   regenerate include/trisample.h with cbindgen
#   bash platforms/c/build.sh --check    only check that the committed header is current
#
# The header is generated from the Rust sources by cbindgen 0.29.0 and committed, so a
# user builds without cbindgen; only --header and --check need it (installed by
# .ci/steps/05-setup-targets.sh: `cargo install --locked cbindgen@0.29.0`). --all needs
# the rustup targets.
set -euo pipefail
cd "$(dirname "$0")"
here=$PWD
export CARGO_TARGET_DIR="$here/target"
cbindgen_version=0.29.0
embedded=(thumbv6m-none-eabi thumbv7em-none-eabihf riscv32imc-unknown-none-elf)

mode=${1:-}
case $mode in "" | --all | --header | --check) ;; *)
  echo "usage: build.sh [--all | --header | --check]" >&2
  exit 2
  ;;
esac

if [[ $mode == --header || $mode == --check ]]; then
  have=$(cbindgen --version 2>/dev/null || true)
  if [[ $have != "cbindgen $cbindgen_version" ]]; then
    echo "build.sh: needs cbindgen $cbindgen_version (found: ${have:-none});" \
      "run: cargo install --locked cbindgen@$cbindgen_version" >&2
    exit 1
  fi

  # cbindgen writes array parameters as pointers to arrays (`uint32_t (*out)[3]`); the
  # header declares them as C arrays (`uint32_t out[3]`), the same pointer in the ABI,
  # so that callers pass an array as they would to any C function.
  header() {
    cbindgen --quiet --config cbindgen.toml --crate trisample-c --output "$1" 2>/dev/null
    sed -E -i 's/\(\*([A-Za-z_][A-Za-z0-9_]*)\)((\[[0-9]+\])+)/\1\2/g' "$1"
  }

  tmp=$(mktemp)
  trap 'rm -f "$tmp"' EXIT
  header "$tmp"
  if [[ $mode == --check ]]; then
    if cmp -s "$tmp" include/trisample.h; then
      echo "ok   include/trisample.h is current (cbindgen $cbindgen_version)"
      exit 0
    fi
    echo "FAIL include/trisample.h is not what cbindgen generates; run bash platforms/c/build.sh --header. Difference:"
    diff include/trisample.h "$tmp" | head -20 || true
    exit 1
  fi
  cmp -s "$tmp" include/trisample.h || cp "$tmp" include/trisample.h
  echo "wrote include/trisample.h (cbindgen $cbindgen_version)"
  exit 0
fi

build() { # target (empty: host) -> copies the library to lib/<name>/libtrisample.a
  local target=$1 name=${1:-host} dir
  if [[ -n $target ]]; then
    cargo build --quiet --release --target "$target"
    dir=$CARGO_TARGET_DIR/$target/release
  else
    cargo build --quiet --release
    dir=$CARGO_TARGET_DIR/release
  fi
  mkdir -p "lib/$name"
  cp "$dir/libtrisample_c.a" "lib/$name/libtrisample.a"
}

if [[ $mode == --all ]]; then
  for t in "${embedded[@]}"; do
    build "$t"
    echo "built lib/$t/libtrisample.a"
  done
fi
build ""
echo "$here/lib/host/libtrisample.a"
