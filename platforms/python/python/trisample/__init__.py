"""Exact, low-discrepancy points on triangles and triangle meshes, numpy in and out.

The Python face of the Rust crate ``trisample`` (docs/python.md): the Basu-Owen,
square-root and low-distortion maps from 32-bit samples to barycentric coordinates
and back, a mesh sampler with exact counts, a fixed seed's points identical on every
machine (and to the ``trisample mesh`` command line), and the generators that feed
them.

Samples are ``uint32`` words: the fraction ``u / 2^32``. Barycentric words are the
raw ``U0.32`` coordinates, three that add up to exactly ``2^32``.

>>> import trisample
>>> trisample.basu_owen_sample([0x80000000]).tolist()
[[715827883, 2863311531, 715827882]]
>>> trisample.basu_owen_invert([[715827883, 2863311531, 715827882]]).tolist()
[2147483648]

Arguments are checked, never cast silently: a float where an integer belongs is a
``TypeError``, a value out of range a ``ValueError``, a face index past the vertices
an ``IndexError``; each message names the argument. A masked array (``numpy.ma``) is a
``TypeError`` wherever an array goes (its hidden data is never read); object arrays,
lists of Python ints of any size, memoryviews and ``__array__`` objects are read
exactly and checked as their values.

>>> import numpy as np
>>> trisample.basu_owen_sample(np.ma.masked_array([1, 2**40 + 5], mask=[0, 1]))
Traceback (most recent call last):
    ...
TypeError: u is a masked array (numpy.ma.MaskedArray, 1 of 2 entries masked): ...
"""

from __future__ import annotations

import numbers
import operator
import os
import warnings

import numpy as np

from . import _trisample

__version__ = "0.2.0"

__all__ = [
    "Mesh",
    "basu_owen_invert",
    "basu_owen_invert_f32",
    "basu_owen_sample",
    "basu_owen_sample_f32",
    "low_distortion_invert",
    "low_distortion_invert_f32",
    "low_distortion_sample",
    "low_distortion_sample_f32",
    "pmj02",
    "read_obj",
    "sobol02",
    "square_root_invert",
    "square_root_invert_f32",
    "square_root_sample",
    "square_root_sample_f32",
    "van_der_corput4",
]

_U32_MAX = 0xFFFF_FFFF
_RAGGED = getattr(
    getattr(np, "exceptions", np), "VisibleDeprecationWarning", DeprecationWarning
)
_METHODS = ("cp", "owen4", "exact", "random")
_RANDOMIZATIONS = ("none", "cranley-patterson", "xor", "owen2", "owen4")


# --- argument checks ---------------------------------------------------------------


def _where(name, shape, flat_index):
    """``name[i, j]`` of the element at ``flat_index`` of an array of ``shape``."""
    if len(shape) == 0:
        return name
    index = np.unravel_index(int(flat_index), shape)
    return f"{name}[{', '.join(str(int(i)) for i in index)}]"


def _max_dims():
    """numpy's limit on the number of axes of an array (64 in numpy 2, 32 before)."""
    for n in (64, 32):
        try:
            np.empty((1,) * n, dtype=np.uint8)
            return n
        except ValueError:
            pass
    return 32


_MAX_DIMS = _max_dims()
_PLAIN = (int, float, complex, str, bytes)


def _masked_error(name, x, how="is"):
    """The TypeError for a masked array (numpy.ma) given as ``name``."""
    mask = np.ma.getmaskarray(x)
    return TypeError(
        f"{name} {how} a masked array (numpy.ma.MaskedArray, {int(mask.sum())} of {mask.size} "
        "entries masked): a masked entry has no value, and its hidden data is not read; "
        f"pass {name}.filled(value) or np.asarray({name}) (the data, masked entries "
        "included) to say which values are meant"
    )


def _refuse_masked(name, x):
    if isinstance(x, np.ma.MaskedArray):
        raise _masked_error(name, x)


def _refuse_masked_inside(name, x, depth=0):
    """A masked array (or an ``__array__`` object giving one) anywhere in nested lists
    and tuples: numpy would read its data, masked entries included."""
    if depth > _MAX_DIMS:
        return  # too deep for numpy: np.asarray refuses it
    for v in x:
        if type(v) in _PLAIN or type(v) is np.ndarray:
            continue
        if isinstance(v, (list, tuple)):
            _refuse_masked_inside(name, v, depth + 1)
        elif isinstance(v, np.ma.MaskedArray) or (
            hasattr(v, "__array__") and isinstance(_asanyarray(name, v), np.ma.MaskedArray)
        ):
            raise TypeError(
                f"{name} holds a masked array (numpy.ma.MaskedArray): a masked entry has "
                "no value, and its hidden data is not read; fill it first (.filled(value))"
            )


