"""The CPU backend: its element-wise passes give the same state on one thread (small sets) as
in the parallel loop, and its health check and good-state copy behave as the run expects."""
import numpy as np

import lisse
from lisse import row_ranges
from lisse.simulation import Simulation


def _advance(serial_below, monkeypatch, steps=40):
    monkeypatch.setattr(row_ranges, "SERIAL_BELOW", serial_below)  # the schemes' element-wise passes too
    sim = Simulation(lisse.builtin_case("dam-break", dp=0.05, t_end=1.0))
    assert sim.system.backend.serial_below is None  # the backend follows row_ranges.SERIAL_BELOW
    s = sim.system
    t = 0.0
    for _ in range(steps):
        s.begin_step()
        t += sim.scheme.step(s, t, 1.0 - t)
    o = np.argsort(s.particles.id)
    return s.particles.x[o], s.particles.rho[o]


def test_serial_and_parallel_passes_give_the_same_state(monkeypatch):
    x1, r1 = _advance(10**9, monkeypatch)  # every element-wise pass on the calling thread
    x2, r2 = _advance(0, monkeypatch)  # every pass in its parallel loop
    assert np.array_equal(x1, x2) and np.array_equal(r1, r2)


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
