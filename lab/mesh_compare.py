#!/usr/bin/env python3
"""Integration error and throughput of `sample mesh` against the tools users have.

Outside `cargo test` (it needs numpy, and optionally trimesh and open3d from PyPI):

    cargo build --release -p trisample-cli --example sample
    pip install numpy trimesh open3d        # trimesh / open3d are optional
    python3 lab/mesh_compare.py [--out docs/mesh-results.md] [--svg docs/mesh-points.svg]

Two meshes are generated and written as OBJ (under a temporary directory):
  * `icosphere`: a level-3 icosphere (1,280 faces) whose vertices are pushed by a smooth
    deterministic warp and a seeded jitter, so the triangle areas spread over two orders
    of magnitude (the output gives the max/min ratio);
  * `rod`: a long thin open cylinder (length 20, radius 0.1, 24 around, 120 rings spaced
    geometrically so triangles near one end are ~25x longer than at the other).
Integrands: smooth f(x) = exp(0.7 x + 0.3 y) cos(1.5 z) (x, y, z scaled to the
unit box of the mesh) and the half-space indicator [n·x > d] through the centre of the box
(an oblique plane). References: the smooth integral by a 7-point degree-5 rule on every
face subdivided 64 times; the indicator exactly, by clipping each face by the plane.
RMSE is over R randomizations (sets) at each N; `ours` is the default (base-4 van der
Corput, Cranley-Patterson rotated), `ours-owen` the Owen scramble, `ours-exact` the
exactly-N form, `random` the CLI's `--random` (independent area-weighted points, what
trimesh and Open3D's uniform sampler do). Throughput: ours through `sample mesh
--throughput` (the library's slice form; no text), trimesh and Open3D in-process, on the
icosphere at N = 2^20.
"""

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TOOL = os.path.join(ROOT, "target", "release", "examples", "sample")
if os.environ.get("CARGO_TARGET_DIR"):
    TOOL = os.path.join(os.environ["CARGO_TARGET_DIR"], "release", "examples", "sample")

try:
    import trimesh
except Exception:  # noqa: BLE001 - optional
    trimesh = None
try:
    import open3d as o3d
except Exception:  # noqa: BLE001 - optional
    o3d = None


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


def write_obj(path, v, f):
    with open(path, "w") as out:
        out.write("".join(f"v {x:.9g} {y:.9g} {z:.9g}\n" for x, y, z in v))
        out.write("".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in f))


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


def run_ours(obj, n, sets, extra):
    out = subprocess.run([TOOL, "mesh", "--obj", obj, "--count", str(n), "--sets", str(sets),
                          "--seed", "1"] + extra, check=True, capture_output=True).stdout
    data = np.array(out.split(), dtype=float).reshape(-1, 9)
    return [data[data[:, 0] == s, 6:9] for s in range(sets)]


def run_trimesh(v, f, n, sets):
    m = trimesh.Trimesh(v, f, process=False)
    return [np.asarray(trimesh.sample.sample_surface(m, n, seed=s)[0]) for s in range(sets)]


def o3d_mesh(v, f):
    m = o3d.geometry.TriangleMesh()
    m.vertices = o3d.utility.Vector3dVector(v)
    m.triangles = o3d.utility.Vector3iVector(f.astype(np.int32))
    return m


def run_o3d_uniform(v, f, n, sets):
    m, out = o3d_mesh(v, f), []
    for s in range(sets):
        o3d.utility.random.seed(s + 1)
        out.append(np.asarray(m.sample_points_uniformly(number_of_points=n).points))
    return out


def run_o3d_poisson(v, f, n, sets):
    m, out = o3d_mesh(v, f), []
    for s in range(sets):
        o3d.utility.random.seed(s + 1)
        out.append(np.asarray(m.sample_points_poisson_disk(number_of_points=n).points))
    return out


# ---------------------------------------------------------------- main


