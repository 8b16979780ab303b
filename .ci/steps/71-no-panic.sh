#!/usr/bin/env bash
# The no-panic proof: platforms/no-panic calls every public function on opaque inputs
# in a bare-metal (thumbv6m-none-eabi) release build whose panic handler calls an
# undefined symbol, so the link fails if any panic path is reachable. Then a self-test:
# with one deliberate unwrap the same build must fail, on that symbol.
set -euo pipefail
cd platforms/no-panic
cargo build --release --quiet
echo "no-panic: linked, no reachable panic path"
# Firmware builds for size (the C library, the Cortex-M demo): opt-level "s" removes
# fewer bounds checks, so prove it there too (its own target dir keeps both builds).
CARGO_PROFILE_RELEASE_OPT_LEVEL=s CARGO_TARGET_DIR=target/opt-s cargo build --release --quiet
echo "no-panic: linked at opt-level s too"
if log=$(cargo build --release --quiet --features deliberate-panic 2>&1); then
  echo "no-panic self-test: a deliberate panic linked, so the check proves nothing"
  exit 1
fi
grep -q "undefined symbol: trisample_panic_is_reachable" <<<"$log" || {
  echo "$log" | tail -20
  echo "no-panic self-test: the build failed for another reason"
  exit 1
}
echo "no-panic self-test: a deliberate panic fails the link, as it must"
