"""The Sod shock tube judged against the exact Riemann solution (validate/riemann.py).

The error of a field f is its L1 norm over the window [a, b] (default [-0.5, 0.5]):
  L1(f) = (1 / (b - a)) sum_i |f_i - f_exact(x_i)| dx_i,
with dx_i the half-distance between particle i's neighbours (the trapezoid rule over particles),
so sparse and dense regions count by their length, as a grid code's L1 would.
"""
from __future__ import annotations

import numpy as np

from .riemann import State, sample

SOD_LEFT = State(1.0, 0.0, 1.0)
SOD_RIGHT = State(0.125, 0.0, 0.1)


def shock_tube_errors(x, rho, u, p, e, t: float, left: State = SOD_LEFT, right: State = SOD_RIGHT,
                      gamma: float = 1.4, window=(-0.5, 0.5)) -> dict:
    """L1 errors of density, velocity, pressure and internal energy in `window`; also n (particles)."""
    x = np.asarray(x, float)
    o = np.argsort(x)
    x, rho, u, p, e = (np.asarray(a, float)[o] for a in (x, rho, u, p, e))
    dx = np.empty_like(x)
    dx[1:-1] = 0.5 * (x[2:] - x[:-2])
    dx[0], dx[-1] = x[1] - x[0], x[-1] - x[-2]
    a, b = window
    sel = (x >= a) & (x <= b)
    ex = sample(x[sel], t, left, right, gamma)
    w = dx[sel] / (b - a)
    out = {name: float(np.sum(np.abs(f[sel] - g) * w)) for name, f, g in zip(("rho", "u", "p", "e"), (rho, u, p, e), ex)}
    out["n"] = int(sel.sum())
    return out
