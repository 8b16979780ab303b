#!/usr/bin/env python3
"""Check that the docs name only files that exist and none of the removed 0.1 names.

Scans README.md, docs/*.md and the newest release section of CHANGELOG.md (with the
`[Unreleased]` section above it, if any; older sections describe history and may name
files and items that are gone):

- **files**: relative markdown link targets (`[text](../src/lib.rs)`, resolved against
  the page's directory; URLs and `#anchors` are skipped) and repository paths in
  backticks, inline or in fenced blocks (`src/...`, `tests/...`, `platforms/...`,
  `lab/...`, `cli/...`, `tools/...`, `.ci/...`, `fuzz/...`, `docs/...`,
  `examples/...`), resolved against the repository root. Paths with placeholders or
  globs (`<target>`, `*`, `...`) are skipped, `{a,b}` is expanded, and generated
  outputs (under `target/`, the C libraries in `platforms/c/lib/`, the wasm builds)
  are not required to exist.
- **old names** (README.md and docs/*.md only; the CHANGELOG's migration table names
  them on purpose): the items and commands removed in 0.2 (issue 21), e.g.
  `uniform::`, `examples/sample`, `--example sample`, `pmj::fill`. A page may record
  history that names them between the lines `<!-- check_docs: history -->` and
  `<!-- check_docs: end -->` (files named there must still exist).

- **docs.rs item links** (every page above, and the rustdoc): no hard-coded
  `docs.rs/trisample/<version>/...` link; the crate doc links items with intra-doc
  links, which rustdoc checks (`-D warnings`) and keeps right across versions.

And the rustdoc, every `//!` and `///` line under src/ (docs.rs and crates.io have no
repository beside the crate, so a relative link there resolves nowhere):

- **no relative links**: a link target is a URL, an `#anchor` or an intra-doc path
  (`crate::mesh::Mesh`, `Self::new`, `mod@bits`), never a file (`docs/report.md`,
  `../README.md`, `tests/...`); name repository files in backticks instead;
- **the crate doc is written in src/lib.rs**, not included from a file (the README's
  relative links broke on docs.rs when it was), and the repository paths it names in
  backticks exist, as on the pages above.

Prints every problem as `file:line: ...` and exits with 1 if there is any.
Usage: python3 tools/check_docs.py  (stdlib only; run from anywhere)
"""
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

PREFIXES = ("src", "tests", "platforms", "lab", "cli", "tools", ".ci", "fuzz", "docs",
            "examples")

# Generated outputs that the docs name but the tree does not hold.
GENERATED = (
    "target/",
    "platforms/c/lib/",
    "platforms/npm/package/wasm/",
    "fuzz/target/",
    "fuzz/artifacts/",
    "fuzz/corpus/",
)

