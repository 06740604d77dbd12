"""The exact solution of the Riemann problem for the 1D Euler equations of an ideal gas
(Toro 2009, "Riemann Solvers and Numerical Methods for Fluid Dynamics", ch. 4).

`star_state` finds the pressure and velocity between the two waves by Newton iteration on the
pressure function f(p) = f_L(p) + f_R(p) + (u_R - u_L) (Toro eqs. 4.5-4.7, 4.37); `sample` gives
density, velocity, pressure and specific internal energy at x / t (Toro sec. 4.5, eqs.
4.50-4.59): shock or rarefaction on each side and the contact in between. Units: any consistent set.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class State:
    rho: float
    u: float
    p: float


def _f(p, s: State, gamma):
    """Toro eqs. 4.6 / 4.7: the velocity jump across the wave on one side, and its derivative."""
    a = np.sqrt(gamma * s.p / s.rho)
    if p > s.p:  # shock
        A = 2.0 / ((gamma + 1.0) * s.rho)
        B = (gamma - 1.0) / (gamma + 1.0) * s.p
        q = np.sqrt(A / (p + B))
        return (p - s.p) * q, q * (1.0 - 0.5 * (p - s.p) / (B + p))
    # rarefaction
    e = (gamma - 1.0) / (2.0 * gamma)
    return 2.0 * a / (gamma - 1.0) * ((p / s.p) ** e - 1.0), 1.0 / (s.rho * a) * (p / s.p) ** (-(gamma + 1.0) / (2.0 * gamma))


def star_state(left: State, right: State, gamma: float = 1.4, tol: float = 1e-12) -> tuple[float, float]:
    """(p*, u*) of the star region."""
    aL, aR = np.sqrt(gamma * left.p / left.rho), np.sqrt(gamma * right.p / right.rho)
    if 2.0 * (aL + aR) / (gamma - 1.0) <= right.u - left.u:
        raise ValueError("the initial states generate a vacuum")
    # two-rarefaction guess (Toro eq. 4.46), robust for Sod-like problems
    e = (gamma - 1.0) / (2.0 * gamma)
    p = ((aL + aR - 0.5 * (gamma - 1.0) * (right.u - left.u)) / (aL / left.p**e + aR / right.p**e)) ** (1.0 / e)
    for _ in range(100):
        fL, dL = _f(p, left, gamma)
        fR, dR = _f(p, right, gamma)
        dp = (fL + fR + right.u - left.u) / (dL + dR)
        p_new = max(p - dp, 1e-14)
        if abs(p_new - p) / (0.5 * (p_new + p)) < tol:
            p = p_new
            break
        p = p_new
    fL, _ = _f(p, left, gamma)
    fR, _ = _f(p, right, gamma)
    return p, 0.5 * (left.u + right.u) + 0.5 * (fR - fL)


def sample(x, t: float, left: State, right: State, gamma: float = 1.4, x0: float = 0.0):
    """Density, velocity, pressure and specific internal energy at positions x at time t > 0."""
    x = np.asarray(x, dtype=float)
    ps, us = star_state(left, right, gamma)
    g1 = (gamma - 1.0) / (gamma + 1.0)
    rho = np.empty_like(x)
    u = np.empty_like(x)
    p = np.empty_like(x)
    for k, s in enumerate((x - x0) / t):
        if s <= us:  # left of the contact
            st, sign = left, 1.0
        else:
            st, sign = right, -1.0
        a = np.sqrt(gamma * st.p / st.rho)
        # work in the frame where the wave moves left: mirror the right side
        ss, ust, uk = sign * s, sign * us, sign * st.u
        if ps > st.p:  # shock (Toro eq. 4.52 / 4.59)
            speed = uk - a * np.sqrt((gamma + 1) / (2 * gamma) * ps / st.p + (gamma - 1) / (2 * gamma))
            if ss <= speed:
                rho[k], u[k], p[k] = st.rho, st.u, st.p
            else:
                rho[k] = st.rho * (ps / st.p + g1) / (g1 * ps / st.p + 1.0)
                u[k], p[k] = us, ps
        else:  # rarefaction (Toro eqs. 4.53-4.56)
            a_star = a * (ps / st.p) ** ((gamma - 1) / (2 * gamma))
            head, tail = uk - a, ust - a_star
            if ss <= head:
                rho[k], u[k], p[k] = st.rho, st.u, st.p
            elif ss >= tail:
                rho[k] = st.rho * (ps / st.p) ** (1.0 / gamma)
                u[k], p[k] = us, ps
            else:
                c = 2.0 / (gamma + 1) + (gamma - 1) / ((gamma + 1) * a) * (uk - ss)
                rho[k] = st.rho * c ** (2.0 / (gamma - 1))
                u[k] = sign * 2.0 / (gamma + 1) * (a + 0.5 * (gamma - 1) * uk + ss)
                p[k] = st.p * c ** (2 * gamma / (gamma - 1))
    return rho, u, p, p / ((gamma - 1.0) * rho)
