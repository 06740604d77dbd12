"""Implicit incompressible SPH (IISPH): one pressure solve a step, by relaxed Jacobi iterations
on the pressure Poisson equation (Ihmsen, Cornelis, Solenthaler, Horvath & Teschner 2014,
"Implicit incompressible SPH", IEEE TVCG 20(3):426-435).

Status: experimental (`scheme = "iisph"`; issue 19 stays open). docs/results.md,
"Incompressible SPH", gives what it holds beside dfsph.

It shares DFSPH's building blocks (schemes/dfsph.py, whose docstring gives the equations): the
summed density, the step's neighbour rows, the mirrored walls with their hydrostatic offset, the
explicit forces, the free-surface rules, the warm start and the time step. What differs is the
solve and the step:

- **The solver.** IISPH's equation (Ihmsen et al. eq. 6-8) is the density solve's
  A kappa = b of dfsph.py: the compression the advected velocities v* would leave,
  b_i = rho^_i + dt D_i(v*) - 1, removed by the pressure acceleration, with
  A kappa = -dt^2 D(a^p(kappa)) (kappa = p / rho0 at rest density [m^2/s^2]). Its diagonal
  a_ii (the paper's eq. 11, d_ii and d_ji) is dt^2 / alpha_i, alpha the DFSPH factor, exactly
  (tested: both are -dt^2 dD_i / dkappa_i of the same pair terms). Each iteration is the
  paper's relaxed Jacobi update, projected onto non-negative pressures (eq. 12 with
  p = max(p, 0)):

      kappa_i <- max(kappa_i + omega r_i / a_ii, 0),   r = b - A kappa,   omega = 0.5

  one product with A an iteration (two passes over the rows, as the paper's two loops). It
  stops when the mean residual over the fluid's count is below `density_error`, the residual of
  a particle at zero pressure counted only where it is compressed (r_i > 0: a pressure that
  cannot pull leaves expansion alone), after `min_iterations`, before `max_iterations`.
  (The paper's signed average of the density error lets compression and expansion cancel; this
  one does not.)
- **The step.** No divergence solve: v* = v^n + dt a^n (the explicit forces), the pressure
  solve, v^{n+1} = v* + dt a^p, x^{n+1} = x^n + dt v^{n+1} (symplectic Euler, the paper's
  Algorithm 1). The density solve starts as dfsph's does: the last step's kappa without
  tension, scaled by the multiple with the least error in A's energy norm (the paper halves
  it: p^0 = 0.5 p(t - dt)).

Units: SI (as dfsph.py).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from .base import register_scheme
from .dfsph import DFSPH, _add_fluid, _fluid_speed, explicit_forces
from .solver_rows import dot

RELAXATION = 0.5  # omega of the relaxed Jacobi update (Ihmsen et al. 2014), at most
STABILITY = 1.6  # omega <= STABILITY / lambda_max(D^-1 A): the stiffest mode then shrinks by 0.6 an iteration
POWER = 30  # power iterations for lambda_max, once a run


@njit(cache=True, parallel=True)
def _jacobi_update(x, r, m, omega):
    """kappa_i <- max(kappa_i + omega m_i r_i, 0) (m = 1 / a_ii; 0 where the row is not an unknown)."""
    for i in prange(x.shape[0]):
        x[i] = max(x[i] + omega * m[i] * r[i], 0.0)


@njit(cache=True)
def _error(x, r):
    """sum_i |r_i| over the rows where the pressure can act: x_i > 0, or r_i > 0 (compression
    left) where x_i = 0."""
    s = 0.0
    for i in range(x.shape[0]):
        if x[i] > 0.0 or r[i] > 0.0:
            s += abs(r[i])
    return s


@njit(cache=True)
def _residual(b, ax, x, r):
    """r = b - A x, and sum_i |r_i| over the rows where the pressure can act: x_i > 0, or
    r_i > 0 (compression left) where x_i = 0 (in one order: the same sum on any thread count)."""
    s = 0.0
    for i in range(x.shape[0]):
        ri = b[i] - ax[i]
        r[i] = ri
        if x[i] > 0.0 or ri > 0.0:
            s += abs(ri)
    return s


@register_scheme
@dataclass
class IISPH(DFSPH):
    """The implicit incompressible scheme: dfsph's building blocks, one projected relaxed
    Jacobi solve a step (the module docstring). Options as dfsph's, without the divergence
    solve's tolerance."""

    max_iterations: int = 1000  # the default: the first steps of a released column take 240-560 (dp = 0.0175 m)
    relaxation: float = RELAXATION  # omega at most; less where the matrix needs it (STABILITY)
    omega: float | None = None  # the relaxation in use, set at the run's first solve (checkpointed)
    lambda_max: float | None = None  # the largest eigenvalue of D^-1 A it was set from

    name = "iisph"
    options = ("alpha", "beta", "viscosity", "nu", "coef_sound", "c0", "density_error", "min_iterations",
               "max_iterations")

    def _iterate(self, apply, x, b, r, m, a_total, acc, tol, least, n):
        """Projected relaxed Jacobi from x (r = b - A x, acc = a^p(x)); a_total = a^p(x) at the end."""
        it = 0
        q = np.empty_like(r)
        if self.omega is None:  # the first solve of the run: the relaxation its matrix allows
            self.lambda_max = self._largest_eigenvalue(apply, m, q)
            self.omega = min(self.relaxation, STABILITY / self.lambda_max)
            _residual(b, apply(x, q), x, r)  # acc and r of x again (the estimate used them)
        err = _error(x, r) / n
        while (err > tol or it < least) and it < self.max_iterations:
            _jacobi_update(x, r, m, self.omega)
            err = _residual(b, apply(x, q), x, r) / n
            it += 1
        a_total[:] = acc
        return it, err

    @staticmethod
    def _largest_eigenvalue(apply, m, q) -> float:
        """The largest eigenvalue of D^-1 A (D = 1 / m, A's diagonal) over the unknowns: POWER
        iterations from a fixed start, its Rayleigh quotient z.A z / z.D z (A is symmetric)."""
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

    def state(self) -> dict:
        return {**super().state(), "omega": self.omega, "lambda_max": self.lambda_max}

    def set_state(self, state: dict) -> None:
        super().set_state(state)
        self.omega = state.get("omega")
        self.lambda_max = state.get("lambda_max")

    def step(self, system, t: float, dt_max: float) -> float:
        ps = system.particles
        self._prepare(system)
        h = self.h
        r = self.rows
        a2, mu = explicit_forces(ps.x, ps.v, ps.kind, self.rho_hat, r.offs, r.nbrs, r.w, 1.0 / self._mirror,
                                 self._dtag, h, self.alpha_av * self.c0, self.beta, self.nu, 1e-6 * h * h,
                                 *self.gravity, *self._offset_gravity, self.acc)
        dt = self._limit(_fluid_speed(ps.v, ps.kind), a2, mu, dt_max)
        _add_fluid(ps.v, self.acc, ps.kind, dt)
        self.density_stats.add(*self._solve(system, dt, False))
        _add_fluid(ps.x, ps.v, ps.kind, dt)
        system.constrain(t + dt)
        self._dt = dt
        return dt

    def summary_numbers(self) -> dict:
        d = self.density_stats
        return {**d.numbers("density"), "density_warm_scale_mean": d.warm_total / d.steps if d.steps else 0.0,
                "density_error": self.density_error, "relaxation": self.omega, "lambda_max": self.lambda_max}

    def progress_note(self) -> str:
        d = self.density_stats
        return f"iters {d.iterations / max(d.steps, 1):.1f}"

    @property
    def _tolerances(self) -> str:
        return f"density error <= {100 * self.density_error:g} %"

    def summary_line(self, case) -> str:
        return (f"iisph (experimental): incompressible, relaxed Jacobi (omega <= {self.relaxation:g}), "
                f"{self._tolerances}")