# (regex, what to say). Removed in 0.2; see CHANGELOG.md for the replacements.
OLD_NAMES = [
    (r"\buniform::", "`uniform::` (now `square_root::`)"),
    (r"examples/sample\b", "`examples/sample` (the CLI is `cli/`)"),
    (r"--example sample\b", "`--example sample` (now `cargo run --release -p trisample-cli --`)"),
    (r"--example report\b", "`--example report` (now `cargo run --release -p trisample-lab --bin report`)"),
    (r"\blab/examples/report\b", "`lab/examples/report` (now `lab/src/bin/report`)"),
    (r"\bfill_tables\b", "`fill_tables` (now `Pmj02BnSampler::tables_into`)"),
    (r"\bpmj::fill\b", "`pmj::fill` (now `pmj::points_into`)"),
    (r"\bto_vec\b", "`pmj::to_vec` (removed)"),
    (r"\bLengthMismatch\b", "`LengthMismatch` (now `LengthError { needed, given }`)"),
    (r"\bbarycentric_from_f32\b", "`barycentric_from_f32` (now `Barycentric::from_f32`)"),
    (r"\bmapping::sample_slice\b", "`mapping::sample_slice` (now `Mapping::sample_slice`)"),
    (r"\bmapping::invert_slice\b", "`mapping::invert_slice` (now `Mapping::invert_slice`)"),
    (r"\bbasu_owen::(sample|invert)(_64)?_slice\b(?!_soa)",
     "`basu_owen::*_slice` (now `BasuOwen::sample_slice` etc., `Mapping` methods)"),
    (r"\bsquare_root::(sample|invert)_slice\b", "`square_root::*_slice` (now `SquareRoot::...`)"),
    (r"\blow_distortion::(sample|invert)_slice\b",
     "`low_distortion::*_slice` (now `LowDistortion::...`)"),
    (r"\bSequence::first\b", "`Sequence::first` (now `iter_from(0).collect_heapless`)"),
    (r"\bCapacityExceeded\b", "`CapacityExceeded` (now `GeneratorError::Length`)"),
    (r"\bBufferTooSmall\b", "`BufferTooSmall` (now `MeshError::Length`)"),
    (r"\btrisample::triangle::", "`trisample::triangle::` (the root re-exports are the only path)"),
    (r"\btriangle::(mapping|world)::", "`triangle::mapping::` / `triangle::world::` (now the root)"),
    (r"\b(sample_pbrt_v4|sample_pbrt_v4_basu_owen|pdf_pbrt_v4)\b",
     "the free pbrt-v4 light functions (now `TriangleLightSampler::new(..)` and its methods)"),
    (r"\blight_choice::choose\b", "`light_choice::choose` (now `LightGeometry::choose`)"),
    (r"\bspherical::solid_angle\(", "`spherical::solid_angle(a, b, c)` (now `SphericalTriangle::solid_angle`)"),
    (r"\bradical_inverse::invert_van_der_corput_base[24]\b",
     "`invert_van_der_corput_base2/4` (each `van_der_corput_base*` is its own inverse)"),
    (r"\bMapping::NAME\b", "`Mapping::NAME` (removed)"),
    (r"\bSequence::Point\b|\bSequence<Point\b", "`Sequence::Point` (now `Sequence::Sample`)"),
    (r"\bgenerators::Generator\b|\bGenerator::(fill|collect_heapless)\b|`Generator`",
     "the `Generator` trait (now `generators::IteratorExt`)"),
]

# A hard-coded docs.rs link to one of the crate's pages (the bare crate URL is fine).
DOCS_RS_ITEM = re.compile(r"docs\.rs/trisample/\S")
# An intra-doc link target: a Rust path, optionally with a disambiguator (`fn@`), `()`
# or `!`, and an anchor.
INTRA_DOC = re.compile(
    r"^(?:[a-z]+@)?[A-Za-z_][A-Za-z0-9_]*(?:::[A-Za-z_][A-Za-z0-9_]*)*(?:\(\)|!)?(?:#[\w.-]+)?$")
RUSTDOC = re.compile(r"^\s*//[/!](?!/)\s?(.*)$")

# A markdown link target: `](target)` or `](<target>)`, and reference definitions.
LINK = re.compile(r"\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REF_DEF = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$")
INLINE_CODE = re.compile(r"(`+)(.+?)\1")
PATH = re.compile(r"(?<![\w./-])((?:%s)/(?:[^\s`'\"(),;|{}]|\{[^{}\s`]*\})*)" % "|".join(
    re.escape(p) for p in PREFIXES))


def pages():
    """(path, first line number, lines, check old names) for every scanned page."""
    out = []
    readme = ROOT / "README.md"
    if readme.exists():
        out.append((readme, 1, readme.read_text().splitlines(), True))
    changelog = ROOT / "CHANGELOG.md"
    if changelog.exists():
        lines = changelog.read_text().splitlines()
        starts = [i for i, l in enumerate(lines) if l.startswith("## ")] + [len(lines)]
        # The newest section, and the release below it while that is `[Unreleased]`.
        last = 0
        while last + 1 < len(starts) - 1 and "unreleased" in lines[starts[last]].lower():
            last += 1
        if len(starts) > 1:
            section = lines[starts[0]:starts[last + 1]]
            out.append((changelog, starts[0] + 1, section, False))
    for page in sorted((ROOT / "docs").glob("*.md")):
        out.append((page, 1, page.read_text().splitlines(), True))
    return out


def expand(path):
    """`a/{b,c}.rs` → [`a/b.rs`, `a/c.rs`]."""
    m = re.search(r"\{([^{}]*)\}", path)
    if not m:
        return [path]
    return [x for alt in m.group(1).split(",")
            for x in expand(path[:m.start()] + alt + path[m.end():])]


def skipped(path):
    return (any(c in path for c in "<>*?$") or "..." in path or "…" in path
            or path.startswith(GENERATED))


def clean(path):
    """Strips what follows a path in prose or code: `::item`, `:line`, `#anchor`, punctuation."""
    path = path.split("::")[0].split("#")[0]
    path = re.sub(r":\d+(-\d+)?$", "", path)
    return path.rstrip(".:,;!")


