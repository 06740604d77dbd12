"""Cubic B-spline kernel (Monaghan & Lattanzio 1985; in the form of Liu & Liu 2003, eq. 3.6).

f(q) = 2/3 - q^2 + q^3/2 for 0 <= q < 1, (2 - q)^3 / 6 for 1 <= q < 2, 0 beyond;
sigma_d = 1, 15 / (7 pi), 3 / (2 pi) in 1D, 2D, 3D. Support 2h.
"""
import math

from numba import njit

from .base import Kernel


@njit(cache=True, inline="always")
def f(q):
    if q < 1.0:
        return 2.0 / 3.0 - q * q + 0.5 * q * q * q
    if q < 2.0:
        t = 2.0 - q
        return t * t * t / 6.0
    return 0.0


@njit(cache=True, inline="always")
def df(q):
    if q < 1.0:
        return -2.0 * q + 1.5 * q * q
    if q < 2.0:
        t = 2.0 - q
        return -0.5 * t * t
    return 0.0


@njit(cache=True, inline="always")
def dfq(q):
    """f'(q) / q, finite at q = 0."""
    if q < 1.0:
        return -2.0 + 1.5 * q
    if q < 2.0:
        t = 2.0 - q
        return -0.5 * t * t / q
    return 0.0


CUBIC = Kernel("cubic", 2.0, f, df, (1.0, 15.0 / (7.0 * math.pi), 3.0 / (2.0 * math.pi)),
               "Monaghan & Lattanzio 1985; Liu & Liu 2003 eq. (3.6)", codes=(0, 0))
