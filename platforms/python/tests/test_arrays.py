"""Array arguments of every kind numpy converts, and the one rule for all of them
(docs/python.md, "Arrays in"): a masked array (numpy.ma) is a TypeError naming the
argument, wherever it hides (given, in a list, behind ``__array__``); every other
array-like (object arrays of Python ints, memoryviews, ``__array__`` objects, ndarray
subclasses, strided views) is converted exactly and checked as its values, or refused
with an error naming the argument. Also: the count limit of the sequences, numpy's
limit on axes, ``read_obj``'s errors and the headline example of docs/python.md."""

from __future__ import annotations

import array
import re

import numpy as np
import pytest

import trisample
from conftest import REPO

MAX_DIMS = 64 if int(np.__version__.split(".")[0]) >= 2 else 32
SQUARE_V = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
SQUARE_F = [[0, 1, 2], [0, 2, 3]]

# One valid input of each map: (function, the argument's name, the input).
U1 = np.array([1, 5, 2**31, 2**32 - 1], dtype=np.uint32)
U2 = trisample.sobol02(4)
MAP_INPUTS = {
    "basu_owen_sample": ("u", U1),
    "basu_owen_invert": ("b", trisample.basu_owen_sample(U1)),
    "square_root_sample": ("u", U2),
    "square_root_invert": ("b", trisample.square_root_sample(U2)),
    "low_distortion_sample": ("u", U2),
    "low_distortion_invert": ("b", trisample.low_distortion_sample(U2)),
    "basu_owen_sample_f32": ("u", np.array([0.0, 0.25, 0.5, 0.75])),
    "basu_owen_invert_f32": ("b", trisample.basu_owen_sample_f32([0.25, 0.5])),
    "square_root_sample_f32": ("u", np.array([[0.25, 0.5], [0.75, 0.125]])),
    "square_root_invert_f32": ("b", trisample.square_root_sample_f32([[0.25, 0.5]])),
    "low_distortion_sample_f32": ("u", np.array([[0.25, 0.5], [0.75, 0.125]])),
    "low_distortion_invert_f32": ("b", trisample.low_distortion_sample_f32([[0.25, 0.5]])),
}


def test_every_map_has_an_input():
    maps = [n for n in trisample.__all__ if n.endswith(("_sample", "_invert", "_f32"))]
    assert sorted(maps) == sorted(MAP_INPUTS)


def masked_error(name):
    return pytest.raises(TypeError, match=rf"^{re.escape(name)} (\(\w+\) gives|is|holds) a masked array")


# --- masked arrays: refused, whatever the mask ------------------------------------


def test_a_hidden_sample_is_not_read():
    # The raw data holds 5 where the mask hides 2^40 + 5 (the low 32 bits): before, the
    # checks skipped the masked entry and the native call read the data, giving [1, 5]'s
    # points.
    with masked_error("u"):
        trisample.basu_owen_sample(np.ma.masked_array([1, 2**40 + 5], mask=[0, 1]))


def test_a_hidden_face_index_builds_no_mesh():
    # 2^32 + 3 masked: before, a mesh on vertex 3.
    faces = np.ma.masked_array([[0, 1, 2**32 + 3]], mask=[[0, 0, 1]])
    with masked_error("faces"):
        trisample.Mesh(SQUARE_V, faces)
    with masked_error("faces"):
        trisample.Mesh(SQUARE_V, np.ma.masked_array([[0, 1, 2**32 - 1]], mask=[[0, 0, 1]], dtype=np.uint32))


@pytest.mark.parametrize("mask", ["none", "one", "all"])
@pytest.mark.parametrize("name", sorted(MAP_INPUTS))
def test_every_map_refuses_a_masked_array(name, mask):
    argument, x = MAP_INPUTS[name]
    m = {"none": np.zeros(x.shape, bool), "one": np.eye(1, x.size, x.size - 1, dtype=bool).reshape(x.shape),
         "all": np.ones(x.shape, bool)}[mask]
    with masked_error(argument):
        getattr(trisample, name)(np.ma.masked_array(x, mask=m))