def _asanyarray(name, x):
    try:
        with warnings.catch_warnings():
            # numpy < 1.24 makes an object array of a ragged list, with this warning.
            warnings.simplefilter("error", _RAGGED)
            return np.asanyarray(x)
    except (ValueError, TypeError, OverflowError, _RAGGED) as e:
        raise ValueError(f"{name}: not an array of numbers ({e})") from None


def _array(name, x, grow=0):
    """``x`` as a plain numpy array (no copy for an array), the one conversion of every
    array argument: a masked array (numpy.ma, also one an ``__array__`` method returns
    or one inside a list) is a TypeError naming ``name``; another ndarray subclass
    (np.matrix, np.memmap) is read as the plain array it holds; lists, tuples, buffers
    (memoryview, bytearray, array.array) and ``__array__`` objects go through
    ``np.asanyarray`` (a failure is a ValueError naming ``name``); an array whose result
    would have more axes than numpy allows (``grow`` more than ``x``) is a ValueError."""
    _refuse_masked(name, x)
    if isinstance(x, np.ndarray):
        a = x if type(x) is np.ndarray else np.asarray(x)
    else:
        interface = getattr(x, "__array_interface__", None)
        if isinstance(interface, dict) and interface.get("mask") is not None:
            raise TypeError(
                f"{name} has a mask (its __array_interface__ has one, which numpy ignores): "
                "a masked entry has no value; pass the filled values"
            )
        if isinstance(x, (list, tuple)):
            _refuse_masked_inside(name, x)
        a = _asanyarray(name, x)
        if isinstance(a, np.ma.MaskedArray):
            raise _masked_error(name, a, f"({type(x).__name__}) gives")
        a = np.asarray(a)
    if a.ndim + grow > _MAX_DIMS:
        raise ValueError(
            f"{name} has {a.ndim} axes: the result would have {a.ndim + grow}, more than "
            f"numpy's {_MAX_DIMS}"
        )
    return a


def _all_integers(x):
    """``x`` (a list or tuple numpy made floats of) as an object array if every value
    in it is an integer (``[-1, 2**63]`` is float64 to numpy), else None."""
    try:
        o = np.array(x, dtype=object)
    except (ValueError, TypeError, OverflowError):
        return None
    flat = o.ravel()
    ok = all(isinstance(v, numbers.Integral) and not isinstance(v, (bool, np.bool_)) for v in flat)
    return o if ok and flat.size else None


def _integers(name, x, lo, hi, what, error=ValueError, grow=0):
    """An integer array of any dtype (or a list of ints) with every value in
    ``lo..=hi``, as a C-contiguous ``uint32`` array of the same shape. Floats, booleans,
    strings and other objects are a TypeError; values out of range ``error``."""
    a = _array(name, x, grow)
    kind = a.dtype.kind
    if kind == "f" and isinstance(x, (list, tuple)):
        # Python ints numpy could not hold in one integer dtype: checked exactly.
        o = _all_integers(x)
        if o is not None:
            a, kind = o, "O"
    if a.dtype == np.uint32 and lo == 0 and hi == _U32_MAX:
        return np.asarray(a, order="C")
    if kind == "O":
        flat = a.ravel()
        for k, v in enumerate(flat):
            if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Integral):
                raise TypeError(
                    f"{_where(name, a.shape, k)} = {v!r} is not an integer: {what}"
                )
        values = [int(v) for v in flat]
        for k, v in enumerate(values):
            if not lo <= v <= hi:
                raise error(f"{_where(name, a.shape, k)} = {v} is out of range: {what}")
        return np.array(values, dtype=np.uint32).reshape(a.shape)
    if a.size == 0 and kind in "biufc":
        # No value to convert (np.asarray([]) is float64): only the shape matters.
        return np.zeros(a.shape, dtype=np.uint32)
    if kind not in "iu":
        got = {"b": "booleans", "f": "floats", "c": "complex numbers"}.get(kind, "values")
        raise TypeError(
            f"{name} must hold integers, got {got} (dtype {a.dtype}): {what}; "
            "nothing is cast (convert explicitly, e.g. with .astype(np.uint32))"
        )
    # min and max first: no temporary array unless a value is out of range.
    if a.size and (int(a.min()) < lo or int(a.max()) > hi):
        k = int(np.flatnonzero((a < lo) | (a > hi))[0])
        v = int(a.ravel()[k])
        raise error(f"{_where(name, a.shape, k)} = {v} is out of range: {what}")
    return np.asarray(a, dtype=np.uint32, order="C")


