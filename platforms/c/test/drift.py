#!/usr/bin/env python3
"""The C glue's drift test: the per-mapping functions of trisample.h against the Rust side.

The C library writes out one set of functions per mapping (cbindgen cannot see through
the macros that generate the Rust ones), so a mapping or a family function added in Rust
can be missed in C, and a C function can outlive its Rust counterpart. This test derives
the expected C names from the Rust side and compares them with the header:

- the mappings: the `mapping!` table of src/triangle/mapping.rs (every `Mapping`
  implementor; a hand-written `impl Mapping for` is an error here, so that none is
  missed). `BasuOwen: u32 => ..., basu_owen::sample_64, ...` gives the family
  `basu_owen` and the mapping's C name `basu_owen` + the part of the sample function's
  name after `sample` (`basu_owen_64` for `BasuOwen64`);
- per mapping, its `Mapping` methods: `trisample_<family>_<sample fn>`,
  `_<invert fn>`, `_<sample fn>_slice` and `_<invert fn>_slice` (every mapping has the
  trait's slice methods);
- per family, every public free function of `trisample::<family>` in
  tests/public_api.txt (`fn <path> <file>` lines): `sample_f32`, `invert_f32`, ...
  as `trisample_<family>_<name>`;
- per world type whose `sample` / `invert` are generic over `Mapping` (`Triangle`,
  `FixedTriangle`, from tests/public_api.txt): `trisample_<type>_sample_<mapping>` and
  `trisample_<type>_invert_<mapping>` for every mapping.

The C side is every `trisample_<family>_*` and `trisample_<world type>_{sample,invert}_*`
function declared in the header. Functions on one side only are failures, named one per
line, unless listed below with the reason. Exit status 0 when they agree, 1 on drift,
2 when an input cannot be parsed.

usage: drift.py [--root DIR] [--header FILE] [--public-api FILE] [--mapping FILE]
"""

import argparse
import re
import sys
from pathlib import Path

# Rust functions the C API does not bind (on purpose or not yet), with the reason.
RUST_ONLY = {
    # Every family's density is the constant 2; C has trisample_triangle_pdf and
    # trisample_fixed_triangle_pdf.
    "trisample_basu_owen_pdf": "constant density (trisample_triangle_pdf)",
    "trisample_square_root_pdf": "constant density (trisample_triangle_pdf)",
    "trisample_low_distortion_pdf": "constant density (trisample_triangle_pdf)",
    "trisample_basu_owen_sample_slice_soa": "structure-of-arrays output, Rust only",
    "trisample_basu_owen_invert_64_f64": "new in 0.2, not bound in C yet",
    "trisample_fixed_triangle_sample_basu_owen_64": "64-bit samples, not bound in C yet",
    "trisample_fixed_triangle_invert_basu_owen_64": "64-bit samples, not bound in C yet",
}

# C functions with no Rust function of the same name, with the reason.
C_ONLY = {
    "trisample_basu_owen_invert_checked": "status-returning form of the fixed-signature invert",
    "trisample_triangle_sample_basu_owen_slice": "batch form of Triangle::sample::<BasuOwen>",
    "trisample_fixed_triangle_sample_basu_owen_slice": "batch form of FixedTriangle::sample::<BasuOwen>",
}

# World types: the public_api.txt path and the C prefix.
WORLD_TYPES = {"Triangle": "triangle", "FixedTriangle": "fixed_triangle"}


def fail_input(msg):
    print(f"drift: {msg}", file=sys.stderr)
    sys.exit(2)


def snake(name):
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", name).lower()


def rust_mappings(text):
    """[(type, family, sample fn, invert fn)] from the `mapping!` table."""
    body = re.search(r"^mapping!\s*\{(.*?)^\}", text, re.S | re.M)
    if not body:
        fail_input("no `mapping! { ... }` table in the mapping file")
    rows = []
    for line in body.group(1).splitlines():
        line = line.split("//")[0].strip()
        if not line:
            continue
        m = re.fullmatch(
            r"(\w+)\s*:\s*[^=]+=>\s*\w+\s*,\s*(\w+)::(\w+)\s*,\s*(\w+)::(\w+)"
            r"(?:\s*,\s*[\w:]+)?\s*;",
            line,
        )
        if not m:
            fail_input(f"cannot parse the mapping! row `{line}`")
        ty, fam, f, fam_inv, inv = m.groups()
        if fam != fam_inv or not f.startswith("sample") or not inv.startswith("invert"):
            fail_input(f"mapping {ty}: expected <family>::sample* and <family>::invert*")
        rows.append((ty, fam, f, inv))
    # Implementors outside the table would be missed: refuse them.
    by_hand = re.findall(r"^\s*impl\s+Mapping\s+for\s+(\w+)", text, re.M)
    if by_hand:
        fail_input(f"`impl Mapping for {by_hand[0]}` outside the mapping! table")
    if not rows:
        fail_input("the mapping! table is empty")
    return rows


