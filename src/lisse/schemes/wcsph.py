"""Weakly-compressible SPH (WCSPH): the rates of change of density and velocity.

For every particle i, over neighbours j within the kernel support (Monaghan 1994):

  continuity   d rho_i/dt = sum_j m_j v_ij . grad_i W_ij  (+ delta-SPH diffusion for fluid i),
  momentum     d v_i/dt   = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij + g,

with v_ij = v_i - v_j, grad_i W_ij = (dW/dr) r_ij / r, Pi_ij the artificial viscosity
(physics/viscosity.py) and the delta-SPH term of physics/diffusion.py. Wall particles (dynamic
boundary particles, Crespo et al. 2007) get only the continuity equation and no acceleration;
fluid particles feel wall particles through the same pressure and viscous terms.

The loop is one compiled, fused pass: each particle writes only its own rates (no races), in
the fixed order of the sorted cells, so results do not depend on the number of threads.
It also returns, per particle, max_j |h v_ij . r_ij / (r_ij^2 + eta^2)| for the time-step
limit of Monaghan & Kos (1999).

Units: SI throughout (rho [kg/m^3], v [m/s], p [Pa], accelerations [m/s^2]).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numba import njit, prange

from ..kernels import Kernel
from ..neighbours.cell_list import CellList, offsets, row_range
from ..physics.density import Continuity, Summation, summation_density
from ..physics.diffusion import DeltaSPH
from ..physics.eos import Tait
from ..physics.viscosity import ArtificialViscosity

_FASTMATH = {"contract", "arcp", "nsz", "afn", "reassoc"}  # no 'nnan'/'ninf': NaN checks must survive


@njit(cache=True, parallel=True, fastmath=_FASTMATH)
def wcsph_rates(x, v, rho, mass, kind, p, c, cells, start, nx, ny, dim, reach,
                df, fac_dw, inv_h, h, r2max,
                alpha, beta, dhc0, hyd, rho0, g, continuity_fluid,
                acc, drho, mu_max):
    """Fill acc (N, 3), drho (N,) and mu_max (N,) for every particle (see the module docstring).

    dhc0 = delta h c0 (0 switches diffusion off); hyd = rho0 / c0^2 for the hydrostatic
    correction (0 switches it off); continuity_fluid = False leaves fluid drho to summation.
    """
    ry, rz = offsets(dim, reach)
    eta2 = 0.01 * h * h
    gx, gy, gz = g[0], g[1], g[2]
    for i in prange(x.shape[0]):
        xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
        vi0, vi1, vi2 = v[i, 0], v[i, 1], v[i, 2]
        rhoi = rho[i]
        pri = p[i] / (rhoi * rhoi)
        ci = c[i]
        fluid_i = kind[i] == 0
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        dr = 0.0
        dd = 0.0
        mumax = 0.0
        cell = cells[i]
        for dz in range(-rz, rz + 1):
            for dy in range(-ry, ry + 1):
                j0, j1 = row_range(cell, dy, dz, nx, ny, start, reach)
                for j in range(j0, j1):
                    fluid_j = kind[j] == 0
                    if not fluid_i and not fluid_j:
                        continue
                    r0 = xi0 - x[j, 0]
                    r1 = xi1 - x[j, 1]
                    r2_ = xi2 - x[j, 2]
                    rr = r0 * r0 + r1 * r1 + r2_ * r2_
                    if rr >= r2max or rr < 1e-24 * r2max:
                        continue
                    r = rr**0.5
                    fij = fac_dw * df(r * inv_h) / r  # (dW/dr) / r  [1/m^(d+2)], negative
                    w0 = vi0 - v[j, 0]
                    w1 = vi1 - v[j, 1]
                    w2 = vi2 - v[j, 2]
                    vr = w0 * r0 + w1 * r1 + w2 * r2_
                    mj = mass[j]
                    rhoj = rho[j]
                    dr += mj * vr * fij
                    mu = h * vr / (rr + eta2)
                    amu = abs(mu)
                    if amu > mumax:
                        mumax = amu
                    if fluid_i:
                        if fluid_j and dhc0 > 0.0:
                            drh = rhoj - rhoi + hyd * (gx * r0 + gy * r1 + gz * r2_)
                            dd -= 2.0 * drh * fij * mj / rhoj
                        prj = p[j] / (rhoj * rhoj)
                        pij = pri + prj
                        if vr < 0.0:
                            pij += (-alpha * 0.5 * (ci + c[j]) * mu + beta * mu * mu) / (0.5 * (rhoi + rhoj))
                        s = -mj * pij * fij
                        a0 += s * r0
                        a1 += s * r1
                        a2 += s * r2_
        if fluid_i:
            acc[i, 0] = a0 + gx
            acc[i, 1] = a1 + gy
            acc[i, 2] = a2 + gz
            drho[i] = (dr if continuity_fluid else 0.0) + dhc0 * dd
        else:
            acc[i, 0] = 0.0
            acc[i, 1] = 0.0
            acc[i, 2] = 0.0
            drho[i] = dr
        mu_max[i] = mumax


@dataclass
class WCSPH:
    """The weakly-compressible scheme: its models and the compiled rates loop.

    kernel, h [m], eos (Tait), viscosity, diffusion (DeltaSPH or None), density (Continuity or
    Summation), gravity (3-vector, m/s^2).
    """

    kernel: Kernel
    h: float
    eos: Tait
    dim: int
    gravity: np.ndarray
    viscosity: ArtificialViscosity = field(default_factory=ArtificialViscosity)
    diffusion: DeltaSPH | None = field(default_factory=DeltaSPH)
    density: Continuity | Summation = field(default_factory=Continuity)

    def __post_init__(self):
        self.gravity = np.asarray(self.gravity, dtype=float)
        self._f, self._df = self.kernel.shape(self.dim)
        self._sigma = self.kernel.sigma_d(self.dim)
        self._n = -1

    @property
    def radius(self) -> float:
        return self.kernel.radius(self.h)

    def _buffers(self, n: int):
        if n != self._n:
            self.p = np.zeros(n)
            self.c = np.zeros(n)
            self.acc = np.zeros((n, 3))
            self.drho = np.zeros(n)
            self.mu_max = np.zeros(n)
            self._n = n

    def rates(self, ps, cl: CellList):
        """Rates of the sorted particle set `ps`: (acc, drho); also sets p, c and mu_max."""
        self._buffers(ps.n)
        cells, start, nx, ny, dim, reach = cl.args
        h = self.h
        inv_h = 1.0 / h
        r2max = self.radius**2
        if isinstance(self.density, Summation):
            summation_density(ps.x, ps.mass, ps.kind, cells, start, nx, ny, dim, reach, self._f,
                              self._sigma / h**dim, inv_h, r2max, ps.rho)
        self.eos.state(ps.rho, self.p, self.c)
        d = self.diffusion
        dhc0 = d.delta * h * self.eos.c0 if d is not None else 0.0
        hyd = self.eos.rho0 / self.eos.c0**2 if (d is not None and d.hydrostatic_correction) else 0.0
        wcsph_rates(ps.x, ps.v, ps.rho, ps.mass, ps.kind, self.p, self.c, cells, start, nx, ny, dim, reach,
                    self._df, self._sigma / h ** (dim + 1), inv_h, h, r2max,
                    self.viscosity.alpha, self.viscosity.beta, dhc0, hyd, self.eos.rho0, self.gravity,
                    not isinstance(self.density, Summation),
                    self.acc, self.drho, self.mu_max)
        return self.acc, self.drho

    def time_step_limits(self) -> tuple[float, float]:
        """(dt_cv, dt_f) of Monaghan & Kos (1999) from the last rates:
        dt_cv = min_i h / (c0 + max_j |mu_ij|), dt_f = min_i sqrt(h / |a_i|)."""
        h = self.h
        dt_cv = h / (self.eos.c0 + float(self.mu_max.max(initial=0.0)))
        amax = float(np.sqrt((self.acc**2).sum(axis=1)).max(initial=0.0))
        dt_f = np.sqrt(h / amax) if amax > 0 else np.inf
        return dt_cv, dt_f
