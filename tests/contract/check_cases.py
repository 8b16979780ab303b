#!/usr/bin/env python3
"""Recompute every expected value of cases.txt from an independent reference.

Nothing here calls the crate. The references:
- Basu-Owen words: the seed's reference digit loop in exact integers, with the crate's
  documented rounding (b0, b1 the nearest 0.32 values of the centroid, b2 = 2^32 - b0 - b1);
- inversion: a sample whose words are those of a vertex's or point's cell (the loop again);
- areas: exact rational arithmetic (fractions.Fraction) on the f32- or i32-rounded
  inputs, |e0 x e1| / 2, and the f32 rounding of the result where the surface returns f32
  (underflow to 0, overflow to inf);
- solid angles: Van Oosterom and Strackee's formula in f64;
- light_choice: the documented rule with exact rational comparisons of squares;
- light sampling: pbrt-v4's published formulas (BilinearPDF; the solid-angle gates
  3e-4 and 6.22 sr on Van Oosterom and Strackee's solid angle in f64; the area density
  r^2 / (A |cos|) at the ray's hit point), with exact rational tests for degenerate
  lights and receivers on the light's plane;
- generators: the count asked for, or the documented error for counts outside the domain;
- error fields: the lengths a call needs and is given, from the op's definition (a batch
  needs an output as long as its input; pmj02bn tables need the smallest non-zero
  multiple of `sets` at or above their length, found by search, none when `sets` is 0).

Usage: check_cases.py [--write] [cases.txt]. Without --write it exits 1 on the first
case whose expectation disagrees (CI); with --write it fills in every `value x` and the
`words` of basu_owen_sample (for new cases).
"""
import math
import struct
import sys
from fractions import Fraction
from pathlib import Path

U32 = 1 << 32


def parse_int(tok):
    try:
        return int(tok)
    except ValueError:
        return None


def f32(tok):
    """The f32 a surface stores for the token (round to nearest even), or None."""
    try:
        x = float(tok)
    except ValueError:
        return None
    if math.isnan(x) or math.isinf(x):
        return x
    try:
        return struct.unpack("f", struct.pack("f", x))[0]
    except OverflowError:
        return math.copysign(math.inf, x)


def round_f32(q: Fraction):
    """Round a non-negative rational to f32 (nearest even), inf past the range."""
    if q == 0:
        return 0.0
    # float(q) rounds correctly to f64; rounding that to f32 can double-round only in
    # the f64 last bits, far below every tolerance of the table.
    x = float(q)
    try:
        return struct.unpack("f", struct.pack("f", x))[0]
    except OverflowError:
        return math.inf


