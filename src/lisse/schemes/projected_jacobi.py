"""The density solve's iterations: relaxed Jacobi projected onto non-negative stiffnesses, the
pressure solver of IISPH (Ihmsen et al. 2014, "Implicit incompressible SPH", IEEE TVCG 20(3), eq.
12 with p = max(p, 0)) and of DFSPH's constant-density solver (Bender & Koschier 2017, Jacobi
iterations with the factor alpha, the density error clamped to compression):

    kappa_i <- max(kappa_i + omega r_i / A_ii, 0),   r = b - A kappa

for A kappa = b of schemes/dfsph.py (A_ii = dt^2 / alpha_i exactly), one product with A an
iteration. It stops when the mean residual over the fluid's count is below the tolerance, the
residual of a particle at zero stiffness counted only where it is compressed (r_i > 0: a
pressure that cannot pull leaves expansion alone; the papers' signed average would let
compression and expansion cancel).

omega: Ihmsen et al.'s 0.5 at most, and at most STABILITY / lambda_max, lambda_max the largest
eigenvalue of D^-1 A (D = A's diagonal), found by POWER power iterations at the run's first
solve and kept (checkpointed, so a resumed run relaxes as the unbroken one). Relaxed Jacobi
converges for omega < 2 / lambda_max; with the Wendland C2 kernel at h = 1.5 dp lambda_max is
3.2-3.3 in 2D (28 neighbours: omega = 0.5 holds) and 5.7-5.9 in 3D (93 neighbours: omega = 0.27;
at 0.5 the 3D dam break blew up within 11 steps). The cubic spline at a support of 2 dp, the
papers', has about a third of these neighbours in 3D.

Why projected Jacobi and not conjugate gradients, which lisse's DFSPH used first: CG's solution
holds tension (kappa < 0) where the flow expands, which the next step's warm start has to drop,
so the warm start is poor (the least-error scale of it averaged 0.03-0.13) and CG took 9-15
iterations a step on the dam break (dp = 0.0175 m), 31 on the 3D dam break (dp = 0.05 m);
projected Jacobi's non-negative solution carries over (scale 0.99-1.0): 6.4-6.6 and 10. The
tension also let the surge's tip through the far wall (2 to 21 particles past its first layer
against 0-2), and in still water the projected solve left 0.05-0.17 % of noise on the floor
gauge against 0.65 % (both with dfsph's free surface held at zero pressure, as it then was;
docs/results.md, "Incompressible SPH").

Units: SI (kappa [m^2/s^2]; b and r fractions of rho0).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from .solver_rows import dot

RELAXATION = 0.5  # omega at most (Ihmsen et al. 2014)
STABILITY = 1.6  # omega <= STABILITY / lambda_max(D^-1 A): the stiffest mode then shrinks by 0.6 an iteration
POWER = 30  # power iterations for lambda_max, once a run


@njit(cache=True, parallel=True)
def _update(x, r, m, omega):
    """kappa_i <- max(kappa_i + omega m_i r_i, 0) (m = 1 / A_ii; 0 where the row is not an unknown)."""
    for i in prange(x.shape[0]):
        x[i] = max(x[i] + omega * m[i] * r[i], 0.0)


@njit(cache=True)
def _error(x, r):
    """sum_i |r_i| over the rows where the pressure can act: x_i > 0, or r_i > 0 (compression
    left) where x_i = 0 (in one order: the same sum on any thread count)."""
    s = 0.0
    for i in range(x.shape[0]):
        if x[i] > 0.0 or r[i] > 0.0:
            s += abs(r[i])
    return s


@njit(cache=True)
def _residual(b, ax, x, r):
    """r = b - A x, and its sum as _error counts it."""
    s = 0.0
    for i in range(x.shape[0]):
        ri = b[i] - ax[i]
        r[i] = ri
        if x[i] > 0.0 or ri > 0.0:
            s += abs(ri)
    return s


def largest_eigenvalue(apply, m, q) -> float:
    """The largest eigenvalue of D^-1 A (D = 1 / m, A's diagonal) over the unknowns (m > 0):
    POWER iterations from a fixed start, the Rayleigh quotient z.A z / z.D z (A is symmetric)."""
    rows = m > 0.0
    z = np.where(rows, np.cos(np.arange(m.shape[0]) * 2.3999632), 0.0)  # fixed, spread over every mode
    lam = 0.0
    for _ in range(POWER):
        az = apply(z, q)
        den = dot(z[rows], z[rows] / m[rows])
        if not den > 0.0:
            return 1.0
        lam = dot(z, az) / den
        z = m * az
        z /= max(float(np.abs(z).max()), 1e-300)
    return max(lam, 1e-12)


@dataclass
class ProjectedJacobi:
    """The solver and the relaxation it settled on (module docstring)."""

    relaxation: float = RELAXATION  # omega at most
    omega: float | None = None  # in use, set at the run's first solve
    lambda_max: float | None = None  # the largest eigenvalue of D^-1 A it was set from

    name = "jacobi"

    def iterate(self, apply, x, b, r, m, a_total, acc, tol: float, least: int, most: int, n: int) -> tuple[int, float]:
        """From x (in place; r = b - A x, acc = a^p(x)), `least` to `most` iterations; apply(k,
        out) writes A k into out and a^p(k) into acc. Leaves a_total = a^p(x). Returns
        (iterations, mean counted |r| over n)."""
        it = 0
        q = np.empty_like(r)
        if self.omega is None:  # the first solve of the run: the relaxation its matrix allows
            self.lambda_max = largest_eigenvalue(apply, m, q)
            self.omega = min(self.relaxation, STABILITY / self.lambda_max)
            _residual(b, apply(x, q), x, r)  # acc and r of x again (the estimate used them)
        err = _error(x, r) / n
        while (err > tol or it < least) and it < most:
            _update(x, r, m, self.omega)
            err = _residual(b, apply(x, q), x, r) / n
            it += 1
        a_total[:] = acc
        return it, err

    def numbers(self) -> dict:
        return {"density_solver": self.name, "relaxation": self.omega, "lambda_max": self.lambda_max}

    def describe(self) -> str:
        return f"projected relaxed Jacobi (omega <= {self.relaxation:g})"

    def state(self) -> dict:
        return {"omega": self.omega, "lambda_max": self.lambda_max}

    def set_state(self, state: dict) -> None:
        self.omega = state.get("omega")
        self.lambda_max = state.get("lambda_max")
