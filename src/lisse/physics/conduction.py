"""Heat conduction through the SPH Laplacian (Cleary & Monaghan 1999, eq. 25; Monaghan 2005, eq. 5.4).

  dT_i/dt = sum_j m_j (rho_i + rho_j) / (rho_i rho_j) D (T_i - T_j) F_ij,
  F_ij = r_ij . grad_i W_ij / (r_ij^2 + eta^2) (<= 0),  eta^2 = 1e-6 h^2 (0.01 h^2 would weaken it by ~2 %),

for a uniform thermal diffusivity D = k / (rho c) [m^2/s] (Cleary & Monaghan's
4 k_i k_j / (k_i + k_j) reduces to 2 k for one material; with rho_i = rho_j the factor is the
same). The pair term is antisymmetric, so the heat content sum_i m_i T_i is conserved exactly
between conducting particles. T is any conducted quantity (temperature [K], or the specific
internal energy of the reference case).

Walls: a wall held at a temperature conducts (its T stays fixed: a Dirichlet wall); an
insulated wall does not take part (zero flux through it). The time step obeys
dt <= 0.125 h^2 / D, as for viscosity.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from ..kernels.dispatch import shape_dfq
from ..neighbours.cell_list import offsets, row_range
from ..row_ranges import ROWS, serial_rows


@dataclass(frozen=True)
class HeatConduction:
    diffusivity: float  # D [m^2/s]

    def __post_init__(self):
        if not self.diffusivity > 0.0:
            raise ValueError(f"diffusivity: must be > 0, got {self.diffusivity!r}")


@njit(**serial_rows(True))
def _conduction_rates_rows(lo, hi, x, rho, mass, temp, kind, conducts, cells, start, nx, ny, dtag, reach, ktag, fac_g,
                           inv_h, h, r2max, diffusivity, dtemp):
    """conduction_rates for rows lo .. hi - 1 (row_ranges.py)."""
    kcode = len(ktag) - 1
    dim = len(dtag)
    ry, rz = offsets(dim, reach)
    eta2 = 1e-6 * h * h
    for i in range(lo, hi):
        if kind[i] != 0 or not conducts[i]:
            dtemp[i] = 0.0
            continue
        rhoi = rho[i]
        ti = temp[i]
        s = 0.0
        cell = cells[i]
        for dz in range(-rz, rz + 1):
            for dy in range(-ry, ry + 1):
                j0, j1 = row_range(cell, dy, dz, nx, ny, start, reach)
                for j in range(j0, j1):
                    if not conducts[j]:
                        continue
                    rr = 0.0
                    for d in range(dim):
                        t = x[i, d] - x[j, d]
                        rr += t * t
                    if rr >= r2max or rr < 1e-24 * r2max:
                        continue
                    f = fac_g * shape_dfq(kcode, rr**0.5 * inv_h) * rr / (rr + eta2)
                    s += mass[j] * (rhoi + rho[j]) / (rhoi * rho[j]) * (ti - temp[j]) * f
        dtemp[i] = diffusivity * s


@njit(cache=True, parallel=True)
def conduction_rates(x, rho, mass, temp, kind, conducts, cells, start, nx, ny, dtag, reach, ktag, fac_g, inv_h, h,
                     r2max, diffusivity, dtemp):
    """dT/dt of every particle into dtemp (0 for walls and for particles that do not conduct)."""
    n_rows = x.shape[0]
    for chunk in prange((n_rows + ROWS - 1) // ROWS):
        lo = np.int64(chunk) * ROWS
        _conduction_rates_rows(lo, min(lo + ROWS, n_rows), x, rho, mass, temp, kind, conducts, cells, start, nx, ny,
                               dtag, reach, ktag, fac_g, inv_h, h, r2max, diffusivity, dtemp)
