"""The package's API as a user meets it: shapes and dtypes, argument errors that name
the argument (and never a silent cast, a panic or an abort), the mesh sampler's
guarantees, the stubs, the docstrings' examples, the GIL and the memory per point."""

from __future__ import annotations

import ast
import doctest
import inspect
import threading
import time
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

import trisample

FUNCTIONS = [
    name for name in trisample.__all__ if inspect.isfunction(getattr(trisample, name))
]
MAPS = [n for n in FUNCTIONS if n.endswith(("_sample", "_invert", "_sample_f32", "_invert_f32"))]
SQUARE = trisample.Mesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 3]])


# --- stubs and docstrings ----------------------------------------------------------


def stub_tree():
    path = Path(trisample.__file__).with_name("__init__.pyi")
    assert path.is_file(), "the stubs are installed with the package"
    assert Path(trisample.__file__).with_name("py.typed").is_file()
    return ast.parse(path.read_text())


def stub_params(node: ast.FunctionDef):
    a = node.args
    names = [(p.arg, "positional") for p in a.posonlyargs + a.args]
    names += [(p.arg, "keyword") for p in a.kwonlyargs]
    return names


def runtime_params(f):
    kinds = {
        inspect.Parameter.POSITIONAL_OR_KEYWORD: "positional",
        inspect.Parameter.POSITIONAL_ONLY: "positional",
        inspect.Parameter.KEYWORD_ONLY: "keyword",
    }
    return [(p.name, kinds[p.kind]) for p in inspect.signature(f).parameters.values()]


def test_stubs_match_the_runtime():
    tree = stub_tree()
    funcs = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    assert set(funcs) | set(classes) == set(trisample.__all__)
    for name, node in funcs.items():
        assert stub_params(node) == runtime_params(getattr(trisample, name)), name
    methods = {n.name: n for n in classes["Mesh"].body if isinstance(n, ast.FunctionDef)}
    for name, node in methods.items():
        attr = inspect.getattr_static(trisample.Mesh, name)
        if isinstance(attr, property):
            assert any(
                isinstance(d, ast.Name) and d.id == "property" for d in node.decorator_list
            ), name
        else:
            assert stub_params(node) == runtime_params(attr), name
    public = {n for n in vars(trisample.Mesh) if not n.startswith("_")} | {"__init__"}
    assert public == set(methods), "every public member of Mesh has a stub"


def public_objects():
    yield "trisample", trisample
    for name in trisample.__all__:
        yield name, getattr(trisample, name)
    for name, attr in vars(trisample.Mesh).items():
        if not name.startswith("_"):
            yield f"Mesh.{name}", attr


@pytest.mark.parametrize("name,obj", list(public_objects()), ids=lambda x: x if isinstance(x, str) else "")
def test_every_public_object_has_an_example(name, obj):
    doc = obj.__doc__ or ""
    assert ">>>" in doc, f"{name}: no runnable example in its docstring"


def test_the_examples_run():
    finder = doctest.DocTestFinder()
    tests = [t for t in finder.find(trisample) if t.examples]
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    for t in tests:
        runner.run(t)
    result = runner.summarize(verbose=False)
    assert result.failed == 0
    # Every public object's example ran (the module, the functions, Mesh and members).
    names = {t.name.split(".", 1)[1] if "." in t.name else t.name for t in tests}
    for name, _ in public_objects():
        assert name in names or name == "trisample", f"{name}: its example did not run"
    assert result.attempted >= 60


# --- shapes and dtypes -------------------------------------------------------------


