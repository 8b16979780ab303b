#!/usr/bin/env bash
# The npm package as a user meets it: builds the two wasm modules into package/ (and
# the test-only golden-vector module of golden-wasm/), `npm pack`s it, installs the
# tarball into an empty project, runs the golden-vector, argument, Into, module-memory
# and contract tests there under node's test runner and type-checks a consumer with tsc.
#   bash platforms/npm/test.sh        (needs node >= 18, npm, the wasm32 target)
# Last line: the pass/fail summary.
set -euo pipefail
cd "$(dirname "$0")"
here=$PWD
root=$(cd ../.. && pwd)
bash build.sh
core=$(wc -c <package/trisample-core.wasm)
[ "$core" -lt 1024 ] || { echo "npm: FAIL the core module is $core bytes (limit 1 KiB)"; exit 1; }
# Test only, not packed: the golden-vector generator compiled to wasm32 (golden-wasm/),
# whose text golden.test.mjs compares with the file (every family, mesh and hashes too).
target=${NPM_WASM_TARGET_DIR:-$here/wasm/target}
(cd golden-wasm && CARGO_TARGET_DIR="$target/golden" RUSTFLAGS= \
  cargo build --quiet --release --target wasm32-unknown-unknown)
golden_wasm=$target/golden/wasm32-unknown-unknown/release/trisample_golden_wasm.wasm

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tarball=$(cd package && npm pack --silent --pack-destination "$work")
echo "npm: package $tarball, $(wc -c <"$work/$tarball") bytes packed"
mkdir "$work/user"
cd "$work/user"
npm init -y >/dev/null
# The consumer's only dependencies: the tarball, and the type checker for the .d.ts.
npm install --silent --no-audit --no-fund "$work/$tarball" typescript@5.6.3 >/dev/null
cp "$here/test/golden.test.mjs" "$here/test/arguments.test.mjs" "$here/test/contract.test.mjs" "$here/test/into.test.mjs" \
  "$here/test/memory.test.mjs" \
  "$here/test/consumer.mts" "$here/test/example.mjs" .
node example.mjs | sed 's/^/npm: example.mjs: /' || { echo "npm: FAIL docs/javascript.md's example"; exit 1; }
status=0
# The contract suite's cases are read in place (tests/contract/README.md); CONTRACT may
# name another file.
GOLDEN="$root/tests/golden/vectors.txt" GOLDEN_WASM="$golden_wasm" CONTRACT="${CONTRACT:-$root/tests/contract/cases.txt}" \
  node --test golden.test.mjs arguments.test.mjs contract.test.mjs into.test.mjs memory.test.mjs >node-test.log 2>&1 || status=1
grep -E '^# (tests|pass|fail|skipped) ' node-test.log | sed 's/^/npm: node --test: /'
grep -E '^ *# contract: ' node-test.log | sed 's/^ *# /npm: /' || true
[ $status = 0 ] || tail -40 node-test.log
npx tsc --noEmit --strict --target es2022 --module nodenext --moduleResolution nodenext consumer.mts || status=1
if [ $status = 0 ]; then
  echo "npm: PASS (packed, installed, golden vectors, argument checks and the contract suite under node --test, tsc --noEmit)"
else
  echo "npm: FAIL"
  exit 1
fi
