"""Quadratic kernel (Johnson, Stryk & Beissel 1996; Liu & Liu 2003 eq. 3.9).

f(q) = 3/16 q^2 - 3/4 q + 3/4 for 0 <= q <= 2; sigma_d = 1, 2 / pi, 5 / (4 pi). Support 2h.
Its derivative does not vanish at q = 0, which suits high-velocity impact but not pressure
noise; it is offered for completeness.
"""
import math

from numba import njit

from .base import Kernel


@njit(cache=True, inline="always")
def f(q):
    if q < 2.0:
        return 0.1875 * q * q - 0.75 * q + 0.75
    return 0.0


@njit(cache=True, inline="always")
def df(q):
    if q < 2.0:
        return 0.375 * q - 0.75
    return 0.0


@njit(cache=True, inline="always")
def dfq(q):
    """f'(q) / q; this kernel's slope does not vanish at q = 0, so q is kept away from 0."""
    if q < 2.0:
        return (0.375 * q - 0.75) / max(q, 1e-12)
    return 0.0


QUADRATIC = Kernel("quadratic", 2.0, f, df, (1.0, 2.0 / math.pi, 5.0 / (4.0 * math.pi)),
                   "Johnson, Stryk & Beissel 1996; Liu & Liu 2003 eq. (3.9)", codes=(2, 2))
