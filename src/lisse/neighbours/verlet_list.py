"""Verlet neighbour list: the pairs within the support plus a skin, kept for several steps
(Verlet 1967; Allen & Tildesley 1987, section 5.3.1).

Each particle lists the particles within (1 + skin) x the support radius of it, found through
the cell list when the list is built; as long as no particle has moved more than half the skin
since then, every pair now within the support is on the list, and the pair loops test the
distance of the listed pairs only. The list is rebuilt (and the particles sorted by cell again)
when a particle has moved further.

Why: the cell rows a 2D search reads hold about twice the particles within the support, and
testing those candidates, with a branch that mispredicts about half the time, was about 40 %
of the WCSPH loop. A list with a 10 % skin holds about 1.2 times the pairs within the support
and is built every few steps (dam break at dp = 0.0175 m: about every 6 to 8 steps).

The cell list stays valid between builds for any search of radius up to the support: its cells
are sized for (1 + skin) x the support (see System), and a particle is at most skin / 2 x the
support from where its cell was taken. So the other compiled loops keep using cell rows.

A wall particle lists only its fluid neighbours: the wall-wall pairs do nothing in the loops
that use the list. Storage: compressed rows (offsets, neighbours), int32 indices, about
4 (1 + skin)^d x (neighbours per particle) bytes per particle.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from .cell_list import CellList, offsets, row_range

SKIN = 0.1  # the list's extra reach, as a fraction of the support radius


@njit(cache=True, parallel=True, fastmath=True)
def _count(x, kind, cells, start, nx, ny, dim, reach, r2, counts):
    ry, rz = offsets(dim, reach)
    for i in prange(x.shape[0]):
        fluid_i = kind[i] == 0
        xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
        c = cells[i]
        k = 0
        for dz in range(-rz, rz + 1):
            for dy in range(-ry, ry + 1):
                j0, j1 = row_range(c, dy, dz, nx, ny, start, reach)
                for j in range(j0, j1):
                    a = xi0 - x[j, 0]
                    b = xi1 - x[j, 1]
                    e = xi2 - x[j, 2]
                    # bitwise, without a branch: about half the candidates are rejected, at random
                    k += (a * a + b * b + e * e < r2) & (j != i) & (fluid_i | (kind[j] == 0))
        counts[i] = k


@njit(cache=True, parallel=True, fastmath=True)
def _fill(x, kind, cells, start, nx, ny, dim, reach, r2, offs, nbrs):
    """Row i is nbrs[offs[i]:offs[i + 1] - 1]; each row has one spare slot at its end, which the
    branch-free fill writes into and leaves."""
    ry, rz = offsets(dim, reach)
    for i in prange(x.shape[0]):
        fluid_i = kind[i] == 0
        xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
        c = cells[i]
        k = offs[i]
        for dz in range(-rz, rz + 1):
            for dy in range(-ry, ry + 1):
                j0, j1 = row_range(c, dy, dz, nx, ny, start, reach)
                for j in range(j0, j1):
                    a = xi0 - x[j, 0]
                    b = xi1 - x[j, 1]
                    e = xi2 - x[j, 2]
                    nbrs[k] = j
                    k += (a * a + b * b + e * e < r2) & (j != i) & (fluid_i | (kind[j] == 0))


@njit(cache=True, parallel=True)
def _largest_shift2(x, x0):
    m = 0.0
    for i in prange(x.shape[0]):
        a = x[i, 0] - x0[i, 0]
        b = x[i, 1] - x0[i, 1]
        e = x[i, 2] - x0[i, 2]
        m = max(m, a * a + b * b + e * e)
    return m


class VerletList:
    """The pair list of one particle set: `build` it from a cell list, ask `holds` before use."""

    def __init__(self, radius: float, skin: float = SKIN):
        self.radius = float(radius)  # the support the list must cover [m]
        self.skin = float(skin)
        self.offs = np.zeros(1, dtype=np.int64)
        self.nbrs = np.zeros(0, dtype=np.int32)
        self.builds = 0
        self._counts = np.zeros(0, dtype=np.int64)

    @property
    def reach(self) -> float:
        """How far the list reaches: (1 + skin) x the support radius [m]."""
        return self.radius * (1.0 + self.skin)

    def build(self, x: np.ndarray, kind: np.ndarray, cl: CellList) -> None:
        """List the pairs closer than `reach` of the positions x (sorted, with cl built on them)."""
        n = x.shape[0]
        if self._counts.shape[0] != n:
            self._counts = np.zeros(n, dtype=np.int64)
        cells, start, nx, ny, dim, reach = cl.args
        r2 = self.reach**2
        _count(x, kind, cells, start, nx, ny, dim, reach, r2, self._counts)
        offs = np.zeros(n + 1, dtype=np.int64)
        np.cumsum(self._counts + 1, out=offs[1:])
        nbrs = np.empty(offs[-1], dtype=np.int32)
        _fill(x, kind, cells, start, nx, ny, dim, reach, r2, offs, nbrs)
        self.offs, self.nbrs = offs, nbrs
        self.builds += 1

    def holds(self, x: np.ndarray, x_built: np.ndarray) -> bool:
        """True while no particle has moved more than skin / 2 x the support since the build
        (positions x_built), so that the list still holds every pair within the support."""
        if x.shape[0] + 1 != self.offs.shape[0]:
            return False
        limit = 0.5 * self.skin * self.radius
        return _largest_shift2(x, x_built) <= limit * limit

    def pairs(self, i: int) -> np.ndarray:
        """The listed neighbours of particle i (for tests and probes)."""
        return self.nbrs[self.offs[i]: self.offs[i + 1] - 1]