def _u32_words(name, x, what="samples are integers in 0..2^32 (u / 2^32, uint32)", grow=0):
    return _integers(name, x, 0, _U32_MAX, what, grow=grow)


def _floats32(name, x, grow=0):
    """A float array as ``(original, C-contiguous float32)``: float64 is rounded to the
    nearest float32 (the one conversion of the _f32 forms); integers and everything
    else are a TypeError. NaN and infinity are found by the native loop
    (:func:`_not_finite`)."""
    a = _array(name, x, grow)
    if a.dtype == np.float32:
        return a, np.asarray(a, order="C")
    if a.size == 0 and a.dtype.kind in "biuf":
        return a, np.zeros(a.shape, dtype=np.float32)
    if a.dtype.kind != "f":
        raise TypeError(
            f"{name} must hold floats (float32 or float64), got dtype {a.dtype}; "
            "uint32 sample words go to the integer forms (without _f32)"
        )
    with np.errstate(over="ignore", invalid="ignore"):
        return a, np.asarray(a, dtype=np.float32, order="C")


def _trailing(name, a, n, what):
    """Checks that ``a``'s last axis has ``n`` entries."""
    if a.ndim == 0 or a.shape[-1] != n:
        raise ValueError(f"{name} must have shape (..., {n}) ({what}), got shape {a.shape}")


def _int(name, x, lo, hi, what):
    """A Python integer in ``lo..=hi`` (ints and numpy integers; not bool, not float)."""
    _refuse_masked(name, x)
    if isinstance(x, (bool, np.bool_)):
        raise TypeError(f"{name} must be an integer, got {x!r}")
    try:
        v = operator.index(x)
    except TypeError:
        raise TypeError(f"{name} must be an integer, got {type(x).__name__} {x!r}") from None
    if not lo <= v <= hi:
        raise ValueError(f"{name} = {v} is out of range: {what}")
    return v


def _count(x, hi=1 << 32):
    return _int("count", x, 0, hi, f"a count is an integer in 0..={hi}")


def _seed(x):
    return _int("seed", x, 0, _U32_MAX, "a seed is an integer in 0..2^32 (u32)")


def _row(name, shape, index):
    """``name[i, j]``: the row (all but the last axis) at flat row ``index``."""
    return _where(name, shape[:-1], index)


def _not_a_point(name, shape, index):
    return ValueError(
        f"{_row(name, shape, index)} is not a point: its three words do not add up to "
        "2^32 (exactly one)"
    )


def _not_finite(name, original, converted, row, width):
    """The ValueError for the first non-finite value in row ``row`` (``width`` values a
    row, flat) of ``converted``: NaN or infinite, or a float64 beyond float32."""
    flat = converted.reshape(-1)
    k = width * row + int(np.flatnonzero(~np.isfinite(flat[width * row : width * (row + 1)]))[0])
    v = float(original.reshape(-1)[k])
    where = _where(name, original.shape, k)
    if np.isfinite(v):
        return ValueError(f"{where} = {v} is beyond the float32 range")
    return ValueError(f"{where} = {v} is not finite")


# --- the maps ----------------------------------------------------------------------


def _sample(family, u, width):
    if width == 1:
        a = _u32_words("u", u, grow=1)
        shape = a.shape
    else:
        a = _u32_words("u", u)
        _trailing("u", a, 2, "[u0, u1] sample pairs")
        shape = a.shape[:-1]
    out = np.empty(shape + (3,), dtype=np.uint32)
    _trisample.map_sample(family, a.reshape(-1), out.reshape(-1))
    return out


def _invert(family, b, width):
    a = _u32_words("b", b, "barycentric words are integers in 0..2^32 (uint32)")
    _trailing("b", a, 3, "raw barycentric words [b0, b1, b2]")
    shape = a.shape[:-1] + (() if width == 1 else (2,))
    out = np.empty(shape, dtype=np.uint32)
    bad = _trisample.map_invert(family, a.reshape(-1), out.reshape(-1))
    if bad is not None:
        raise _not_a_point("b", a.shape, bad)
    return out


