"""Heat conduction between two halves at temperatures T_l and T_r meeting at x0 (an infinite bar):
T(x, t) = (T_l + T_r) / 2 + (T_r - T_l) / 2 erf((x - x0) / (2 sqrt(D t))) (Carslaw & Jaeger 1959,
sec. 2.4), D the thermal diffusivity [m^2/s]."""
from __future__ import annotations

import math

import numpy as np


def two_halves(x, t: float, diffusivity: float, t_left: float = 1.0, t_right: float = 2.0, x0: float = 0.5):
    s = 2.0 * math.sqrt(diffusivity * t)
    erf = np.vectorize(math.erf)
    return 0.5 * (t_left + t_right) + 0.5 * (t_right - t_left) * erf((np.asarray(x, float) - x0) / s)
