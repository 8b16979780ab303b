#!/usr/bin/env python3
"""Integration error, exact counts, seeds and throughput of the Python package
`trisample` (platforms/python) against the mesh samplers users have.

Outside `cargo test` (it needs numpy and the package; trimesh, Open3D and PyTorch3D are
optional, each skipped when it does not import):

    pip install platforms/python            # builds the wheel (cargo needed)
    pip install trimesh scipy open3d        # optional; scipy for sample_surface_even
    pip install torch pytorch3d             # optional; skipped when it does not install
    python3 lab/mesh_compare.py [--out results.md] [--svg points.svg]

Two meshes are generated (vertices rounded to float32, the package's positions, so that
every sampler and every reference sees the same mesh):
  * `icosphere`: a level-3 icosphere (1,280 faces) whose vertices are pushed by a smooth
    deterministic warp and a seeded jitter, so the triangle areas spread over two orders
    of magnitude (the output gives the max/min ratio);
  * `rod`: a long thin open cylinder (length 20, radius 0.1, 24 around, 120 rings spaced
    geometrically so triangles near one end are ~25x longer than at the other).
Integrands: smooth f(x) = exp(0.7 x + 0.3 y) cos(1.5 z) (x, y, z scaled to the
unit box of the mesh) and the half-space indicator [n·x > d] through the centre of the box
(an oblique plane). References: the smooth integral by a 7-point degree-5 rule on every
face subdivided 64 times; the indicator exactly, by clipping each face by the plane.
RMSE is over R randomizations (sets) at each N; `ours` is `Mesh.sample` with the default
method (base-4 van der Corput, Cranley-Patterson rotated), `ours-owen` method="owen4",
`ours-exact` method="exact", `random` method="random" (independent area-weighted points,
what trimesh's sample_surface and Open3D's uniform sampler do). `trimesh-even` is
sample_surface_even, which returns fewer points than asked: its estimate averages what it
returned (the mean count is printed). Then a table of counts and seeds at N = 4,000 (the
count of trimesh issue 558): the points returned, and whether the same seed gives the
same points twice. Throughput: every sampler in-process (ours: the whole `Mesh.sample`
call, output arrays included), on the icosphere, best of 3.
"""

import argparse
import os
import platform
import sys
import time

import numpy as np

try:
    import trisample
except ImportError:
    sys.exit("the package is missing: pip install platforms/python")
try:
    import trimesh
    import trimesh.sample
except Exception:  # noqa: BLE001 - optional
    trimesh = None
try:
    import scipy  # noqa: F401 - sample_surface_even needs it
except Exception:  # noqa: BLE001 - optional
    scipy = None
try:
    import open3d as o3d
except Exception:  # noqa: BLE001 - optional
    o3d = None
try:
    import torch
    from pytorch3d.ops import sample_points_from_meshes
    from pytorch3d.structures import Meshes
except Exception as e:  # noqa: BLE001 - optional, and often not installable
    torch, PYTORCH3D_MISSING = None, f"{type(e).__name__}: {e}"


# ---------------------------------------------------------------- meshes


def icosphere(level=3, seed=1):
    t = (1 + 5 ** 0.5) / 2
    v = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
         [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]]
    f = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4],
         [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8],
         [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]]
    v = [np.array(p, float) / np.linalg.norm(p) for p in v]
    for _ in range(level):
        cache, nf = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = v[a] + v[b]
                v.append(m / np.linalg.norm(m))
                cache[key] = len(v) - 1
            return cache[key]

        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        f = nf
    v = np.array(v)
    rng = np.random.default_rng(seed)
    # Uneven: squeeze towards +z (areas shrink there), stretch -z, and jitter.
    z = v[:, 2:3]
    v = v * (1.0 + 0.6 * np.tanh(-2 * z)) + rng.normal(0, 0.02, v.shape)
    return v, np.array(f, dtype=np.int64)


