#!/usr/bin/env bash
# Long, time-limited fuzzing of one target (not run by CI; CI's smoke is .ci/steps/70-fuzz.sh):
#   bash fuzz/long.sh <target> [seconds, default 600]
# Starts from the committed regressions plus fuzz/corpus/<target> (kept between runs,
# not committed) and prints libFuzzer's final statistics. A finding lands in
# fuzz/artifacts/<target>/: fix it, then copy it into fuzz/regressions/<target>/.
set -euo pipefail
cd "$(dirname "$0")"
export RUSTC_BOOTSTRAP=1
t=${1:?usage: bash fuzz/long.sh <target> [seconds]}
seconds=${2:-600}
mkdir -p "corpus/$t"
[ -d "regressions/$t" ] && cp -n "regressions/$t"/* "corpus/$t"/
cargo fuzz run "$t" "corpus/$t" -- -max_total_time="$seconds" -print_final_stats=1 2>&1 |
  grep -E '^(#[0-9]+[[:space:]]+DONE|stat::|==|SUMMARY|thread .* panicked)' || true
test -z "$(ls -A "artifacts/$t" 2>/dev/null)" || { echo "findings in fuzz/artifacts/$t"; exit 1; }
