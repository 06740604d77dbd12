"""Equations of state.

Tait (Batchelor 1967; Monaghan 1994, eq. 3.3 with the weakly-compressible choice of c0):
p = B ((rho / rho0)^gamma - 1), B = c0^2 rho0 / gamma, so that the speed of sound at rho0 is c0;
the local speed of sound is c = c0 (rho / rho0)^((gamma - 1) / 2). Units: p [Pa], rho [kg/m^3],
c [m/s]. A background pressure p_b [Pa] may be added to p (closed or periodic domains without
a free surface, where it keeps pressures positive against the tensile instability; Morris et
al. 1997, Adami et al. 2013).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange


@njit(cache=True, inline="always")
def tait_p(rho_i, rho0, b, gamma, pb):
    """The Tait pressure [Pa] of density rho_i: B ((rho / rho0)^gamma - 1) + p_b, without pow for
    the usual gamma = 7 (r^7 = (r^3)^2 r). The one expression tait_state, tait_pressure and
    schemes/wcsph.tait_particle_terms share, so their pressures have the same bits."""
    r = rho_i / rho0
    if gamma == 7.0:
        r3 = r * r * r
        return b * (r3 * r3 * r - 1.0) + pb
    return b * (r**gamma - 1.0) + pb


@njit(cache=True, parallel=True)
def tait_state(rho, rho0, b, gamma, c0, pb, p, c):
    """Pressure p and sound speed c of every particle from its density (Tait)."""
    half = 0.5 * (gamma - 1.0)
    for i in prange(rho.shape[0]):
        p[i] = tait_p(rho[i], rho0, b, gamma, pb)
        r = rho[i] / rho0
        c[i] = c0 * (r * r * r) if gamma == 7.0 else c0 * r**half


@njit(cache=True, parallel=True)
def tait_pressure(rho, rho0, b, gamma, pb, p):
    """Pressure p of every particle from its density (Tait)."""
    for i in prange(rho.shape[0]):
        p[i] = tait_p(rho[i], rho0, b, gamma, pb)


@dataclass(frozen=True)
class Tait:
    """The Tait equation of state for a weakly-compressible liquid."""

    rho0: float  # reference density [kg/m^3]
    c0: float  # speed of sound at rho0 [m/s]
    gamma: float = 7.0
    background: float = 0.0  # background pressure p_b [Pa]

    @property
    def b(self) -> float:
        """The pressure constant B = c0^2 rho0 / gamma [Pa]."""
        return self.c0**2 * self.rho0 / self.gamma

    def pressure(self, rho) -> np.ndarray:
        return self.b * ((np.asarray(rho, dtype=float) / self.rho0) ** self.gamma - 1.0) + self.background

    def density(self, p) -> np.ndarray:
        """The density at pressure p above the background (the inverse of `pressure` - p_b)."""
        return self.rho0 * (1.0 + np.asarray(p, dtype=float) / self.b) ** (1.0 / self.gamma)

    def state(self, rho, p, c) -> None:
        """Pressure p [Pa] and sound speed c [m/s] of every particle, into the arrays given."""
        tait_state(rho, self.rho0, self.b, self.gamma, self.c0, self.background, p, c)

    def pressure_into(self, rho, p) -> None:
        """Pressure p [Pa] of every particle, into the array given (no sound speeds)."""
        tait_pressure(rho, self.rho0, self.b, self.gamma, self.background, p)