def seed_loop_words(u):
    one = 1 << 16
    a, b, c = (one, 0), (0, one), (0, 0)
    half = lambda p, q: ((p[0] + q[0]) // 2, (p[1] + q[1]) // 2)  # noqa: E731
    for i in range(16):
        d = (u >> (2 * (15 - i))) & 3
        if d == 0:
            a, b, c = half(b, c), half(a, c), half(a, b)
        elif d == 1:
            a, b, c = a, half(a, b), half(a, c)
        elif d == 2:
            a, b, c = half(b, a), b, half(b, c)
        else:
            a, b, c = half(c, a), half(c, b), c
    n0 = a[0] + b[0] + c[0]
    n1 = a[1] + b[1] + c[1]
    # The centroid is n/(3·2^16); its nearest 0.32 value is round(n·2^16/3).
    w0 = round(Fraction(n0 << 16, 3))
    w1 = round(Fraction(n1 << 16, 3))
    return [w0, w1, U32 - w0 - w1]


def cross(e0, e1):
    return [e0[1] * e1[2] - e0[2] * e1[1], e0[2] * e1[0] - e0[0] * e1[2], e0[0] * e1[1] - e0[1] * e1[0]]


def exact_area2x4(v):
    """(2·area)^2 exactly, for 3 vertices of Fractions or ints."""
    a, b, c = v
    e0 = [a[i] - c[i] for i in range(3)]
    e1 = [b[i] - c[i] for i in range(3)]
    n = cross(e0, e1)
    return sum(x * x for x in n)


def sqrt_fraction(q: Fraction):
    """sqrt of a non-negative rational to about 60 significant digits, as a Fraction."""
    if q == 0:
        return Fraction(0)
    scale = 200
    num = q.numerator * (10 ** (2 * scale))
    r = math.isqrt(num // q.denominator)
    return Fraction(r, 10**scale)


def area_triangle(args):
    v = [f32(t) for t in args]
    if any(x is None for x in v):
        return ("skip",)
    if any(math.isnan(x) or math.isinf(x) for x in v):
        return ("error", "non_finite")
    p = [[Fraction(x) for x in v[i : i + 3]] for i in (0, 3, 6)]
    return ("value", round_f32(sqrt_fraction(exact_area2x4(p)) / 2), sqrt_fraction(exact_area2x4(p)) / 2)


def area_fixed(args):
    v = [int(t) for t in args]
    assert all(-(2**31) <= x < 2**31 for x in v)
    p = [v[i : i + 3] for i in (0, 3, 6)]
    exact = sqrt_fraction(Fraction(exact_area2x4(p))) / 2
    return ("value", float(exact), exact)


def solid_angle(args):
    v = [f32(t) for t in args]
    if any(math.isnan(x) or math.isinf(x) for x in v):
        return ("error", "non_finite")
    a, b, c = (v[i : i + 3] for i in (0, 3, 6))
    if any(all(x == 0 for x in p) for p in (a, b, c)):
        return ("error", "zero_length")
    n = lambda p: [x / math.sqrt(sum(y * y for y in p)) for y in [0] for x in p]  # noqa: E731
    a, b, c = n(a), n(b), n(c)
    dot = lambda p, q: sum(x * y for x, y in zip(p, q))  # noqa: E731
    num = dot(a, cross(b, c))
    den = 1 + dot(a, b) + dot(b, c) + dot(c, a)
    omega = abs(2 * math.atan2(num, den))
    return ("value", omega, Fraction(omega))


def light_choice(args):
    *nums, source = args
    v = [f32(t) for t in nums]
    if source == "pbrt":
        return ("choice", "basu-owen")
    light = [[Fraction(x) if math.isfinite(x) else None for x in v[i : i + 3]] for i in (0, 3, 6)]
    point, normal = v[9:12], v[12:15]
    if not all(math.isfinite(x) for x in point + normal):
        return ("choice", "square-root")
    m = cross([light[0][i] - light[2][i] for i in range(3)], [light[1][i] - light[2][i] for i in range(3)])
    m2 = sum(x * x for x in m)
    # Degenerate: zero area, or an area that underflows f32.
    if round_f32(sqrt_fraction(m2) / 2) == 0:
        return ("choice", "square-root")
    x = [Fraction(t) for t in point]
    nrm = [Fraction(t) for t in normal]
    cen = [(light[0][k] + light[1][k] + light[2][k]) / 3 for k in range(3)]
    r2 = max(sum((p[k] - cen[k]) ** 2 for k in range(3)) for p in light)
    to_c = [cen[k] - x[k] for k in range(3)]
    h2 = sum(to_c[k] * m[k] for k in range(3)) ** 2 / m2
    d2 = max(sum(t * t for t in to_c) - h2, Fraction(0))
    above = [sum(nrm[k] * (p[k] - x[k]) for k in range(3)) for p in light]
    cut = min(above) <= 0 < max(above)
    wide = r2 >= h2 and 4 * d2 <= r2  # R/h ≥ 1 and d/R ≤ 1/2
    return ("choice", "basu-owen" if wide or cut else "square-root")


F32_MAX = struct.unpack("f", bytes.fromhex("ffff7f7f"))[0]
MIN_SPHERICAL, MAX_SPHERICAL = 3e-4, 6.22


def bilinear_pdf(args):
    """pbrt-v4's BilinearPDF with the crate's documented clamps: weights to [0, f32::MAX]
    (negative and NaN to 0), 0 outside [0, 1]^2 or for NaN, 1 when every weight is 0;
    exact in rationals, rounded to f32."""
    v = [f32(t) for t in args]
    x, y, *w = v
    w = [0.0 if math.isnan(c) or c < 0 else min(c, F32_MAX) for c in w]
    if math.isnan(x) or math.isnan(y) or not (0 <= x <= 1 and 0 <= y <= 1):
        return ("value", 0.0, Fraction(0))
    w = [Fraction(c) for c in w]
    total = sum(w)
    if total == 0:
        return ("value", 1.0, Fraction(1))
    x, y = Fraction(x), Fraction(y)
    bilerp = (1 - x) * (1 - y) * w[0] + x * (1 - y) * w[1] + (1 - x) * y * w[2] + x * y * w[3]
    exact = 4 * bilerp / total
    return ("value", round_f32(exact), exact)


def light_geometry(v):
    """(light vertices, receiver, normal) as Fractions, or None for a non-finite input."""
    if not all(math.isfinite(x) for x in v):
        return None
    q = [Fraction(x) for x in v]
    return [q[0:3], q[3:6], q[6:9]], q[9:12], q[12:15]


def light_strategy_of(v):
    """The gates of pbrt-v4's Triangle::Sample: 'none', 'area' or 'spherical', and the
    solid angle (f64) for the last two."""
    g = light_geometry(v)
    if g is None:
        return ("none", None)
    (a, b, c), x, _ = g
    n = cross([b[i] - a[i] for i in range(3)], [c[i] - a[i] for i in range(3)])
    if all(t == 0 for t in n):
        return ("none", None)  # degenerate light
    if sum(n[i] * (x[i] - a[i]) for i in range(3)) == 0:
        return ("none", None)  # the receiver on the light's plane
    dirs = []
    for p in (a, b, c):
        d = [float(p[i] - x[i]) for i in range(3)]
        length = math.sqrt(sum(t * t for t in d))
        dirs.append([t / length for t in d])
    da, db, dc = dirs
    dot = lambda p, q: sum(s * t for s, t in zip(p, q))  # noqa: E731
    omega = abs(2 * math.atan2(dot(da, cross(db, dc)), 1 + dot(da, db) + dot(db, dc) + dot(dc, da)))
    # A case this close to a gate would test rounding, not the rule: keep the table clear.
    for gate in (MIN_SPHERICAL, MAX_SPHERICAL):
        assert abs(omega - gate) > 1e-3 * gate, f"solid angle {omega} too close to a gate"
    return ("spherical" if MIN_SPHERICAL <= omega <= MAX_SPHERICAL else "area", omega)


def light_is_finite(v):
    """A light is a `Triangle<3>`: `Triangle::new` refuses a NaN or infinite vertex."""
    return all(math.isfinite(x) for x in v[:9])


def light_strategy(args):
    v = [f32(t) for t in args]
    if not light_is_finite(v):
        return ("error", "non_finite")
    return ("choice", light_strategy_of(v)[0])


def light_pdf(args):
    """pbrt-v4's Triangle::PDF(ctx, wi) for the cases the table has: 0 for no strategy, a
    zero or non-finite direction or a ray that misses; r^2 / (A |cos|) by area; 1 / Omega
    by solid angle with a zero normal (no warp). Cases with a warp are the Rust tests'."""
    v = [f32(t) for t in args]
    if not light_is_finite(v):
        return ("error", "non_finite")
    strategy, omega = light_strategy_of(v[:15])
    d = v[15:18]
    zero = ("value", 0.0, Fraction(0))
    if strategy == "none" or not all(math.isfinite(t) for t in d) or all(t == 0 for t in d):
        return zero
    (a, b, c), x, normal = light_geometry(v[:15])
    d = [Fraction(t) for t in d]
    pa, pb, pc = ([p[i] - x[i] for i in range(3)] for p in (a, b, c))
    s = [sum(d[i] * m[i] for i in range(3)) for m in (cross(pb, pc), cross(pc, pa), cross(pa, pb))]
    n = cross([b[i] - a[i] for i in range(3)], [c[i] - a[i] for i in range(3)])
    denom = sum(n[i] * d[i] for i in range(3))
    if not (all(t >= 0 for t in s) or all(t <= 0 for t in s)) or denom == 0:
        return zero
    t = sum(n[i] * pa[i] for i in range(3)) / denom  # hit point x + t·d
    if t <= 0:
        return zero
    if strategy == "area":
        d2 = sum(u * u for u in d)
        r2 = t * t * d2
        # |cos| = |n·d| / (|n| |d|), A = |n| / 2: r^2 / (A |cos|) = 2 r^2 |d| / |n·d|
        exact = 2 * r2 * sqrt_fraction(d2) / abs(denom)
        return ("value", round_f32(exact), exact)
    assert all(t == 0 for t in normal), "the table's spherical pdf cases have no warp"
    return ("value", round_f32(Fraction(1 / omega)), Fraction(1 / omega))


def count_op(limit_ok):
    def f(args):
        n = parse_int(args[0]) if len(args) == 1 else None
        if n is None or n < 0:
            return ("error", "invalid_argument")
        return limit_ok(n)

    return f


def pmj_count(n):
    if 1 <= n <= 65536 and n & (n - 1) == 0:
        return ("count", n)
    return ("error", "unsupported_count")


def bo_sample(args):
    u = parse_int(args[0]) if len(args) == 1 else None
    if u is None or not 0 <= u < U32:
        return ("error", "invalid_argument")
    return ("words", seed_loop_words(u))


def bo_invert(args):
    if len(args) != 3:
        return ("error", "length")
    w = [parse_int(t) for t in args]
    if any(x is None or not 0 <= x < U32 for x in w):
        return ("error", "invalid_argument")
    if sum(w) != U32:
        return ("error", "not_a_point")
    return ("skip",)  # valid words: checked by the runners' round trips


def lengths(args):
    """The op's two non-negative integer arguments."""
    v = [parse_int(t) for t in args]
    assert len(v) == 2 and all(x is not None and x >= 0 for x in v), f"two lengths: {args}"
    return v


def slice_op(args):
    """A batch of `n` inputs into an output with room for `m` points: it needs `n`."""
    n, m = lengths(args)
    return ("count", n) if m == n else ("error", "length", n, m)


def pmj02bn_tables(args):
    """`given` points of tables for `sets` sequences: they need a whole, non-zero number
    of points per sequence, the smallest such length at or above `given` (0 when `sets` is
    0: no length has a whole number of points in each of no sequences)."""
    sets, given = lengths(args)
    if sets == 0:
        return ("error", "length", 0, given)
    needed = next(k for k in range(max(given, 1), given + sets + 1) if k % sets == 0)
    if needed == given:
        return ("count", given // sets)
    return ("error", "length", needed, given)


def roundtrip(args):
    u = parse_int(args[9])
    assert u is not None and 0 <= u < U32
    return ("words", [u])


OPS = {
    "basu_owen_sample": bo_sample,
    "basu_owen_invert": bo_invert,
    "triangle_area": area_triangle,
    "triangle_roundtrip": roundtrip,
    "fixed_triangle_area": area_fixed,
    "spherical_solid_angle": solid_angle,
    "van_der_corput4": count_op(lambda n: ("count", n) if n <= U32 else ("error", "index_overflow")),
    "sobol02": count_op(lambda n: ("count", n) if n <= U32 else ("error", "index_overflow")),
    "pmj02": count_op(pmj_count),
    "light_choice": light_choice,
    "bilinear_pdf": bilinear_pdf,
    "light_strategy": light_strategy,
    "light_pdf": light_pdf,
    "basu_owen_sample_slice": slice_op,
    "basu_owen_invert_slice": slice_op,
    "pmj02bn_tables": pmj02bn_tables,
}


def main():
    write = "--write" in sys.argv
    paths = [a for a in sys.argv[1:] if not a.startswith("--")]
    path = Path(paths[0]) if paths else Path(__file__).with_name("cases.txt")
    out, bad, seen, n = [], 0, set(), 0
    for line in path.read_text().splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            out.append(line)
            continue
        fields = [f.strip() for f in line.split("|")]
        assert len(fields) == 4, f"not four fields: {line}"
        cid, op, args, expect = fields
        assert cid not in seen, f"duplicate id {cid}"
        seen.add(cid)
        n += 1
        ref = OPS[op](args.split())
        exp = expect.split()
        ok = True
        if ref[0] == "skip":
            pass
        elif ref[0] == "error" and len(ref) == 4:
            # A length error's fields: they must differ, or swapping them would pass.
            _, kind, needed, given = ref
            assert needed != given, f"{cid}: needed = given = {needed}, a swap could not fail"
            ok = exp == ["error", kind, "needed", str(needed), "given", str(given)]
        elif ref[0] == "error":
            ok = exp == ["error", ref[1]]
        elif ref[0] == "words":
            if write and exp[0] == "words":
                exp = ["words"] + [str(w) for w in ref[1]]
            ok = exp == ["words"] + [str(w) for w in ref[1]]
        elif ref[0] == "count":
            ok = exp == ["count", str(ref[1])]
        elif ref[0] == "choice":
            ok = exp == ["choice", ref[1]]
        elif ref[0] == "value":
            _, rounded, exact = ref
            if exp[0] != "value" or len(exp) != 4 or exp[2] != "rel":
                ok = False
            else:
                if write and exp[1] == "x":
                    exp[1] = repr(float(exact))
                v, rel = float(exp[1]), float(exp[3])
                if math.isinf(rounded) or rounded == 0:
                    # The surface's f32 result is exactly this.
                    ok = float(exp[1]) == rounded and rel == 0
                else:
                    # The table's value is the exact one to f64 precision, and the f32
                    # rounding of the exact value is within the tolerance.
                    ok = abs(Fraction(v) - exact) <= exact * Fraction(1, 10**15) and abs(
                        rounded - float(exact)
                    ) <= rel * float(exact)
        if not ok:
            bad += 1
            print(f"{path.name}: {cid}: expected {' '.join(exp)!r}, reference gives {ref}")
        out.append(" | ".join([cid, op, args, " ".join(exp)]) if write else line)
    if write:
        path.write_text("\n".join(out) + "\n")
    if bad:
        sys.exit(1)
    print(f"contract cases: {n} checked against independent references")


if __name__ == "__main__":
    main()
