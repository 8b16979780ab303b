#!/usr/bin/env bash
# Fuzz smoke, deterministic: every cargo-fuzz target (fuzz/fuzz_targets) first replays
# its committed regression inputs (fuzz/regressions/<target>/, every past finding), then
# runs a fixed number of executions (-runs) from a fixed seed, starting from a fresh
# copy of those inputs. A count, not a wall-clock limit: the same inputs on every
# machine, however fast. Each target checks the documented contracts of
# tests/invariants/, so a finding is a failed assertion, not only a crash.
# Long, time-limited fuzzing is a separate command: fuzz/long.sh.
# FUZZ_RUNS_SCALE multiplies every count (default 1). Stable toolchain, RUSTC_BOOTSTRAP=1.
set -euo pipefail
cd fuzz
export RUSTC_BOOTSTRAP=1
scale=${FUZZ_RUNS_SCALE:-1}
# Executions per target: 5-20 s each on the 2-core CI machine, about 75 s in all.
declare -A runs=(
  [fixed_point]=1000000 [float]=1500000 [triangles]=1000000 [slices]=300000
  [generators]=20000 [pmj]=40000 [spherical]=150000 [mesh]=150000 [area]=200000
)
cargo fuzz build
for t in $(cargo fuzz list); do
  n=$(( ${runs[$t]:-20000} * scale ))
  corpus=$(mktemp -d)
  if [ -d "regressions/$t" ]; then
    # Replay each committed finding on its own (a failure names the file) ...
    for f in "regressions/$t"/*; do
      cargo fuzz run "$t" "$f" >/dev/null 2>&1 || {
        cargo fuzz run "$t" "$f" 2>&1 | tail -30
        echo "fuzz target $t: regression input $f fails"
        exit 1
      }
    done
    # ... and seed the fuzzing with them.
    cp "regressions/$t"/* "$corpus"/
  fi
  out=$(cargo fuzz run "$t" "$corpus" -- -runs="$n" -seed=1 2>&1) || {
    echo "$out" | tail -40
    echo "fuzz target $t failed (the input is in fuzz/artifacts/$t/; add it to fuzz/regressions/$t/ once fixed)"
    exit 1
  }
  rm -rf "$corpus"
  echo "fuzz $t: $(echo "$out" | grep -E '^#[0-9]+[[:space:]]+DONE' | tail -1)"
done
