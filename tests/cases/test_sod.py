"""The Sod shock tube (gas scheme) against the exact Riemann solution at t = 0.2.

CI runs the built-in resolution (about 400 particles on [-0.5, 0.5]) and half of it; the
report's convergence study adds 800 (`lisse validate sod`).
"""
import numpy as np
import pytest

import lisse
from lisse.validate.shock_tube import shock_tube_errors


def _run(dp):
    res = lisse.Simulation(lisse.builtin_case("sod", dp=dp)).run(None)
    s = res.system
    ps = s.particles
    s.scheme.update_pressure(ps)
    f = ps.kind == 0
    return res, shock_tube_errors(ps.x[f, 0], ps.rho[f], ps.v[f, 0], s.scheme.p[f], ps.e[f], res.summary["t_end"])


@pytest.fixture(scope="module")
def runs():
    return {dp: _run(dp) for dp in (0.0028, 0.0014)}


def test_density_error_at_400_particles(runs):
    err = runs[0.0014][1]
    assert 380 <= err["n"] <= 420
    assert err["rho"] <= 0.015, err


def test_every_error_falls_with_resolution(runs):
    coarse, fine = runs[0.0028][1], runs[0.0014][1]
    for name in ("rho", "u", "p", "e"):
        assert fine[name] < coarse[name], (name, coarse, fine)


def test_total_energy_and_momentum_are_conserved(runs):
    res = runs[0.0014][0]
    ps = res.system.particles
    m = ps.mass
    energy = np.sum(m * (ps.e + 0.5 * ps.v[:, 0] ** 2))
    start = lisse.Simulation(res.system.case).system.particles  # the initial state, at rest
    e0 = np.sum(start.mass * start.e)
    assert abs(energy - e0) < 1e-3 * e0, (energy, e0)
    assert abs(np.sum(m * ps.v[:, 0])) < 1e-9 * np.sum(m * np.abs(ps.v[:, 0]))
