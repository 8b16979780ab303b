#!/usr/bin/env bash
# The README's test command, after the contract table's own check: every expected value
# of tests/contract/cases.txt recomputed from independent references (exact rationals,
# the seed's loop), so that every surface's runner tests against a verified table.
set -euo pipefail
python3 tests/contract/check_cases.py
cargo test
# The usage examples (`cargo test` has built them): each run, its output checked against independent values.
python3 tools/check_examples.py
