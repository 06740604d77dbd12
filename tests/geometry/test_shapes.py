"""Shapes fill the right volume at spacing dp; STL meshes are read, filled, and refused if open."""
import math
import struct

import numpy as np
import pytest

import lisse
from lisse.case import CaseError, case_from_dict
from lisse.geometry import Box, Circle, Cylinder, Difference, Polygon, StlSolid, Union

CUBE_V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)
CUBE_F = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6),
          (3, 0, 4), (3, 4, 7)]


def write_ascii(path, faces, scale=0.2):
    with open(path, "w") as f:
        f.write("solid cube\n")
        for a, b, c in faces:
            f.write(" facet normal 0 0 0\n  outer loop\n")
            for k in (a, b, c):
                f.write("   vertex %.9g %.9g %.9g\n" % tuple(CUBE_V[k] * scale))
            f.write("  endloop\n endfacet\n")
        f.write("endsolid cube\n")


def write_binary(path, faces, scale=0.2):
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(faces)))
        for a, b, c in faces:
            f.write(struct.pack("<12fH", 0, 0, 0, *(CUBE_V[a] * scale), *(CUBE_V[b] * scale), *(CUBE_V[c] * scale), 0))


@pytest.mark.parametrize("shape,volume,dp", [
    (Circle((0.5, 0.5), 0.2), math.pi * 0.04, 0.01),
    (Circle((0.5, 0.5, 0.5), 0.2), 4 / 3 * math.pi * 0.008, 0.02),
    (Polygon(((0, 0), (1, 0), (0, 1))), 0.5, 0.01),
    (Cylinder((0, 0, 0), (0, 0, 0.3), 0.1), math.pi * 0.01 * 0.3, 0.01),
    (Union((Box((0, 0), (1, 1)), Box((0.5, 0.5), (1.5, 1.5)))), 1.75, 0.05),
    (Difference(Box((0, 0), (1, 1)), (Circle((0.5, 0.5), 0.25),)), 1 - math.pi / 16, 0.01),
])
def test_fill_volume(shape, volume, dp):
    n = len(shape.fill(dp))
    dim = shape.dim
    assert abs(n * dp**dim - volume) < 0.03 * volume


@pytest.mark.parametrize("writer", [write_ascii, write_binary])
def test_stl_cube(tmp_path, writer):
    f = tmp_path / "cube.stl"
    writer(f, CUBE_F)
    s = StlSolid(str(f))
    pts = s.fill(0.02)
    assert len(pts) == 1000  # 0.2 m cube at 0.02 m: 10^3 cell centres
    assert np.all((pts > 0) & (pts < 0.2))


def test_open_stl_is_refused(tmp_path):
    f = tmp_path / "open.stl"
    write_ascii(f, CUBE_F[:-1])
    with pytest.raises(ValueError, match="not closed"):
        StlSolid(str(f))
    data = {"dim": 3, "dp": 0.02, "t_end": 0.1, "fluid": [{"stl": {"file": "open.stl"}}]}
    with pytest.raises(CaseError, match="not closed"):
        case_from_dict(data, base=tmp_path)
    with pytest.raises(CaseError, match="missing.stl"):
        case_from_dict({**data, "fluid": [{"stl": {"file": "missing.stl"}}]}, base=tmp_path)


def test_stl_fluid_in_a_case_file(tmp_path):
    write_ascii(tmp_path / "block.stl", CUBE_F)
    (tmp_path / "case.toml").write_text(
        'dim = 3\ndp = 0.04\nt_end = 0.01\ngravity = [0.0, 0.0, -9.81]\n'
        '[[fluid]]\nstl = { file = "block.stl" }\n[[wall]]\ntank = { lo = [0.0, 0.0, 0.0], hi = [0.4, 0.4, 0.4] }\n')
    case = lisse.load_case(tmp_path / "case.toml")
    res = lisse.Simulation(case).run(progress=False)
    assert res.summary["n_fluid"] == 125 and res.summary["n_escaped"] == 0
