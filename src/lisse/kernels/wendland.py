"""Wendland C2 and C4 kernels (Wendland 1995; Dehnen & Aly 2012, table 1), support 2h.

With s = q / 2 (s < 1):
C2, 2D and 3D: f = (1 - s)^4 (4 s + 1) = (1 - q/2)^4 (2 q + 1), sigma = 7/(4 pi), 21/(16 pi).
C2, 1D:        f = (1 - s)^3 (3 s + 1),                           sigma = 5/8
               (the same function as Lucy's kernel: lucy.py serves both).
C4, 2D and 3D: f = (1 - s)^6 (35/3 s^2 + 6 s + 1),                sigma = 9/(4 pi), 495/(256 pi).
C4, 1D:        f = (1 - s)^5 (8 s^2 + 5 s + 1),                   sigma = 3/4.
The 1D functions differ from the 2D/3D ones (positive definiteness depends on dimension), so
each dimension has its own compiled pair f, df; `Kernel.shape(dim)` picks it.
"""
import math

from numba import njit

from . import lucy
from .base import Kernel


@njit(cache=True, inline="always")
def c2_f(q):
    if q < 2.0:
        t = 1.0 - 0.5 * q
        t2 = t * t
        return t2 * t2 * (2.0 * q + 1.0)
    return 0.0


@njit(cache=True, inline="always")
def c2_df(q):
    # d/dq (1 - q/2)^4 (2q + 1) = -5 q (1 - q/2)^3
    if q < 2.0:
        t = 1.0 - 0.5 * q
        return -5.0 * q * t * t * t
    return 0.0


@njit(cache=True, inline="always")
def c4_f(q):
    if q < 2.0:
        s = 0.5 * q
        t = 1.0 - s
        t3 = t * t * t
        return t3 * t3 * (35.0 / 3.0 * s * s + 6.0 * s + 1.0)
    return 0.0


@njit(cache=True, inline="always")
def c4_df(q):
    # d/ds (1-s)^6 (35/3 s^2 + 6 s + 1) = -56/3 s (1-s)^5 (5 s + 1); times ds/dq = 1/2
    if q < 2.0:
        s = 0.5 * q
        t = 1.0 - s
        t5 = t * t * t * t * t
        return -28.0 / 3.0 * s * t5 * (5.0 * s + 1.0)
    return 0.0


@njit(cache=True, inline="always")
def c4_f_1d(q):
    if q < 2.0:
        s = 0.5 * q
        t = 1.0 - s
        return t * t * t * t * t * (8.0 * s * s + 5.0 * s + 1.0)
    return 0.0


@njit(cache=True, inline="always")
def c4_df_1d(q):
    # d/ds (1-s)^5 (8 s^2 + 5 s + 1) = -14 s (1-s)^4 (4 s + 1); times 1/2
    if q < 2.0:
        s = 0.5 * q
        t = 1.0 - s
        t2 = t * t
        return -7.0 * s * t2 * t2 * (4.0 * s + 1.0)
    return 0.0


@njit(cache=True, inline="always")
def c2_dfq(q):
    """f'(q) / q = -5 (1 - q/2)^3."""
    if q < 2.0:
        t = 1.0 - 0.5 * q
        return -5.0 * t * t * t
    return 0.0


@njit(cache=True, inline="always")
def c4_dfq(q):
    """f'(q) / q = -14/3 (1 - q/2)^5 (5 q/2 + 1)."""
    if q < 2.0:
        s = 0.5 * q
        t = 1.0 - s
        return -14.0 / 3.0 * t * t * t * t * t * (5.0 * s + 1.0)
    return 0.0


@njit(cache=True, inline="always")
def c4_dfq_1d(q):
    """f'(q) / q = -3.5 (1 - q/2)^4 (2 q + 1)."""
    if q < 2.0:
        s = 0.5 * q
        t = 1.0 - s
        t2 = t * t
        return -3.5 * t2 * t2 * (4.0 * s + 1.0)
    return 0.0


WENDLAND_C2 = Kernel("wendland_c2", 2.0, c2_f, c2_df, (5.0 / 8.0, 7.0 / (4.0 * math.pi), 21.0 / (16.0 * math.pi)),
                     "Wendland 1995; Dehnen & Aly 2012 table 1", lucy.f, lucy.df, codes=(3, 5))
WENDLAND_C4 = Kernel("wendland_c4", 2.0, c4_f, c4_df, (3.0 / 4.0, 9.0 / (4.0 * math.pi), 495.0 / (256.0 * math.pi)),
                     "Wendland 1995; Dehnen & Aly 2012 table 1", c4_f_1d, c4_df_1d, codes=(7, 6))
