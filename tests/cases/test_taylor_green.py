"""The Taylor-Green vortex at Re = 100 (transport-velocity scheme) against exp(-8 pi^2 t / Re).

CI runs 50 x 50 particles (the built-in case has 100 x 100; `lisse validate taylor-green`), where
the decay rate of the largest speed is held to 3 % (the full-resolution target is 2 %; measured
1.5 % at 50 x 50, 0.5 % at 100 x 100: docs/results.md).
"""
import numpy as np
import pytest

import lisse
from lisse.validate.reference import load_reference

RATE = -8 * np.pi**2 / 100


@pytest.fixture(scope="module")
def run():
    return lisse.Simulation(lisse.builtin_case("taylor-green", dp=0.02)).run(None)


def _rate(t, y):
    sel = (t > 0) & (t <= 1.0 + 1e-9)
    return np.polyfit(t[sel], np.log(y[sel]), 1)[0]


def test_reference_decay_is_the_analytic_one():
    ref = load_reference("taylor_green_2d_Re100_analytic_decay.csv")
    assert np.allclose(ref["u_max"], np.exp(RATE * ref["t"]), rtol=1e-8)


def test_largest_speed_decays_at_the_viscous_rate(run):
    rate = _rate(run.probes["t"], run.probes["u_max"])
    assert abs(rate / RATE - 1) <= 0.03, rate


def test_kinetic_energy_decays_at_twice_the_rate(run):
    rate = _rate(run.probes["t"], run.probes["e_kin"]) / 2
    assert abs(rate / RATE - 1) <= 0.03, rate


def test_no_particle_leaves_and_mass_is_exact(run):
    s = run.summary
    assert s["n_escaped"] == 0 and s["mass_error"] == 0.0
