"""Viscosity models.

ArtificialViscosity (Monaghan 1992, eq. 4.2): for approaching pairs (v_ij . r_ij < 0)
Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij, mu_ij = h v_ij . r_ij / (r_ij^2 + eta^2),
eta^2 = 0.01 h^2, rho_ij the pair mean and c_ij = c0 (as in DualSPHysics; the sound speed of a
weakly-compressible liquid differs from c0 by about 1 %); Pi_ij [m^5 / (kg s^2)] enters the momentum
equation beside p_i / rho_i^2 + p_j / rho_j^2. alpha ~ 0.01-0.02 for free-surface water.

LaminarViscosity (Morris, Fox & Zhu 1997, eq. 8): the SPH Laplacian of the velocity,
(nu Lap v)_i = sum_j m_j (mu_i + mu_j) / (rho_i rho_j) F_ij v_ij with F_ij = r_ij . grad W_ij / (r^2 + eta^2)
and mu = rho nu; nu [m^2/s] the kinematic viscosity. Wall particles enter with their own
(prescribed) velocity, so walls are no-slip. The time step obeys dt <= 0.125 h^2 / nu.
"""
from dataclasses import dataclass


@dataclass(frozen=True)
class ArtificialViscosity:
    alpha: float = 0.02
    beta: float = 0.0

    def __post_init__(self):
        if not self.alpha >= 0.0:
            raise ValueError(f"alpha: must be >= 0, got {self.alpha!r}")
        if not self.beta >= 0.0:
            raise ValueError(f"beta: must be >= 0, got {self.beta!r}")


@dataclass(frozen=True)
class LaminarViscosity:
    nu: float  # kinematic viscosity [m^2/s]

    def __post_init__(self):
        if not self.nu > 0.0:
            raise ValueError(f"nu: must be > 0, got {self.nu!r}")