def exists(path):
    return (ROOT / path).exists()


def check():
    problems = []
    for page, first, lines, old_names in pages():
        name = page.relative_to(ROOT).as_posix()
        fenced = False
        history = False
        for n, line in enumerate(lines, first):
            where = f"{name}:{n}"
            if line.lstrip().startswith(("```", "~~~")):
                fenced = not fenced
                continue
            if "<!-- check_docs: history -->" in line:
                history = True
            elif "<!-- check_docs: end -->" in line:
                history = False
            if DOCS_RS_ITEM.search(line):
                problems.append(f"{where}: a hard-coded docs.rs link (link items from the "
                                "crate doc with intra-doc links)")
            if old_names and not history:
                for pattern, what in OLD_NAMES:
                    if re.search(pattern, line):
                        problems.append(f"{where}: old name {what}")
            # Relative link targets (outside code).
            if not fenced:
                prose = INLINE_CODE.sub("", line)
                targets = LINK.findall(prose)
                m = REF_DEF.match(prose)
                if m:
                    targets.append(m.group(1))
                for target in targets:
                    if re.match(r"^[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
                        continue
                    target = target.split("#")[0].split("?")[0]
                    if not target:
                        continue
                    resolved = (page.parent / target).resolve()
                    try:
                        rel = resolved.relative_to(ROOT).as_posix()
                    except ValueError:
                        problems.append(f"{where}: link outside the repository: {target}")
                        continue
                    if skipped(rel):
                        continue
                    if not resolved.exists():
                        problems.append(f"{where}: link to a missing file: {target}")
            # Repository paths in code (inline spans, or the whole line in a fence).
            spans = [line] if fenced else [m.group(2) for m in INLINE_CODE.finditer(line)]
            for span in spans:
                for path in code_paths(span):
                    problems.append(f"{where}: names a missing file: {path}")
    return problems


def code_paths(span):
    """The repository paths named in a code span that do not exist."""
    missing = []
    for raw in PATH.findall(span):
        raw = clean(raw)
        if skipped(raw) or raw.rstrip("/") in PREFIXES:
            continue
        missing.extend(p for p in expand(raw) if not skipped(p) and not exists(p))
    return missing


def check_rustdoc():
    """Relative links and docs.rs item links in the rustdoc; the crate doc's own checks."""
    problems = []
    lib = ROOT / "src" / "lib.rs"
    for n, line in enumerate(lib.read_text().splitlines(), 1):
        if re.match(r"^\s*#!\[doc\s*=\s*include_str!", line):
            problems.append(f"src/lib.rs:{n}: the crate doc is included from a file; write it "
                            "in src/lib.rs (`//!` lines) with intra-doc links")
    for source in sorted((ROOT / "src").rglob("*.rs")):
        name = source.relative_to(ROOT).as_posix()
        fenced = False
        for n, text in enumerate(source.read_text().splitlines(), 1):
            m = RUSTDOC.match(text)
            if not m:
                fenced = False
                continue
            line = m.group(1)
            where = f"{name}:{n}"
            if line.lstrip().startswith(("```", "~~~")):
                fenced = not fenced
                continue
            if DOCS_RS_ITEM.search(line):
                problems.append(f"{where}: a hard-coded docs.rs link (use an intra-doc link)")
            if fenced:
                continue
            prose = INLINE_CODE.sub("", line)
            targets = LINK.findall(prose)
            d = REF_DEF.match(prose)
            if d:
                targets.append(d.group(1))
            for target in targets:
                if (re.match(r"^[a-z][a-z0-9+.-]*:(?!:)", target) or target.startswith("#")
                        or INTRA_DOC.match(target)):
                    continue
                problems.append(f"{where}: a relative link in rustdoc ({target}): it resolves "
                                "nowhere on docs.rs; name the file in backticks")
            if source == lib:
                for span in (c.group(2) for c in INLINE_CODE.finditer(line)):
                    for path in code_paths(span):
                        problems.append(f"{where}: names a missing file: {path}")
    return problems


def main():
    problems = check() + check_rustdoc()
    for p in problems:
        print(p)
    if problems:
        print(f"check_docs: {len(problems)} problem(s)", file=sys.stderr)
        return 1
    print("check_docs: every file the docs name exists; no removed names; no relative or "
          "docs.rs item links in the rustdoc")
    return 0


if __name__ == "__main__":
    sys.exit(main())