def _sample_f32(family, u, width):
    orig, a = _floats32("u", u, grow=1 if width == 1 else 0)
    if width == 1:
        shape = a.shape
    else:
        _trailing("u", a, 2, "[u0, u1] sample pairs")
        shape = a.shape[:-1]
    out = np.empty(shape + (3,), dtype=np.float32)
    bad = _trisample.map_sample_f32(family, a.reshape(-1), out.reshape(-1))
    if bad is not None:
        raise _not_finite("u", orig, a, bad, width)
    return out


def _invert_f32(family, b, width):
    orig, a = _floats32("b", b)
    _trailing("b", a, 3, "barycentric coordinates [b0, b1, b2]")
    shape = a.shape[:-1] + (() if width == 1 else (2,))
    out = np.empty(shape, dtype=np.float32)
    bad = _trisample.map_invert_f32(family, a.reshape(-1), out.reshape(-1))
    if bad is not None:
        raise _not_finite("b", orig, a, bad, 3)
    return out


def basu_owen_sample(u):
    """Basu-Owen: each uint32 sample (``u / 2^32``) to its point, the raw words
    ``[b0, b1, b2]`` (uint32, adding up to exactly ``2^32``).

    ``u``: integers of any shape (any integer dtype or a list, every value in
    ``0..2^32``); the result has shape ``u.shape + (3,)``. Base-4 van der Corput
    samples put ``4^k`` points one in each level-``k`` sub-triangle.

    >>> import trisample
    >>> trisample.basu_owen_sample([0, 0x80000000]).tolist()
    [[1431655765, 1431655765, 1431655766], [715827883, 2863311531, 715827882]]
    >>> int(trisample.basu_owen_sample(12345).sum(dtype="uint64")) == 2**32
    True
    """
    return _sample("basu_owen", u, 1)


def basu_owen_invert(b):
    """The inverse of :func:`basu_owen_sample`: raw words ``[b0, b1, b2]`` (last axis
    of 3, uint32, adding up to ``2^32``) to the sample whose cell holds the point.

    A row that is not a point is a ``ValueError`` naming it.

    >>> import trisample
    >>> trisample.basu_owen_invert([[715827883, 2863311531, 715827882]]).tolist()
    [2147483648]
    >>> u = trisample.van_der_corput4(8)
    >>> bool((trisample.basu_owen_invert(trisample.basu_owen_sample(u)) == u).all())
    True
    """
    return _invert("basu_owen", b, 1)


def square_root_sample(u):
    """The traditional square-root map: sample pairs ``[u0, u1]`` (last axis of 2,
    uint32) to raw words ``[b0, b1, b2]`` (shape ``u.shape[:-1] + (3,)``).

    >>> import trisample
    >>> trisample.square_root_sample([[0, 0], [1 << 30, 1 << 31]]).tolist()
    [[4294920955, 0, 46341], [2147483648, 1073741824, 1073741824]]
    """
    return _sample("square_root", u, 2)


def square_root_invert(b):
    """The inverse of :func:`square_root_sample`: raw words (last axis of 3) to sample
    pairs ``[u0, u1]`` (uint32).

    >>> import trisample
    >>> u = trisample.sobol02(4)
    >>> bool((trisample.square_root_invert(trisample.square_root_sample(u)) == u).all())
    True
    """
    return _invert("square_root", b, 2)


def low_distortion_sample(u):
    """Heitz's low-distortion map (pbrt-v4's ``SampleUniformTriangle``): sample pairs
    ``[u0, u1]`` (last axis of 2, uint32) to raw words ``[b0, b1, b2]``.

    >>> import trisample
    >>> trisample.low_distortion_sample([[1 << 31, 1 << 31]]).tolist()
    [[1073741824, 1073741824, 2147483648]]
    """
    return _sample("low_distortion", u, 2)


def low_distortion_invert(b):
    """The inverse of :func:`low_distortion_sample`: raw words (last axis of 3) to
    sample pairs ``[u0, u1]`` (uint32).

    >>> import trisample
    >>> b = trisample.low_distortion_sample(trisample.sobol02(16, randomization="owen2", seed=3))
    >>> bool((trisample.low_distortion_sample(trisample.low_distortion_invert(b)) == b).all())
    True
    """
    return _invert("low_distortion", b, 2)


