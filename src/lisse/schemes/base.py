"""What a scheme is to the rest of lisse: the protocol every scheme follows, and the base class
of the explicit schemes.

A scheme turns the particles into their next state. The System builds it from the case
(`from_case`), asks it how to fill blocks (`spacing`, `initial_density`, `init_fields`) and
calls it at every step; the time loop only calls `step`. The protocol, in the order a run
meets it:

- `name` (class attribute): the name a case file gives (`scheme = "..."`); the registry
  `lisse.schemes.SCHEMES` maps it to the class (`register_scheme`).
- `options` (class attribute): the case fields the scheme reads besides the common ones
  (dp, kernel, h_over_dp, rho0, gravity, cfl); docs/reference.md lists them under it.
- `wall_treatments` (class attribute): the wall treatments it accepts (names in
  `lisse.boundaries.BOUNDARIES`); the case is refused with any other.
- `validate(case)` (class method): the scheme's own rules on the case, raising CaseError
  with the field, the value and what is allowed.
- `from_case(case, treatments)` (class method): the scheme of a case, given the wall
  treatments in use (objects of `lisse.boundaries`).
- `radius` [m]: the kernel support, the reach of the neighbour search.
- `spacing(dp, rho)`, `initial_density(p, rho_block)`, `init_fields(ps, pressure)`: how a
  block of density rho [kg/m^3] at gauge pressure p [Pa] is filled, and the fields of its own.
- `density_bounds(rho0)`: the fluid densities a sound run stays within (the health check):
  (lo, hi) [kg/m^3], or two arrays, one pair per phase (indexed by the particle field `phase`).
- `reads`, `writes`: the fields its evaluation reads besides x, and those it recomputes
  (summation density, h); `scalars`: fields integrated besides x, v, rho, with their rates
  in `scalar_rates` after each evaluation; `kept_fields()`: per-particle results of an
  evaluation that become particle fields.
- `rates(view, cell_list, sync)`: for an explicit scheme, the rates (acc, drho) of a sorted
  particle set; `time_step_limits()`: (dt_cv, dt_f) from the last rates.
- `setup(system, integrator)`: called once before the run; `step(system, t, dt_max) -> dt`:
  advance the system by one step no longer than dt_max [s]. An explicit scheme steps through
  its integrator (integrators/); an implicit one runs its pressure solve here.
- `state()` / `set_state(dict)`: what a checkpoint must hold besides the particle fields
  (an explicit scheme: its integrator's).
- `drift(ps, dt)`: called by the leapfrog after its drift (the transport velocity adds to it).
- `update_pressure(ps)`, `p`: pressures for probes and output; `wall_forces(...)`: the load
  of the fluid on wall particles, for the wall-pressure probe; `body_forces(...)` the same
  from the rows of the last rates, for rigid bodies (where `couples_bodies`).
- `sound_speed(case)` [m/s] or None, `summary_line(case)` and `preflight(system, report)`:
  what the summary, `lisse run` and `lisse check` say of it, and the time step it expects at
  rest; `restored(ps)`: after a checkpoint replaced the fields; `summary_numbers()` and
  `progress_note()`: its own numbers for summary.json and the progress bar.
"""
from __future__ import annotations

import math

import numpy as np

from ..registry import registrar


