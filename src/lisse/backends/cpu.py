"""The CPU backend: the per-step work on the particles that is not a scheme's physics, run with
Numba on the host's cores.

What the time loop does at each step on every particle outside the schemes' loops and the
integrators' updates goes through one object, the System's `backend`: the health check fused
with the count of particles outside the domain (one pass), and the saved good state (copied
into buffers it keeps, no allocation per copy; only while the fields take at most
GOOD_COPY_MAX_BYTES: a copy of every field is 185 bytes a particle in 3D WCSPH, 740 MB at
4 x 10^6 particles, and a run that large has its latest checkpoint as its last good state). A later backend (GPU, domain decomposition) replaces this object; the
schemes' neighbour loops and the integrators' updates are still their own modules' compiled
loops (not yet behind the backend).

Each pass is a flat parallel loop over the particles. Serial versions for small sets were
tried and dropped: as functions of a range of rows they lost the parallel loop's vectorisation
(the equation of state of the dam break, 8,055 particles: 101 us against 40 us on one thread,
in-process A/B), and on a quiet 2-core host a parallel loop's launch costs only 5-10 us.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from .. import health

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
