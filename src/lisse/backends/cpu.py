"""The CPU backend: the per-step work on the particles that is not a scheme's physics, run with
Numba on the host's cores.

What the time loop does at each step on every particle outside the schemes' rates goes through
one object, the System's `backend`:
- sort and list: the cell list and the Verlet list it makes (`cell_list`, `pair_list`), the
  sort of the particles by cell and the list's rebuild when it no longer holds every pair
  (`sort`, `build_pairs`; neighbours/);
- kicks and drifts: the integrators' element-wise updates (`leapfrog_kick_drift`,
  `leapfrog_kick`, `symplectic_predict`, `symplectic_correct`, `verlet_update`: the loops are
  backends/cpu_updates.py; integrators/ say what each computes and in what order);
- the health check fused with the count of particles outside the domain (one pass), and the
  saved good state (copied into buffers it keeps, no allocation per copy; only while the fields
  take at most GOOD_COPY_MAX_BYTES: a copy of every field is 185 bytes a particle in 3D WCSPH,
  740 MB at 4 x 10^6 particles, and a run that large has its latest checkpoint as its last good
  state).
The image sets (periodic and mirror images, boundaries/) get their cell lists from it too.
A later backend (GPU, domain decomposition) replaces this object. What it does not yet cover:
the schemes' rates, whose neighbour passes are made by neighbours/traversal.py (a CPU loop
generator: another backend needs its own).

Each pass is a flat parallel loop over the particles. Serial versions for small sets were
tried and dropped: as functions of a range of rows they lost the parallel loop's vectorisation
(the equation of state of the dam break, 8,055 particles: 101 us against 40 us on one thread,
in-process A/B), and on a quiet 2-core host a parallel loop's launch costs only 5-10 us.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from .. import health
from ..neighbours import CellList
from ..neighbours.verlet_list import VerletList
from . import cpu_updates as updates

GOOD_COPY_MAX_BYTES = 256 * 2**20  # particle fields larger than this are not copied in memory (see above)


def keeps_good_copy(fields: dict) -> bool:
    """Whether the backend keeps a copy of these particle fields in memory as the last good state."""
    return sum(a.nbytes for a in fields.values()) <= GOOD_COPY_MAX_BYTES


@njit(cache=True, parallel=True)
def outside(x, kind, lo, hi, dim):
    """Number of fluid particles outside the box [lo, hi]."""
    n = 0
    for i in prange(x.shape[0]):
        out = 0
        for d in range(dim):
            out |= (x[i, d] < lo[d]) | (x[i, d] > hi[d])
        n += out & (kind[i] == 0)
    return n


class CpuBackend:
    """The per-step passes of one System on the CPU (see the module docstring)."""

    def __init__(self, system):
        self.system = system
        self._flags = np.zeros(0, dtype=np.int8)
        self._good = None
        self._outside = None  # the domain count of the last health check, until begin_step uses it

    # -- sort and list ------------------------------------------------------------------------
    def cell_list(self, grid) -> CellList:
        """The cell list the particles are sorted by, on this grid."""
        return CellList(grid)

    def pair_list(self, radius: float) -> VerletList:
        """The list of the pairs within `radius` that the scheme's loop reads."""
        return VerletList(radius)

    def sort(self, ps, cell_list, pairs) -> None:
        """Sort the particles by cell (every field alike), so neighbours are close in memory.
        With a pair list (`pairs`), only once it no longer holds every pair within the support;
        then the list is built again on the sorted particles."""
        if pairs is None:
            order = cell_list.build(ps.x)
            if order is not None:
                ps.reorder(order)
        elif not pairs.holds(ps.x, ps.x_list):
            ps.x_list[:] = ps.x
            self.build_pairs(ps, cell_list, pairs)

    def build_pairs(self, ps, cell_list, pairs) -> None:
        """Sort the particles by the cells of the build positions `x_list` and list the pairs
        on them (after a sort that is due, and after a restored checkpoint)."""
        order = cell_list.build(ps.x_list)
        if order is not None:
            ps.reorder(order)
        pairs.build(ps.x_list, ps.kind, cell_list)

    # -- kicks and drifts (integrators/; the loops: backends/cpu_updates.py) --------------------
    def leapfrog_kick_drift(self, ps, dt: float) -> None:
        s = self.system
        updates.leapfrog_kick_drift(ps.x, ps.v, ps.rho, ps.acc_n, ps.drho_n, dt, ps.kind, s.summed_density,
                                    s.wall_rho_floor)

    def leapfrog_kick(self, ps, acc, drho, dt: float) -> None:
        s = self.system
        updates.leapfrog_kick(ps.v, ps.rho, acc, drho, dt, ps.acc_n, ps.drho_n, ps.kind, s.summed_density,
                              s.wall_rho_floor)

    def symplectic_predict(self, ps, acc, drho, half: float) -> None:
        s = self.system
        updates.symplectic_predict(ps.x, ps.v, ps.rho, acc, drho, half, ps.x_n, ps.v_n, ps.rho_n, ps.kind,
                                   s.summed_density, s.wall_rho_floor)

    def symplectic_correct(self, ps, acc, drho, dt: float) -> None:
        s = self.system
        updates.symplectic_correct(ps.x, ps.v, ps.rho, acc, drho, dt, ps.x_n, ps.v_n, ps.rho_n, ps.kind,
                                   s.summed_density, s.wall_rho_floor)

    def verlet_update(self, ps, acc, drho, dt: float, euler: bool) -> None:
        s = self.system
        updates.verlet_update(ps.x, ps.v, ps.rho, acc, drho, dt, ps.v_prev, ps.rho_prev, euler, ps.kind,
                              s.summed_density, s.wall_rho_floor)

    # -- health and the good state ------------------------------------------------------------
    def count_outside(self, ps, lo, hi) -> int:
        """Number of fluid particles outside the box [lo, hi] (the domain). Right after a health
        check (the time loop's order: check, callbacks, next step) the count that check made in
        its pass is used, once; the positions have not moved since (the callbacks only reorder
        them), and a periodic wrap in between only brings particles back inside, so a count of 0
        is exact and a positive one sends the caller to its exact test."""
        n, self._outside = self._outside, None
        if n is not None:
            return n
        return int(outside(ps.x, ps.kind, lo, hi, self.system.dim))

    def health(self, ps, bounds) -> dict | None:
        """The health check (health.py) with the flags in a buffer kept between steps, fused with
        the count of fluid particles outside the domain that the next begin_step needs (one pass,
        not two): None if every particle is sound, else the report."""
        if self._flags.shape[0] != ps.n:
            self._flags = np.empty(ps.n, dtype=np.int8)
        n_bad, self._outside = health.scan(ps, bounds, self._flags, self.system.domain)
        return health.report(ps, self._flags) if n_bad else None

    def save_good(self, fields: dict) -> dict | None:
        """A copy of every particle field, into buffers kept from the last copy where the fields
        have the same shapes (no allocation per copy); returns it. None, and no copy held, where
        the fields are larger than GOOD_COPY_MAX_BYTES."""
        if not keeps_good_copy(fields):
            self._good = None
            return None
        good = self._good
        if good is None or good.keys() != fields.keys() or any(good[k].shape != a.shape for k, a in fields.items()):
            good = {k: a.copy() for k, a in fields.items()}
        else:
            for k, a in fields.items():
                np.copyto(good[k], a)
        self._good = good
        return good