def test_masked_vertices_and_counts():
    v = np.ma.masked_array(SQUARE_V, mask=np.eye(4, 3, dtype=bool), dtype=float)
    with masked_error("vertices"):
        trisample.Mesh(v, SQUARE_F)
    with masked_error("vertices"):  # a hidden NaN: before, "[0.0, 0.0, None] is beyond..."
        trisample.Mesh(np.ma.masked_invalid([[0, 0, np.nan], [1, 0, 0], [0, 1, 0]]), [[0, 1, 2]])
    # A 0-d masked count reads as its data through __index__ (before: 3 points).
    for f in (trisample.van_der_corput4, trisample.sobol02, trisample.pmj02):
        with masked_error("count"):
            f(np.ma.masked_array(4, mask=True))
    with masked_error("seed"):
        trisample.pmj02(4, seed=np.ma.masked_array(1, mask=False))
    square = trisample.Mesh(SQUARE_V, SQUARE_F)
    with masked_error("sets"):
        square.sample(4, sets=np.ma.masked_array(2, mask=True))


def test_masked_arrays_hidden_in_lists_and_behind_array_methods():
    hidden = np.ma.masked_array([1, 2**40 + 5], mask=[0, 1])
    with masked_error("u"):
        trisample.basu_owen_sample([hidden])
    with masked_error("u"):  # np.ma.masked in a list of floats: before, a silent 0.0
        trisample.basu_owen_sample_f32([0.5, np.ma.masked])
    with masked_error("b"):
        trisample.basu_owen_invert([[1, 2, 3], np.ma.masked_array([2**32, 0, 0], mask=[1, 0, 0])])

    class Wrapper:
        def __init__(self, a):
            self.a = a

        def __array__(self, dtype=None, copy=None):
            return self.a

    with masked_error("u"):
        trisample.basu_owen_sample(Wrapper(hidden))
    with masked_error("u"):
        trisample.basu_owen_sample([Wrapper(hidden)])
    with masked_error("faces"):
        trisample.Mesh(SQUARE_V, Wrapper(np.ma.masked_array(SQUARE_F, mask=[[0, 0, 1], [0, 0, 0]])))

    class Interface:  # numpy ignores the array interface's mask
        def __init__(self, a, mask):
            self.a, self.mask = a, mask

        @property
        def __array_interface__(self):
            d = dict(self.a.__array_interface__)
            d["mask"] = self.mask
            return d

    data = np.array([1, 2**32 + 5], dtype=np.uint64)
    with pytest.raises(TypeError, match=r"^u has a mask"):
        trisample.basu_owen_sample(Interface(data, np.array([1, 0], np.bool_)))
    assert np.array_equal(trisample.basu_owen_sample(Interface(U1, None)), trisample.basu_owen_sample(U1))


# --- other array-likes: converted exactly, or refused with a name -------------------


def test_lists_of_python_ints_numpy_makes_floats_of_are_checked_as_ints():
    # np.asarray([-1, 2**63]) is float64: before, "u must hold integers, got floats".
    with pytest.raises(ValueError, match=r"^u\[0\] = -1 is out of range"):
        trisample.basu_owen_sample([-1, 2**63])
    with pytest.raises(ValueError, match=r"^u\[1\] = 9223372036854775808 is out of range"):
        trisample.basu_owen_sample([1, 2**63])
    with pytest.raises(IndexError, match=r"^faces\[1, 0\] = -1 is out of range"):
        trisample.Mesh(SQUARE_V, [[0, 1, 2], [-1, 1, 2**63]])
    # Floats in such a list are still floats.
    with pytest.raises(TypeError, match=r"^u must hold integers, got floats"):
        trisample.basu_owen_sample([1.5, 2**63])


def test_object_arrays_of_big_ints_are_exact():
    obj = np.array([1, 5, 2**31, 2**32 - 1], dtype=object)
    assert np.array_equal(trisample.basu_owen_sample(obj), trisample.basu_owen_sample(U1))
    for big in (2**32, 2**32 + 1, 2**64 + 5, 2**100, -(2**70)):
        with pytest.raises(ValueError, match=rf"^u\[1\] = {big} is out of range"):
            trisample.basu_owen_sample(np.array([1, big], dtype=object))
    with pytest.raises(TypeError, match=r"^u\[1\] = 2.0 is not an integer"):
        trisample.basu_owen_sample(np.array([1, 2.0], dtype=object))
    with pytest.raises(TypeError, match=r"^u must hold floats"):
        trisample.basu_owen_sample_f32(np.array([0.5, 0.25], dtype=object))
    with pytest.raises(IndexError, match=r"^faces\[0, 2\] = 4294967299 is out of range"):
        trisample.Mesh(SQUARE_V, np.array([[0, 1, 2**32 + 3]], dtype=object))


