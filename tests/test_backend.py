"""The CPU backend and the integrators' wall-density floor: the health check and the good-state
copy behave as the run expects, and dynamic walls never drop below rho0 whichever integrator
updates them (the floor is applied in the integrators' own pass)."""
import numpy as np
import pytest

import lisse
from lisse.simulation import Simulation


@pytest.mark.parametrize("integrator", ["leapfrog", "symplectic", "verlet"])
def test_dynamic_walls_stay_at_or_above_rho0(integrator):
    sim = Simulation(lisse.builtin_case("dam-break", dp=0.05, t_end=1.0, integrator=integrator))
    s = sim.system
    assert s.wall_rho_floor == sim.case.rho0
    t = 0.0
    lowest = np.inf
    for _ in range(60):
        s.begin_step()
        t += sim.scheme.step(s, t, 1.0 - t)
        lowest = min(lowest, s.particles.rho[s.particles.kind != 0].min())
    assert lowest >= sim.case.rho0


def test_no_floor_without_dynamic_walls():
    sim = Simulation(lisse.builtin_case("dam-break", dp=0.05, t_end=1.0, boundary="ghost"))
    assert sim.system.wall_rho_floor == -np.inf


def test_health_check_flags_and_good_state_reuses_its_buffers():
    sim = Simulation(lisse.builtin_case("hydrostatic", dp=0.1, t_end=0.1))
    b, ps = sim.system.backend, sim.system.particles
    bounds = sim.system.density_bounds()
    assert b.health(ps, bounds) is None
    good = b.save_good(ps.fields)
    first = {k: a for k, a in good.items()}
    ps.rho[0] = np.nan
    report = b.health(ps, bounds)
    assert report["n_bad"] == 1 and report["cause"] == "non-finite density"
    again = b.save_good(ps.fields)
    assert all(again[k] is first[k] for k in first) and np.isnan(again["rho"][0])
    assert b.count_outside(ps, *sim.system.domain) == 0
