#!/usr/bin/env bash
# Tests the C library: builds it (bash build.sh --all), then compiles five C99 programs
# with gcc -std=c99 -Wall -Wextra -Werror -pedantic and runs them on the host, and again
# with arm-none-eabi-gcc + newlib semihosting under QEMU: against the
# thumbv7em-none-eabihf library on mps2-an386 (Cortex-M4F, hard float), and against the
# thumbv6m-none-eabi library on mps2-an385 (Cortex-M3 running v6-M code, soft float):
#   test/golden.c    the golden vectors, compared byte for byte with tests/golden/vectors.txt
#                    (every family but mesh::, which the C API does not bind yet)
#   test/api.c       the contracts (NULL, alignment, length, overlap, codes) and each family
#   test/order.c     the order of the checks (NULL, alignment, length, overlap, values) in
#                    every function that takes a pointer and returns a status
#   docs/c.md        its example, compared with the output printed below it there
#   test/minimal.c   the three fixed Basu–Owen functions only (for the size report)
# Then reports the code size the C API adds to the Cortex-M4 firmware. The last line is
# the pass/fail summary. Needs .ci/steps/05-setup-targets.sh (rustup targets, cbindgen,
# qemu-system-arm, gcc-arm-none-eabi, libnewlib-arm-none-eabi).
set -euo pipefail
cd "$(dirname "$0")"
start=$SECONDS
root=../..
docs=$root/docs/c.md
out=target/c-test
rm -rf "$out"
mkdir -p "$out"
# The golden vectors of every family the C API binds: all but `mesh::` (not bound yet).
golden=$out/golden-c.txt
grep -v '^mesh::' "$root/tests/golden/vectors.txt" >"$golden"
passed=0
failed=0

ok() {
  echo "ok   $1"
  passed=$((passed + 1))
}
fail() {
  echo "FAIL $1"
  failed=$((failed + 1))
}

bash build.sh --all >"$out/build.log" 2>&1 || {
  cat "$out/build.log"
  echo "c: build failed"
  exit 1
}
host_lib=$(tail -1 "$out/build.log")

# The example: the first ```c block after the marker, and the ```text block after it.
awk '/<!-- example:/ {m = 1} m && /^```c$/ {c = 1; next} c && /^```$/ {exit} c' \
  "$docs" >"$out/example.c"
awk '/<!-- example:/ {m = 1} m && /^```text$/ {t = 1; next} t && /^```$/ {exit} t' \
  "$docs" >"$out/example.expected"
[[ -s $out/example.c ]] || fail "docs/c.md has no example block"

cflags=(-std=c99 -Wall -Wextra -Werror -pedantic -Iinclude)
arm_flags=(-mthumb -Os --specs=rdimon.specs -ffunction-sections -fdata-sections
  -Wl,--gc-sections -Wl,--no-warn-execstack -Wl,--section-start=.vectors=0
  -Wl,-u,mps2_vectors)
# Per board: the library and the matching core and float ABI.
an386_lib=lib/thumbv7em-none-eabihf/libtrisample.a
an386_flags=(-mcpu=cortex-m4 -mfloat-abi=hard -mfpu=fpv4-sp-d16)
an385_lib=lib/thumbv6m-none-eabi/libtrisample.a
an385_flags=(-mcpu=cortex-m0 -mfloat-abi=soft)

qemu() { # board elf -> stdout; the exit status is the program's (semihosting exit)
  timeout 120 qemu-system-arm -machine "mps2-$1" -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -kernel "$2" 2>"$out/qemu.err"
}

compare() { # label status output expected
  local label=$1 status=$2 file=$3 expected=$4
  if [[ $status == 0 ]] && cmp -s "$file" "$expected"; then
    ok "$label ($(wc -l <"$file") lines identical)"
  else
    fail "$label: exit status $status; first difference:"
    diff "$expected" "$file" | head -5 || true
  fi
}

