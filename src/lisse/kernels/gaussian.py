"""Gaussian kernel truncated at q = 3 (Gingold & Monaghan 1977; Liu & Liu 2003 eq. 3.4).

f(q) = exp(-q^2) for q < 3, 0 beyond. The normalisation is that of the truncated kernel, so it
integrates to 1 exactly rather than to 1 - O(1e-5):
sigma_1 = 1 / (sqrt(pi) erf 3), sigma_2 = 1 / (pi (1 - e^-9)),
sigma_3 = 1 / (4 pi (sqrt(pi)/4 erf 3 - 3/2 e^-9)). Support 3h.
"""
import math

from numba import njit

from .base import Kernel


@njit(cache=True, inline="always")
def f(q):
    if q < 3.0:
        return math.exp(-q * q)
    return 0.0


@njit(cache=True, inline="always")
def df(q):
    if q < 3.0:
        return -2.0 * q * math.exp(-q * q)
    return 0.0


@njit(cache=True, inline="always")
def dfq(q):
    """f'(q) / q."""
    if q < 3.0:
        return -2.0 * math.exp(-q * q)
    return 0.0


_E9 = math.exp(-9.0)
GAUSSIAN = Kernel(
    "gaussian", 3.0, f, df,
    (1.0 / (math.sqrt(math.pi) * math.erf(3.0)),
     1.0 / (math.pi * (1.0 - _E9)),
     1.0 / (4.0 * math.pi * (math.sqrt(math.pi) / 4.0 * math.erf(3.0) - 1.5 * _E9))),
    "Gingold & Monaghan 1977; Liu & Liu 2003 eq. (3.4), truncated at 3h and renormalised",
    codes=(1, 1),
)