def rod(around=24, rings=120, length=20.0, radius=0.1):
    s = np.geomspace(1, 25, rings - 1)
    zs = np.concatenate([[0], np.cumsum(s)])
    zs = zs / zs[-1] * length
    ang = 2 * np.pi * np.arange(around) / around
    v = np.array([[radius * np.cos(a), radius * np.sin(a), z] for z in zs for a in ang])
    f = []
    for r in range(rings - 1):
        for k in range(around):
            a, b = r * around + k, r * around + (k + 1) % around
            c, d = a + around, b + around
            f += [[a, b, d], [a, d, c]]
    return v, np.array(f, dtype=np.int64)


def face_areas(v, f):
    t = v[f]
    return 0.5 * np.linalg.norm(np.cross(t[:, 0] - t[:, 2], t[:, 1] - t[:, 2]), axis=1)


# ---------------------------------------------------------------- integrands


class Integrands:
    def __init__(self, v):
        self.lo, self.hi = v.min(0), v.max(0)
        self.centre = (self.lo + self.hi) / 2
        n = np.array([0.6, -0.48, 0.64])
        self.n = n / np.linalg.norm(n)
        self.d = self.n @ self.centre + 0.05 * np.linalg.norm(self.hi - self.lo)

    def smooth(self, p):
        q = (p - self.lo) / (self.hi - self.lo)
        return np.exp(0.7 * q[:, 0] + 0.3 * q[:, 1]) * np.cos(1.5 * q[:, 2])

    def indicator(self, p):
        return (p @ self.n > self.d).astype(float)


def reference_smooth(v, f, g):
    # Radon's 7-point degree-5 rule on each face split into 64 (level-3 midpoints).
    a1, b1 = (6 - 15 ** 0.5) / 21, (9 + 2 * 15 ** 0.5) / 21
    a2, b2 = (6 + 15 ** 0.5) / 21, (9 - 2 * 15 ** 0.5) / 21
    w1, w2 = (155 - 15 ** 0.5) / 1200, (155 + 15 ** 0.5) / 1200
    pts = [(1 / 3, 1 / 3, 1 / 3, 9 / 40)]
    pts += [(a1, a1, b1, w1), (a1, b1, a1, w1), (b1, a1, a1, w1)]
    pts += [(a2, a2, b2, w2), (a2, b2, a2, w2), (b2, a2, a2, w2)]
    tris = v[f]
    for _ in range(3):
        a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
        ab, bc, ca = (a + b) / 2, (b + c) / 2, (c + a) / 2
        tris = np.concatenate([np.stack(x, 1) for x in
                               ([a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca])])
    area = 0.5 * np.linalg.norm(np.cross(tris[:, 0] - tris[:, 2], tris[:, 1] - tris[:, 2]), axis=1)
    total = 0.0
    for l0, l1, l2, w in pts:
        p = l0 * tris[:, 0] + l1 * tris[:, 1] + l2 * tris[:, 2]
        total += w * np.sum(area * g.smooth(p))
    return total


def reference_indicator(v, f, g):
    total = 0.0
    for tri in v[f]:
        s = tri @ g.n - g.d
        poly = []
        for i in range(3):
            p, q, sp, sq = tri[i], tri[(i + 1) % 3], s[i], s[(i + 1) % 3]
            if sp > 0:
                poly.append(p)
            if (sp > 0) != (sq > 0):
                poly.append(p + (q - p) * (sp / (sp - sq)))
        for k in range(1, len(poly) - 1):
            total += 0.5 * np.linalg.norm(np.cross(poly[k] - poly[0], poly[k + 1] - poly[0]))
    return total


# ---------------------------------------------------------------- samplers


def run_ours(mesh, n, sets, method, seed=1):
    points, _, _ = mesh.sample(n, sets=sets, seed=seed, method=method)
    return list(points.astype(np.float64).reshape(sets, n, 3))


