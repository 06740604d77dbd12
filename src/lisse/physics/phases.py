"""Fluid phases: the material of each fluid block of a multiphase case.

A Phase is one immiscible fluid: its reference density rho0 [kg/m^3], its speed of sound c0
[m/s] (unset: the case's), the exponent gamma of its Tait equation of state
p = B_k ((rho / rho0_k)^gamma_k - 1) + p_b with B_k = rho0_k c0_k^2 / gamma_k (the case's
background pressure p_b shared by all phases, so pressure is continuous across an interface;
Colagrossi & Landrini 2003, eq. 2.1), and its kinematic viscosity nu [m^2/s] (unset: the case's;
the laminar model uses the dynamic viscosity mu_k = rho0_k nu_k). A gas phase (air over water)
takes gamma = 1.4 as Colagrossi & Landrini do.

`PhaseTable` turns the case's phases into the small arrays the compiled loops index by a
particle's phase number (int8 field "phase"; wall particles take the `wall` phase, the densest:
see schemes/multiphase.py).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import CaseError


@dataclass(frozen=True)
class Phase:
    """One fluid: name, rho0 [kg/m^3], c0 [m/s] or None (the case's), nu [m^2/s] or None (the
    case's), gamma [-] of its Tait equation of state."""

    name: str
    rho0: float
    c0: float | None = None
    nu: float | None = None
    gamma: float = 7.0

    def validate(self, where: str) -> None:
        def bad(field, value, allowed):
            raise CaseError(f"{where}.{field}: got {value!r}; allowed: {allowed}")

        if not isinstance(self.name, str) or not self.name:
            bad("name", self.name, "a non-empty name")
        if not _positive(self.rho0):
            bad("rho0", self.rho0, "a finite density > 0 [kg/m^3]")
        if self.c0 is not None and not _positive(self.c0):
            bad("c0", self.c0, "a finite speed of sound > 0 [m/s], or unset (the case's)")
        if self.nu is not None and not (_number(self.nu) and self.nu >= 0):
            bad("nu", self.nu, "a finite kinematic viscosity >= 0 [m^2/s], or unset (the case's)")
        if not (_number(self.gamma) and self.gamma >= 1.0):
            bad("gamma", self.gamma, "a number >= 1 (7 for a liquid, 1.4 for air)")


def _number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _positive(v) -> bool:
    return _number(v) and v > 0


@dataclass(frozen=True)
class PhaseTable:
    """The case's phases as arrays indexed by phase number (units as Phase), and `wall`, the
    phase whose equation of state and rho0 the wall particles take (the densest)."""

    names: tuple
    rho0: np.ndarray
    c0: np.ndarray
    gamma: np.ndarray
    nu: np.ndarray
    wall: int

    @classmethod
    def of(cls, case) -> "PhaseTable":
        phases = case.phases
        c = case.sound_speed
        return cls(names=tuple(p.name for p in phases),
                   rho0=np.array([p.rho0 for p in phases], float),
                   c0=np.array([p.c0 if p.c0 is not None else c for p in phases], float),
                   gamma=np.array([p.gamma for p in phases], float),
                   nu=np.array([p.nu if p.nu is not None else case.nu for p in phases], float),
                   wall=int(np.argmax([p.rho0 for p in phases])))

    @property
    def b(self) -> np.ndarray:
        """B_k = rho0_k c0_k^2 / gamma_k [Pa]."""
        return self.rho0 * self.c0**2 / self.gamma

    @property
    def mu(self) -> np.ndarray:
        """Dynamic viscosities mu_k = rho0_k nu_k [Pa s]."""
        return self.rho0 * self.nu

    def index(self, name: str) -> int:
        return self.names.index(name)

    def density(self, p, k: int) -> np.ndarray:
        """The density of phase k at gauge pressure p [Pa] (the inverse of its Tait law less p_b)."""
        return self.rho0[k] * (1.0 + np.asarray(p, dtype=float) / self.b[k]) ** (1.0 / self.gamma[k])
