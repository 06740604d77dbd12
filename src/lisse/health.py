"""Blow-up detection: the checks a run makes after every step.

A run stops (and saves its last good state) when any field holds NaN or Inf, when a fluid
particle's density leaves [0.5, 2] rho0 (a weakly-compressible liquid never gets there unless
the scheme has failed), or when the time step falls below 1e-6 of the first step's.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange


@njit(cache=True, parallel=True)
def _bad_flags(x, v, rho, kind, group, rho_lo, rho_hi, out, lo, hi, dim):
    """Flag each particle's first fault into out (0: sound); return how many are flagged and,
    in the same pass, how many fluid particles lie outside the box [lo, hi] (the domain; an
    empty box, hi < lo, counts none). A fluid particle's density bounds are rho_lo[g],
    rho_hi[g] with g = group[i] (its phase), or g = 0 for all where group has one entry."""
    n = 0
    n_out = 0
    one = group.shape[0] != x.shape[0]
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
            elif kind[i] == 0:
                g = 0 if one else group[i]
                if rho[i] < rho_lo[g] or rho[i] > rho_hi[g]:
                    f = 4
        out[i] = f
        n += f != 0
        o = 0
        for d in range(dim):
            o |= (x[i, d] < lo[d]) | (x[i, d] > hi[d])
        n_out += o & (kind[i] == 0)
    return n, n_out


_NO_BOX = (np.zeros(3), np.full(3, -1.0))


CAUSES = {1: "non-finite position", 2: "non-finite velocity", 3: "non-finite density",
          4: "fluid density outside the sound range ([0.5, 2] rho0 for a liquid, rho0 of its phase)"}


_ONE_GROUP = np.zeros(1, dtype=np.int8)


def scan(ps, bounds, flags: np.ndarray, box=None) -> tuple[int, int]:
    """One pass over the particles: (particles flagged into flags, fluid particles outside the
    box (lo, hi); 0 without a box). bounds: the fluid densities allowed, (lo, hi) [kg/m^3], or
    two arrays indexed by the particle field `phase` (one pair per phase)."""
    b_lo, b_hi = box if box is not None else _NO_BOX
    r_lo, r_hi = bounds
    if np.ndim(r_lo) == 0:
        group, r_lo, r_hi = _ONE_GROUP, np.array([r_lo], float), np.array([r_hi], float)
    else:
        group, r_lo, r_hi = ps.phase, np.asarray(r_lo, float), np.asarray(r_hi, float)
    n_bad, n_out = _bad_flags(ps.x, ps.v, ps.rho, ps.kind, group, r_lo, r_hi, flags, b_lo, b_hi,
                              ps.dim if box is not None else 0)
    return int(n_bad), int(n_out)


def check(ps, rho0: float, bounds: tuple[float, float] | None = None, flags: np.ndarray | None = None) -> dict | None:
    """None if every particle is sound, else a report: cause and the first offending particles.
    bounds: the fluid densities allowed (default [0.5, 2] rho0, a weakly-compressible liquid);
    flags: an int8 buffer of ps.n rows to flag into (a run's backend keeps one)."""
    if flags is None:
        flags = np.empty(ps.n, dtype=np.int8)
    n_bad, _ = scan(ps, bounds if bounds is not None else (0.5 * rho0, 2.0 * rho0), flags)
    return report(ps, flags) if n_bad else None


def report(ps, flags: np.ndarray) -> dict:
    """The report of the particles flagged by scan: cause and the first offending particles."""
    bad = np.nonzero(flags)[0]
    first = bad[:10]
    return {
        "cause": CAUSES[int(flags[bad[0]])],
        "n_bad": int(len(bad)),
        "particles": [{"id": int(ps.id[i]), "kind": int(ps.kind[i]), "x": ps.x[i].tolist(), "v": ps.v[i].tolist(),
                       "rho": float(ps.rho[i]), "problem": CAUSES[int(flags[i])]} for i in first],
    }
