"""The crate's golden vectors (tests/golden/vectors.txt, written by the crate and
printed bit for bit by the firmware and the wasm module) through the Python package:
every record of a function the package has must match, and every such family must
have run. Records of functions the package does not have are counted, by name."""

from __future__ import annotations

import re
from collections import Counter

import numpy as np
import pytest

import trisample

LINE = re.compile(r"^(\S+) \[([0-9a-f, ]*)\] -> \[([0-9a-f, ]*)\]$")


def words(field):
    return [int(w, 16) for w in field.split(", ")] if field else []


def f32(bits):
    return np.array(bits, dtype=np.uint32).view(np.float32)


def bits(x):
    return np.asarray(x, dtype=np.float32).view(np.uint32).tolist()


def mesh_positions(repo):
    from test_cli import golden_meshes, read_obj

    return read_obj(golden_meshes(repo)["mesh_positions"])


def check_basu_owen_sample(i, o):
    assert trisample.basu_owen_sample(np.array(i, dtype=np.uint32)).tolist() == [o]


def check_basu_owen_invert(i, o):
    assert trisample.basu_owen_invert([i]).tolist() == o


def check_square_root_sample(i, o):
    assert trisample.square_root_sample([i]).tolist() == [o]


def check_square_root_invert(i, o):
    assert trisample.square_root_invert([i]).tolist() == [o]


def check_low_distortion_sample(i, o):
    assert trisample.low_distortion_sample([i]).tolist() == [o]


def check_low_distortion_invert(i, o):
    assert trisample.low_distortion_invert([i]).tolist() == [o]


def check_basu_owen_sample_f32(i, o):
    u = f32(i)
    if not np.isfinite(u).all():
        # The crate maps NaN and infinity somewhere (documented); the package refuses
        # them: a ValueError naming the argument.
        with pytest.raises(ValueError, match=r"^u\[0\] = (nan|inf|-inf) is not finite"):
            trisample.basu_owen_sample_f32(u)
        return
    assert bits(trisample.basu_owen_sample_f32(u)) == [o]


def check_basu_owen_invert_f32(i, o):
    b0, b1 = f32(i)
    # b2 does not enter the inverse (the record keeps b0 and b1); the generator's own.
    b = np.array([[b0, b1, np.float32(1) - b0 - b1]], dtype=np.float32)
    assert bits(trisample.basu_owen_invert_f32(b)) == o


def check_van_der_corput_base4(i, o):
    assert trisample.van_der_corput4(1, start=i[0]).tolist() == o


def check_sobol02(i, o):
    assert trisample.sobol02(1, start=i[0]).tolist() == [o]


CHECKS = {
    "basu_owen::sample": check_basu_owen_sample,
    "basu_owen::invert": check_basu_owen_invert,
    "square_root::sample": check_square_root_sample,
    "square_root::invert": check_square_root_invert,
    "low_distortion::sample": check_low_distortion_sample,
    "low_distortion::invert": check_low_distortion_invert,
    "basu_owen::sample_f32": check_basu_owen_sample_f32,
    "basu_owen::invert_f32": check_basu_owen_invert_f32,
    "radical_inverse::van_der_corput_base4": check_van_der_corput_base4,
    "sobol::sobol02": check_sobol02,
    # mesh::table and mesh::apportion: below, on the golden f32 mesh.
}

# What the package does not have, by record name.
ABSENT = {
    "basu_owen::sample_64": "no 64-bit map in the package",
    "basu_owen::invert_64": "no 64-bit map in the package",
    "radical_inverse::van_der_corput_base2": "no base-2 van der Corput in the package",
    "random::Pcg32::new": "no random generator in the package",
    "random::Pcg32::from_seed": "no random generator in the package",
    "random::hash32": "no hash in the package",
    "random::hash32_pair": "no hash in the package",
    "spherical::solid_angle": "no spherical triangles in the package",
    "spherical::sample": "no spherical triangles in the package",
    "spherical::sample_basu_owen": "no spherical triangles in the package",
    "spherical::invert": "no spherical triangles in the package",
    "spherical::fast::solid_angle": "no spherical triangles in the package",
    "spherical::fast::sample": "no spherical triangles in the package",
    "spherical::fast::sample_basu_owen": "no spherical triangles in the package",
    "spherical::fast::invert": "no spherical triangles in the package",
    "mesh::sample": "Mesh.sample takes sequences, not raw 64-bit samples "
    "(its points are checked against the CLI in test_cli.py)",
    "mesh::table_i32": "Mesh positions are float",
    "mesh::sample_i32": "Mesh positions are float",
    "mesh::apportion_i32": "Mesh positions are float",
}


@pytest.fixture(scope="module")
def records(repo):
    out = []
    for n, line in enumerate((repo / "tests/golden/vectors.txt").read_text().splitlines(), 1):
        m = LINE.match(line)
        assert m, f"vectors.txt line {n}: {line}"
        out.append((n, m.group(1), words(m.group(2)), words(m.group(3))))
    return out


def test_golden_vectors_of_the_maps_and_generators(records):
    ran, absent = Counter(), Counter()
    for n, name, i, o in records:
        if name in CHECKS:
            try:
                CHECKS[name](i, o)
            except AssertionError as e:
                raise AssertionError(f"vectors.txt line {n}: {name} {i} -> {o}: {e}") from e
            ran[name] += 1
        elif name.startswith("mesh::table") or name.startswith("mesh::apportion"):
            if name in ("mesh::table", "mesh::apportion"):
                continue  # the next test
            absent[name] += 1
        else:
            assert name in ABSENT, f"a record the runner does not know: {name}"
            absent[name] += 1
    for name in CHECKS:
        assert ran[name] > 0, f"no record of {name} ran"
    print(f"golden: {sum(ran.values())} records checked ({dict(ran)}); "
          f"{sum(absent.values())} of functions the package does not have")


def test_golden_mesh_area_and_apportionment(records, repo):
    vertices, faces = mesh_positions(repo)
    mesh = trisample.Mesh(vertices, faces)
    tables = [(i, o) for _, name, i, o in records if name == "mesh::table"]
    assert len(tables) == 1
    (t,), out = tables[0]
    assert t == len(faces) == mesh.triangle_count
    area_bits = (out[0] << 32) | out[1]
    assert np.array([mesh.area]).view(np.uint64)[0] == area_bits
    assert mesh.pdf == 1.0 / mesh.area
    ran = 0
    for _, name, (n,), counts in (r for r in records if r[1] == "mesh::apportion"):
        _, face, _ = mesh.sample(n, method="exact")
        assert np.bincount(face, minlength=t).tolist() == counts, n
        ran += 1
    assert ran == 6