run_all() { # where: host, an386 or an385
  local where=$1 name src status lib flags
  for name in golden api order example minimal; do
    case $name in
    example) src=$out/example.c ;;
    *) src=test/$name.c ;;
    esac
    status=0
    if [[ $where == host ]]; then
      gcc "${cflags[@]}" -O2 "$src" "$host_lib" -lm -o "$out/$name-host" || {
        fail "$name: host build"
        continue
      }
      "$out/$name-host" >"$out/$name-host.txt" || status=$?
    else
      lib=${where}_lib
      flags=${where}_flags[@]
      arm-none-eabi-gcc "${cflags[@]}" "${arm_flags[@]}" "${!flags}" "$src" \
        test/mps2_start.c "${!lib}" -lm -Wl,-Map="$out/$name-$where.map" \
        -o "$out/$name-$where.elf" || {
        fail "$name: arm-none-eabi-gcc build for $where"
        continue
      }
      qemu "$where" "$out/$name-$where.elf" >"$out/$name-$where.txt" || status=$?
    fi
    case $name in
    golden) compare "golden vectors through the C API, $where" "$status" \
      "$out/$name-$where.txt" "$golden" ;;
    example) compare "docs/c.md example, $where" "$status" "$out/$name-$where.txt" \
      "$out/example.expected" ;;
    minimal) compare "three fixed Basu–Owen functions, $where" "$status" \
      "$out/$name-$where.txt" <(echo "minimal: ok") ;;
    api | order)
      if [[ $status == 0 ]]; then
        ok "$where: $(tail -1 "$out/$name-$where.txt")"
      else
        fail "$where: $name checks (exit status $status):"
        grep -v "^$name:" "$out/$name-$where.txt" | head -10 || true
      fi
      ;;
    esac
  done
}

# The header is also valid C++ (cpp_compat: extern "C" guards).
if command -v g++ >/dev/null; then
  if echo '#include "trisample.h"' | g++ -std=c++11 -Wall -Wextra -Werror -fsyntax-only \
    -x c++ -Iinclude -; then
    ok "trisample.h compiles as C++11"
  else
    fail "trisample.h does not compile as C++11"
  fi
fi

run_all host
run_all an386
run_all an385

# The three must agree with each other too, and a changed bit must be caught.
if cmp -s "$out/golden-host.txt" "$out/golden-an386.txt" &&
  cmp -s "$out/golden-host.txt" "$out/golden-an385.txt"; then
  ok "host, Cortex-M4F and Cortex-M3 (v6-M) golden output identical"
else
  fail "host, Cortex-M4F and Cortex-M3 (v6-M) golden output differ"
fi
sed '1s/5555555[56]\]$/55555554]/' "$out/golden-an386.txt" >"$out/tampered"
if cmp -s "$out/tampered" "$golden"; then
  fail "the comparison did not notice a changed bit"
fi

# What the C API adds to the firmware: the bytes of the input sections linked from
# libtrisample.a (the library with the compiler builtins it pulls in), from the map.
lib_bytes() { # map -> "text rodata data bss"
  awk -v lib="libtrisample.a(" '
    function hex(s, i, n) {
      n = 0
      for (i = 3; i <= length(s); i++) n = n * 16 + index("0123456789abcdef", substr(s, i, 1)) - 1
      return n
    }
    /^Linker script and memory map/ {mapped = 1}
    !mapped {next}
    /^ \.[^ ]+$/ {sect = $1; next}
    /^ \.[^ ]+ +0x/ {sect = $1; $1 = ""; $0 = $0}
    $1 ~ /^0x/ && $2 ~ /^0x/ && index($3, lib) {
      size = hex($2)
      if (sect ~ /^\.text/) t += size
      else if (sect ~ /^\.(rodata|ARM)/) r += size
      else if (sect ~ /^\.data/) d += size
      else if (sect ~ /^\.bss/) b += size
    }
    END {printf "%d %d %d %d\n", t, r, d, b}' "$1"
}
if [[ -f $out/golden-an386.elf && -f $out/minimal-an386.elf ]]; then
  echo "sizes (mps2-an386, Cortex-M4F, arm-none-eabi-gcc -Os, --gc-sections; bytes):"
  for name in minimal example golden api; do
    read -r t r d b < <(lib_bytes "$out/$name-an386.map")
    read -r _ _ _ total _ < <(arm-none-eabi-size "$out/$name-an386.elf" | tail -1)
    printf '  %-8s firmware %6d (text+data+bss); from libtrisample.a: text %d, rodata %d, data %d, bss %d\n' \
      "$name" "$total" "$t" "$r" "$d" "$b"
  done
fi

# Which library functions call into core's panic machinery (the panic handler spins on
# bare metal; docs/c.md, "Panics"). Informational: listed, not failed.
panics=$(mkdir -p "$out/objs" && cd "$out/objs" && arm-none-eabi-ar x "../../../$an386_lib" &&
  arm-none-eabi-objdump -dr -C trisample_c-*.o | awk '
    /^[0-9a-f]+ <.*>:$/ {fn = substr($0, index($0, "<") + 1); sub(/>:$/, "", fn)}
    /R_ARM_THM_(CALL|JUMP24).*core::panicking/ && fn !~ /^core::/ {print fn}' | sort -u)
echo "panic call sites in the thumbv7em library: ${panics:-none}"

echo "c: $passed passed, $failed failed ($((SECONDS - start)) s)"
[[ $failed == 0 ]]
