"""`Mesh.sample` against the command line's `trisample mesh`: the same points, in the
same order, bit for bit, on the golden meshes (tests/golden/generator.rs), the CLI
tests' uneven mesh (cli/tests/mesh_cli.rs: a quad, a sliver, a degenerate face, two
objects) and a noisy icosphere, for every method, several seeds, sets and counts
(70,000 points: more than one chunk).

The meshes reach Python through an independent reader (`read_obj` below: `v` and `f`
lines, polygons fanned from their first vertex, negative indices), not through the
CLI's tobj."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import trisample


def read_obj(text: str):
    """Vertices (float32, as an OBJ reader parses them) and triangles in file order."""
    vertices, faces = [], []
    for line in text.splitlines():
        words = line.split()
        if not words:
            continue
        if words[0] == "v":
            vertices.append([float(x) for x in words[1:4]])
        elif words[0] == "f":
            idx = []
            for w in words[1:]:
                k = int(w.split("/")[0])
                idx.append(k - 1 if k > 0 else len(vertices) + k)
            faces.extend([idx[0], idx[j], idx[j + 1]] for j in range(1, len(idx) - 1))
    return np.array(vertices, dtype=np.float32), np.array(faces, dtype=np.int64)


def rust_const(path: Path, name: str) -> str:
    """The text of a Rust constant's initializer (up to the closing `];` or `";`)."""
    text = path.read_text()
    m = re.search(rf"const {name}: [^=]*= (.*?)(\];|\";)\n", text, re.S)
    assert m, f"{name} not found in {path}"
    return m.group(1)


def golden_meshes(repo: Path):
    """The golden vectors' meshes, as OBJ text (the i32 positions read as floats)."""
    gen = repo / "tests/golden/generator.rs"
    faces = [int(x) for x in re.findall(r"-?\d+", rust_const(gen, "MESH_INDICES").split("=")[-1])]
    faces = [faces[k : k + 3] for k in range(0, len(faces), 3)]
    out = {}
    for name in ("MESH_POSITIONS", "MESH_POSITIONS_I32"):
        body = rust_const(gen, name)
        nums = re.findall(r"-?[\d_]+(?:\.[\d_]+)?(?:e-?\d+)?", body)
        # Drop the array type's numbers ([[f32; 3]; 7]) if the pattern caught them.
        vals = [float(x) for x in nums]
        assert len(vals) % 3 == 0, name
        lines = [f"v {x} {y} {z}" for x, y, z in zip(vals[0::3], vals[1::3], vals[2::3])]
        lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
        out[name.lower()] = "\n".join(lines) + "\n"
    return out


def uneven_mesh(repo: Path) -> str:
    """The CLI tests' UNEVEN mesh (a Rust string literal with `\\` line continuation)."""
    path = repo / "cli/tests/mesh_cli.rs"
    if not path.exists():
        path = repo / "examples/sample/tests/mesh_cli.rs"
    m = re.search(r'const UNEVEN: &str = "\\\n(.*?)";', path.read_text(), re.S)
    assert m, "UNEVEN not found"
    return m.group(1)


def icosphere_obj(level=2, seed=5) -> str:
    """An uneven, noisy icosphere (faces of very different areas), as OBJ text."""
    t = (1 + 5**0.5) / 2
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
                m = (v[a] + v[b]) / 2
                v.append(m / np.linalg.norm(m))
                cache[key] = len(v) - 1
            return cache[key]

        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        f = nf
    rng = np.random.default_rng(seed)
    pts = np.array(v) * (1 + 0.3 * rng.random((len(v), 1)))
    pts[:, 0] *= 3  # stretched: uneven areas
    pts = pts.astype(np.float32)
    lines = [f"v {float(x)!r} {float(y)!r} {float(z)!r}" for x, y, z in pts]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in f]
    return "\n".join(lines) + "\n"


