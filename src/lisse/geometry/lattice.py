"""Regular lattices of particles at spacing dp, with particles at cell centres.

A box [lo, hi] filled at spacing dp holds n_d = floor((hi_d - lo_d) / dp) particles per axis at
lo_d + (k + 1/2) dp, so the fluid truly spans the box (a block [0, W] x [0, H] has its first
row at dp/2 and its pressure at the floor is rho0 g H).
"""
import numpy as np


def count_along(span: float, dp: float) -> int:
    return int(np.floor(span / dp + 1e-6))


def lattice(lo, hi, dp: float) -> np.ndarray:
    """Cell-centred lattice points inside the box [lo, hi] (shape (n, dim))."""
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    axes = [lo[d] + (np.arange(count_along(hi[d] - lo[d], dp)) + 0.5) * dp for d in range(lo.size)]
    mesh = np.meshgrid(*axes, indexing="ij")
    return np.stack([m.ravel() for m in mesh], axis=1)


def bulk_distances2(radius: float, dp: float, dim: int) -> np.ndarray:
    """The squared distances [m^2] from a lattice point to every point of the lattice of spacing
    dp within (and a little beyond) `radius` around it, itself included (0): the neighbourhood of
    a particle in the bulk of a starting lattice."""
    k = int(np.ceil(radius / dp)) + 1
    pts = lattice([-k * dp] * dim, [k * dp] * dim, dp)
    centre = pts[np.argmin(np.sum(pts**2, axis=1))]
    return np.sum((pts - centre) ** 2, axis=1)

