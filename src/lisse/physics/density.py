"""Density models.

Continuity (Monaghan 1992, eq. 2.6): d rho_i / dt = sum_j m_j (v_i - v_j) . grad_i W_ij,
integrated in time; the default for free-surface flows, since it needs no correction at the
free surface.

Summation (Monaghan 1992, eq. 2.4): rho_i = sum_j m_j W_ij (self included) over fluid and wall
neighbours, recomputed from the positions at every evaluation; exact mass conservation per
kernel volume, but it underestimates density at a free surface.
"""
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from ..kernels.dispatch import shape_f

from ..neighbours.cell_list import offsets, row_range
from ..row_ranges import ROWS, serial_rows


@dataclass(frozen=True)
class Continuity:
    name: str = "continuity"


@dataclass(frozen=True)
class Summation:
    name: str = "summation"


@njit(**serial_rows())
def _summation_density_rows(lo, hi, x, mass, kind, cells, start, nx, ny, dim, reach, ktag, fac_w, inv_h, r2max, rho):
    """summation_density for rows lo .. hi - 1 (row_ranges.py). Compiled without fastmath: with
    it, a run whose loops were just compiled and one that loaded them from Numba's cache gave the
    hydrostatic tank 1.4e-9 m apart after 0.05 s (the only such loop of 16 configurations; tests/
    test_compile_cache.py), so a resumed run could not match an uninterrupted one."""
    kcode = len(ktag) - 1  # a compile-time constant: see kernels/dispatch.py
    ry, rz = offsets(dim, reach)
    for i in range(lo, hi):
        if kind[i] != 0:
            continue
        c = cells[i]
        s = 0.0
        for dz in range(-rz, rz + 1):
            for dy in range(-ry, ry + 1):
                j0, j1 = row_range(c, dy, dz, nx, ny, start, reach)
                for j in range(j0, j1):
                    r2 = 0.0
                    for d in range(3):
                        t = x[i, d] - x[j, d]
                        r2 += t * t
                    if r2 < r2max:
                        s += mass[j] * shape_f(kcode, r2**0.5 * inv_h)
        rho[i] = s * fac_w


@njit(cache=True, parallel=True)
def summation_density(x, mass, kind, cells, start, nx, ny, dim, reach, ktag, fac_w, inv_h, r2max, rho):
    """rho_i = sum_j m_j W_ij for fluid particles (kind 0); wall densities are left as they are."""
    n_rows = x.shape[0]
    for chunk in prange((n_rows + ROWS - 1) // ROWS):
        lo = np.int64(chunk) * ROWS
        _summation_density_rows(lo, min(lo + ROWS, n_rows), x, mass, kind, cells, start, nx, ny, dim, reach, ktag,
                                fac_w, inv_h, r2max, rho)