@pytest.mark.parametrize("fmt", ["B", "H", "I", "L", "Q", "b", "h", "i", "l", "q"])
def test_memoryviews_of_integer_formats(fmt):
    values = [0, 1, 100, 127]
    if array.array(fmt).itemsize >= 4 and fmt.isupper():
        values += [2**32 - 1]
    want = trisample.basu_owen_sample(np.array(values, dtype=np.uint32))
    for buffer in (array.array(fmt, values), memoryview(array.array(fmt, values))):
        assert np.array_equal(trisample.basu_owen_sample(buffer), want)
    if fmt.islower():
        with pytest.raises(ValueError, match=r"^u\[1\] = -1 is out of range"):
            trisample.basu_owen_sample(memoryview(array.array(fmt, [0, -1])))
    if array.array(fmt).itemsize == 8:
        with pytest.raises(ValueError, match=r"^u\[0\] = 4294967296 is out of range"):
            trisample.basu_owen_sample(memoryview(array.array(fmt, [2**32])))


def test_memoryviews_of_float_formats_and_strided_views():
    with pytest.raises(TypeError, match=r"^u must hold integers, got floats"):
        trisample.basu_owen_sample(memoryview(array.array("d", [1.0, 2.0])))
    f = array.array("f", [0.25, 0.5])
    assert np.array_equal(trisample.basu_owen_sample_f32(memoryview(f)), trisample.basu_owen_sample_f32(np.float32([0.25, 0.5])))
    # A strided memoryview and a 2-D one (cast with a shape).
    m = memoryview(array.array("I", [1, 99, 5, 99, 2**31, 99]))[::2]
    assert np.array_equal(trisample.basu_owen_sample(m), trisample.basu_owen_sample([1, 5, 2**31]))
    words = array.array("I", trisample.basu_owen_sample(U1).ravel().tolist())
    shaped = memoryview(words).cast("B").cast("I", (4, 3))
    assert np.array_equal(trisample.basu_owen_invert(shaped), U1)


def test_array_methods_subclasses_and_to_numpy():
    class Wrapper:
        def __array__(self, dtype=None, copy=None):
            return np.array([1, 5, 2**31, 2**32 - 1], dtype=np.int64)

    assert np.array_equal(trisample.basu_owen_sample(Wrapper()), trisample.basu_owen_sample(U1))

    class OnlyToNumpy:  # pandas-like, without __array__: numpy sees one object
        def to_numpy(self):
            return U1

    with pytest.raises(TypeError, match=r"^u = <.*OnlyToNumpy.*> is not an integer"):
        trisample.basu_owen_sample(OnlyToNumpy())
    with pytest.raises(ValueError, match=r"^vertices must have shape \(V, 3\), got shape \(\)"):
        trisample.Mesh(OnlyToNumpy(), SQUARE_F)

    class Sub(np.ndarray):
        pass

    sub = np.asarray(U1).view(Sub)
    got = trisample.basu_owen_sample(sub)
    assert type(got) is np.ndarray and np.array_equal(got, trisample.basu_owen_sample(U1))
    with pytest.warns(PendingDeprecationWarning):
        mat = np.matrix([[1, 5], [2**31, 2**32 - 1]], dtype=np.uint32)
    b = trisample.basu_owen_sample(mat)
    assert type(b) is np.ndarray and b.shape == (2, 2, 3)
    assert np.array_equal(b.reshape(4, 3), trisample.basu_owen_sample(U1))


def test_integer_vertices_are_exact_or_refused():
    # Compared in float64 before, 2^53 + 1 and 2^64 - 1 passed as "exact" float32s.
    for big, dtype in [(2**53 + 1, np.int64), (2**64 - 1, np.uint64), (2**24 + 1, np.int32), (-(2**24) - 1, np.int64)]:
        with pytest.raises(ValueError, match=r"^vertices\[1\] = .* is not exactly a float32"):
            trisample.Mesh(np.array([[0, 0, 0], [big, 0, 0], [0, 1, 0]], dtype=dtype), [[0, 1, 2]])
    # In a list with a negative number numpy makes float64 of them, rounding 2^64 - 1.
    with pytest.raises(ValueError, match=r"^vertices\[1\] = \[18446744073709551615, 0, 0\] is not exactly"):
        trisample.Mesh([[0, 0, 0], [2**64 - 1, 0, 0], [-1, 1, 0]], [[0, 1, 2]])
    with pytest.raises(ValueError, match=r"^vertices\[2\] = \[0.5, 9007199254740993, 0\] is not exactly"):
        trisample.Mesh([[0, 0, 0], [1, 0, 0], [0.5, 2**53 + 1, 0]], [[0, 1, 2]])
    # 2^60 and 2^24 are float32 values: the triangle (0, 0, 0), (2^60, 0, 0), (0, 1, 0)
    # has area 2^59 exactly.
    m = trisample.Mesh(np.array([[0, 0, 0], [2**60, 0, 0], [0, 1, 0]], dtype=np.int64), [[0, 1, 2]])
    assert m.area == 2.0**59
    assert trisample.Mesh(np.array([[0, 0, 0], [2**24, 0, 0], [0, 2, 0]], dtype=np.uint64), [[0, 1, 2]]).area == 2.0**24


