"""Wall pressure gauge: the pressure a gauge mounted flush in a wall would read.

A kernel centred on the wall surface is cut in half by the wall, and fluid keeps a gap of order
dp from dynamic boundary particles, so interpolating the pressure at the wall is biased. The
gauge instead reads what a real flush-mounted gauge reads, a load: the normal force of the fluid
on the wall particles behind a face of width about `width` (default 4h, the kernel's diameter)
centred at `at`, divided by the face's area:

  p = -(sum_i F_i . n) / (n_face dp^(dim - 1)),

F_i the force of the fluid on wall particle i (probes/wall_force.py), n the wall's unit normal
into the fluid, over the wall particles of every layer whose centre lies within width/2 of `at`
along the wall; n_face of them are in the first layer, each standing for dp^(dim-1) of wall. This reads rho0 g H in a still tank whatever gap the fluid keeps from the wall. Place the gauge
at least 2h from any other wall: near a corner the wall particles of both walls share the load.
Units: Pa.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .base import Probe
from .wall_force import wall_forces


@dataclass
class WallPressure(Probe):
    name: str
    at: tuple  # a point on the wall surface [m]
    normal: tuple  # unit normal of the wall, pointing into the fluid
    width: float | None = None  # gauge face width [m]; default 4 h
    unit: str = "Pa"

    def sample(self, system) -> float:
        dim = system.dim
        n = np.zeros(3)
        n[:dim] = self.normal[:dim]
        n /= np.linalg.norm(n)
        x0 = np.zeros(3)
        x0[:dim] = self.at[:dim]
        width = self.width or 4.0 * system.scheme.h
        ps = system.particles
        rel = ps.x - x0
        normal_dist = rel @ n
        tangential = rel - np.outer(normal_dist, n)
        behind = (ps.kind != 0) & (normal_dist < 0) & (normal_dist > -system.scheme.radius - system.dp)
        face = behind if dim == 1 else behind & np.all(np.abs(tangential) < 0.5 * width, axis=1)
        sel = np.nonzero(face)[0]
        n_face = int(np.sum(face & (normal_dist > -system.dp)))
        if n_face == 0:
            return float("nan")
        size = n_face * system.dp ** (dim - 1)
        force = wall_forces(system, sel).sum(axis=0)
        return float(-(force @ n) / size)
