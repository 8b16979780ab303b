#!/usr/bin/env bash
# Miri over the integration tests sized for it (each shrinks under cfg(miri)) and the
# doc tests. Test targets that spawn the CLI are left out (Miri cannot spawn
# processes), and so are the unit tests (--lib) and the other integration tests until
# their loops get cfg(miri) sizes (docs/robustness.md, "Miri", states the time).
set -euo pipefail
targets=(properties bad_inputs basu_owen_exhaustive basu_owen_reference basu_owen_float
  basu_owen_inverse_points van_der_corput_cells)
# libm's x86 sqrt is inline assembly, which Miri cannot run: use its portable code.
args=(--features libm/force-soft-floats)
for t in "${targets[@]}"; do args+=(--test "$t"); done
cargo +nightly miri test --quiet "${args[@]}"
cargo +nightly miri test --quiet --features libm/force-soft-floats --doc
