#!/usr/bin/env bash
# Serves platforms/ on 127.0.0.1 (the page imports the npm package from
# platforms/npm/package, whose wasm modules this builds first), loads web/index.html in
# headless Chromium with fixed settings in the URL query and checks what the DOM shows
# against the golden vectors and the stratification claim of Pharr's post.
set -euo pipefail
cd "$(dirname "$0")"
bash ../npm/build.sh
golden=../../tests/golden/vectors.txt
cd ..
profile=$(mktemp -d)
port=$((20000 + RANDOM % 20000))
python3 -m http.server "$port" --bind 127.0.0.1 >/dev/null 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null; rm -rf "$profile"' EXIT
for _ in $(seq 50); do
  python3 -c "import socket; socket.create_connection(('127.0.0.1', $port), 1)" 2>/dev/null && break
  sleep 0.1
done
passed=0
failed=0

page() { # query -> DOM
  timeout 60 chromium --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --disable-quic \
    --user-data-dir="$profile" --virtual-time-budget=5000 --dump-dom \
    "http://127.0.0.1:$port/web/index.html?$1" 2>/dev/null
}

output() { # dom id -> text of <output id=id>
  sed -n "s:.*<output id=\"$2\">\([^<]*\)</output>.*:\1:p" <<<"$1"
}

golden_point() { # sample hex -> "b0 b1 b2" from the golden file
  sed -n "s/^basu_owen::sample \[$1\] -> \[\(.*\)\]$/\1/p" "web/$golden" | tr -d ,
}

expect() { # label got want
  if [[ $2 == "$3" ]]; then
    echo "ok   $1: $2"
    passed=$((passed + 1))
  else
    echo "FAIL $1: page shows '$2', expected '$3'"
    failed=$((failed + 1))
  fi
}

# 4^4 base-4 van der Corput points: one in each of the 256 level-4 cells (the seed's
# claim); the first sample is 0.
dom=$(page "generator=vdc4&n=256&k=4&seed=0")
expect "vdc4 N=256 k=4 cell check" "$(output "$dom" cells)" "256 of 256"
expect "vdc4 first point" "$(output "$dom" first)" "$(golden_point 00000000)"
# Three panels (Basu–Owen, square root, low distortion) of 256 points each.
expect "vdc4 circles drawn" "$(grep -o '<circle' <<<"$dom" | wc -l)" 768
# The 2-D maps on Sobol' points: a count is shown (no one-per-cell guarantee there).
expect "square-root panel counted" "$(output "$dom" cells-square-root | sed 's/^[0-9]* of/N of/')" "N of 256"
expect "low-distortion panel counted" "$(output "$dom" cells-low-distortion | sed 's/^[0-9]* of/N of/')" "N of 256"

# Pcg32(42, 54): its first output is 0xa15c02b7 (published), whose point is golden.
dom=$(page "generator=random&n=16&k=2&seed=42")
expect "random seed 42 first point" "$(output "$dom" first)" "$(golden_point a15c02b7)"
expect "random status" "$(output "$dom" status)" "ready: random, N = 16, k = 2, seed = 42"

# A base-4 Owen scramble keeps the stratification.
dom=$(page "generator=owen4&n=1024&k=5&seed=7")
expect "owen4 N=1024 k=5 cell check" "$(output "$dom" cells)" "1024 of 1024"

# pmj02bn for the 2-D maps, its CP-rotated base-4 counterpart for Basu–Owen (a
# Cranley–Patterson rotation of a full base-4 block keeps one point per cell only up to
# the cells it shifts across, so only the page's readiness is checked here).
dom=$(page "generator=pmj02bn&n=64&k=3&seed=5")
expect "pmj02bn status" "$(output "$dom" status)" "ready: pmj02bn, N = 64, k = 3, seed = 5"

echo "web page: $passed passed, $failed failed"
[[ $failed == 0 ]]
