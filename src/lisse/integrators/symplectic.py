"""Symplectic position-Verlet time stepping (Leimkuhler, Reich & Skeel 1996, as used by
DualSPHysics; Dominguez et al. 2022, eqs. 20-22). Two rate evaluations per step.

Predictor (half step):  x' = x + dt/2 v,  v' = v + dt/2 a(x, v, rho),  rho' = rho + dt/2 D.
Corrector with the rates at the half step (a', D'):
  v^{n+1} = v + dt a',
  rho^{n+1} = rho (2 - eps) / (2 + eps),  eps = -(D' / rho') dt,
  x^{n+1} = x + dt (v^{n+1} + v) / 2.
A wall particle's density is kept at or above the system's `wall_rho_floor` in the same pass
(dynamic walls). The integrator knows no physics: it asks the system for rates and constraints.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange


@njit(cache=True, parallel=True)
def _predict(x, v, rho, acc, drho, half, x0, v0, rho0, kind, summed, floor):
    for i in prange(x.shape[0]):
        for d in range(3):
            x0[i, d] = x[i, d]
            v0[i, d] = v[i, d]
            x[i, d] += half * v[i, d]
            v[i, d] += half * acc[i, d]
        rho0[i] = rho[i]
        if not (summed and kind[i] == 0):  # fluid density by summation is recomputed, not integrated
            rho[i] += half * drho[i]
            if kind[i] != 0 and rho[i] < floor:
                rho[i] = floor


@njit(cache=True, parallel=True)
def _correct(x, v, rho, acc, drho, dt, x0, v0, rho0, kind, summed, floor):
    for i in prange(x.shape[0]):
        if not (summed and kind[i] == 0):
            eps = -drho[i] / rho[i] * dt
            rho[i] = rho0[i] * (2.0 - eps) / (2.0 + eps)
            if kind[i] != 0 and rho[i] < floor:
                rho[i] = floor
        for d in range(3):
            vn = v0[i, d] + dt * acc[i, d]
            x[i, d] = x0[i, d] + 0.5 * dt * (vn + v0[i, d])
            v[i, d] = vn


class Symplectic:
    name = "symplectic"
    moves_bodies = False  # rigid bodies (bodies/) step with the leapfrog only
    evaluations_per_step = 2

    def __init__(self, timestep):
        self.timestep = timestep

    def setup(self, system) -> None:
        ps = system.particles
        for name, like in (("x_n", ps.x), ("v_n", ps.v), ("rho_n", ps.rho)):
            if name not in ps.fields:
                ps.add_field(name, np.zeros_like(like))
        for f in system.scalars:  # temperature, internal energy: midpoint rule
            if f + "_n" not in ps.fields:
                ps.add_field(f + "_n", np.zeros_like(ps.rho))

    def state(self) -> dict:
        return {}

    def set_state(self, state: dict) -> None:
        pass

    def step(self, system, t: float, dt_max: float) -> float:
        """Advance the system by one step no longer than dt_max; return the step taken."""
        acc, drho = system.rates(t)
        dt = min(self.timestep(*system.time_step_limits()), dt_max)
        ps = system.particles
        _predict(ps.x, ps.v, ps.rho, acc, drho, 0.5 * dt, ps.x_n, ps.v_n, ps.rho_n, ps.kind, system.summed_density,
                 system.wall_rho_floor)
        for f, rate in system.scalar_rates.items():
            ps.fields[f + "_n"][:] = ps.fields[f]
            ps.fields[f][:] += 0.5 * dt * rate
        system.constrain(t + 0.5 * dt)
        acc, drho = system.rates(t + 0.5 * dt)
        ps = system.particles
        _correct(ps.x, ps.v, ps.rho, acc, drho, dt, ps.x_n, ps.v_n, ps.rho_n, ps.kind, system.summed_density,
                 system.wall_rho_floor)
        for f, rate in system.scalar_rates.items():
            ps.fields[f][:] = ps.fields[f + "_n"] + dt * rate
        system.constrain(t + dt)
        return dt