def run_trimesh(v, f, n, sets, seed=1):
    m = trimesh.Trimesh(v, f, process=False)
    return [np.asarray(trimesh.sample.sample_surface(m, n, seed=seed + s)[0]) for s in range(sets)]


def run_trimesh_even(v, f, n, sets, seed=1):
    m = trimesh.Trimesh(v, f, process=False)
    return [np.asarray(trimesh.sample.sample_surface_even(m, n, seed=seed + s)[0])
            for s in range(sets)]


def run_pytorch3d(v, f, n, sets, seed=1):
    m = Meshes(verts=[torch.tensor(v, dtype=torch.float32)], faces=[torch.tensor(f)])
    out = []
    for s in range(sets):
        torch.manual_seed(seed + s)
        out.append(sample_points_from_meshes(m, n)[0].numpy().astype(np.float64))
    return out


def o3d_mesh(v, f):
    m = o3d.geometry.TriangleMesh()
    m.vertices = o3d.utility.Vector3dVector(v)
    m.triangles = o3d.utility.Vector3iVector(f.astype(np.int32))
    return m


def run_o3d_uniform(v, f, n, sets, seed=1):
    m, out = o3d_mesh(v, f), []
    for s in range(sets):
        o3d.utility.random.seed(seed + s)
        out.append(np.asarray(m.sample_points_uniformly(number_of_points=n).points))
    return out


def run_o3d_poisson(v, f, n, sets, seed=1):
    m, out = o3d_mesh(v, f), []
    for s in range(sets):
        o3d.utility.random.seed(seed + s)
        out.append(np.asarray(m.sample_points_poisson_disk(number_of_points=n).points))
    return out


# ---------------------------------------------------------------- main


def rmse(estimates, exact):
    e = np.array(estimates)
    return float(np.sqrt(np.mean((e - exact) ** 2)))


def versions():
    return (f"python {platform.python_version()}, numpy {np.__version__}, "
            f"trisample {trisample.__version__}, "
            f"trimesh {trimesh.__version__ if trimesh else 'not installed'}"
            f"{'' if scipy or not trimesh else ' (no scipy: no sample_surface_even)'}, "
            f"open3d {o3d.__version__ if o3d else 'not installed'}, "
            + (f"torch {torch.__version__} with pytorch3d" if torch
               else f"pytorch3d not installed ({PYTORCH3D_MISSING.splitlines()[0]})"))