def basu_owen_sample_f32(u):
    """Basu-Owen in float32: samples in ``[0, 1)`` (any shape) to barycentric
    ``[b0, b1, b2]`` float32 (shape ``u.shape + (3,)``).

    ``u`` is float32, or float64 rounded to the nearest float32 (the one conversion of
    the ``_f32`` forms); finite values outside ``[0, 1)`` are clamped into it as the
    crate documents, NaN or infinity is a ``ValueError``, integers a ``TypeError``.

    >>> import trisample
    >>> trisample.basu_owen_sample_f32([0.5]).tolist()
    [[0.1666666716337204, 0.6666666865348816, 0.1666666716337204]]
    """
    return _sample_f32("basu_owen", u, 1)


def basu_owen_invert_f32(b):
    """The inverse of :func:`basu_owen_sample_f32`: barycentric float32 (last axis of
    3) to samples in ``[0, 1)``; NaN or infinity is a ``ValueError``.

    >>> import trisample
    >>> trisample.basu_owen_invert_f32(trisample.basu_owen_sample_f32([0.25])).tolist()
    [0.25]
    """
    return _invert_f32("basu_owen", b, 1)


def square_root_sample_f32(u):
    """The square-root map in float32 (pbrt-v3's formula): pairs ``[u0, u1]`` in
    ``[0, 1)`` (last axis of 2) to ``[b0, b1, b2]`` float32. Inputs as in
    :func:`basu_owen_sample_f32`.

    >>> import trisample
    >>> trisample.square_root_sample_f32([[0.25, 0.5]]).tolist()
    [[0.5, 0.25, 0.25]]
    """
    return _sample_f32("square_root", u, 2)


def square_root_invert_f32(b):
    """The inverse of :func:`square_root_sample_f32`: ``[b0, b1, b2]`` float32 (last
    axis of 3) to pairs ``[u0, u1]``.

    >>> import trisample
    >>> trisample.square_root_invert_f32([[0.5, 0.25, 0.25]]).tolist()
    [[0.25, 0.5]]
    """
    return _invert_f32("square_root", b, 2)


def low_distortion_sample_f32(u):
    """The low-distortion map in float32: pairs ``[u0, u1]`` in ``[0, 1)`` (last axis
    of 2) to ``[b0, b1, b2]`` float32. Inputs as in :func:`basu_owen_sample_f32`.

    >>> import trisample
    >>> b = trisample.low_distortion_sample_f32([[0.25, 0.5]])
    >>> b.shape, str(b.dtype)
    ((1, 3), 'float32')
    """
    return _sample_f32("low_distortion", u, 2)


def low_distortion_invert_f32(b):
    """The inverse of :func:`low_distortion_sample_f32`: ``[b0, b1, b2]`` float32 (last
    axis of 3) to pairs ``[u0, u1]``.

    >>> import trisample
    >>> u = trisample.low_distortion_invert_f32(trisample.low_distortion_sample_f32([[0.25, 0.5]]))
    >>> [round(x, 6) for x in u[0].tolist()]
    [0.25, 0.5]
    """
    return _invert_f32("low_distortion", b, 2)


# --- generators --------------------------------------------------------------------


def _randomization(randomization, seed, what):
    seed = _seed(seed)
    if randomization is None:
        randomization = "none"
    if not isinstance(randomization, str):
        raise TypeError(
            f"randomization must be None or one of {', '.join(_RANDOMIZATIONS)}, "
            f"got {randomization!r}"
        )
    if randomization not in _RANDOMIZATIONS:
        raise ValueError(
            f"randomization must be None or one of {', '.join(_RANDOMIZATIONS)}, "
            f"got {randomization!r}"
        )
    if randomization == "none" and seed != 0:
        raise ValueError(
            f"seed = {seed} seeds nothing: {what} is deterministic without a "
            "randomization (pass randomization='cranley-patterson', 'xor', 'owen2' or 'owen4')"
        )
    return randomization, seed


# The most points one call of van_der_corput4 or sobol02 returns (a 4 GiB or 8 GiB
# array): checked before anything is allocated. The sequences have 2^32 points; a
# longer run is made in pieces (``start``).
_MAX_POINTS = 1 << 30


def _start_count(start, count):
    n = _count(count)
    if n > _MAX_POINTS:
        raise ValueError(
            f"count = {n} is more than one call returns: at most 2^30 = {_MAX_POINTS} points "
            "a call; take a longer run in pieces with start="
        )
    i = _int("start", start, 0, _U32_MAX, "a start index is an integer in 0..2^32")
    if i + n > 1 << 32:
        raise ValueError(
            f"count = {n} from start = {i} runs past the 2^32 points of the sequence"
        )
    return i, n


