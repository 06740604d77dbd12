"""The pressure solves' neighbour rows: each particle's neighbours within the support and their
gradient weights, listed once a step and read by every iteration of the step's solves.

An incompressible step (schemes/dfsph.py) solves for the stiffnesses kappa at fixed positions:
each iteration applies the pressure acceleration and then the density's rate of it, two passes
over every pair, 15 to 60 passes a step, all at the same positions. Row i of the list holds the
neighbours j != i with |x_i - x_j| < the support (both directions of each pair, so that a pass
over the rows gathers and never scatters: every thread writes only its own rows, and the sums
come in the cell rows' order, the same for any number of threads), and each neighbour's weight

  w_ij = V_j (dW/dr)(r_ij) / r_ij   [1/m^(d+2) m^d = 1/m^2]

so that V_j grad_i W_ij = w_ij (x_i - x_j): a pass reads j, w_ij and x_j, with no search, no
rejected candidate and no kernel evaluation. Rows are listed where `listed` says (the fluid's;
every wall particle's too where the solve has wall unknowns); other rows are empty.

Why: over cell rows a 2D pass tests about 2.9 times the particles within the support (3 x 3
cells of the support's size) and evaluates the kernel at each neighbour. Measured on the dam
break at dp = 0.0175 m (8,055 particles, the first 0.3 s, warm caches, 2-core host): a pass of
the solve took 1.32-1.41 ms over cell rows and 0.21-0.22 ms over these rows, their build 1.27
ms a step (one cell-row pass); whole steps over the first 0.2 s, old and new code alternated,
three repeats: 4.03 x faster on 1 thread (157/39.5, 156/37.0, 144/35.7 ms a step), 3.11 x on 2
threads (96.0/31.8, 90.9/25.0, 104.7/33.7 ms). The explicit forces (viscosity) read the rows
too: 1.7 ms a step over cell rows, 0.68 ms over the rows. Storage: 12 bytes a
listed pair (an int32 index and a float64 weight): with h = 1.5 dp, about 28 neighbours a
particle in 2D (340 bytes) and 113 in 3D (1.36 kB), built anew every step (the steps of an
incompressible scheme move particles by up to cfl h, more than a Verlet list's skin).

The list comes from the step's one neighbour search, the one that sums the densities and the
factors (dfsph.py's density_factor): it writes each row into scratch rows of equal room, a
block of BLOCK rows at a time (room grown to the longest row met, the block searched again when
a row did not fit), and `build` packs them end to end. Why: the search and a second one for the
listing took 1.49 and 1.35 ms a step of the dam break (dp = 0.0175 m); one search writing the
rows took the whole step from 9.50 to 8.85 ms (iisph, 2 threads, old and new code paired over
1.5 s: 0.932 x, per-turn median 0.917; 1 thread 0.960, 0.871), the same bits.

Units: SI (x [m], w [1/m^2], kappa [m^2/s^2], v [m/s]).
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange


_FASTMATH = {"contract", "arcp", "nsz", "afn"}  # no 'reassoc': sums in a fixed order, the same bits run to run
BLOCK = 16384  # rows searched into the scratch rows at a time
ROOM_START = 48  # a scratch row's entries at first (2D bulk: 28 neighbours; 3D: 113, grown at the first step)
ROOM_SPARE = 8  # entries beyond the longest row met, when a row did not fit


@njit(cache=True, parallel=True)
def _pack(b0, b1, room, offs, sj, sw, nbrs, w):
    """Rows b0 .. b1 - 1 from the scratch rows (row i at (i - b0) room) into the list."""
    for i in prange(b0, b1):
        k0 = offs[i]
        base = np.int64(i - b0) * room
        for t in range(offs[i + 1] - k0):
            nbrs[k0 + t] = sj[base + t]
            w[k0 + t] = sw[base + t]


@njit(cache=True, parallel=True, fastmath=_FASTMATH)
def pressure_acceleration(x, kind, k, offs, nbrs, w, dtag, out):
    """a^p_i = -sum_j (k_i + k_j) w_ij (x_i - x_j) [m/s^2] over row i, for every fluid particle
    (0 for walls): the pressure acceleration of the stiffnesses k [m^2/s^2] (dfsph.py, eq. 1)."""
    dim = len(dtag)
    for i in prange(x.shape[0]):
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        if kind[i] == 0:
            ki = k[i]
            for p in range(offs[i], offs[i + 1]):
                j = nbrs[p]
                f = (ki + k[j]) * w[p]
                a0 -= f * (x[i, 0] - x[j, 0])
                if dim >= 2:
                    a1 -= f * (x[i, 1] - x[j, 1])
                if dim >= 3:
                    a2 -= f * (x[i, 2] - x[j, 2])
        out[i, 0] = a0
        out[i, 1] = a1
        out[i, 2] = a2


@njit(cache=True, parallel=True, fastmath=_FASTMATH)
def density_rate(x, v, rows, offs, nbrs, w, dtag, scale, out):
    """scale D_i, D_i = sum_j w_ij (v_i - v_j) . (x_i - x_j) [1/s] over row i, for every particle
    where the mask `rows` is true (0 elsewhere): the rate of change of rho^ / rho0 the velocities
    v cause (scale: the solve's -dt^2, applied here rather than in a pass of its own)."""
    dim = len(dtag)
    for i in prange(x.shape[0]):
        s = 0.0
        if rows[i]:
            for p in range(offs[i], offs[i + 1]):
                j = nbrs[p]
                vr = (v[i, 0] - v[j, 0]) * (x[i, 0] - x[j, 0])
                if dim >= 2:
                    vr += (v[i, 1] - v[j, 1]) * (x[i, 1] - x[j, 1])
                if dim >= 3:
                    vr += (v[i, 2] - v[j, 2]) * (x[i, 2] - x[j, 2])
                s += w[p] * vr
            out[i] = scale * s
        else:
            out[i] = 0.0


@njit(cache=True)
def dot(a, b) -> float:
    """sum_i a_i b_i in one thread, in index order (the same bits on any thread count). Why not
    NumPy's a @ b: above about 10^4 elements it calls a multi-threaded BLAS, whose threads then
    spin on the cores the compiled loops' threads need; on the 3D dam break at dp = 0.05 m
    (21,612 particles, 2-core host) the first 0.15 s of dfsph took 7.7 s against 1.1 s with
    that BLAS on one thread, every loop of the step slowed 2-4 x, not only the products."""
    s = 0.0
    for i in range(a.shape[0]):
        s += a[i] * b[i]
    return s


class SolverRows:
    """The rows of one particle set at its current positions: `build`, then the two passes."""

    def __init__(self):
        self.offs = np.zeros(1, dtype=np.int64)
        self.nbrs = np.zeros(0, dtype=np.int32)
        self.w = np.zeros(0)
        self.room = ROOM_START  # entries of a scratch row, grown to the longest row met
        self._sj = np.zeros(0, dtype=np.int32)
        self._sw = np.zeros(0)

    @property
    def pairs(self) -> int:
        return int(self.offs[-1])

    def build(self, fill, listed, counts) -> None:
        """List the rows where `listed` from the search fill(b0, b1, room, sj, sw), which writes
        rows b0 .. b1 - 1 into scratch rows of `room` entries (row i's neighbours j at sj[(i - b0)
        room:], their weights in sw) and each row's length into counts (more than room where the
        row did not fit: that block is searched again with room enough). BLOCK rows at a time, so
        the scratch stays small at any size (2D: 28 neighbours a row, 3D: 113)."""
        n = listed.shape[0]
        if self.offs.shape[0] != n + 1:
            self.offs = np.zeros(n + 1, dtype=np.int64)
        offs = self.offs
        for b0 in range(0, n, BLOCK):
            b1 = min(b0 + BLOCK, n)
            while True:
                need = (b1 - b0) * self.room
                if self._sj.shape[0] < need:
                    self._sj = np.empty(need, dtype=np.int32)
                    self._sw = np.empty(need)
                fill(b0, b1, self.room, self._sj, self._sw)
                c = np.where(listed[b0:b1], counts[b0:b1], 0)
                longest = int(c.max(initial=0))
                if longest <= self.room:
                    break
                self.room = longest + ROOM_SPARE  # a longer row than ever: this block again
            np.cumsum(c, out=offs[b0 + 1:b1 + 1])
            offs[b0 + 1:b1 + 1] += offs[b0]
            total = int(offs[b1])
            if self.nbrs.shape[0] < total:  # room to grow, kept from step to step
                grown = int(1.25 * total) + 1024
                self.nbrs = np.concatenate([self.nbrs[:offs[b0]], np.empty(grown - offs[b0], dtype=np.int32)])
                self.w = np.concatenate([self.w[:offs[b0]], np.empty(grown - offs[b0])])
            _pack(b0, b1, self.room, offs, self._sj, self._sw, self.nbrs, self.w)

    def pressure_acceleration(self, x, kind, k, dtag, out) -> np.ndarray:
        pressure_acceleration(x, kind, k, self.offs, self.nbrs, self.w, dtag, out)
        return out

    def density_rate(self, x, v, rows, dtag, out, scale: float = 1.0) -> np.ndarray:
        density_rate(x, v, rows, self.offs, self.nbrs, self.w, dtag, scale, out)
        return out