# --- axes, counts, read_obj ---------------------------------------------------------


def test_numpys_limit_on_axes_is_named():
    deep = np.zeros((1,) * MAX_DIMS, np.uint32)
    for name in ("basu_owen_sample", "basu_owen_sample_f32"):
        x = deep if name == "basu_owen_sample" else deep.astype(np.float32)
        with pytest.raises(ValueError, match=rf"^u has {MAX_DIMS} axes: the result would have {MAX_DIMS + 1}"):
            getattr(trisample, name)(x)
    # The maps that keep the number of axes take the deepest arrays numpy has.
    u = np.zeros((1,) * (MAX_DIMS - 1) + (2,), np.uint32)
    assert trisample.square_root_sample(u).shape == (1,) * (MAX_DIMS - 1) + (3,)
    b = trisample.basu_owen_sample(np.zeros((1,) * (MAX_DIMS - 1), np.uint32))
    assert trisample.basu_owen_invert(b).shape == (1,) * (MAX_DIMS - 1)


@pytest.mark.parametrize("f", [trisample.van_der_corput4, trisample.sobol02], ids=["van_der_corput4", "sobol02"])
def test_a_count_past_the_limit_is_refused_before_allocating(f):
    # Before: a 16 GiB array, or numpy's MemoryError not naming count.
    for n in (2**30 + 1, 2**32):
        with pytest.raises(ValueError, match=rf"^count = {n} is more than one call returns: at most 2\^30"):
            f(n)
    with pytest.raises(ValueError, match=r"^count = 4294967297 is out of range"):
        f(2**32 + 1)
    # The end of the sequence, in a piece.
    assert len(f(3, start=2**32 - 3)) == 3


def test_an_allocation_failure_names_count(monkeypatch):
    def refuse(*args, **kwargs):
        raise MemoryError("Unable to allocate")

    monkeypatch.setattr(trisample.np, "empty", refuse)
    for f in (trisample.van_der_corput4, trisample.sobol02):
        with pytest.raises(MemoryError, match=r"^count = 1000: the output"):
            f(1000)


def test_read_obj_errors_name_the_path(tmp_path):
    missing = tmp_path / "missing.obj"
    with pytest.raises(FileNotFoundError) as info:
        trisample.read_obj(missing)
    assert info.value.filename == str(missing) and str(missing) in str(info.value)
    with pytest.raises(IsADirectoryError) as info:
        trisample.read_obj(tmp_path)
    assert info.value.filename == str(tmp_path) and str(tmp_path) in str(info.value)
    with pytest.raises(FileNotFoundError) as info:
        trisample.read_obj(str(missing).encode())
    assert info.value.filename == str(missing)
    with pytest.raises(ValueError, match=r"^path: 'a\\x00b' cannot be opened"):
        trisample.read_obj("a\0b")
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nf 1 2 x\n")
    with pytest.raises(ValueError, match=rf"^path: {re.escape(str(bad))} is not a valid OBJ file"):
        trisample.read_obj(bad)


# --- docs/python.md's example -------------------------------------------------------


def test_the_docs_example_runs_as_written():
    text = (REPO / "docs/python.md").read_text()
    section = text.split("\n## Example\n", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(blocks) >= 2, "the example's code blocks"
    namespace: dict = {}
    for code in blocks:
        exec(compile(code, "docs/python.md", "exec"), namespace)
    # The headline example's values, against the cube's own numbers: area 6, the
    # integral of |p|^2 over its surface 7, 10,000 points in 12 equal faces.
    assert namespace["mesh"].area == 6.0
    assert abs(namespace["estimate"] - 7).max() < 0.01
    counts = np.bincount(namespace["face"], minlength=12)
    assert counts.sum() == 10_000 and set(counts.tolist()) <= {833, 834}
