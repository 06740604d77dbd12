"""Repulsive boundary particles (Monaghan & Kajtar 2009, eq. 3.1).

A wall with `boundary = "repulsive"` is one layer of particles on its surface, spaced
dp / beta (beta = 3, as Monaghan & Kajtar advise for this kernel). They carry no density or
pressure: each pushes every fluid particle a within its reach with the acceleration

  f_ak = K / beta^(d-1) * r_ak / |r_ak|^2 * Phi(q) * 2 m_k / (m_a + m_k),   q = 2 |r_ak| / R,

r_ak = x_a - x_k, R the support radius of the case's kernel, Phi(q) = 1.77/32 (1 + 5q/2 + 2q^2)
(2 - q)^5 the dimensionless Wendland C4 shape of Monaghan & Kajtar's section 4 (1.77 at q = 0,
0 for q >= 2). Summed along a wall of particles spaced dp / beta the force depends on the
distance to the wall only, not on the position along it (beta^(d-1) undoes the closer spacing:
the sum is an integral over the wall), and grows as 1/|r| once a fluid particle comes closer
than the spacing to one particle, so fluid does not slip between them. K [m^2/s^2] is the
square of a speed: Monaghan & Kajtar use g D for a still tank of depth D, the default here
(|g| times the deepest block's height; 0.01 c0^2 without gravity).

The pair also gets the artificial viscosity (Monaghan & Kajtar's -m_k Pi_ak grad W) with the wall
particle's density taken equal to the fluid particle's, so the wall damps motion towards it;
the wall particles do not enter the continuity equation. Units: accelerations m/s^2.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from .base import WallTreatment, register_boundary

BETA = 3.0  # fluid spacing over wall-particle spacing


@dataclass(frozen=True)
class RepulsiveWall:
    K: float  # strength [m^2/s^2]
    beta: float = BETA

    def factor(self, dim: int) -> float:
        """K / beta^(d-1) [m^2/s^2]."""
        return self.K / self.beta ** (dim - 1)


@njit(cache=True, inline="always")
def repulsion_shape(q):
    """Phi(q) of the module docstring (dimensionless)."""
    if q >= 2.0:
        return 0.0
    t = 2.0 - q
    t2 = t * t
    return 1.77 / 32.0 * (1.0 + 2.5 * q + 2.0 * q * q) * t2 * t2 * t


@njit(cache=True, inline="always")
def repulsive_pair(rr, mb, ma, rho_a, visc, fab, k_rep, inv_hr):
    """The acceleration of fluid particle a by repulsive wall particle b, over r_ab: the force of
    the module docstring and the artificial viscosity -m_b Pi_ab grad W with rho_b = rho_a.
    rr = |r_ab|^2 [m^2], visc the pair's viscous factor [m^2/s^2] (schemes/wcsph._pair), fab =
    (dW/dr) / r [1/m^(d+2)], k_rep = K / beta^(d-1), inv_hr = 2 / R. Multiply by r_ab."""
    s = -mb * visc / rho_a * fab
    s += k_rep * repulsion_shape(rr**0.5 * inv_hr) / rr * 2.0 * mb / (ma + mb)
    return s


def _face_grid(lo, hi, spacing):
    """The closed lattice of [lo, hi] with about `spacing` between points, ends included."""
    axes = []
    for a, b in zip(lo, hi):
        n = max(1, int(round((b - a) / spacing)))
        axes.append(np.linspace(a, b, n + 1))
    mesh = np.meshgrid(*axes, indexing="ij")
    return np.stack([m.ravel() for m in mesh], axis=1)


def surface_points(body, dp: float, beta: float = BETA) -> np.ndarray:
    """The repulsive particles of a wall body, spaced about dp / beta on its wetted surface: a
    Tank's interior faces (its open top left out), every face of a solid Box."""
    from ..geometry import Box, Tank

    if not isinstance(body, (Tank, Box)):
        raise ValueError(f"a {type(body).__name__.lower()} body; repulsive walls need a tank or a box")
    lo, hi = np.asarray(body.lo, float), np.asarray(body.hi, float)
    pts = _face_grid(lo, hi, dp / beta)
    tol = 1e-9 * dp
    on_face = np.zeros(len(pts), bool)
    dim = len(lo)
    for d in range(dim):
        on_lo = np.abs(pts[:, d] - lo[d]) < tol
        on_hi = np.abs(pts[:, d] - hi[d]) < tol
        if isinstance(body, Tank) and d == dim - 1:
            on_face |= on_lo  # the open top is no wall
        else:
            on_face |= on_lo | on_hi
    return pts[on_face]


@register_boundary
class RepulsiveWalls(WallTreatment):
    """One layer of particles on a tank's or a box's surface, dp / beta apart, that push the
    fluid by the force of the module docstring (no density, no pressure)."""

    name = "repulsive"
    flag = "rep"
    reads = ("rep",)

    def __init__(self, case, walls):
        super().__init__(case, walls)
        self.model = RepulsiveWall(case.repulsion_strength)

    @classmethod
    def validate(cls, case, k: int, wall) -> None:
        from ..errors import CaseError
        from ..geometry import Box, Tank

        if not isinstance(wall.body, (Tank, Box)):
            raise CaseError(f"walls[{k}].boundary: got {cls.name!r}; allowed: dynamic or ghost for a wall that is "
                            "neither a tank nor a box")
        if case.density == "summation":
            raise CaseError(f"density: got {case.density!r}; allowed: continuity with repulsive walls (their "
                            "particles, dp/3 apart, carry no density)")

    def wall_points(self, body, dp: float, layers: int):
        return surface_points(body, dp, self.model.beta)

    def pair_flags(self, view, scheme):
        """(flags, K / beta^(d-1) [m^2/s^2], 2 / R [1/m]) for the pair loop."""
        return view.rep, self.model.factor(scheme.dim), 2.0 / scheme.radius

    def describe(self, system) -> str:
        return f"repulsive, one layer dp/{self.model.beta:g} apart"
