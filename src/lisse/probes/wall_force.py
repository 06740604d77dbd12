"""Force of the fluid on wall particles: the load a force gauge (load cell) in a wall reads.

The force on wall particle i is the exact counterpart of the wall's pair forces on the fluid in
the momentum equation (schemes/wcsph.py):
  F_i = -sum_j m_i m_j (p_i / rho_i^2 + p_j / rho_j^2 + Pi_ij) grad_i W_ij   over fluid j,
so the forces summed over all wall particles balance what the walls do to the fluid (in a
still tank, its weight). Mirror walls have no particles: their load is carried by the fluid's
images (boundaries/mirror.py), which stand in for them here. A repulsive wall particle (boundaries/repulsive.py) gets minus its push
on the fluid, and the artificial viscosity with rho_i = rho_j. Units: N (per metre of span in 2D, N in 3D; N/m^2 per metre... in 1D).
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from ..boundaries.repulsive import repulsion_shape
from ..kernels.dispatch import shape_df

from ..neighbours.cell_list import offsets, row_range
from ..row_ranges import ROWS, serial_rows


@njit(**serial_rows(False))
def _wall_forces_rows(lo, hi, sel, x, v, rho, mass, kind, p, c0, cells, start, nx, ny, dim, reach, ktag, fac_dw, inv_h,
                      h, r2max, alpha, rep, k_rep, inv_hr, out):
    """_wall_forces for rows lo .. hi - 1 (row_ranges.py)."""
    kcode = len(ktag) - 1  # a compile-time constant: see kernels/dispatch.py
    ry, rz = offsets(dim, reach)
    eta2 = 0.01 * h * h
    for k in range(lo, hi):
        i = sel[k]
        f0 = 0.0
        f1 = 0.0
        f2 = 0.0
        pri = p[i] / (rho[i] * rho[i])
        cell = cells[i]
        for dz in range(-rz, rz + 1):
            for dy in range(-ry, ry + 1):
                j0, j1 = row_range(cell, dy, dz, nx, ny, start, reach)
                for j in range(j0, j1):
                    if kind[j] != 0:
                        continue
                    r0 = x[i, 0] - x[j, 0]
                    r1 = x[i, 1] - x[j, 1]
                    r2_ = x[i, 2] - x[j, 2]
                    rr = r0 * r0 + r1 * r1 + r2_ * r2_
                    if rr >= r2max or rr == 0.0:
                        continue
                    r = rr**0.5
                    fij = fac_dw * shape_df(kcode, r * inv_h) / r
                    vr = (v[i, 0] - v[j, 0]) * r0 + (v[i, 1] - v[j, 1]) * r1 + (v[i, 2] - v[j, 2]) * r2_
                    if rep[i]:  # a repulsive particle: minus its force on the fluid, and the viscosity
                        pij = 0.0
                        if vr < 0.0:
                            pij = -alpha * c0 * h * vr / (rr + eta2) / rho[j]
                        s = -mass[i] * mass[j] * pij * fij
                        s += mass[j] * k_rep * repulsion_shape(r * inv_hr) / rr * 2.0 * mass[i] / (mass[i] + mass[j])
                    else:
                        pij = pri + p[j] / (rho[j] * rho[j])
                        if vr < 0.0:
                            mu = h * vr / (rr + eta2)
                            pij += -alpha * c0 * mu / (0.5 * (rho[i] + rho[j]))
                        s = -mass[i] * mass[j] * pij * fij
                    f0 += s * r0
                    f1 += s * r1
                    f2 += s * r2_
        out[k, 0] = f0
        out[k, 1] = f1
        out[k, 2] = f2


@njit(cache=True, parallel=True)
def _wall_forces(sel, x, v, rho, mass, kind, p, c0, cells, start, nx, ny, dim, reach,
                 ktag, fac_dw, inv_h, h, r2max, alpha, rep, k_rep, inv_hr, out):
    n_rows = sel.shape[0]
    for chunk in prange((n_rows + ROWS - 1) // ROWS):
        lo = np.int64(chunk) * ROWS
        _wall_forces_rows(lo, min(lo + ROWS, n_rows), sel, x, v, rho, mass, kind, p, c0, cells, start, nx, ny, dim,
                          reach, ktag, fac_dw, inv_h, h, r2max, alpha, rep, k_rep, inv_hr, out)


def wall_forces(system, selection: np.ndarray, view=None) -> np.ndarray:
    """Forces (n, 3) [N] of the fluid on the wall particles with sorted indices `selection` of
    `view` = (set, cell_list, p), default system.wall_view() (with mirror walls, the images)."""
    ps, cl, p = view if view is not None else system.wall_view()
    sch = system.scheme
    out = np.zeros((len(selection), 3))
    if len(selection) == 0:
        return out
    cells, start, nx, ny, dim, reach = cl.args
    rep = ps.fields["rep"] if "rep" in ps.fields else np.zeros(ps.n, dtype=np.int8)
    k_rep = sch.repulsive.factor(dim) if getattr(sch, "repulsive", None) is not None else 0.0
    _wall_forces(np.asarray(selection, dtype=np.int64), ps.x, ps.v, ps.rho, ps.mass, ps.kind, p, sch.eos.c0,
                 cells, start, nx, ny, dim, reach, sch.kernel.tag(dim), sch.kernel.sigma_d(dim) / sch.h ** (dim + 1),
                 1.0 / sch.h, sch.h, sch.radius**2, sch.viscosity.alpha, rep, k_rep, 2.0 / sch.radius, out)
    return out