def _output(name, n, shape):
    """An empty uint32 output array, or a MemoryError naming ``name``."""
    try:
        return np.empty(shape, dtype=np.uint32)
    except MemoryError:
        raise MemoryError(
            f"{name} = {n}: the output, {4 * int(np.prod(shape))} bytes, could not be "
            "allocated; take fewer points a call (start= picks up where a piece ended)"
        ) from None


def van_der_corput4(count, *, randomization=None, seed=0, start=0):
    """``count`` points of the base-4 van der Corput sequence (uint32 samples), from
    index ``start`` (default 0), randomized by ``randomization`` (None,
    ``"cranley-patterson"``, ``"xor"``, ``"owen2"`` or ``"owen4"``) with parameter
    ``seed`` (a u32; a seed without a randomization is a ``ValueError``).

    ``count``: an integer in ``0..=2^30`` (the most points a call returns, 4 GiB),
    ``start + count <= 2^32``. Through :func:`basu_owen_sample`,
    the first ``4^k`` points fall one in each level-``k`` sub-triangle (with
    ``"owen4"`` too). A long sequence can be made in pieces: ``start`` picks up where
    the last piece ended.

    >>> import trisample
    >>> trisample.van_der_corput4(4).tolist()
    [0, 1073741824, 2147483648, 3221225472]
    >>> len(trisample.van_der_corput4(16, randomization="owen4", seed=7))
    16
    >>> trisample.van_der_corput4(2, start=2).tolist()
    [2147483648, 3221225472]
    """
    i, n = _start_count(start, count)
    r, s = _randomization(randomization, seed, "van_der_corput4")
    out = _output("count", n, (n,))
    _trisample.van_der_corput4(r, s, i, out)
    return out


def sobol02(count, *, randomization=None, seed=0, start=0):
    """``count`` points of the Sobol' (0, 2) sequence from index ``start``, shape
    ``(count, 2)`` uint32, randomized as in :func:`van_der_corput4` (each dimension
    with its own parameter derived from ``seed``). ``count`` as there: at most 2^30
    points (8 GiB) a call.

    >>> import trisample
    >>> trisample.sobol02(4).tolist()
    [[0, 0], [2147483648, 2147483648], [1073741824, 3221225472], [3221225472, 1073741824]]
    """
    i, n = _start_count(start, count)
    r, s = _randomization(randomization, seed, "sobol02")
    out = _output("count", n, (n, 2))
    _trisample.sobol02(r, s, i, out.reshape(-1))
    return out


def pmj02(count, *, blue_noise=False, seed=0):
    """The ``count`` points of the progressive multi-jittered (0, 2) set for ``seed``
    (a u32), shape ``(count, 2)`` uint32; ``blue_noise=True`` gives pmj02bn.

    ``count`` must be a power of two in ``1..=65536`` (a ``ValueError`` otherwise).

    >>> import trisample
    >>> p = trisample.pmj02(16, seed=1)
    >>> p.shape, str(p.dtype)
    ((16, 2), 'uint32')
    >>> sorted((p[:, 0] >> 28).tolist()) == list(range(16))  # one per column stratum
    True
    """
    n = _count(count)
    if not isinstance(blue_noise, (bool, np.bool_)):
        raise TypeError(f"blue_noise must be True or False, got {blue_noise!r}")
    s = _seed(seed)
    if n == 0 or n & (n - 1) or n > 65536:
        raise ValueError(f"count = {n} is not supported: pmj02 needs a power of two in 1..=65536")
    out = np.empty((n, 2), dtype=np.uint32)
    _trisample.pmj02(bool(blue_noise), s, out.reshape(-1))
    return out


# --- meshes ------------------------------------------------------------------------


