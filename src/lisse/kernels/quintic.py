"""Quintic spline kernel (Morris, Fox & Zhu 1997, eq. 18; Liu & Liu 2003 eq. 3.11).

f(q) = (3 - q)^5 - 6 (2 - q)^5 + 15 (1 - q)^5, each term only while its bracket is positive;
sigma_d = 1/120, 7/(478 pi), 1/(120 pi). Support 3h. (The 3D value 3/(359 pi) often quoted
with Morris et al. integrates to 1.0028, not 1; 1/(120 pi) is the exact normalisation.)
"""
import math

from numba import njit

from .base import Kernel


@njit(cache=True, inline="always")
def f(q):
    if q >= 3.0:
        return 0.0
    t3 = 3.0 - q
    r = t3 * t3 * t3 * t3 * t3
    if q < 2.0:
        t2 = 2.0 - q
        r -= 6.0 * t2 * t2 * t2 * t2 * t2
        if q < 1.0:
            t1 = 1.0 - q
            r += 15.0 * t1 * t1 * t1 * t1 * t1
    return r


@njit(cache=True, inline="always")
def df(q):
    if q >= 3.0:
        return 0.0
    t3 = 3.0 - q
    r = -5.0 * t3 * t3 * t3 * t3
    if q < 2.0:
        t2 = 2.0 - q
        r += 30.0 * t2 * t2 * t2 * t2
        if q < 1.0:
            t1 = 1.0 - q
            r -= 75.0 * t1 * t1 * t1 * t1
    return r


@njit(cache=True, inline="always")
def dfq(q):
    """f'(q) / q (finite at 0: f'(q) ~ -q f''(0) near 0)."""
    if q < 1e-6:
        return 20.0 * 27.0 - 120.0 * 8.0 + 300.0  # f''(0) = 20*3^3 - 120*2^3 + 300 = -120
    return df(q) / q


QUINTIC = Kernel("quintic", 3.0, f, df, (1.0 / 120.0, 7.0 / (478.0 * math.pi), 1.0 / (120.0 * math.pi)),
                 "Morris, Fox & Zhu 1997 eq. (18); Liu & Liu 2003 eq. (3.11)", codes=(4, 4))
