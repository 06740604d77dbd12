"""A rigid body's quantity as a probe column: where it is, how it moves, what the fluid does to it.

`quantity` is one of the columns of bodies.csv (bodies/coupling.py: x, y, z [m] of the centre of
mass, qw qx qy qz, angle [deg] about z, vx vy vz [m/s], wx wy wz [rad/s], fx fy fz [N], tx ty tz
[N m]; force and torque of the last rates, gravity included) or "bottom": the lowest point of
the body's surface along the vertical [m] (its lowest particle less dp / 2), from which a draft
is read against a surface-elevation gauge. `body` is the body's number among the case's bodies.
"""
from __future__ import annotations

from dataclasses import dataclass

from .base import Probe

QUANTITIES = ("x", "y", "z", "qw", "qx", "qy", "qz", "angle", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy", "fz",
              "tx", "ty", "tz", "bottom")


@dataclass
class BodyQuantity(Probe):
    name: str
    quantity: str = "y"
    body: int = 0
    unit: str = ""

    def __post_init__(self):
        if self.quantity not in QUANTITIES:
            raise ValueError(f"quantity: got {self.quantity!r}; allowed: {', '.join(QUANTITIES)}")

    def sample(self, system) -> float:
        bodies = system.bodies
        if self.quantity == "bottom":
            ps = system.particles
            up = system.dim - 1
            return float(ps.x[ps.motion == bodies.first + self.body, up].min() - 0.5 * system.dp)
        row = bodies.rows(system.t_now)[self.body]
        return float(row[1 + bodies.COLUMNS.index(self.quantity)])
