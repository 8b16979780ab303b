#!/usr/bin/env bash
# The report (lab/examples/report, package trisample-lab) in its quick form (about 30 s
# after a release build of the example), then a check that every output it links from
# index.html exists and the summary is not empty.
set -euo pipefail
cargo run --release -p trisample-lab --example report -- --quick > /dev/null
out="${CARGO_TARGET_DIR:-target}/report"
for f in summary.md report.md tables.csv index.html discrepancy.svg \
         convergence_smooth.svg convergence_edge.svg convergence_light.svg convergence_shadowed.svg \
         render_large_reference.png render_small_reference.png; do
  [ -s "$out/$f" ] || { echo "report: missing $out/$f"; exit 1; }
done
missing=0
for f in $(grep -o 'src="[^"]*"' "$out/index.html" | sed 's/src="//; s/"$//'); do
  [ -s "$out/$f" ] || { echo "report: index.html links to missing $f"; missing=1; }
done
[ "$missing" = 0 ]
grep -q '^| large | 16 |' "$out/summary.md" || { echo "report: no render row in summary.md"; exit 1; }
echo "report: $(grep -o 'src="' "$out/index.html" | wc -l) linked outputs present"
