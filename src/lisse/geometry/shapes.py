"""Shapes beyond the box: circles (2D) and spheres (3D), polygons (2D), unions and differences.

Every shape answers `contains(points)` (a boolean per point) and `bounds()`; `fill(dp)` keeps
the cell-centred lattice points of the bounding box that lie inside, so every shape is filled on
the same lattice as the boxes and tanks it meets.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np



class Shape:
    dim: int

    def contains(self, x: np.ndarray) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover - interface
        raise NotImplementedError

    def fill(self, dp: float) -> np.ndarray:
        lo, hi = self.bounds()
        # the global lattice (points at (k + 1/2) dp) covering the bounds, from integer k, so two
        # shapes that meet (a drop and the pool it is cut out of) have the same points to the bit
        # and a point on the edge is in exactly one of them
        k0 = np.floor(np.asarray(lo, float) / dp)
        k1 = np.ceil(np.asarray(hi, float) / dp)
        axes = [(np.arange(k0[d], k1[d]) + 0.5) * dp for d in range(len(k0))]
        mesh = np.meshgrid(*axes, indexing="ij")
        pts = np.stack([m.ravel() for m in mesh], axis=1) if all(len(a) for a in axes) else np.zeros((0, len(k0)))
        return pts[self.contains(pts)] if len(pts) else pts

    @property
    def lo(self):
        return tuple(self.bounds()[0])

    @property
    def hi(self):
        return tuple(self.bounds()[1])


@dataclass(frozen=True)
class Circle(Shape):
    """A disk (2D) or ball (3D) of `radius` [m] about `centre` [m]."""

    centre: tuple
    radius: float

    def __post_init__(self):
        if not self.radius > 0:
            raise ValueError(f"radius must be > 0, got {self.radius!r}")
        if len(self.centre) not in (2, 3):
            raise ValueError(f"centre must have 2 or 3 coordinates, got {self.centre!r}")

    @property
    def dim(self) -> int:
        return len(self.centre)

    def contains(self, x):
        x = np.asarray(x)[:, : self.dim]
        return np.sum((x - np.asarray(self.centre)) ** 2, axis=1) < self.radius**2

    def bounds(self):
        c = np.asarray(self.centre, dtype=float)
        return c - self.radius, c + self.radius


@dataclass(frozen=True)
class Polygon(Shape):
    """A simple polygon (2D) with `vertices` [(x, y), ...] [m], inside by the even-odd rule."""

    vertices: tuple

    def __post_init__(self):
        v = np.asarray(self.vertices, dtype=float)
        if v.ndim != 2 or v.shape[1] != 2 or len(v) < 3:
            raise ValueError(f"a polygon needs at least 3 vertices (x, y), got {self.vertices!r}")

    dim = 2

    def contains(self, x):
        x = np.asarray(x)[:, :2]
        v = np.asarray(self.vertices, dtype=float)
        inside = np.zeros(len(x), dtype=bool)
        px, py = x[:, 0], x[:, 1]
        for (x1, y1), (x2, y2) in zip(v, np.roll(v, -1, axis=0)):
            crosses = (y1 > py) != (y2 > py)
            with np.errstate(divide="ignore", invalid="ignore"):
                xc = x1 + (py - y1) * (x2 - x1) / (y2 - y1)
            inside ^= crosses & (px < xc)
        return inside

    def bounds(self):
        v = np.asarray(self.vertices, dtype=float)
        return v.min(axis=0), v.max(axis=0)


@dataclass(frozen=True)
class Union(Shape):
    """Points inside any of `parts`."""

    parts: tuple

    @property
    def dim(self) -> int:
        return self.parts[0].dim

    def contains(self, x):
        return np.any([p.contains(x) for p in self.parts], axis=0)

    def bounds(self):
        b = [p.bounds() for p in self.parts]
        return np.min([l for l, _ in b], axis=0), np.max([h for _, h in b], axis=0)


@dataclass(frozen=True)
class Difference(Shape):
    """Points inside `base` and outside every one of `minus`."""

    base: object
    minus: tuple

    @property
    def dim(self) -> int:
        return self.base.dim

    def contains(self, x):
        keep = self.base.contains(x)
        for m in self.minus:
            keep &= ~m.contains(x)
        return keep

    def bounds(self):
        return self.base.bounds()


@dataclass(frozen=True)
class Cylinder(Shape):
    """Points within `radius` [m] of the segment from `p0` to `p1` [m], between its end planes
    (a cylinder in 3D, a rectangle along the segment in 2D)."""

    p0: tuple
    p1: tuple
    radius: float

    def __post_init__(self):
        if len(self.p0) != len(self.p1) or len(self.p0) not in (2, 3):
            raise ValueError(f"p0 and p1 need 2 or 3 coordinates each, got {self.p0!r}, {self.p1!r}")
        if not self.radius > 0:
            raise ValueError(f"radius must be > 0, got {self.radius!r}")
        if np.allclose(self.p0, self.p1):
            raise ValueError("p0 and p1 must differ")

    @property
    def dim(self) -> int:
        return len(self.p0)

    def contains(self, x):
        x = np.asarray(x)[:, : self.dim]
        a, b = np.asarray(self.p0, float), np.asarray(self.p1, float)
        axis = b - a
        length = np.linalg.norm(axis)
        axis /= length
        s = (x - a) @ axis
        radial = np.linalg.norm((x - a) - np.outer(s, axis), axis=1)
        return (s >= 0) & (s <= length) & (radial < self.radius)

    def bounds(self):
        a, b = np.asarray(self.p0, float), np.asarray(self.p1, float)
        return np.minimum(a, b) - self.radius, np.maximum(a, b) + self.radius
