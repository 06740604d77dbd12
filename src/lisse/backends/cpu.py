"""The CPU backend: the per-step work on the particles that is not a scheme's physics, run with
Numba on the host's cores.

Everything that runs at each step on every particle outside the schemes' neighbour loops goes
through one object, the System's `backend`: the integrators' updates (`each`), the count of
particles outside the domain, the health check and the saved good state. A later backend (GPU,
domain decomposition) replaces this object without touching the schemes' physics.

Each element-wise pass is a serial function of a range of rows and a thin parallel loop over
ranges of ROWS (row_ranges.py). `each(parallel, rows, *args)` runs the parallel loop, or, for a
set of fewer than row_ranges.SERIAL_BELOW particles (1,000), the rows function over all rows at
once on the calling thread (row_ranges.each; the schemes' element-wise passes, such as the
equation of state, use the same rule). On a quiet 2-core host the two break even at about 1,000
particles (the leapfrog's kick: 11.0 us parallel, 10.7 us serial; at 8,000, 44 us against 77 us);
the same arithmetic gives the same results either way. The schemes' neighbour loops stay
parallel at every size.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from .. import health, row_ranges
from ..row_ranges import ROWS, serial_rows


@njit(**serial_rows())
def outside_rows(lo, hi, x, kind, box_lo, box_hi, dim):
    """Number of fluid particles among rows lo .. hi - 1 outside the box [box_lo, box_hi]."""
    n = 0
    for i in range(lo, hi):
        out = 0
        for d in range(dim):
            out |= (x[i, d] < box_lo[d]) | (x[i, d] > box_hi[d])
        n += out & (kind[i] == 0)
    return n


@njit(cache=True, parallel=True)
def outside(x, kind, box_lo, box_hi, dim):
    n_rows = x.shape[0]
    n = 0
    for chunk in prange((n_rows + ROWS - 1) // ROWS):
        lo = np.int64(chunk) * ROWS
        n += outside_rows(lo, min(lo + ROWS, n_rows), x, kind, box_lo, box_hi, dim)
    return n


class CpuBackend:
    """The per-step passes of one System on the CPU (see the module docstring)."""

    def __init__(self, system, serial_below: int | None = None):
        self.system = system
        self.serial_below = serial_below
        self._flags = np.zeros(0, dtype=np.int8)
        self._good = None

    def each(self, parallel, rows, *args):
        """Run an element-wise pass over every particle: `rows(0, n, *args)` for a small set, else
        the parallel loop `parallel(*args)` (both return the pass's result)."""
        return row_ranges.each(parallel, rows, self.system.particles.n, *args, serial_below=self.serial_below)

    def count_outside(self, ps, lo, hi) -> int:
        """Number of fluid particles outside the box [lo, hi] (the domain)."""
        return int(self.each(outside, outside_rows, ps.x, ps.kind, np.asarray(lo, float), np.asarray(hi, float),
                             self.system.dim))

    def health(self, ps, bounds) -> dict | None:
        """health.check with the flags in a buffer kept between steps: None if every particle is
        sound, else the report."""
        if self._flags.shape[0] != ps.n:
            self._flags = np.empty(ps.n, dtype=np.int8)
        return health.check(ps, 0.0, bounds, self._flags)

    def save_good(self, fields: dict) -> dict:
        """A copy of every particle field, into buffers kept from the last copy where the fields
        have the same shapes (no allocation per copy); returns it."""
        good = self._good
        if good is None or good.keys() != fields.keys() or any(good[k].shape != a.shape for k, a in fields.items()):
            good = {k: a.copy() for k, a in fields.items()}
        else:
            for k, a in fields.items():
                np.copyto(good[k], a)
        self._good = good
        return good