def test_shapes_follow_the_input():
    for shape in [(), (5,), (2, 3)]:
        u = np.arange(int(np.prod(shape)), dtype=np.uint32).reshape(shape) * 977_000_001
        b = trisample.basu_owen_sample(u)
        assert b.shape == shape + (3,) and b.dtype == np.uint32
        assert (b.sum(axis=-1, dtype=np.uint64) == 1 << 32).all()
        back = trisample.basu_owen_invert(b)
        assert back.shape == shape and (back == u).all()
    u2 = trisample.sobol02(12).reshape(3, 4, 2)
    for fam in ("square_root", "low_distortion"):
        b = getattr(trisample, fam + "_sample")(u2)
        assert b.shape == (3, 4, 3) and b.dtype == np.uint32
        assert getattr(trisample, fam + "_invert")(b).shape == (3, 4, 2)
        f = getattr(trisample, fam + "_sample_f32")(np.float32(u2) / np.float32(2**32))
        assert f.shape == (3, 4, 3) and f.dtype == np.float32
        assert getattr(trisample, fam + "_invert_f32")(f).shape == (3, 4, 2)


def test_every_integer_dtype_and_layout_gives_the_same_words():
    u = np.array([0, 1, 2**31, 2**32 - 1, 123456789], dtype=np.uint32)
    want = trisample.basu_owen_sample(u)
    for x in [u.astype(np.int64), u.astype(np.uint64), u.tolist(), np.array(u.tolist(), dtype=object)]:
        assert np.array_equal(trisample.basu_owen_sample(x), want)
    small = np.array([0, 1, 200], dtype=np.uint8)
    assert np.array_equal(trisample.basu_owen_sample(small), trisample.basu_owen_sample([0, 1, 200]))
    # A strided (non-contiguous) view and a big-endian array.
    wide = np.zeros(10, dtype=np.uint32)
    wide[::2] = u
    assert np.array_equal(trisample.basu_owen_sample(wide[::2]), want)
    assert np.array_equal(trisample.basu_owen_sample(u.astype(">u4")), want)


def test_generators():
    v = trisample.van_der_corput4(4**5)
    assert v.dtype == np.uint32 and v.shape == (1024,)
    # One point per level-5 sub-triangle.
    cells = {tuple(w >> 27 for w in b) for b in trisample.basu_owen_sample(v).tolist()}
    assert len(cells) == 1024
    for r in ("cranley-patterson", "xor", "owen2", "owen4"):
        a = trisample.van_der_corput4(64, randomization=r, seed=3)
        assert not np.array_equal(a, v[:64])
        assert np.array_equal(a, trisample.van_der_corput4(64, randomization=r, seed=3))
    assert np.array_equal(trisample.van_der_corput4(10, start=5), trisample.van_der_corput4(15)[5:])
    s = trisample.sobol02(256, randomization="owen2", seed=9)
    assert s.shape == (256, 2) and s.dtype == np.uint32
    for blue in (False, True):
        p = trisample.pmj02(256, blue_noise=blue, seed=4)
        assert p.shape == (256, 2)
        # (0, 2) elementary intervals: every 16x16 split of 256 points, one per cell.
        for k in range(9):
            cells = (p[:, 0] >> (32 - k)).astype(np.uint64) << np.uint64(8 - k) | (p[:, 1] >> (24 + k))
            assert len(np.unique(cells)) == 256, (blue, k)
    assert trisample.pmj02(65536).shape == (65536, 2)


# --- errors ------------------------------------------------------------------------