def rmse(estimates, exact):
    e = np.array(estimates)
    return float(np.sqrt(np.mean((e - exact) ** 2)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=None, help="write the markdown here too")
    ap.add_argument("--svg", default=None, help="write a figure of points here")
    ap.add_argument("--sets", type=int, default=32, help="randomizations per N")
    ap.add_argument("--max-log4", type=int, default=8, help="largest N = 4^k (8: 65,536)")
    ap.add_argument("--poisson-max", type=int, default=4096, help="largest N for Poisson disk")
    args = ap.parse_args()
    if not os.path.exists(TOOL):
        sys.exit(f"{TOOL} is missing: cargo build --release -p trisample-cli --example sample")
    tmp = tempfile.mkdtemp(prefix="mesh-compare-")
    meshes = {"icosphere": icosphere(), "rod": rod()}
    lines = []
    say = lambda s="": (print(s, flush=True), lines.append(s))  # noqa: E731
    say(f"machine: {platform.machine()}, {os.cpu_count()} cores, {platform.platform()}; "
        f"python {platform.python_version()}, numpy {np.__version__}, "
        f"trimesh {trimesh.__version__ if trimesh else 'not installed'}, "
        f"open3d {o3d.__version__ if o3d else 'not installed'}")
    say(f"sets (randomizations) per N: {args.sets}")
    ns = [4 ** k for k in range(4, args.max_log4 + 1)]
    for name, (v, f) in meshes.items():
        obj = os.path.join(tmp, name + ".obj")
        write_obj(obj, v, f)
        # What the CLI reads: the written (rounded) coordinates.
        v = np.loadtxt([l for l in open(obj) if l.startswith("v ")], usecols=(1, 2, 3))
        area = face_areas(v, f)
        g = Integrands(v)
        exact = {"smooth": reference_smooth(v, f, g), "indicator": reference_indicator(v, f, g)}
        say()
        say(f"## {name}: {len(f)} triangles, area {area.sum():.6g}, "
            f"max/min triangle area {area.max() / area.min():.1f}")
        say(f"reference integrals: smooth {exact['smooth']:.12g}, "
            f"indicator {exact['indicator']:.12g}")
        samplers = [("ours", lambda n, s: run_ours(obj, n, s, [])),
                    ("ours-owen", lambda n, s: run_ours(obj, n, s, ["--owen4"])),
                    ("ours-exact", lambda n, s: run_ours(obj, n, s, ["--exact"])),
                    ("random", lambda n, s: run_ours(obj, n, s, ["--random"]))]
        if trimesh:
            samplers.append(("trimesh", lambda n, s: run_trimesh(v, f, n, s)))
        if o3d:
            samplers.append(("o3d-uniform", lambda n, s: run_o3d_uniform(v, f, n, s)))
            samplers.append(("o3d-poisson", lambda n, s: run_o3d_poisson(v, f, n, s)))
        results = {}
        for sname, fn in samplers:
            for n in ns:
                if sname == "o3d-poisson" and n > args.poisson_max:
                    continue
                sets = args.sets if sname != "o3d-poisson" else min(args.sets, 8)
                pts = fn(n, sets)
                for iname in exact:
                    est = [area.sum() * np.mean(getattr(g, iname)(p)) for p in pts]
                    results[(sname, iname, n)] = rmse(est, exact[iname])
        for iname in exact:
            say()
            say(f"### {name}, {iname}: RMSE (relative to the integral)")
            say()
            snames = [s for s, _ in samplers]
            say("| N | " + " | ".join(snames) + " | variance: random / ours | random / ours-owen |")
            say("|---:|" + "---:|" * (len(snames) + 2))
            for n in ns:
                row = []
                for s in snames:
                    r = results.get((s, iname, n))
                    row.append("" if r is None else f"{r / abs(exact[iname]):.3g}")
                ratio = (results[("random", iname, n)] / results[("ours", iname, n)]) ** 2
                owen = (results[("random", iname, n)] / results[("ours-owen", iname, n)]) ** 2
                say(f"| {n:,} | " + " | ".join(row) + f" | {ratio:.0f}x | {owen:.0f}x |")
    # Throughput on the icosphere at 2^20 points.
    v, f = meshes["icosphere"]
    obj = os.path.join(tmp, "icosphere.obj")
    n = 1 << 20
    say()
    say(f"### throughput, icosphere ({len(f)} triangles), N = {n:,} points, best of 3")
    say()
    say("| sampler | points/s |")
    say("|---|---:|")
    for label, extra in [("ours (sample_slice, CP-rotated vdC)", []),
                         ("ours (sample_slice, Owen-scrambled vdC)", ["--owen4"]),
                         ("ours (sample_exact)", ["--exact"])]:
        best = 0
        for _ in range(3):
            out = subprocess.run([TOOL, "mesh", "--obj", obj, "--count", str(n), "--throughput"] + extra,
                                 check=True, capture_output=True, text=True).stdout
            best = max(best, float(out.split("points_per_second")[1].split()[0]))
        say(f"| {label} | {best:,.0f} |")
    timed = []
    if trimesh:
        m = trimesh.Trimesh(v, f, process=False)
        timed.append(("trimesh.sample.sample_surface", lambda: trimesh.sample.sample_surface(m, n)))
    if o3d:
        om = o3d_mesh(v, f)
        timed.append(("open3d sample_points_uniformly", lambda: om.sample_points_uniformly(n)))
        timed.append(("open3d sample_points_poisson_disk (N = 4,096)",
                      lambda: om.sample_points_poisson_disk(4096)))
    for label, fn in timed:
        best = float("inf")
        for _ in range(3):
            t0 = time.perf_counter()
            fn()
            best = min(best, time.perf_counter() - t0)
        count = 4096 if "poisson" in label else n
        say(f"| {label} | {count / best:,.0f} |")
    if args.svg:
        figure(args.svg, meshes["icosphere"], os.path.join(tmp, "icosphere.obj"))
        say()
        say(f"figure: {args.svg}")
    if args.out:
        with open(args.out, "w") as out:
            out.write("\n".join(lines) + "\n")


def figure(path, mesh, obj, n=1024):
    """Points on the icosphere's front half (orthographic, looking down -y): ours next
    to area-weighted random, same N."""
    v, f = mesh
    panels = [("ours (CP-rotated vdC, base 4)", run_ours(obj, n, 1, [])[0]),
              ("area-weighted random", run_ours(obj, n, 1, ["--random"])[0])]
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