class Scheme:
    """The defaults of the protocol above; a scheme overrides what it does differently."""

    name = ""
    options: tuple = ()
    wall_treatments: tuple = ("dynamic",)
    scalars: tuple = ()
    reads: tuple = ("v", "rho", "mass", "kind")
    writes: tuple = ()
    uses_pair_list = False  # its rates run over the System's Verlet list where one is kept
    couples_bodies = False  # it gives the force of the fluid on a rigid body's particles (body_forces)
    needs_mirror = False  # its rates read each wall particle's mirror offset (field "mirror": no-slip walls)
    integrator = None  # an explicit scheme's integrator, given by `setup`
    set_up = False  # whether `setup` has run (a System built without a Simulation has no time stepping)

    # -- the case ---------------------------------------------------------------------------
    @classmethod
    def validate(cls, case) -> None:
        pass

    @classmethod
    def from_case(cls, case, treatments):
        raise NotImplementedError(f"scheme {cls.name!r} does not say how it is built from a case")

    @staticmethod
    def sound_speed(case):
        """The speed of sound [m/s] the summary reports (None: none to report)."""
        return None

    # -- filling blocks ---------------------------------------------------------------------
    @staticmethod
    def spacing(dp: float, rho: float) -> float:
        return dp

    @staticmethod
    def initial_density(p, rho_block: float) -> np.ndarray:
        return np.full(np.shape(p), float(rho_block))

    def init_fields(self, ps, pressure) -> None:
        pass

    @staticmethod
    def density_bounds(rho0: float) -> tuple[float, float]:
        return 0.5 * rho0, 2.0 * rho0

    # -- the step ---------------------------------------------------------------------------
    def setup(self, system, integrator) -> None:
        self.integrator = integrator
        self.set_up = True
        if integrator is not None:
            integrator.setup(system)

    def step(self, system, t: float, dt_max: float) -> float:
        """An explicit step: the integrator asks the system for rates (and so this scheme)."""
        return self.integrator.step(system, t, dt_max)

    @property
    def evaluations_per_step(self) -> int:
        return self.integrator.evaluations_per_step if self.integrator is not None else 1

    def state(self) -> dict:
        return self.integrator.state() if self.integrator is not None else {}

    def set_state(self, state: dict) -> None:
        if self.integrator is not None:
            self.integrator.set_state(state)

    def drift(self, ps, dt: float) -> None:
        pass

    def kept_fields(self) -> dict:
        """{particle field: array over the evaluated set} of what the last evaluation keeps."""
        return {}

    # -- probes and checks ------------------------------------------------------------------
    def wall_forces(self, view, cl, selection, p, out) -> None:
        """The forces of the fluid on the selected wall particles into out (n, 3) [N]; NaN (no
        reading) for a scheme that does not define them."""
        out[:] = np.nan

    def body_forces(self, view, cl, selection, out) -> None:
        """The forces (n, 3) [N] of the fluid on the selected wall particles of a rigid body,
        from the last rates (a scheme with `couples_bodies`)."""
        raise NotImplementedError(f"scheme {self.name!r} gives no force on a rigid body")

    def summary_line(self, case) -> str:
        """What `lisse run` says of the scheme's speed of sound when it starts."""
        c0 = self.sound_speed(case)
        return f"c0 = {c0:.4g} m/s" if c0 is not None else f"scheme {self.name}"

    def summary_numbers(self) -> dict:
        """The scheme's own numbers for summary.json (an implicit scheme: its solvers' iterations
        and errors)."""
        return {}

    def progress_note(self) -> str:
        """A few words for the progress bar (an implicit scheme: its iterations a step)."""
        return ""

    def restored(self, ps) -> None:
        """After a checkpoint replaced the particle fields: bring the scheme's own state up to date."""

    def work_done(self) -> int:
        """A count of the scheme's variable work so far (an implicit scheme: its solvers'
        iterations), read by `lisse check` before and after the steps it times."""
        return 0

    def run_cost(self, system, us: float, work: int, steps: int) -> tuple[float, str]:
        """The cost of a run's typical step [us a particle-step] from that of `steps` steps timed
        from rest (`us`, doing `work` of work_done's count), and a note of how; an explicit
        scheme's steps cost the same from rest as later: as timed."""
        return us, ""

    def preflight(self, system, report) -> float:
        """Lines for `lisse check` about the scheme's speeds; returns the time step expected at
        rest [s] (before the diffusive limit)."""
        case = system.case
        c0 = self.sound_speed(case)
        if c0 is None:
            return math.inf
        return case.cfl * system.case.h / c0


SCHEMES: dict[str, type] = {}
register_scheme = registrar(SCHEMES)  # a class decorator: adds a scheme class under its `name`