NAN = float("nan")
ERRORS = [
    # (call, exception, the message's start)
    (lambda: trisample.basu_owen_sample([1.0, 2.0]), TypeError, "u must hold integers"),
    (lambda: trisample.basu_owen_sample(np.float32([0.5])), TypeError, "u must hold integers"),
    (lambda: trisample.basu_owen_sample([True]), TypeError, "u must hold integers"),
    (lambda: trisample.basu_owen_sample(["7"]), TypeError, "u must hold integers"),
    (lambda: trisample.basu_owen_sample([1, 2**32]), ValueError, "u[1] = 4294967296 is out of range"),
    (lambda: trisample.basu_owen_sample([[0, 1], [2, -5]]), ValueError, "u[1, 1] = -5 is out of range"),
    (lambda: trisample.basu_owen_sample([2**80]), ValueError, "u[0] = 1208925819614629174706176 is out of range"),
    (lambda: trisample.basu_owen_sample([1, None]), TypeError, "u[1] = None is not an integer"),
    (lambda: trisample.basu_owen_sample([[1], [2, 3]]), ValueError, "u: not an array"),
    (lambda: trisample.square_root_sample([1, 2, 3]), ValueError, "u must have shape (..., 2)"),
    (lambda: trisample.basu_owen_invert([1, 2]), ValueError, "b must have shape (..., 3)"),
    (lambda: trisample.basu_owen_invert([[2**32 - 1, 1, 0], [0, 0, 0]]), ValueError, "b[1] is not a point"),
    (lambda: trisample.low_distortion_invert(np.zeros((2, 2, 3), np.uint32)), ValueError, "b[0, 0] is not a point"),
    (lambda: trisample.basu_owen_sample_f32([0.5, NAN]), ValueError, "u[1] = nan is not finite"),
    (lambda: trisample.basu_owen_sample_f32([1, 2]), TypeError, "u must hold floats"),
    (lambda: trisample.square_root_sample_f32([[0.5, 1e300]]), ValueError, "u[0, 1] = 1e+300 is beyond the float32 range"),
    (lambda: trisample.basu_owen_invert_f32([[0.2, 0.3, float("inf")]]), ValueError, "b[0, 2] = inf is not finite"),
    (lambda: trisample.van_der_corput4(-1), ValueError, "count = -1 is out of range"),
    (lambda: trisample.van_der_corput4(2.0), TypeError, "count must be an integer"),
    (lambda: trisample.van_der_corput4("8"), TypeError, "count must be an integer"),
    (lambda: trisample.van_der_corput4(True), TypeError, "count must be an integer"),
    (lambda: trisample.van_der_corput4(2**32 + 1), ValueError, "count = 4294967297 is out of range"),
    (lambda: trisample.van_der_corput4(2, start=2**32 - 1), ValueError, "count = 2 from start"),
    (lambda: trisample.van_der_corput4(4, seed=3), ValueError, "seed = 3 seeds nothing"),
    (lambda: trisample.van_der_corput4(4, randomization="owen3"), ValueError, "randomization must be"),
    (lambda: trisample.sobol02(4, randomization="xor", seed=-1), ValueError, "seed = -1 is out of range"),
    (lambda: trisample.sobol02(4, randomization="xor", seed=2**32), ValueError, "seed = 4294967296"),
    (lambda: trisample.pmj02(0), ValueError, "count = 0 is not supported"),
    (lambda: trisample.pmj02(48), ValueError, "count = 48 is not supported"),
    (lambda: trisample.pmj02(4, blue_noise=1), TypeError, "blue_noise must be"),
    (lambda: trisample.Mesh([[0, 0, NAN], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]), ValueError, "vertices[0] = [0.0, 0.0, nan] has a NaN"),
    (lambda: trisample.Mesh([[0, 0, 0], [np.inf, 0, 0], [0, 1, 0]], [[0, 1, 2]]), ValueError, "vertices[1]"),
    (lambda: trisample.Mesh([[0, 0, 0], [1e39, 0, 0], [0, 1, 0]], [[0, 1, 2]]), ValueError, "vertices[1] = [1e+39, 0.0, 0.0] is beyond the float32 range"),
    (lambda: trisample.Mesh([[0, 0, 0], [2**25 + 1, 0, 0], [0, 1, 0]], [[0, 1, 2]]), ValueError, "vertices[1]"),
    (lambda: trisample.Mesh([[0, 0], [1, 0], [0, 1]], [[0, 1, 2]]), ValueError, "vertices must have shape (V, 3)"),
    (lambda: trisample.Mesh([["a", "b", "c"]] * 3, [[0, 1, 2]]), TypeError, "vertices must hold floats"),
    (lambda: trisample.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 3]]), IndexError, "faces[0, 2] = 3 is out of range"),
    (lambda: trisample.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2], [-1, 0, 1]]), IndexError, "faces[1, 0] = -1 is out of range"),
    (lambda: trisample.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0.0, 1.0, 2.0]]), TypeError, "faces must hold integers"),
    (lambda: trisample.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [0, 1, 2]), ValueError, "faces must have shape (F, 3)"),
    (lambda: trisample.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.zeros((0, 3), int)), ValueError, "faces: the mesh has no triangles"),
    (lambda: trisample.Mesh([[0, 0, 0], [1, 1, 1], [2, 2, 2]], [[0, 1, 2]]), ValueError, "faces: the mesh has zero total area"),
    (lambda: SQUARE.sample(-3), ValueError, "count = -3 is out of range"),
    (lambda: SQUARE.sample(2**32 + 1), ValueError, "count = 4294967297 is out of range"),
    (lambda: SQUARE.sample(3.0), TypeError, "count must be an integer"),
    (lambda: SQUARE.sample(3, sets=-1), ValueError, "sets = -1 is out of range"),
    (lambda: SQUARE.sample(3, seed=1.5), TypeError, "seed must be an integer"),
    (lambda: SQUARE.sample(3, method="sobol"), ValueError, "method must be one of"),
    (lambda: SQUARE.sample(3, method=None), TypeError, "method must be one of"),
    (lambda: SQUARE.sample(2**32, sets=2**32 - 1), MemoryError, "count = 4294967296, sets = 4294967295"),
]