def _vertices(x):
    a = _array("vertices", x)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"vertices must have shape (V, 3), got shape {a.shape}")
    kind = a.dtype.kind
    if kind == "f" and isinstance(x, (list, tuple)):
        # Python ints numpy made floats of (beside a float, a negative number or one past
        # int64): each must be exactly a float32, as an integer array's must.
        o = np.array(x, dtype=object)
        for k, v in enumerate(o.ravel()):
            if isinstance(v, numbers.Integral) and abs(int(v)) > 1 << 24 and int(np.float32(v)) != v:
                raise ValueError(
                    f"vertices[{k // 3}] = {o[k // 3].tolist()} is not exactly a float32 "
                    "(integer coordinates beyond 2^24): pass floats"
                )
    if kind == "f":
        finite = np.isfinite(a)
        if not finite.all():
            v = int(np.flatnonzero(~finite.all(axis=1))[0])
            raise ValueError(f"vertices[{v}] = {a[v].tolist()} has a NaN or infinite coordinate")
        with np.errstate(over="ignore"):
            b = np.asarray(a, dtype=np.float32, order="C")
        if not np.isfinite(b).all():
            v = int(np.flatnonzero(~np.isfinite(b).all(axis=1))[0])
            raise ValueError(f"vertices[{v}] = {a[v].tolist()} is beyond the float32 range")
        return b
    if kind in "iu":
        b = a.astype(np.float32)
        # |x| <= 2^24 is exact in float32; a larger one is compared as Python ints (a
        # float64 comparison would round 2^53 + 1 and 2^64 - 1 as float32 does).
        for k in np.flatnonzero(((a > 1 << 24) | (a < -(1 << 24))).ravel()):
            if int(a.ravel()[k]) != int(b.ravel()[k]):
                v = int(k) // 3
                raise ValueError(
                    f"vertices[{v}] = {a[v].tolist()} is not exactly a float32 "
                    "(integer coordinates beyond 2^24): pass floats"
                )
        return np.asarray(b, order="C")
    raise TypeError(f"vertices must hold floats (float32 or float64), got dtype {a.dtype}")


def _faces(x, vertex_count):
    a = _array("faces", x)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"faces must have shape (F, 3), got shape {a.shape}")
    hi = min(vertex_count - 1, _U32_MAX)
    return _integers(
        "faces",
        x,  # not a: a list numpy made floats of is checked as the integers it holds
        0,
        hi,
        f"a face index is an integer in 0..{vertex_count} (the vertex count)",
        error=IndexError,
    )


def read_obj(path):
    """An OBJ file's ``(vertices, faces)`` as the command line's ``trisample mesh``
    reads it: vertices ``(V, 3)`` float32 (each decimal parsed straight to float32),
    faces ``(F, 3)`` int64 in file order, polygons fanned from their first vertex into
    consecutive triangles, line elements (``l``) not faces, the objects one after
    another. ``Mesh(*read_obj(path))`` then samples the CLI's points for that file.

    A file that cannot be opened is the ``OSError`` ``open(path, "rb")`` gives
    (``FileNotFoundError``, ``IsADirectoryError``, ``PermissionError``: the message and
    the exception's ``filename`` name the path), a file the OBJ reader refuses a
    ``ValueError`` naming the path; the values are checked by :class:`Mesh`.

    >>> import os, tempfile, trisample
    >>> with tempfile.TemporaryDirectory() as d:
    ...     path = os.path.join(d, "quad.obj")
    ...     with open(path, "w") as f:
    ...         _ = f.write("v 0 0 0\\nv 1 0 0\\nv 1 1 0\\nv 0 1 0\\nf 1 2 3 4\\n")
    ...     vertices, faces = trisample.read_obj(path)
    >>> vertices.shape, faces.tolist()
    ((4, 3), [[0, 1, 2], [0, 2, 3]])
    """
    try:
        p = os.fsdecode(os.fspath(path))
    except TypeError:
        raise TypeError(
            f"path must be a str, bytes or os.PathLike, got {type(path).__name__}"
        ) from None
    try:
        with open(p, "rb") as f:
            data = f.read()
    except ValueError as e:  # a NUL in the path
        raise ValueError(f"path: {p!r} cannot be opened ({e})") from None
    try:
        vertices, faces = _trisample.read_obj(data)
    except ValueError as e:
        raise ValueError(f"path: {p} {e}") from None
    return vertices.reshape(-1, 3), faces.astype(np.int64).reshape(-1, 3)


