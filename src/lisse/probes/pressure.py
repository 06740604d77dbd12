"""Wall pressure gauge: the pressure a gauge mounted flush in a wall would read.

A kernel centred on the wall surface is cut in half by the wall, and the fluid keeps a gap of
order dp from dynamic boundary particles, so interpolating there is biased. The gauge instead
interpolates the fluid pressure (Shepard-normalised, fluid particles only) at two points on the
wall normal, at distances d1 = support + dp/2 and d2 = 2 d1 from the wall surface, where the
kernel lies whole in the fluid, and extrapolates linearly to the wall:
  p_wall = p(d1) - d1 (p(d2) - p(d1)) / (d2 - d1) = 2 p(d1) - p(d2).
This is exact for a hydrostatic (linear) pressure field and assumes nothing about rho0 or g.
A point counts as in the fluid where sum_j W_j V_j > 0.9 (1 in the bulk, 1/2 at a free
surface). If the far point is out of the fluid (shallow water), the gauge reads p(d1) + rho0 |g| d1 instead
and says so in its `mode`. Units: Pa.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .base import Probe
from .interpolation import shepard


@dataclass
class WallPressure(Probe):
    name: str
    at: tuple  # a point on the wall surface [m]
    normal: tuple  # unit normal pointing into the fluid
    unit: str = "Pa"

    def sample(self, system) -> float:
        sch = system.scheme
        n = np.zeros(3)
        n[: len(self.normal)] = self.normal
        n /= np.linalg.norm(n)
        x0 = np.zeros(3)
        x0[: len(self.at)] = self.at
        d1 = sch.radius + 0.5 * system.dp
        pts = np.stack([x0 + d1 * n, x0 + 2 * d1 * n])
        vals, wsum = shepard(system, pts, sch.p)
        # A point lies in the fluid when the kernel sum sum_j W_j V_j (1 in the bulk) is > 0.9.
        full = wsum > 0.9
        if full[0] and full[1]:
            self.mode = "linear"
            return float(2.0 * vals[0] - vals[1])
        if full[0]:
            self.mode = "hydrostatic"
            return float(vals[0] + sch.eos.rho0 * np.linalg.norm(sch.gravity) * d1)
        self.mode = "dry"
        return 0.0
