"""Series solutions of start-up channel flows between parallel plates y = 0 and y = L, fluid at
rest at t = 0 (Morris, Fox & Zhu 1997, eqs. 21-22). Units: SI.

Poiseuille (a body force F [m/s^2] along x, both plates fixed):
  u(y, t) = F y (L - y) / (2 nu) - sum_{n >= 0} 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L)
            exp(-(2n+1)^2 pi^2 nu t / L^2).
Couette (the plate y = L moves at U from t = 0):
  u(y, t) = U y / L + sum_{n >= 1} 2 U (-1)^n / (n pi) sin(n pi y / L) exp(-n^2 pi^2 nu t / L^2).
"""
from __future__ import annotations

import numpy as np


def poiseuille(y, t: float, F: float, nu: float, L: float, terms: int = 200) -> np.ndarray:
    y = np.asarray(y, dtype=float)
    u = F * y * (L - y) / (2 * nu)
    if np.isinf(t):
        return u
    for n in range(terms):
        k = 2 * n + 1
        u -= 4 * F * L**2 / (nu * np.pi**3 * k**3) * np.sin(k * np.pi * y / L) * np.exp(-(k * np.pi) ** 2 * nu * t / L**2)
    return u


def couette(y, t: float, U: float, nu: float, L: float, terms: int = 400) -> np.ndarray:
    y = np.asarray(y, dtype=float)
    u = U * y / L
    if np.isinf(t):
        return u
    for n in range(1, terms + 1):
        u += 2 * U * (-1) ** n / (n * np.pi) * np.sin(n * np.pi * y / L) * np.exp(-(n * np.pi) ** 2 * nu * t / L**2)
    return u


def profile_error(y, u, t: float, exact, **params) -> float:
    """Largest |u_i - u_exact(y_i, t)| over the particles, as a fraction of the steady peak speed."""
    ref = exact(y, t, **params)
    peak = np.abs(exact(np.linspace(0, params["L"], 201), np.inf, **params)).max()
    return float(np.abs(np.asarray(u) - ref).max() / peak)
