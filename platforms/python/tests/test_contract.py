"""The contract suite (tests/contract/README.md) through the Python package: every case
of tests/contract/cases.txt whose op the package has runs and must give the expected
outcome; the others are skipped as "not applicable" and counted, by op.

Python is a dynamic surface: each token reaches the function as a user would type it
(integers as int, decimals as float, nan/inf/-inf as float, bare words as str), so
no case is skipped for its argument types. An expected `error KIND` is the exception
class and message below (the message names the argument); nothing else may escape,
a PanicException (a BaseException) included. An `error length needed N given M` of an
op the package has would check the kind and count "fields not exposed" (its messages
state shapes, not a LengthError's fields); none has one today.
"""

from __future__ import annotations

import os
import re
from collections import Counter
from pathlib import Path

import pytest

import trisample
from conftest import REPO

CASES_FILE = Path(os.environ.get("CONTRACT", REPO / "tests/contract/cases.txt"))

# KIND -> (exception classes, a regex the message must match after the argument name).
ERRORS = {
    "invalid_argument": ((TypeError, ValueError), r"(is out of range|must hold integers|must be an integer)"),
    "length": ((ValueError,), r"must have shape"),
    "not_a_point": ((ValueError,), r"is not a point"),
    "unsupported_count": ((ValueError,), r"is not supported"),
}

NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


def token(t: str):
    """A token as a user would type it in Python."""
    if t in ("nan", "inf", "+inf", "-inf"):
        return float(t)
    if re.fullmatch(r"[-+]?\d+", t):
        return int(t)
    if NUMBER.match(t):
        return float(t)
    return t  # a bare word


def count_of(a):
    return {"count": len(a)}


# Every op the package has: (the call, the argument its errors name).
OPS = {
    "basu_owen_sample": (lambda a: trisample.basu_owen_sample(*a).tolist(), "u"),
    "basu_owen_invert": (lambda a: [int(trisample.basu_owen_invert(a))], "b"),
    "van_der_corput4": (lambda a: count_of(trisample.van_der_corput4(*a)), "count"),
    "sobol02": (lambda a: count_of(trisample.sobol02(*a)), "count"),
    "pmj02": (lambda a: count_of(trisample.pmj02(*a)), "count"),
}

# The ops the package does not have (tests/contract/README.md), with the reason.
ABSENT = {
    "triangle_area": "no single world-space triangle in the package (Mesh areas are float64 "
    "sums and a zero-area mesh is an error)",
    "triangle_roundtrip": "no single world-space triangle in the package",
    "fixed_triangle_area": "no fixed-point (i32) triangle in the package",
    "spherical_solid_angle": "no spherical triangles in the package",
    "light_choice": "no light_choice in the package",
    "bilinear_pdf": "no light sampling in the package",
    "light_strategy": "no light sampling in the package",
    "light_pdf": "no light sampling in the package",
    "basu_owen_sample_slice": "the package allocates its outputs (no out= form): no length to mismatch",
    "basu_owen_invert_slice": "the package allocates its outputs (no out= form): no length to mismatch",
    "pmj02bn_tables": "no Pmj02BnSampler in the package",
}


def parse(text: str):
    cases, ids = [], set()
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        fields = [f.strip() for f in line.split("|")]
        assert len(fields) == 4, f"cases.txt line {n}: {len(fields)} fields: {raw}"
        cid, op, args, expect = fields
        assert re.fullmatch(r"[a-z0-9-]+", cid), f"line {n}: bad id {cid}"
        assert cid not in ids, f"line {n}: duplicate id {cid}"
        ids.add(cid)
        kind, *rest = expect.split()
        if kind == "error":
            # `error KIND`, or `error KIND needed N given M` (the fields this surface
            # does not expose: the kind is checked, the case counted).
            fields = len(rest) == 5 and rest[1::2] == ["needed", "given"]
            assert len(rest) == 1 or fields, f"line {n}: {expect}"
            e = ("error", rest[0]) + ((int(rest[2]), int(rest[4])) if fields else ())
        elif kind == "words":
            e = ("words", [int(w) for w in rest])
        elif kind == "count":
            e = ("count", int(rest[0]))
        elif kind in ("value", "choice"):
            e = (kind, rest)
        else:
            raise AssertionError(f"line {n}: bad expect {expect}")
        cases.append((n, cid, op, [token(t) for t in args.split()], e))
    return cases


CASES = parse(CASES_FILE.read_text())


def check(op, args, expect, cid):
    call, argument = OPS[op]
    kind, want = expect[:2]
    if kind == "error":
        assert want in ERRORS, f"{cid}: the runner has no mapping for error {want}"
        classes, pattern = ERRORS[want]
        try:
            got = call(args)
        except classes as e:
            msg = str(e)
            assert msg.startswith(argument), f"{cid}: the message does not name {argument}: {msg}"
            assert re.search(pattern, msg), f"{cid}: {type(e).__name__}({msg!r}) is not {want}"
            return
        raise AssertionError(f"{cid}: expected error {want}, got {got!r}")
    got = call(args)
    if kind == "words":
        flat = got[0] if got and isinstance(got[0], list) else got
        assert flat == want, f"{cid}: {flat} != {want}"
    elif kind == "count":
        assert got == {"count": want}, f"{cid}: {got}"
    else:
        raise AssertionError(f"{cid}: {op} cannot give {kind}")


@pytest.mark.parametrize(
    "line,cid,op,args,expect", CASES, ids=[f"{c[1]}" for c in CASES]
)
def test_case(line, cid, op, args, expect):
    if op not in OPS:
        assert op in ABSENT, f"cases.txt has op {op}, which this runner does not know"
        pytest.skip(f"not applicable: {ABSENT[op]}")
    check(op, args, expect, cid)


def test_every_op_ran_and_what_did_not_apply():
    applied = Counter(c[2] for c in CASES if c[2] in OPS)
    absent = Counter(c[2] for c in CASES if c[2] not in OPS)
    fields = sum(1 for c in CASES if c[2] in OPS and len(c[4]) == 4)
    for op in OPS:
        assert applied[op] > 0, f"no case of {op} in {CASES_FILE}: the runner ran nothing for it"
    for op in absent:
        assert op in ABSENT, f"cases.txt has op {op}, which this runner does not know"
    print(
        f"contract: {len(CASES)} cases, {sum(applied.values())} applied "
        f"({', '.join(f'{k} {v}' for k, v in applied.items())}), "
        f"{sum(absent.values())} not applicable "
        f"({', '.join(f'{k} {v}' for k, v in absent.items())}); "
        f"error fields not exposed (the kind checked): {fields}"
    )
