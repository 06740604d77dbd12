"""Dynamic boundary particles (DBC; Crespo, Gomez-Gesteira & Dalrymple 2007).

Wall particles sit in layers that fill the kernel support behind the wall surface. They take
their density from the continuity equation (as fluid particles do) and their pressure from the
same equation of state, but they do not move: a fluid particle that approaches a wall raises
the density, hence the pressure, of the wall particles near it and is pushed back.

As in DualSPHysics, a wall particle's density is not allowed below rho0, so walls never pull
fluid towards them.
"""
from dataclasses import dataclass

import numpy as np
from numba import njit, prange


@njit(cache=True, parallel=True)
def _clamp_walls(rho, kind, rho0):
    for i in prange(rho.shape[0]):
        if kind[i] != 0 and rho[i] < rho0:
            rho[i] = rho0


@dataclass(frozen=True)
class DynamicBoundary:
    name: str = "dynamic"

    def constrain(self, ps, rho0: float, t: float) -> None:
        _clamp_walls(ps.rho, ps.kind, rho0)

    @staticmethod
    def layers(support_radius: float, dp: float) -> int:
        """Wall layers needed to fill the kernel support: ceil(support / dp)."""
        return int(np.ceil(support_radius / dp - 1e-9))
