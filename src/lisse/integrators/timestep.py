"""Adaptive time step (Monaghan & Kos 1999, eqs. 8-10; Morris et al. 1997 for viscosity).

dt = min(CFL * min(dt_cv, dt_f), dt_nu), with
  dt_cv = min_i h / (c0 + max_j |h v_ij . r_ij / (r_ij^2 + eta^2)|)   (sound and viscosity),
  dt_f  = min_i sqrt(h / |a_i|)                                        (body forces),
  dt_nu = 0.125 h^2 / nu                                               (laminar viscosity or heat
                                                                        conduction: nu the larger diffusivity).
Units: seconds.
"""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class AdaptiveTimeStep:
    cfl: float = 0.2
    nu: float = 0.0  # kinematic viscosity of a laminar model [m^2/s], 0 if none
    h: float = 1.0

    def __post_init__(self):
        if not (0.0 < self.cfl <= 1.0):
            raise ValueError(f"cfl: must be in (0, 1], got {self.cfl!r}")

    def __call__(self, dt_cv: float, dt_f: float) -> float:
        dt_nu = 0.125 * self.h**2 / self.nu if self.nu > 0 else np.inf
        return min(self.cfl * min(dt_cv, dt_f), dt_nu)