@pytest.mark.parametrize("call,exc,start", ERRORS, ids=[e[2][:40] for e in ERRORS])
def test_errors_name_the_argument(call, exc, start):
    with pytest.raises(exc) as info:
        call()
    assert type(info.value) is exc
    assert str(info.value).startswith(start), str(info.value)


def test_hostile_inputs_raise_only_the_documented_errors():
    # Every map on odd dtypes, shapes and values: a result or TypeError / ValueError,
    # never anything else (a panic would be pyo3's PanicException, a BaseException).
    rng = np.random.default_rng(1)
    inputs = [
        [], [[]], 0, -0.0, NAN, "x", None, [None], {"a": 1}, np.zeros((0, 3)),
        np.zeros((4, 0), np.uint32), np.zeros((2, 3), np.uint64), np.full((2, 3), 2**63, np.uint64),
        np.array([1 + 2j]), np.zeros((1, 3), np.float16), rng.integers(0, 2**32, (7, 3), dtype=np.uint64),
        rng.random((5, 3)), rng.random((5, 2)) * 1e40, np.array([[2**31, 2**31, 0]], np.uint32),
        np.array(["1", "2", "3"]), np.zeros(3, dtype=[("a", "i4")]),
    ]
    for name in MAPS:
        f = getattr(trisample, name)
        for x in inputs:
            try:
                f(x)
            except (TypeError, ValueError):
                pass


# --- meshes ------------------------------------------------------------------------


def uneven_mesh():
    v = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.25, 0, 0], [3, 0, 1], [3, 0.05, 1], [3, 1, 1]]
    f = [[0, 4, 3], [4, 1, 2], [4, 2, 3], [1, 5, 6], [0, 0, 1], [5, 7, 6]]
    return trisample.Mesh(v, f)


def test_mesh_properties():
    m = uneven_mesh()
    areas = m.triangle_areas
    assert areas.dtype == np.float64 and areas.shape == (6,) and areas[4] == 0
    assert abs(areas.sum() - m.area) < 1e-12 and m.pdf == 1 / m.area
    with pytest.raises(ValueError):
        areas[0] = 1.0  # read-only
    assert "6 faces" in repr(m)


