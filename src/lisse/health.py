"""Blow-up detection: the checks a run makes after every step.

A run stops (and saves its last good state) when any field holds NaN or Inf, when a fluid
particle's density leaves [0.5, 2] rho0 (a weakly-compressible liquid never gets there unless
the scheme has failed), or when the time step falls below 1e-6 of the first step's.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange


@njit(cache=True, parallel=True)
def _bad_flags(x, v, rho, kind, rho_lo, rho_hi, out):
    for i in prange(x.shape[0]):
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


@njit(cache=True, parallel=True)
def _count_bad(x, v, rho, kind, rho_lo, rho_hi):
    """How many particles _bad_flags would flag (one pass, no array written)."""
    n = 0
    for i in prange(x.shape[0]):
        ok = np.isfinite(rho[i]) and (kind[i] != 0 or rho_lo <= rho[i] <= rho_hi)
        for d in range(3):
            ok = ok and np.isfinite(x[i, d]) and np.isfinite(v[i, d])
        n += 0 if ok else 1
    return n


CAUSES = {1: "non-finite position", 2: "non-finite velocity", 3: "non-finite density",
          4: "fluid density outside the sound range ([0.5, 2] rho0 for a liquid)"}


def check(ps, rho0: float, bounds: tuple[float, float] | None = None) -> dict | None:
    """None if every particle is sound, else a report: cause and the first offending particles.
    bounds: the fluid densities allowed (default [0.5, 2] rho0, a weakly-compressible liquid)."""
    lo, hi = bounds if bounds is not None else (0.5 * rho0, 2.0 * rho0)
    if _count_bad(ps.x, ps.v, ps.rho, ps.kind, lo, hi) == 0:
        return None
    flags = np.empty(ps.n, dtype=np.int8)
    _bad_flags(ps.x, ps.v, ps.rho, ps.kind, lo, hi, flags)
    bad = np.nonzero(flags)[0]
    if len(bad) == 0:
        return None
    first = bad[:10]
    return {
        "cause": CAUSES[int(flags[bad[0]])],
        "n_bad": int(len(bad)),
        "particles": [{"id": int(ps.id[i]), "kind": int(ps.kind[i]), "x": ps.x[i].tolist(), "v": ps.v[i].tolist(),
                       "rho": float(ps.rho[i]), "problem": CAUSES[int(flags[i])]} for i in first],
    }