def public_fns(text):
    """The paths of every `fn` line of public_api.txt."""
    fns = set()
    for line in text.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[0] == "fn":
            fns.add(parts[1])
    if not fns:
        fail_input("no `fn <path> <file>` lines in the public item list")
    return fns


def header_fns(text):
    """Every function declared in the header (comments stripped first)."""
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    return set(re.findall(r"\b(trisample_[a-z0-9_]+)\s*\(", text))


def main():
    here = Path(__file__).resolve().parent
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", type=Path, default=here.parents[2])
    ap.add_argument("--header", type=Path)
    ap.add_argument("--public-api", type=Path)
    ap.add_argument("--mapping", type=Path)
    args = ap.parse_args()
    root = args.root
    header = args.header or root / "platforms/c/include/trisample.h"
    api = args.public_api or root / "tests/public_api.txt"
    mapping = args.mapping or root / "src/triangle/mapping.rs"
    try:
        mappings = rust_mappings(mapping.read_text())
        fns = public_fns(api.read_text())
        declared = header_fns(header.read_text())
    except OSError as e:
        fail_input(str(e))

    families = sorted({fam for _, fam, _, _ in mappings})
    expected = {}  # C name -> where the Rust side has it
    for ty, fam, f, inv in mappings:
        for name in (f, inv, f + "_slice", inv + "_slice"):
            expected[f"trisample_{fam}_{name}"] = f"{ty} as Mapping ({fam}::{name})"
    for path in sorted(fns):
        m = re.fullmatch(r"trisample::(?:triangle::)?(\w+)::(\w+)", path)
        if m and m.group(1) in families:
            expected.setdefault(f"trisample_{m.group(1)}_{m.group(2)}", path)
    for rust, c in WORLD_TYPES.items():
        for verb in ("sample", "invert"):
            if f"trisample::{rust}::{verb}" not in fns:
                continue
            for ty, fam, f, _ in mappings:
                mapping_c = fam + f[len("sample"):]
                expected[f"trisample_{c}_{verb}_{mapping_c}"] = (
                    f"{rust}::{verb}::<{ty}>"
                )

    prefixes = tuple(f"trisample_{fam}_" for fam in families) + tuple(
        f"trisample_{c}_{verb}_" for c in WORLD_TYPES.values() for verb in ("sample", "invert")
    )
    c_side = {n for n in declared if n.startswith(prefixes)}

    failures = []
    for name in sorted(set(expected) - c_side - set(RUST_ONLY)):
        failures.append(f"missing in trisample.h: {name} (Rust: {expected[name]})")
    for name in sorted(c_side - set(expected) - set(C_ONLY)):
        failures.append(f"extra in trisample.h: {name} (no Rust counterpart)")
    # The lists must not go stale either.
    for name in sorted(set(RUST_ONLY) & c_side):
        failures.append(f"stale RUST_ONLY entry: {name} is in trisample.h now")
    for name in sorted(set(RUST_ONLY) - set(expected)):
        failures.append(f"stale RUST_ONLY entry: {name} is not on the Rust side")
    for name in sorted(set(C_ONLY) - c_side):
        failures.append(f"stale C_ONLY entry: {name} is not in trisample.h")

    for line in failures:
        print(f"drift: {line}")
    bound = len(set(expected) & c_side)
    summary = (
        f"{len(mappings)} mappings ({', '.join(t for t, _, _, _ in mappings)}), "
        f"{len(families)} families: {bound} per-mapping C functions match the Rust side"
    )
    if failures:
        print(f"drift: FAILED, {len(failures)} difference(s); {summary}")
        return 1
    print(f"drift: ok, {summary} ({len(RUST_ONLY)} Rust-only, {len(C_ONLY)} C-only listed)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
