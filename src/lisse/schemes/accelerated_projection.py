"""The density solve by accelerated projected gradients: Nesterov's momentum on the projected
relaxed Jacobi iterations of projected_jacobi.py, with adaptive restart (FISTA: Beck & Teboulle
2009, "A fast iterative shrinkage-thresholding algorithm for linear inverse problems", SIAM J.
Imaging Sci. 2(1):183-202; the gradient restart: O'Donoghue & Candes 2015, "Adaptive restart for
accelerated gradient schemes", Found. Comput. Math. 15(3):715-732).

The density solve of schemes/dfsph.py asks for stiffnesses kappa >= 0 (a pressure pushes, never
pulls) with A kappa = b where kappa > 0 and A kappa >= b where kappa = 0, A symmetric positive
definite: the minimum of f(kappa) = kappa.A kappa / 2 - b.kappa over kappa >= 0, the fixed point
of the projected Jacobi iterations, so the same solution and the same stopping rule (the mean
|r| over the rows where the pressure can act, r = b - A kappa; projected_jacobi.py). With M =
diag(1 / A_ii) = alpha / dt^2 and s = STEP / lambda_max (lambda_max the largest eigenvalue of M
A, found once a run by power iterations and checkpointed), an iteration is

    y = kappa_k + beta_k (kappa_k - kappa_{k-1}),   beta_k = (t_k - 1) / t_{k+1},
    t_{k+1} = (1 + sqrt(1 + 4 t_k^2)) / 2,  t_0 = 1
    kappa_{k+1} = max(y - s M (A y - b), 0)

with A y = A kappa_k + beta_k (A kappa_k - A kappa_{k-1}) from the products already made (A is
linear), so one product with A an iteration, as Jacobi's. Restart: where the step would go uphill
((A y - b).(kappa_{k+1} - kappa_k) > 0) the momentum is dropped (t = 1) and the step is Jacobi's
from kappa_k. For a convex quadratic over a box the error in f falls as 1 / k^2 instead of 1 / k;
the momentum carries the smooth modes (a collapsing column's hydrostatic change) that Jacobi
shrinks by only 1 - omega lambda_min an iteration. The step s = 1 / lambda_max is FISTA's
(1 / L in the metric of M); 1.5 / lambda_max diverged on the dam break within 0.3 s.

Why (docs/results.md, "The density solve with momentum"): on the dam break at dp = 0.0175 m,
projected Jacobi took 6.9 density iterations a step at cfl 0.2 and 20.4 at 0.4 (a longer step
asks for a larger change of the pressure); with momentum 5.3 and 11.6. Not the default
(`density_solver = "jacobi"` is): still water is noisier with it, the still tank's floor noise
over [9, 10] s 0.04-3.1 % at cfl 0.19-0.21 (median 0.67 %) against Jacobi's 0.07-0.33 % (median
0.18 %), for a reason not found. Tried first, not kept:
conjugate gradients with proportioning and gradient projections (MPRGP, Dostal & Schoeberl 2005),
the standard method for this problem: of 2,815 iterations over the dam break's first 0.3 s,
2,606 were expansion steps (some free-surface row hit kappa = 0 along almost every conjugate
direction), so it ran as a projected gradient method at two products an iteration (17.2
iterations a step against Jacobi's 24.5 and this one's 12.5).

Units: SI (kappa [m^2/s^2]; b, r fractions of rho0).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from .projected_jacobi import _error, _residual, largest_eigenvalue

STEP = 1.0  # s x lambda_max (FISTA's 1 / L)


@njit(cache=True)
def _momentum_step(x, x_prev, ax, ax_prev, b, m, beta, s, out):
    """out = max(y - s m (A y - b), 0) with y = x + beta (x - x_prev) and A y from A x and A
    x_prev; returns (A y - b).(out - x), the restart test (one thread, in index order: the same
    bits on any thread count)."""
    up = 0.0
    for i in range(x.shape[0]):
        y = x[i] + beta * (x[i] - x_prev[i])
        g = ax[i] + beta * (ax[i] - ax_prev[i]) - b[i]
        xn = max(y - s * m[i] * g, 0.0)
        out[i] = xn
        up += g * (xn - x[i])
    return up


@dataclass
class AcceleratedProjection:
    """The solver, and the largest eigenvalue of M A its step is sized by (module docstring)."""

    step: float = STEP  # s lambda_max
    lambda_max: float | None = None  # set at the run's first solve (checkpointed)
    restarts: int = 0  # momentum restarts over the run (the summary)

    name = "accelerated"

    def iterate(self, apply, x, b, r, m, a_total, acc, tol: float, least: int, most: int, n: int) -> tuple[int, float]:
        """From x (in place; r = b - A x, acc = a^p(x)), `least` to `most` iterations; apply(k,
        out) writes A k into out and a^p(k) into acc. Leaves a_total = a^p(x), r = b - A x.
        Returns (iterations, mean counted |r| over n)."""
        ax = np.empty_like(r)
        if self.lambda_max is None:  # the first solve of the run: the step its matrix allows
            self.lambda_max = largest_eigenvalue(apply, m, ax)
            _residual(b, apply(x, ax), x, r)  # acc and r of x again (the estimate used them)
        s = self.step / self.lambda_max
        np.subtract(b, r, out=ax)
        x_prev, ax_prev, x_new = x.copy(), ax.copy(), np.empty_like(x)
        err = _error(x, r) / n
        it = 0
        t = 1.0
        while (err > tol or it < least) and it < most:
            t_next = 0.5 * (1.0 + math.sqrt(1.0 + 4.0 * t * t))
            if _momentum_step(x, x_prev, ax, ax_prev, b, m, (t - 1.0) / t_next, s, x_new) > 0.0:
                self.restarts += 1  # uphill: Jacobi's step from x, momentum dropped
                t_next = 1.0
                _momentum_step(x, x_prev, ax, ax_prev, b, m, 0.0, s, x_new)
            x_prev[:] = x
            x[:] = x_new
            ax, ax_prev = ax_prev, ax
            err = _residual(b, apply(x, ax), x, r) / n
            t = t_next
            it += 1
        a_total[:] = acc
        return it, err

    def numbers(self) -> dict:
        return {"density_solver": self.name, "lambda_max": self.lambda_max, "momentum_restarts": self.restarts}

    def describe(self) -> str:
        return f"projected gradients with momentum (step {self.step:g} / lambda_max)"

    def state(self) -> dict:
        return {"lambda_max": self.lambda_max, "restarts": self.restarts}

    def set_state(self, state: dict) -> None:
        self.lambda_max = state.get("lambda_max")
        self.restarts = state.get("restarts", 0)
