"""Blow-up detection: the checks a run makes after every step.

A run stops (and saves its last good state) when any field holds NaN or Inf, when a fluid
particle's density leaves [0.5, 2] rho0 (a weakly-compressible liquid never gets there unless
the scheme has failed), or when the time step falls below 1e-6 of the first step's.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from .row_ranges import ROWS, each, serial_rows


@njit(**serial_rows())
def bad_flags_rows(lo, hi, x, v, rho, kind, rho_lo, rho_hi, out):
    """Flag each particle's first fault into out (0: sound; the codes of CAUSES); return how many
    of rows lo .. hi - 1 are flagged."""
    n = 0
    for i in range(lo, hi):
        f = 0
        for d in range(3):
            if not np.isfinite(x[i, d]):
                f = 1
            elif not np.isfinite(v[i, d]):
                f = 2
        if f == 0:
            if not np.isfinite(rho[i]):
                f = 3
            elif kind[i] == 0 and (rho[i] < rho_lo or rho[i] > rho_hi):
                f = 4
        out[i] = f
        n += f != 0
    return n


@njit(cache=True, parallel=True)
def bad_flags(x, v, rho, kind, rho_lo, rho_hi, out):
    """bad_flags_rows over every particle, in ranges of ROWS side by side (row_ranges.py)."""
    n_rows = x.shape[0]
    n = 0
    for chunk in prange((n_rows + ROWS - 1) // ROWS):
        lo = np.int64(chunk) * ROWS
        n += bad_flags_rows(lo, min(lo + ROWS, n_rows), x, v, rho, kind, rho_lo, rho_hi, out)
    return n


CAUSES = {1: "non-finite position", 2: "non-finite velocity", 3: "non-finite density",
          4: "fluid density outside the sound range ([0.5, 2] rho0 for a liquid)"}


def report(ps, flags) -> dict:
    """The report of a failed check from the flags of bad_flags: cause and the first offending particles."""
    bad = np.nonzero(flags)[0]
    return {
        "cause": CAUSES[int(flags[bad[0]])],
        "n_bad": int(len(bad)),
        "particles": [{"id": int(ps.id[i]), "kind": int(ps.kind[i]), "x": ps.x[i].tolist(), "v": ps.v[i].tolist(),
                       "rho": float(ps.rho[i]), "problem": CAUSES[int(flags[i])]} for i in bad[:10]],
    }


def check(ps, rho0: float, bounds: tuple[float, float] | None = None, flags: np.ndarray | None = None) -> dict | None:
    """None if every particle is sound, else a report: cause and the first offending particles.
    bounds: the fluid densities allowed (default [0.5, 2] rho0, a weakly-compressible liquid);
    flags: an int8 buffer of ps.n rows to flag into (a run's backend keeps one)."""
    lo, hi = bounds if bounds is not None else (0.5 * rho0, 2.0 * rho0)
    if flags is None:
        flags = np.empty(ps.n, dtype=np.int8)
    if each(bad_flags, bad_flags_rows, ps.n, ps.x, ps.v, ps.rho, ps.kind, lo, hi, flags) == 0:
        return None
    return report(ps, flags)
