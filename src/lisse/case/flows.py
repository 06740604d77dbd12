"""Named initial flow fields a fluid block can start with (`flow = "taylor_green"`).

Each gives velocity [m/s] and pressure [Pa] at the particles' positions from the block's box
(its period or size) and a speed scale U [m/s].

taylor_green (Taylor & Green 1937; the 2D periodic form of Adami, Hu & Adams 2013, sec. 4.1):
  u = -U cos(2 pi x / L) sin(2 pi y / L),  v = U sin(2 pi x / L) cos(2 pi y / L),
  p = -rho U^2 (cos(4 pi x / L) + cos(4 pi y / L)) / 4,
with L the block's width along x; it decays as exp(-8 pi^2 nu t / L^2) (Re = U L / nu).
"""
from __future__ import annotations

import numpy as np


def taylor_green(x: np.ndarray, lo, hi, speed: float, rho0: float):
    L = float(hi[0] - lo[0])
    k = 2.0 * np.pi / L
    X, Y = x[:, 0] - lo[0], x[:, 1] - lo[1]
    v = np.zeros((len(x), x.shape[1]))
    v[:, 0] = -speed * np.cos(k * X) * np.sin(k * Y)
    v[:, 1] = speed * np.sin(k * X) * np.cos(k * Y)
    p = -0.25 * rho0 * speed**2 * (np.cos(2 * k * X) + np.cos(2 * k * Y))
    return v, p


FLOWS = {"taylor_green": taylor_green}
