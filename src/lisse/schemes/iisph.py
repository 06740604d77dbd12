"""Implicit incompressible SPH (IISPH): one pressure solve a step, by relaxed Jacobi iterations
on the pressure Poisson equation (Ihmsen, Cornelis, Solenthaler, Horvath & Teschner 2014,
"Implicit incompressible SPH", IEEE TVCG 20(3):426-435).

Status: experimental (`scheme = "iisph"`; issue 19 stays open); docs/results.md,
"Incompressible SPH", gives what it holds beside dfsph.

It is dfsph (schemes/dfsph.py, whose docstring gives the equations) without the divergence
solve. IISPH's equation (Ihmsen et al. eq. 6-8) is dfsph's density solve A kappa = b: the
compression the advected velocities v* would leave, b_i = rho^_i + dt D_i(v*) - 1, removed by
the pressure acceleration, A kappa = -dt^2 D(a^p(kappa)) (kappa = p / rho0 at rest density
[m^2/s^2]); its diagonal a_ii (the paper's eq. 11, from d_ii and d_ji) is dt^2 / alpha_i, alpha
the DFSPH factor, exactly (tested); the paper's iterations (eq. 12, p = max(p, 0)) are the
projected relaxed Jacobi iterations of projected_jacobi.py, the default (`density_solver =
"accelerated"` takes fewer iterations, 19.7 against 27.1 a step on the still tank, but doubled
its floor noise, 1.25 -> 2.38 %, and its RMS speed, 0.59 -> 1.15 % of sqrt(g H), in one run).
One step, the paper's Algorithm 1: the explicit forces, v* = v^n + dt a^n, the pressure
solve, v^{n+1} = v* + dt a^p, x^{n+1} = x^n + dt v^{n+1} (symplectic Euler). The solve starts as
dfsph's does, from the last step's kappa scaled by the multiple with the least error in A's
energy norm (the paper halves it: p^0 = 0.5 p(t - dt)). Shared too: the summed density, the
step's neighbour rows, the mirrored walls with their hydrostatic offset, the explicit forces,
the free-surface rules and the time step.

What the divergence solve adds, measured (docs/results.md): still water at rest, the still
tank's floor noise 0.32 % under dfsph against 1.0-1.25 % here (0.375 % in one run), its
fastest particle 0.02 m/s against 0.11-0.16 m/s (a few particles below the surface beside the
walls); on the dam break the two take about the same iterations and time. Here the free
surface's particles are held at kappa = 0 (`surface_held`: unheld, a surface particle of the
still tank reached 0.68 m/s), which dfsph does not do (dfsph.py says why).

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
    surface_held = True  # the free surface's particles at kappa = 0 (module docstring)
    options = ("alpha", "beta", "viscosity", "nu", "coef_sound", "c0", "density_error", "min_iterations",
               "max_iterations", "density_solver")

    def summary_line(self, case) -> str:
        return f"iisph (experimental): incompressible, {self.solver.describe()}, {self._tolerances}"
