#!/usr/bin/env python3
"""Run the usage examples (examples/*.rs) and check what they print against values
computed here, independently of the crate:

- area_light: every pixel's estimate within 0.1 % of the exact irradiance, recomputed
  from the printed scene with Lambert's polygon formula;
- mesh: the counts sum to N, each within one of N·area/total (areas recomputed from the
  printed vertices), zero for the degenerate triangles, each triangle's level-1
  sub-triangle counts within one of count/4, and every printed point on its triangle;
- firmware: 64 distinct probes inside the pad, one in each of its 64 level-3
  sub-triangles (found from the coordinates with exact rationals), and their mean
  within 1 mm of the pad's centroid.

Usage: python3 tools/check_examples.py [NAME...]   (all three by default; run from
the repository root, CARGO_TARGET_DIR is honoured)."""

import json
import math
import re
import subprocess
import sys
from fractions import Fraction

AREA_LIGHT_TOLERANCE = 1e-3


def run(name):
    out = subprocess.run(["cargo", "run", "--quiet", "--example", name],
                         check=True, capture_output=True, text=True).stdout
    return out.splitlines()


def fail(name, msg):
    sys.exit(f"check_examples: {name}: {msg}")


def field(line, key):
    """The value after `key ` in a line: a bracketed list (JSON) or one token."""
    m = re.search(rf"(?:^| ){key} ", line)
    if not m:
        raise ValueError(f"no {key!r} in {line!r}")
    rest = line[m.end():]
    if not rest.startswith("["):
        return rest.split(" ", 1)[0]
    depth = 0
    for i, ch in enumerate(rest):
        depth += {"[": 1, "]": -1}.get(ch, 0)
        if depth == 0:
            return json.loads(rest[: i + 1])
    raise ValueError(f"unbalanced {key!r} in {line!r}")


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def unit(a):
    n = math.sqrt(dot(a, a))
    return [x / n for x in a]


def lambert(x, n, verts, radiance):
    v = [unit(sub(p, x)) for p in verts]
    s = 0.0
    for i in range(len(v)):
        a, b = v[i], v[(i + 1) % len(v)]
        s += math.acos(max(-1.0, min(1.0, dot(a, b)))) * dot(n, unit(cross(a, b)))
    return radiance / 2 * abs(s)


def check_area_light(lines):
    head = lines[0]
    light = field(head, "light")
    radiance = float(field(head, "radiance"))
    pixels = [l for l in lines if l.startswith("pixel ")]
    if len(pixels) != 5:
        fail("area_light", f"{len(pixels)} pixel lines, expected 5")
    worst = 0.0
    for l in pixels:
        x, n = field(l, "point"), field(l, "normal")
        estimate, printed = float(field(l, "estimate")), float(field(l, "exact"))
        exact = lambert(x, n, light, radiance)
        if abs(printed - exact) > 1e-6 * exact:
            fail("area_light", f"printed exact {printed} but Lambert's formula gives {exact}: {l}")
        err = abs(estimate - exact) / exact
        worst = max(worst, err)
        if err > AREA_LIGHT_TOLERANCE:
            fail("area_light", f"estimate {estimate} vs exact {exact}: {err:.2e} > {AREA_LIGHT_TOLERANCE}")
    return f"5 pixels within {worst:.1e} of the exact irradiance (tolerance {AREA_LIGHT_TOLERANCE})"


def check_mesh(lines):
    n = int(field(lines[0], "points"))
    tris = [l for l in lines if l.startswith("triangle ")]
    areas, counts = [], []
    for l in tris:
        a, b, c = field(l, "vertices")
        areas.append(0.5 * math.sqrt(sum(x * x for x in cross(sub(b, a), sub(c, a)))))
        counts.append(int(field(l, "count")))
    total = sum(areas)
    if sum(counts) != n:
        fail("mesh", f"counts {counts} sum to {sum(counts)}, not {n}")
    for t, (l, area, count) in enumerate(zip(tris, areas, counts)):
        quota = n * area / total
        if abs(count - quota) >= 1 + 1e-9:
            fail("mesh", f"triangle {t}: count {count} is not within one of {quota:.4f}")
        if area == 0 and count != 0:
            fail("mesh", f"triangle {t} has no area but {count} points")
        cells = field(l, "cells")
        if sum(cells) != count or any(abs(c - count / 4) >= 1 for c in cells):
            fail("mesh", f"triangle {t}: level-1 counts {cells} for {count} points")
    points = [l for l in lines if l.startswith("point ")]
    for l in points:
        t = int(field(l, "triangle"))
        b, p = field(l, "barycentric"), field(l, "position")
        verts = field(tris[t], "vertices")
        if counts[t] == 0 or min(b) < 0 or abs(sum(b) - 1) > 1e-12:
            fail("mesh", f"bad point {l}")
        q = [sum(b[i] * verts[i][k] for i in range(3)) for k in range(3)]
        if max(abs(x - y) for x, y in zip(p, q)) > 1e-6:
            fail("mesh", f"point {p} is not {q}, its barycentric combination")
    return f"{len(tris)} triangles, counts {counts} sum to {n}, each within one of its quota; {len(points)} points on their triangles"


def level_cells(b, levels):
    """The midpoint-subdivision cell of exact barycentrics b, `levels` deep."""
    path = []
    half = Fraction(1, 2)
    for _ in range(levels):
        if half in b:
            return None  # on a cell boundary: ambiguous
        corner = next((i for i in range(3) if b[i] > half), None)
        if corner is None:
            path.append(3)
            b = [1 - 2 * w for w in b]
        else:
            path.append(corner)
            b = [2 * w - (1 if i == corner else 0) for i, w in enumerate(b)]
    return tuple(path)


def check_firmware(lines):
    mm = 1 << 16
    pad = field(lines[0], "pad")
    (ax, ay), (bx, by), (cx, cy) = pad
    det = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
    probes = [l for l in lines if l.startswith("probe ")]
    if len(probes) != 64:
        fail("firmware", f"{len(probes)} probes, expected 64")
    cells, pts = set(), []
    for l in probes:
        x, y = int(field(l, "x")), int(field(l, "y"))
        # Exact barycentrics of (x, y).
        b1 = Fraction((x - ax) * (cy - ay) - (cx - ax) * (y - ay), det)
        b2 = Fraction((bx - ax) * (y - ay) - (x - ax) * (by - ay), det)
        b = [1 - b1 - b2, b1, b2]
        if min(b) < 0:
            fail("firmware", f"probe outside the pad: {l}")
        cell = level_cells(b, 3)
        if cell is None or cell in cells:
            fail("firmware", f"probe shares a level-3 cell or sits on a boundary: {l}")
        cells.add(cell)
        pts.append((x, y))
    mean = [sum(p[k] for p in pts) // len(pts) for k in range(2)]
    printed = [int(field(lines[-1], "x")), int(field(lines[-1], "y"))]
    if mean != printed:
        fail("firmware", f"printed mean {printed}, the points' mean is {mean}")
    centroid = [(ax + bx + cx) / 3, (ay + by + cy) / 3]
    off = math.dist(mean, centroid) / mm
    if off > 1:
        fail("firmware", f"mean {mean} is {off:.2f} mm from the centroid {centroid}")
    return f"64 probes in 64 distinct level-3 cells, mean {off:.3f} mm from the centroid"


CHECKS = {"area_light": check_area_light, "mesh": check_mesh, "firmware": check_firmware}


def main():
    names = sys.argv[1:] or list(CHECKS)
    for name in names:
        print(f"check_examples: {name}: {CHECKS[name](run(name))}")


if __name__ == "__main__":
    main()