class Mesh:
    """An indexed triangle mesh to sample, uniformly in area.

    ``vertices``: shape ``(V, 3)``, float32 or float64 (rounded to the nearest float32:
    the sampler's positions are float32, as the CLI's), finite. ``faces``: shape
    ``(F, 3)``, integers in ``0..V`` (any integer dtype). Zero-area faces are allowed
    (never chosen) as long as the total area is not zero.

    >>> import numpy as np, trisample
    >>> square = trisample.Mesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
    ...                         [[0, 1, 2], [0, 2, 3]])
    >>> square.area, square.pdf, square.triangle_areas.tolist()
    (1.0, 1.0, [0.5, 0.5])
    >>> points, face, barycentric = square.sample(8, seed=1)
    >>> points.shape, np.bincount(face).tolist()
    ((8, 3), [4, 4])
    """

    __slots__ = ("_native", "_areas")

    def __init__(self, vertices, faces):
        v = _vertices(vertices)
        f = _faces(faces, v.shape[0])
        self._native = _trisample.NativeMesh(v.reshape(-1), f.reshape(-1))
        areas = self._native.triangle_areas()
        areas.flags.writeable = False
        self._areas = areas

    @property
    def area(self) -> float:
        """The total area (float64, the crate's deterministic sum in face order).

        >>> import trisample
        >>> trisample.Mesh([[0, 0, 0], [2, 0, 0], [0, 2, 0]], [[0, 1, 2]]).area
        2.0
        """
        return self._native.area

    @property
    def pdf(self) -> float:
        """The density of the points with respect to area: ``1 / area``.

        >>> import trisample
        >>> trisample.Mesh([[0, 0, 0], [2, 0, 0], [0, 2, 0]], [[0, 1, 2]]).pdf
        0.5
        """
        return self._native.pdf

    @property
    def triangle_areas(self):
        """Each face's area, shape ``(F,)`` float64 (read-only).

        >>> import trisample
        >>> m = trisample.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 0]],
        ...                    [[0, 1, 2], [0, 1, 3]])
        >>> m.triangle_areas.tolist()
        [0.5, 0.0]
        """
        return self._areas

    @property
    def triangle_count(self) -> int:
        """The number of faces ``F``.

        >>> import trisample
        >>> trisample.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]).triangle_count
        1
        """
        return self._native.triangle_count

    def __repr__(self):
        return (
            f"trisample.Mesh({self._native.vertex_count} vertices, "
            f"{self._native.triangle_count} faces, area {self._native.area!r})"
        )

    def sample(self, count, *, sets=1, seed=0, method="cp"):
        """``sets`` sets of ``count`` points, uniform in area, as
        ``(points, face, barycentric)``: shapes ``(count*sets, 3)`` float32,
        ``(count*sets,)`` int64 (the face index) and ``(count*sets, 3)`` float64 (the
        weights of the face's three vertices, in the face's order). Set ``k`` is rows
        ``k*count .. (k+1)*count``.

        The points, their order and their values are those of the command line's
        ``trisample mesh --obj FILE --count N --sets K --seed S`` for the same mesh:

        - ``"cp"`` (default): base-4 van der Corput samples with a Cranley-Patterson
          rotation per set (from ``Pcg32(seed, set)``); every face gets its area's
          share of each set within one point;
        - ``"owen4"``: the same sequence, Owen-scrambled in base 4 per set;
        - ``"exact"``: exactly ``count * A_i / A`` points per face (largest remainder),
          stratified inside each face, the strata shifted per set; deterministic
          counts, so an integral estimate from them is biased;
        - ``"random"``: independent area-weighted random points (what trimesh and
          Open3D do).

        ``count``: an integer in ``0..=2^32``; ``sets``: in ``0..2^32``; ``seed``: a u32.
        The output arrays (44 bytes a point) are the only memory per point; the work
        runs in chunks with the GIL released.

        >>> import numpy as np, trisample
        >>> m = trisample.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
        ...                    [[0, 1, 2], [0, 1, 3], [0, 2, 3]])
        >>> points, face, barycentric = m.sample(6, sets=2, seed=7, method="exact")
        >>> points.shape, face.tolist()
        ((12, 3), [0, 0, 1, 1, 2, 2, 0, 0, 1, 1, 2, 2])
        >>> bool(np.allclose(barycentric.sum(axis=1), 1.0))
        True
        """
        n = _count(count)
        k = _int("sets", sets, 0, _U32_MAX, "sets is an integer in 0..2^32 (u32)")
        s = _seed(seed)
        if not isinstance(method, str):
            raise TypeError(f"method must be one of {', '.join(_METHODS)}, got {method!r}")
        if method not in _METHODS:
            raise ValueError(f"method must be one of {', '.join(_METHODS)}, got {method!r}")
        total = n * k
        try:
            points = np.empty((total, 3), dtype=np.float32)
            face = np.empty(total, dtype=np.int64)
            barycentric = np.empty((total, 3), dtype=np.float64)
        except (MemoryError, ValueError) as e:
            raise MemoryError(
                f"count = {n}, sets = {k}: {total} points need {44 * total} bytes of "
                f"output ({e})"
            ) from None
        self._native.sample(
            n, k, s, method, points.reshape(-1), face, barycentric.reshape(-1)
        )
        return points, face, barycentric
