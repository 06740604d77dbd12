"""Ghost wall particles: wall pressure extrapolated from the fluid (Adami, Hu & Adams 2012, eq. 27).

Each wall particle w of a wall with `boundary = "ghost"` takes, at every evaluation, the pressure
  p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf) / sum_f W_wf,   r_wf = x_w - x_f,
over the fluid particles f in its support: the fluid's pressure, Shepard-averaged, plus the
hydrostatic (and inertial, for a wall accelerating at a_w) increment over the distance from the
fluid to the wall particle. Its density follows from the equation of state, so the pressure
term of the fluid sees a wall that carries exactly the fluid's load; no pressure below the
background is allowed (walls do not pull fluid). A wall particle with no fluid neighbour keeps
p = p_b. Velocities for the viscous term are the no-slip extension of boundaries/no_slip.py
(Adami et al. use 2 v_w - v~, of which that is the first-order form). Units: Pa, kg/m^3.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from ..kernels.dispatch import shape_f
from ..neighbours.cell_list import offsets, row_range
from ..row_ranges import ROWS, serial_rows
from .base import WallTreatment, register_boundary


@njit(**serial_rows(True))
def _ghost_wall_state_rows(lo, hi, x, rho, p, kind, ghost, wall_acc, cells, start, nx, ny, dtag, reach, ktag, inv_h,
                           r2max, g, rho0, b, gamma, pb):
    """ghost_wall_state for rows lo .. hi - 1 (row_ranges.py)."""
    kcode = len(ktag) - 1
    dim = len(dtag)
    ry, rz = offsets(dim, reach)
    inv_gamma = 1.0 / gamma
    for i in range(lo, hi):
        if kind[i] == 0 or not ghost[i]:
            continue
        sw = 0.0
        sp = 0.0
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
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
                    if rr >= r2max:
                        continue
                    w = shape_f(kcode, rr**0.5 * inv_h)
                    sw += w
                    sp += p[j] * w
                    rw = rho[j] * w
                    s0 += rw * r0
                    s1 += rw * r1
                    s2 += rw * r2_
        pw = pb
        if sw > 0.0:
            pw = (sp + (g[0] - wall_acc[i, 0]) * s0 + (g[1] - wall_acc[i, 1]) * s1
                  + (g[2] - wall_acc[i, 2]) * s2) / sw
            if pw < pb:
                pw = pb
        p[i] = pw
        rho[i] = rho0 * (1.0 + (pw - pb) / b) ** inv_gamma


@njit(cache=True, parallel=True)
def ghost_wall_state(x, rho, p, kind, ghost, wall_acc, cells, start, nx, ny, dtag, reach, ktag, inv_h, r2max, g,
                     rho0, b, gamma, pb):
    """Set p and rho of every ghost wall particle (see the module docstring)."""
    n_rows = x.shape[0]
    for chunk in prange((n_rows + ROWS - 1) // ROWS):
        lo = np.int64(chunk) * ROWS
        _ghost_wall_state_rows(lo, min(lo + ROWS, n_rows), x, rho, p, kind, ghost, wall_acc, cells, start, nx, ny, dtag,
                               reach, ktag, inv_h, r2max, g, rho0, b, gamma, pb)


@register_boundary
class GhostWall(WallTreatment):
    """Layers of wall particles whose pressure and density are set from the fluid before the
    pressure terms (Adami et al. 2012, eq. 27); their density is not integrated."""

    name = "ghost"
    flag = "ghost"
    carries_bodies = True  # a body's acceleration enters its wall pressure (Bodies.place sets wall_acc)
    reads = ("ghost", "wall_acc")

    def add_fields(self, ps) -> None:
        ps.add_field("wall_acc", np.zeros((ps.n, 3)))  # the wall's acceleration (moving walls), m/s^2

    changes_pressures = True

    def pressure_pass(self, scheme, view, cl, sync) -> None:
        """p and rho of every ghost wall particle of `view` from the fluid around it."""
        cells, start, nx, ny, dim, reach = cl.args
        e = scheme.eos
        h = scheme.h
        ghost_wall_state(view.x, view.rho, scheme.p, view.kind, view.ghost, view.wall_acc, cells, start, nx, ny,
                         (0,) * dim, reach, scheme.kernel.tag(dim), 1.0 / h, scheme.radius**2, scheme.gravity, e.rho0,
                         e.b, e.gamma, e.background)
        if sync is not None:
            sync(scheme.p, view.rho)

    def after_rates(self, scheme, view) -> None:
        """A ghost wall's density is set from the fluid, not integrated."""
        scheme.drho[view.ghost.astype(np.bool_)] = 0.0

    def describe(self, system) -> str:
        return f"ghost, {system.layers} layers"
