"""Density diffusion (delta-SPH).

Molteni & Colagrossi (2009), eq. 9, with the hydrostatic correction of Fourtakas et al. (2019),
eq. 20, added to the continuity equation of fluid particle i over fluid neighbours j:

  D_i = delta h c0 sum_j psi_ij . grad_i W_ij V_j,
  psi_ij = 2 (rho_j - rho_i - rho^H_ji) r_ji / |r_ij|^2,

with V_j = m_j / rho_j and rho^H_ji = rho^H_j - rho^H_i the hydrostatic density difference,
taken to first order in p / B: rho^H_ji = -rho0 (g . r_ij) / c0^2 (g the gravity vector,
r_ij = r_i - r_j). Without gravity the correction vanishes. Units: D_i [kg / (m^3 s)].
"""
from dataclasses import dataclass


@dataclass(frozen=True)
class DeltaSPH:
    delta: float = 0.1
    hydrostatic_correction: bool = True

    def __post_init__(self):
        if not self.delta >= 0.0:
            raise ValueError(f"delta: must be >= 0, got {self.delta!r}")
