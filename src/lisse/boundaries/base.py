"""What a wall treatment is to the rest of lisse: the protocol each treatment follows, and the
registry `BOUNDARIES`.

Each wall body of a case has a treatment (its `boundary`, else the case's). The System makes
one object per treatment in use, given the case and the walls that use it, and calls it at
fixed points of a run; no other module tests a treatment's name. The protocol, in the order a
run meets it:

- `name` (class attribute): the name case files give (`boundary = "..."`).
- `validate(case, k, wall)` (class method): the treatment's rules on wall k of the case (its
  shape, the scheme, the density model), raising CaseError with the field, the value and what
  is allowed.
- `wall_points(body, dp, layers)`: the positions of the wall particles of a body (none for a
  treatment that uses images of the fluid instead).
- `flag`: the name of an int8 particle field set to 1 on this treatment's wall particles (None:
  no flag); `add_fields(ps)`: any further fields of its own.
- `reads`: the particle fields the rates loops read for it.
- `makes_images`: the loops see images of the fluid rather than only the particles (the image
  set of `images_for(system, grid)`, as boundaries/image_set.py describes); no Verlet list.
- `pressure_pass(scheme, view, cl, sync)`, run where `changes_pressures` is True: a pass between the
  equation of state and the pressure terms (the ghost state); without one the scheme fuses the two.
- `pair_flags(view, scheme)`: what it adds to the pair terms of the WCSPH loop: (flags, k, inv_hr)
  of the repulsive force, or None.
- `after_rates(scheme, view)`: a change to the rates once summed.
- `wall_density_floor()`: the least density [kg/m^3] a wall particle may have after an update
  (dynamic walls: rho0; -inf: none); the integrators apply it in their own update pass.
- `constrain(system, t)`: after each drift and kick (reflections); returns the number of fluid
  particles it put back (mirror walls), else 0.
- `describe(system)`: a few words for `lisse check`.
- `carries_bodies`: a rigid body's particles may use this treatment (their force on the
  fluid and back is the scheme's wall force: dynamic walls).
"""
from __future__ import annotations

import math

from ..registry import registrar


class WallTreatment:
    """The defaults of the protocol above; a treatment overrides what it does differently."""

    name = ""
    flag: str | None = None
    reads: tuple = ()
    makes_images = False
    carries_bodies = False  # a rigid body (bodies/) may be made of its wall particles

    def __init__(self, case, walls):
        self.case = case
        self.walls = tuple(walls)  # (index among the case's walls, Wall) of the walls using it

    @classmethod
    def validate(cls, case, k: int, wall) -> None:
        pass

    def wall_points(self, body, dp: float, layers: int):
        from ..geometry import Tank

        return body.fill(dp, body.layers or layers) if isinstance(body, Tank) else body.fill(dp)

    def add_fields(self, ps) -> None:
        pass

    def images_for(self, system, grid):
        return None

    changes_pressures = False  # True: pressure_pass sets pressures the pair terms read (the scheme runs it)

    def pressure_pass(self, scheme, view, cl, sync) -> None:
        pass

    def pair_flags(self, view, scheme):
        return None

    def after_rates(self, scheme, view) -> None:
        pass

    def wall_density_floor(self) -> float:
        return -math.inf

    def constrain(self, system, t: float) -> int:
        return 0

    def describe(self, system) -> str:
        return self.name


BOUNDARIES: dict[str, type] = {}
register_boundary = registrar(BOUNDARIES)  # a class decorator: adds a wall treatment class under its `name`
