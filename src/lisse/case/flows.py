"""Named initial flow fields a fluid block can start with (`flow = "taylor_green"`).

Each gives velocity [m/s] and pressure [Pa] at the particles' positions from the block's box
(its period or size) and a speed scale U [m/s].

taylor_green (Taylor & Green 1937; the 2D periodic form of Adami, Hu & Adams 2013, sec. 4.1):
  u = -U cos(2 pi x / L) sin(2 pi y / L),  v = U sin(2 pi x / L) cos(2 pi y / L),
  p = -rho U^2 (cos(4 pi x / L) + cos(4 pi y / L)) / 4,
with L the block's width along x; it decays as exp(-8 pi^2 nu t / L^2) (Re = U L / nu).

interface_mode_above, interface_mode_below: the potential flow of a small wave of an interface
between two fluids, the block lying above (the interface at its bottom, y0 = lo[-1]) or below
(y0 = hi[-1]) it (Chandrasekhar 1961, sec. 91; the initial state of the Rayleigh-Taylor check):
  v_y = U exp(-k |y - y0|) cos(k x),   v_x = +-U exp(-k |y - y0|) sin(k x)   (+ above, - below),
with k = 2 pi / L, L the block's width along x (walls at lo[0] and hi[0] are free-slip lines of
the mode); divergence-free on each side, the normal velocity continuous at y0; p = 0 (the
hydrostatic pressure is added where the block is hydrostatic).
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


def _interface_mode(x, lo, hi, speed, sign, y0):
    k = 2.0 * np.pi / float(hi[0] - lo[0])
    X = x[:, 0] - lo[0]
    decay = speed * np.exp(-k * np.abs(x[:, -1] - y0))
    v = np.zeros((len(x), x.shape[1]))
    v[:, 0] = sign * decay * np.sin(k * X)
    v[:, -1] = decay * np.cos(k * X)
    return v, np.zeros(len(x))


def interface_mode_above(x: np.ndarray, lo, hi, speed: float, rho0: float):
    return _interface_mode(x, lo, hi, speed, 1.0, float(lo[-1]))


def interface_mode_below(x: np.ndarray, lo, hi, speed: float, rho0: float):
    return _interface_mode(x, lo, hi, speed, -1.0, float(hi[-1]))


FLOWS = {"taylor_green": taylor_green, "interface_mode_above": interface_mode_above,
         "interface_mode_below": interface_mode_below}
