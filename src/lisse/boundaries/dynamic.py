"""Dynamic boundary particles (DBC; Crespo, Gomez-Gesteira & Dalrymple 2007).

Wall particles sit in layers that fill the kernel support behind the wall surface. They take
their density from the continuity equation (as fluid particles do) and their pressure from the
same equation of state, but they do not move: a fluid particle that approaches a wall raises
the density, hence the pressure, of the wall particles near it and is pushed back.

As in DualSPHysics, a wall particle's density is not allowed below rho0, so walls never pull
fluid towards them: the integrators' updates clamp it (`wall_density_floor`) in the same pass
that integrates it.
"""
import numpy as np

from .base import WallTreatment, register_boundary


def layers(support_radius: float, dp: float) -> int:
    """Wall layers needed to fill the kernel support: ceil(support / dp)."""
    return int(np.ceil(support_radius / dp - 1e-9))


@register_boundary
class DynamicBoundary(WallTreatment):
    """Layers of wall particles filling the kernel support; density by the continuity equation,
    never below rho0."""

    name = "dynamic"
    carries_bodies = True

    def wall_density_floor(self) -> float:
        """The least density [kg/m^3] of a wall particle after each update: rho0 (with phases,
        the wall phase's: Case.wall_rho0)."""
        return self.case.wall_rho0

    def describe(self, system) -> str:
        return f"dynamic, {system.layers} layers"