@pytest.mark.parametrize("method,slack", [("cp", 1), ("owen4", 2), ("exact", 1)])
def test_each_set_gives_every_face_its_share(method, slack):
    m = uneven_mesh()
    # 4^5 points: the sequence's strata are whole (the CLI tests' claim, at 4^4).
    n = 1024
    share = n * m.triangle_areas / m.area
    p, f, b = m.sample(n, sets=4, seed=11, method=method)
    for k in range(4):
        counts = np.bincount(f[k * n : (k + 1) * n], minlength=6)
        assert (np.abs(counts - share) < slack).all(), (method, k, counts, share)
        assert counts[4] == counts[5] == 0, "zero-area faces are never chosen"
    assert not np.array_equal(p[:n], p[n : 2 * n]), "sets differ"


@pytest.mark.parametrize("method", ["cp", "owen4", "exact", "random"])
def test_points_are_on_their_faces_and_seeds_repeat(method):
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0.25, 0, 0], [3, 0, 1], [3, 0.05, 1], [3, 1, 1], [0, 1, 0]])
    f = np.array([[0, 3, 7], [3, 1, 2], [3, 2, 7], [1, 4, 5], [4, 6, 5]])
    m = trisample.Mesh(v, f)
    p, face, b = m.sample(500, sets=2, seed=7, method=method)
    assert p.dtype == np.float32 and face.dtype == np.int64 and b.dtype == np.float64
    assert len(p) == len(face) == len(b) == 1000, "exactly count * sets points"
    assert (b >= 0).all() and np.allclose(b.sum(axis=1), 1, atol=1e-12)
    want = np.einsum("nk,nkd->nd", b, v[f[face]])
    assert np.allclose(p, want, atol=1e-6)
    again = m.sample(500, sets=2, seed=7, method=method)
    assert all(np.array_equal(x, y) for x, y in zip((p, face, b), again)), "the same seed, the same points"
    other = m.sample(500, sets=2, seed=8, method=method)
    assert not np.array_equal(p, other[0])
    # float64 vertices are rounded to float32: the same mesh as float32 input.
    m32 = trisample.Mesh(v.astype(np.float32), f.astype(np.uint32))
    assert all(np.array_equal(x, y) for x, y in zip(again, m32.sample(500, sets=2, seed=7, method=method)))


# --- the GIL and memory ------------------------------------------------------------


def big_mesh():
    rng = np.random.default_rng(2)
    v = rng.random((3000, 3))
    f = rng.integers(0, 3000, (5000, 3))
    return trisample.Mesh(v, f)


def test_threads_sample_one_mesh_at_once():
    # The mesh is immutable: threads may share it (each call releases the GIL).
    m = big_mesh()
    want = m.sample(100_000, seed=5)
    got = [None] * 4

    def work(k):
        got[k] = m.sample(100_000, seed=5)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for g in got:
        assert all(np.array_equal(x, y) for x, y in zip(g, want))


def test_long_calls_release_the_gil():
    m = big_mesh()
    n = 2_000_000
    started = time.perf_counter()
    m.sample(n)
    alone = time.perf_counter() - started
    ticks = 0
    done = threading.Event()

    def work():
        m.sample(n)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        ticks += 1
    t.join()
    # With the GIL held for the whole call this loop could not run while it works; with
    # it released, it runs all along (hundreds of thousands of iterations a second).
    assert ticks > 1000 * max(alone, 0.05), (ticks, alone)


def test_memory_per_point_is_the_output():
    m = big_mesh()
    n = 300_000
    m.sample(10)
    tracemalloc.start()
    try:
        out = m.sample(n)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert sum(a.nbytes for a in out) == 44 * n
    # numpy's buffers are traced: the outputs, and nothing else per point.
    assert peak < 44 * n + 64 * 1024, peak
    u = np.arange(n, dtype=np.uint32)
    tracemalloc.start()
    try:
        b = trisample.basu_owen_sample(u)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert b.nbytes == 12 * n and peak < 12 * n + 64 * 1024, peak
