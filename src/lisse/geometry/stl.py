"""Closed triangle meshes from STL files (ASCII or binary), filled with particles (3D).

A point is inside when a ray from it crosses the surface an odd number of times (the ray's
direction is slightly skewed so that it does not run along edges of axis-aligned meshes).
A mesh that is not closed (an edge used by other than two triangles) has no inside, and is
refused with a message saying how many edges are open.
"""
from __future__ import annotations

import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .shapes import Shape

_RAY = np.array([1.0, 0.000123, 0.000317])
_RAY /= np.linalg.norm(_RAY)


def read_stl(path) -> np.ndarray:
    """Triangles (M, 3, 3) [m] of an ASCII or binary STL file."""
    data = Path(path).read_bytes()
    if len(data) >= 84:
        n = struct.unpack("<I", data[80:84])[0]
        if 84 + 50 * n == len(data):
            rec = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]),
                                count=n, offset=84)
            return rec["v"].astype(float)
    text = data.decode("ascii", errors="replace")
    if not text.lstrip().startswith("solid"):
        raise ValueError(f"{path}: neither a binary nor an ASCII STL file")
    verts = [list(map(float, ln.split()[1:4])) for ln in text.splitlines() if ln.strip().startswith("vertex")]
    if not verts or len(verts) % 3:
        raise ValueError(f"{path}: an ASCII STL file needs 3 vertices per facet, found {len(verts)}")
    return np.asarray(verts, dtype=float).reshape(-1, 3, 3)


def open_edges(tri: np.ndarray) -> int:
    """Number of edges not shared by exactly two triangles (0 for a closed mesh)."""
    scale = max(float(np.abs(tri).max()), 1e-300)
    keys = np.round(tri / scale * 1e9).astype(np.int64)
    edges = np.concatenate([keys[:, [0, 1]], keys[:, [1, 2]], keys[:, [2, 0]]])
    a, b = edges[:, 0], edges[:, 1]
    first = _lex_less(a, b)[:, None]
    lo, hi = np.where(first, a, b), np.where(first, b, a)
    _, counts = np.unique(np.concatenate([lo, hi], axis=1), axis=0, return_counts=True)
    return int(np.sum(counts != 2))


def _lex_less(a, b):
    """Row-wise lexicographic a < b for integer arrays (n, 3)."""
    less = np.zeros(len(a), dtype=bool)
    decided = np.zeros(len(a), dtype=bool)
    for k in range(a.shape[1]):
        lt, gt = a[:, k] < b[:, k], a[:, k] > b[:, k]
        less |= lt & ~decided
        decided |= lt | gt
    return less


@dataclass(frozen=True)
class StlSolid(Shape):
    """The inside of the closed triangle mesh in the STL file `path` (coordinates in metres)."""

    path: str
    triangles: np.ndarray = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        tri = read_stl(self.path)
        n_open = open_edges(tri)
        if n_open:
            raise ValueError(f"{self.path}: the mesh is not closed ({n_open} edges do not join exactly two "
                             f"triangles); close it (e.g. fill its holes) so it has an inside")
        object.__setattr__(self, "triangles", tri)

    dim = 3

    def bounds(self):
        t = self.triangles.reshape(-1, 3)
        return t.min(axis=0), t.max(axis=0)

    def contains(self, x):
        x = np.asarray(x, dtype=float)[:, :3]
        crossings = np.zeros(len(x), dtype=np.int64)
        for v0, v1, v2 in self.triangles:  # Moller-Trumbore, one triangle against all points
            e1, e2 = v1 - v0, v2 - v0
            p = np.cross(_RAY, e2)
            det = e1 @ p
            if abs(det) < 1e-300:
                continue
            s = x - v0
            u = (s @ p) / det
            q = np.cross(s, e1)
            v = (q @ _RAY) / det
            t = (q @ e2) / det
            crossings += (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
        return crossings % 2 == 1
