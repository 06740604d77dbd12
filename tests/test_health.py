"""The blow-up checks: a sound state passes; each kind of fault is found, counted and named."""
import numpy as np

import lisse
from lisse import health
from lisse.simulation import Simulation


def test_sound_state_passes_and_each_fault_is_found():
    sim = Simulation(lisse.builtin_case("dam-break", dp=0.1, t_end=0.01), threads=1)
    ps = sim.system.particles
    rho0 = sim.case.rho0
    assert health.check(ps, rho0) is None
    fluid = np.nonzero(ps.kind == 0)[0]
    wall = np.nonzero(ps.kind != 0)[0]
    faults = [("x", (fluid[3], 1), np.nan, "non-finite position"),
              ("v", (fluid[5], 0), np.inf, "non-finite velocity"),
              ("rho", wall[2], np.nan, "non-finite density"),
              ("rho", fluid[7], 2.5 * rho0, "fluid density outside")]
    for name, where, value, cause in faults:
        a = ps.fields[name]
        keep = a[where]
        a[where] = value
        report = health.check(ps, rho0)
        a[where] = keep
        assert report is not None and report["n_bad"] == 1 and report["cause"].startswith(cause)
        assert report["particles"][0]["id"] == int(ps.id[where[0] if isinstance(where, tuple) else where])
    ps.rho[wall[0]] = 2.5 * rho0  # a wall particle's density is not bounded (only finite)
    assert health.check(ps, rho0) is None
    ps.rho[fluid[:4]] = 0.4 * rho0  # several at once: all counted
    assert health.check(ps, rho0)["n_bad"] == 4