def samplers_for(mesh, v, f):
    """(name, fn(n, sets, seed) -> list of point arrays) of every available sampler."""
    out = [("ours", lambda n, s, seed=1: run_ours(mesh, n, s, "cp", seed)),
           ("ours-owen", lambda n, s, seed=1: run_ours(mesh, n, s, "owen4", seed)),
           ("ours-exact", lambda n, s, seed=1: run_ours(mesh, n, s, "exact", seed)),
           ("random", lambda n, s, seed=1: run_ours(mesh, n, s, "random", seed))]
    if trimesh:
        out.append(("trimesh", lambda n, s, seed=1: run_trimesh(v, f, n, s, seed)))
        if scipy:
            out.append(("trimesh-even", lambda n, s, seed=1: run_trimesh_even(v, f, n, s, seed)))
    if o3d:
        out.append(("o3d-uniform", lambda n, s, seed=1: run_o3d_uniform(v, f, n, s, seed)))
        out.append(("o3d-poisson", lambda n, s, seed=1: run_o3d_poisson(v, f, n, s, seed)))
    if torch:
        out.append(("pytorch3d", lambda n, s, seed=1: run_pytorch3d(v, f, n, s, seed)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=None, help="write the markdown here too")
    ap.add_argument("--svg", default=None, help="write a figure of points here")
    ap.add_argument("--sets", type=int, default=32, help="randomizations per N")
    ap.add_argument("--max-log4", type=int, default=8, help="largest N = 4^k (8: 65,536)")
    ap.add_argument("--poisson-max", type=int, default=4096, help="largest N for Poisson disk")
    ap.add_argument("--even-max", type=int, default=16384,
                    help="largest N for trimesh's sample_surface_even")
    ap.add_argument("--throughput-n", type=int, default=1 << 20, help="points per timed call")
    args = ap.parse_args()
    # Vertices rounded to float32 (the package's positions): one mesh for every sampler.
    meshes = {name: (v.astype(np.float32).astype(np.float64), f)
              for name, (v, f) in {"icosphere": icosphere(), "rod": rod()}.items()}
    lines = []
    say = lambda s="": (print(s, flush=True), lines.append(s))  # noqa: E731
    say(f"machine: {platform.machine()}, {os.cpu_count()} cores, {platform.platform()}; "
        + versions())
    say(f"sets (randomizations) per N: {args.sets}")
    ns = [4 ** k for k in range(4, args.max_log4 + 1)]
    for name, (v, f) in meshes.items():
        mesh = trisample.Mesh(v, f)
        area = face_areas(v, f)
        g = Integrands(v)
        exact = {"smooth": reference_smooth(v, f, g), "indicator": reference_indicator(v, f, g)}
        say()
        say(f"## {name}: {len(f)} triangles, area {area.sum():.6g}, "
            f"max/min triangle area {area.max() / area.min():.1f}")
        say(f"reference integrals: smooth {exact['smooth']:.12g}, "
            f"indicator {exact['indicator']:.12g}")
        samplers = samplers_for(mesh, v, f)
        results, even_counts = {}, {}
        for sname, fn in samplers:
            for n in ns:
                if sname == "o3d-poisson" and n > args.poisson_max:
                    continue
                if sname == "trimesh-even" and n > args.even_max:
                    continue
                sets = args.sets if sname not in ("o3d-poisson", "trimesh-even") else min(args.sets, 8)
                pts = fn(n, sets)
                if sname == "trimesh-even":
                    even_counts[n] = np.mean([len(p) for p in pts])
                for iname in exact:
                    est = [area.sum() * np.mean(getattr(g, iname)(p)) for p in pts]
                    results[(sname, iname, n)] = rmse(est, exact[iname])
        snames = [s for s, _ in samplers]
        ratios = [("trimesh", "ours")] if "trimesh" in snames else []
        ratios += [("random", "ours"), ("random", "ours-owen")]
        for iname in exact:
            say()
            say(f"### {name}, {iname}: RMSE (relative to the integral)")
            say()
            say("| N | " + " | ".join(snames) + " | "
                + " | ".join(f"variance: {a} / {b}" for a, b in ratios) + " |")
            say("|---:|" + "---:|" * (len(snames) + len(ratios)))
            for n in ns:
                row = []
                for s in snames:
                    r = results.get((s, iname, n))
                    row.append("" if r is None else f"{r / abs(exact[iname]):.3g}")
                for a, b in ratios:
                    row.append(f"{(results[(a, iname, n)] / results[(b, iname, n)]) ** 2:.0f}x")
                say(f"| {n:,} | " + " | ".join(row) + " |")
        if even_counts:
            say()
            say("trimesh-even, mean points returned: "
                + ", ".join(f"{c:,.0f} of {n:,}" for n, c in even_counts.items()))
    # Exact counts and seeds, on the icosphere.
    v, f = meshes["icosphere"]
    mesh = trisample.Mesh(v, f)
    n = 4000
    say()
    say(f"### counts and seeds, icosphere, N = {n:,} asked")
    say()
    say("| sampler | points returned | same seed, same points | another seed, other points |")
    say("|---|---:|:-:|:-:|")
    for sname, fn in samplers_for(mesh, v, f):
        a, b, c = fn(n, 1, 7)[0], fn(n, 1, 7)[0], fn(n, 1, 8)[0]
        same = a.shape == b.shape and np.array_equal(a, b)
        other = not (a.shape == c.shape and np.array_equal(a, c))
        say(f"| {sname} | {len(a):,} | {'yes' if same else 'no'} | {'yes' if other else 'no'} |")
    # Throughput on the icosphere.
    n = args.throughput_n
    even_n = min(n, 1 << 16)
    say()
    say(f"### throughput, icosphere ({len(f)} triangles), N = {n:,} points a call "
        "(unless noted), best of 3, one thread")
    say()
    say("| sampler | points/s |")
    say("|---|---:|")
    timed = [(f"trisample Mesh.sample, method=\"{m}\"", n, lambda m=m: mesh.sample(n, method=m))
             for m in ("cp", "owen4", "exact", "random")]
    if trimesh:
        tm = trimesh.Trimesh(v, f, process=False)
        timed.append(("trimesh.sample.sample_surface", n, lambda: trimesh.sample.sample_surface(tm, n)))
        if scipy:
            timed.append((f"trimesh.sample.sample_surface_even (N = {even_n:,} asked; per point "
                          "asked)", even_n, lambda: trimesh.sample.sample_surface_even(tm, even_n)))
    if o3d:
        om = o3d_mesh(v, f)
        timed.append(("open3d sample_points_uniformly", n, lambda: om.sample_points_uniformly(n)))
        timed.append(("open3d sample_points_poisson_disk (N = 4,096)", 4096,
                      lambda: om.sample_points_poisson_disk(4096)))
    if torch:
        pm = Meshes(verts=[torch.tensor(v, dtype=torch.float32)], faces=[torch.tensor(f)])
        timed.append(("pytorch3d sample_points_from_meshes", n, lambda: sample_points_from_meshes(pm, n)))
    for label, count, fn in timed:
        best = float("inf")
        for _ in range(3):
            t0 = time.perf_counter()
            fn()
            best = min(best, time.perf_counter() - t0)
        say(f"| {label} | {count / best:,.0f} |")
    if args.svg:
        figure(args.svg, meshes["icosphere"], trisample.Mesh(*meshes["icosphere"]))
        say()
        say(f"figure: {args.svg}")
    if args.out:
        with open(args.out, "w") as out:
            out.write("\n".join(lines) + "\n")


def figure(path, mesh, sampler, n=1024):
    """Points on the icosphere's front half (orthographic, looking down -y): ours next
    to area-weighted random, same N."""
    v, f = mesh
    panels = [("ours (CP-rotated vdC, base 4)", run_ours(sampler, n, 1, "cp")[0]),
              ("area-weighted random", run_ours(sampler, n, 1, "random")[0])]
    w, h, pad = 360, 360, 20
    lo, hi = v[:, [0, 2]].min(0), v[:, [0, 2]].max(0)
    scale = (w - 2 * pad) / (hi - lo).max()
    proj = lambda p: (pad + (p[:, 0] - lo[0]) * scale, h - pad - (p[:, 2] - lo[1]) * scale)  # noqa: E731
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * w}" height="{h + 30}" '
           f'font-family="sans-serif" font-size="13">']
    front = f[(v[f][:, :, 1].mean(1) < 0)]
    for k, (title, pts) in enumerate(panels):
        dx = k * w
        out.append(f'<text x="{dx + w / 2}" y="{h + 20}" text-anchor="middle">{title}, N = {n}</text>')
        for tri in v[front]:
            x, y = proj(tri)
            d = " ".join(f"{dx + a:.1f},{b:.1f}" for a, b in zip(x, y))
            out.append(f'<polygon points="{d}" fill="none" stroke="#ccc" stroke-width="0.5"/>')
        p = pts[pts[:, 1] < 0]
        x, y = proj(p)
        out += [f'<circle cx="{dx + a:.1f}" cy="{b:.1f}" r="1.6" fill="#c33"/>' for a, b in zip(x, y)]
    out.append("</svg>")
    with open(path, "w") as fh:
        fh.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
