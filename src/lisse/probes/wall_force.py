"""Force of the fluid on wall particles: the load a force gauge (load cell) in a wall reads.

The force on wall particle i is the exact counterpart of the wall's pair forces on the fluid in
the scheme's momentum equation: minus the sum over fluid j of m_j times the acceleration the
pair terms give j from i (schemes/wcsph.wall_forces_loop, with the scheme's own pair function),
  F_i = -sum_j m_i m_j (p_i / rho_i^2 + p_j / rho_j^2 + Pi_ij) grad_i W_ij   over fluid j,
so the forces summed over all wall particles balance what the walls do to the fluid (in a
still tank, its weight). Mirror walls have no particles: their load is carried by the fluid's
images (boundaries/mirror.py), which stand in for them here. A repulsive wall particle
(boundaries/repulsive.py) gets minus its push on the fluid, and the artificial viscosity with
rho_i = rho_j. Units: N (per metre of span in 2D).
"""
from __future__ import annotations

import numpy as np


def wall_forces(system, selection: np.ndarray, view=None) -> np.ndarray:
    """Forces (n, 3) [N] of the fluid on the wall particles with sorted indices `selection` of
    `view` = (set, cell_list, p), default system.wall_view() (with mirror walls, the images)."""
    ps, cl, p = view if view is not None else system.wall_view()
    out = np.zeros((len(selection), 3))
    if len(selection) == 0:
        return out
    system.scheme.wall_forces(ps, cl, selection, p, out)
    return out
