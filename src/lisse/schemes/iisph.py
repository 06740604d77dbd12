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

from .base import register_scheme
from .dfsph import DFSPH


@register_scheme
@dataclass
class IISPH(DFSPH):
    """The implicit incompressible scheme: dfsph's building blocks, one projected relaxed
    Jacobi solve a step (the module docstring). Options as dfsph's, without the divergence
    solve's tolerance."""

    name = "iisph"
    divergence_solve = False
    options = ("alpha", "beta", "viscosity", "nu", "coef_sound", "c0", "density_error", "min_iterations",
               "max_iterations")

    def summary_line(self, case) -> str:
        return (f"iisph (experimental): incompressible, relaxed Jacobi (omega <= {self.jacobi.relaxation:g}), "
                f"{self._tolerances}")