def run_cli(cli: Path, obj: Path, count: int, sets: int, seed: int, method: str):
    args = [str(cli), "mesh", "--obj", str(obj), "--count", str(count), "--sets", str(sets),
            "--seed", str(seed)]
    if method != "cp":
        args.append("--" + method)
    out = subprocess.run(args, capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.split()
    cols = np.array(lines, dtype=object).reshape(-1, 9) if lines else np.empty((0, 9), object)
    return {
        "set": cols[:, 0].astype(np.int64),
        "index": cols[:, 1].astype(np.int64),
        "face": cols[:, 2].astype(np.int64),
        # Rust prints the shortest decimal that reads back as the same f64 / f32.
        "barycentric": cols[:, 3:6].astype(np.float64),
        "points": cols[:, 6:9].astype(np.float64).astype(np.float32),
    }


# Polygons, negative (relative) indices, texture and normal references, a line
# element, groups and objects, comments: what OBJ exporters write.
FEATURES_OBJ = """\
# exporter output
mtllib none.mtl
o first
v 0 0 0
v 2 0 0
v 2 1 0.5
v 0 1 0
v 1 2 0.25
vt 0 0
vt 1 0
vt 1 1
vn 0 0 1
g cap
usemtl red
f 1/1/1 2/2/1 3/3/1 5/3/1 4/1/1
l 1 2 3
o second
v 3 0 1
v 4 0 1.5
v 4 1.5 1
v 3 1 2
s 1
f -4//1 -3//1 -2//1 -1//1
f 6 7 9
"""

MESHES = ["mesh_positions", "mesh_positions_i32", "uneven", "icosphere", "features"]
CASES = [
    # (count, sets, seed)
    (1, 3, 0),
    (7, 2, 9),
    (1000, 3, 12345),
    (4096, 1, 4294967295),
]


@pytest.fixture(scope="module")
def objs(repo, tmp_path_factory):
    d = tmp_path_factory.mktemp("objs")
    texts = golden_meshes(repo)
    texts["uneven"] = uneven_mesh(repo)
    texts["icosphere"] = icosphere_obj()
    texts["features"] = FEATURES_OBJ
    paths = {}
    for name, text in texts.items():
        p = d / f"{name}.obj"
        p.write_text(text)
        paths[name] = (p, text)
    return paths


def compare(cli, obj, text, count, sets, seed, method):
    vertices, faces = read_obj(text)
    # The package's reader gives the same triangles as this test's (corner by corner;
    # tobj numbers the vertices per object, in the order the faces use them).
    v2, f2 = trisample.read_obj(obj)
    assert v2.dtype == np.float32 and f2.dtype == np.int64
    assert np.array_equal(v2[f2], vertices[faces])
    mesh = trisample.Mesh(vertices, faces)
    points, face, barycentric = mesh.sample(count, sets=sets, seed=seed, method=method)
    want = run_cli(cli, obj, count, sets, seed, method)
    n = count * sets
    assert len(want["face"]) == n == len(face)
    rows = np.arange(n)
    if count:
        assert (want["set"] == rows // count).all() and (want["index"] == rows % count).all()
    assert np.array_equal(face, want["face"]), "faces differ"
    assert np.array_equal(barycentric, want["barycentric"]), "barycentric coordinates differ"
    assert np.array_equal(points, want["points"]), "points differ"
    return n


@pytest.mark.parametrize("method", ["cp", "owen4", "exact", "random"])
@pytest.mark.parametrize("mesh_name", MESHES)
def test_mesh_sample_equals_the_cli(cli, objs, mesh_name, method):
    obj, text = objs[mesh_name]
    total = 0
    for count, sets, seed in CASES:
        total += compare(cli, obj, text, count, sets, seed, method)
    assert total == sum(c * s for c, s, _ in CASES)


@pytest.mark.parametrize("method", ["cp", "exact"])
def test_more_than_one_chunk_equals_the_cli(cli, objs, method):
    # 70,000 points: past the native loop's chunk (65,536), where the GIL is released
    # and retaken and the sequence's state carries over.
    assert trisample._trisample.CHUNK < 70_000
    obj, text = objs["icosphere"]
    compare(cli, obj, text, 70_000, 1, 3, method)


def test_zero_points_and_zero_sets(objs):
    vertices, faces = read_obj(objs["uneven"][1])
    mesh = trisample.Mesh(vertices, faces)
    for count, sets in [(0, 3), (5, 0)]:
        p, f, b = mesh.sample(count, sets=sets)
        assert p.shape == (0, 3) and f.shape == (0,) and b.shape == (0, 3)


def test_read_obj_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        trisample.read_obj(tmp_path / "missing.obj")
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    with pytest.raises((ValueError, IndexError)) as info:
        trisample.Mesh(*trisample.read_obj(bad))
    assert str(info.value).startswith(("path", "faces"))
    binary = tmp_path / "binary.obj"
    binary.write_bytes(b"v 0 0 0\n\xff\xfe")
    with pytest.raises(ValueError, match="^path: .* is not UTF-8 text"):
        trisample.read_obj(binary)
    with pytest.raises(TypeError, match="^path must be"):
        trisample.read_obj(3)
