#!/usr/bin/env bash
# The report (the binary lab/src/bin/report, package trisample-lab) in its quick form
# (about 30 s after a release build of the binary), then a check that every output it links from
# index.html exists and the summary is not empty.
set -euo pipefail
cargo run --release -p trisample-lab --bin report -- --quick > /dev/null
out="${CARGO_TARGET_DIR:-target}/report"
for f in summary.md report.md tables.csv index.html discrepancy.svg \
         convergence_smooth.svg convergence_edge.svg convergence_light.svg convergence_shadowed.svg \
         render_large_reference.png render_small_reference.png \
         seed_conditions.csv seed_conditions.md geometry_map.csv geometry_law.csv geometry_map.svg \
         seed_large_reference.png seed_small_pbrt-style_mis-on_hybrid_error.png; do
  [ -s "$out/$f" ] || { echo "report: missing $out/$f"; exit 1; }
done
missing=0
for f in $(grep -o 'src="[^"]*"' "$out/index.html" | sed 's/src="//; s/"$//'); do
  [ -s "$out/$f" ] || { echo "report: index.html links to missing $f"; missing=1; }
done
[ "$missing" = 0 ]
grep -q '^| large | 16 |' "$out/summary.md" || { echo "report: no render row in summary.md"; exit 1; }
# The issue's CSV contracts: exact headers, and every baseline (with the hybrid rows).
[ "$(head -1 "$out/seed_conditions.csv")" = "light,spp,baseline,mis,region,ratio,ratio_stderr" ] || { echo "report: seed_conditions.csv header"; exit 1; }
[ "$(head -1 "$out/geometry_map.csv")" = "baseline,n,r_over_h,d_over_r,ratio" ] || { echo "report: geometry_map.csv header"; exit 1; }
for b in pbrt-style fresh pbrt-style+hybrid fresh+hybrid; do
  grep -q "^large,16,$b,on,image," "$out/seed_conditions.csv" || { echo "report: no $b row in seed_conditions.csv"; exit 1; }
done
if grep -Eq ',(NaN|inf)' "$out/seed_conditions.csv"; then echo "report: non-finite ratio in seed_conditions.csv"; exit 1; fi
# Issue 23's CSV: its header, every row (2 lights x 3 spp x 2 baselines x 2 MIS x 7
# methods x 4 regions), pbrt-v4's rows exactly 1 (the ratio's denominator), finite.
ls="$out/light_sampling.csv"
[ -s "$out/light_sampling.svg" ] || { echo "report: missing light_sampling.svg"; exit 1; }
[ "$(head -1 "$ls")" = "light,spp,baseline,mis,method,region,mse,mse_stderr,ratio,ratio_stderr" ] || { echo "report: light_sampling.csv header"; exit 1; }
[ "$(tail -n +2 "$ls" | wc -l)" = 672 ] || { echo "report: light_sampling.csv has $(tail -n +2 "$ls" | wc -l) rows, not 672"; exit 1; }
for m in area-square-root area-basu-owen spherical-arvo spherical-basu-owen pbrt-v4 pbrt-v4-basu-owen hybrid; do
  [ "$(grep -c ",$m," "$ls")" = 96 ] || { echo "report: light_sampling.csv: not 96 rows of $m"; exit 1; }
done
awk -F, 'NR > 1 && $5 == "pbrt-v4" && ($9 != "1.0000" || $10 != "0.0000") { print "report: pbrt-v4 row not 1: " $0; bad = 1 } END { exit bad }' "$ls"
if grep -Eiq ',(nan|inf)' "$ls"; then echo "report: non-finite value in light_sampling.csv"; exit 1; fi
grep -q '<table' "$out/index.html" || { echo "report: index.html has no HTML table"; exit 1; }
echo "report: $(grep -o 'src="' "$out/index.html" | wc -l) linked outputs present"
