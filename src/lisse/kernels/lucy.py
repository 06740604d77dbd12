"""Lucy's quartic kernel (Lucy 1977), written with support 2h like the other kernels.

With s = q / 2: f(q) = (1 + 3 s)(1 - s)^3 for s < 1. For a support radius H = 2h, Lucy's
normalisations 5/(4H), 5/(pi H^2), 105/(16 pi H^3) give sigma_d = 5/8, 5/(4 pi), 105/(128 pi).
"""
import math

from numba import njit

from .base import Kernel


@njit(cache=True, inline="always")
def f(q):
    if q < 2.0:
        s = 0.5 * q
        t = 1.0 - s
        return (1.0 + 3.0 * s) * t * t * t
    return 0.0


@njit(cache=True, inline="always")
def df(q):
    # d/dq of (1 + 3s)(1 - s)^3 with s = q/2: 0.5 * (-12 s (1 - s)^2)
    if q < 2.0:
        s = 0.5 * q
        t = 1.0 - s
        return -6.0 * s * t * t
    return 0.0


@njit(cache=True, inline="always")
def dfq(q):
    """f'(q) / q = -3 (1 - q/2)^2."""
    if q < 2.0:
        t = 1.0 - 0.5 * q
        return -3.0 * t * t
    return 0.0


LUCY = Kernel("lucy", 2.0, f, df, (5.0 / 8.0, 5.0 / (4.0 * math.pi), 105.0 / (128.0 * math.pi)),
              "Lucy 1977, support radius 2h", codes=(3, 3))
