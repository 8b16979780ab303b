"""The Python package's own contract table, contract_arrays.txt: the ops, tokens and
expectations of tests/contract/cases.txt, each case's values reaching the function in
a masked array, an object array, a memoryview, an ``__array__`` object, a strided view,
... (the `FORM:op` of the table's header). The other surfaces have no such forms, so
the table is Python's alone (tests/contract/README.md).

Every expectation is first recomputed from tests/contract/check_cases.py's independent
references (the seed's digit loop for Basu-Owen words, direct counting for the
generators) and the rule of docs/python.md (a masked array is refused, whatever its
mask; every other form gives the plain values' outcome); then the call must give it.
"""

from __future__ import annotations

import array
import importlib.util
import re
from collections import Counter

import numpy as np
import pytest

import trisample
from conftest import REPO
from test_contract import ERRORS as BASE_ERRORS
from test_contract import token

TABLE = REPO / "platforms/python/tests/contract_arrays.txt"

spec = importlib.util.spec_from_file_location("check_cases", REPO / "tests/contract/check_cases.py")
reference = importlib.util.module_from_spec(spec)
spec.loader.exec_module(reference)

# The refusals of array forms name the argument too, with these words.
ERRORS = dict(BASE_ERRORS)
ERRORS["invalid_argument"] = (
    (TypeError, ValueError),
    BASE_ERRORS["invalid_argument"][1][:-1] + r"|is not an integer|a masked array)",
)

MASKED_FORMS = {"masked", "list-of-masked", "gives-masked"}
REFUSED_FORMS = MASKED_FORMS | {"to-numpy", "memoryview-d", "memoryview-f"}
FORMS = REFUSED_FORMS | {"object", "list", "memoryview-I", "memoryview-B", "memoryview-Q", "memoryview-q",
                         "gives", "strided", "zero-d"}
COUNT_OPS = {"van_der_corput4", "sobol02", "pmj02"}
OPS = {"basu_owen_sample": "u", "basu_owen_invert": "b", "van_der_corput4": "count", "sobol02": "count",
       "pmj02": "count"}


def parse(text):
    cases = []
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        cid, formop, args, expect = [f.strip() for f in line.split("|")]
        form, op = formop.split(":")
        assert form in FORMS and op in OPS, f"line {n}: {formop}"
        toks = args.split()
        kind, *rest = expect.split()
        if kind == "error":
            e = ("error", rest[0])
        elif kind == "count":
            e = ("count", int(rest[0]))
        else:
            e = (kind, [int(w) for w in rest])
        cases.append((cid, form, op, toks, e))
    return cases


CASES = parse(TABLE.read_text())


def expected(form, op, toks):
    """The outcome from the independent references and the documented rule."""
    if form in REFUSED_FORMS:
        return ("error", "invalid_argument")
    plain = [t.lstrip("~") for t in toks]
    if op == "basu_owen_sample":
        words = []
        for t in plain:
            r = reference.OPS[op]([t])
            if r[0] == "error":
                return r
            words += r[1]
        return ("words", words)
    return reference.OPS[op](plain)


def test_the_table_agrees_with_the_references():
    ids = Counter(c[0] for c in CASES)
    assert max(ids.values()) == 1, "unique ids"
    for cid, form, op, toks, want in CASES:
        ref = expected(form, op, toks)
        if ref == ("skip",):  # a valid point: its sample's words must be the tokens
            assert want[0] == "words" and len(want[1]) == 1, cid
            assert reference.seed_loop_words(want[1][0]) == [int(t) for t in toks], cid
        else:
            assert ref == want, f"{cid}: the table says {want}, the reference {ref}"


class Gives:
    def __init__(self, a):
        self.a = a

    def __array__(self, dtype=None, copy=None):
        return self.a


class ToNumpy:
    def __init__(self, a):
        self.a = a

    def to_numpy(self):
        return self.a


def build(form, op, toks):
    values = [token(t.lstrip("~")) for t in toks]
    mask = [t.startswith("~") for t in toks]
    scalar = op in COUNT_OPS
    if form in MASKED_FORMS:
        m = np.ma.masked_array(values[0] if scalar else values, mask=mask[0] if scalar else mask)
        return {"masked": m, "list-of-masked": [m], "gives-masked": Gives(m)}[form]
    if form == "object":
        return np.array(values, dtype=object)
    if form == "list":
        return values
    if form.startswith("memoryview-"):
        return memoryview(array.array(form.split("-")[1], values))
    if form == "gives":
        return Gives(np.array(values))
    if form == "to-numpy":
        return ToNumpy(np.array(values))
    if form == "strided":
        a = np.full(2 * len(values), 2**40 + 5, dtype=np.int64)
        a[::2] = values
        return a[::2]
    if form == "zero-d":
        return np.array(values[0])
    raise AssertionError(form)


def call(op, x):
    f = getattr(trisample, op)
    if op in COUNT_OPS:
        return ("count", len(f(x)))
    return ("words", np.asarray(f(x)).ravel().tolist())


@pytest.mark.parametrize("cid,form,op,toks,want", CASES, ids=[c[0] for c in CASES])
def test_case(cid, form, op, toks, want):
    x = build(form, op, toks)
    argument = OPS[op]
    if want[0] == "error":
        classes, pattern = ERRORS[want[1]]
        with pytest.raises(classes) as info:
            call(op, x)
        msg = str(info.value)
        assert msg.startswith(argument), f"{cid}: the message does not name {argument}: {msg}"
        assert re.search(pattern, msg), f"{cid}: {type(info.value).__name__}({msg!r}) is not {want[1]}"
        if form in MASKED_FORMS:
            assert isinstance(info.value, TypeError) and "masked array" in msg, msg
    else:
        got = call(op, x)
        assert got == want, f"{cid}: {got} != {want}"


def test_every_form_and_op_ran():
    forms = Counter(c[1] for c in CASES)
    assert set(forms) == FORMS, f"forms without a case: {FORMS - set(forms)}"
    assert {c[2] for c in CASES} == set(OPS)
    print(f"contract (array forms): {len(CASES)} cases, {dict(forms)}")
