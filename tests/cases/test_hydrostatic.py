"""The still-water tank at reduced resolution (CI): floor pressure and stillness.

Full resolution (41 x 41, 10 s) runs with `lisse run hydrostatic`; see docs/results.md.
"""
import math

import numpy as np
import pytest

import lisse

RHO0, G, H = 1000.0, 9.81, 1.0


@pytest.fixture(scope="module")
def run():
    return lisse.run("hydrostatic", dp=1 / 21, t_end=4.0, probe_every=0.01)


def test_floor_pressure_within_one_percent(run):
    t, p = run.probes["t"], run.probes["bottom"]
    mean = p[t >= 3.0].mean()
    assert abs(mean - RHO0 * G * H) < 0.01 * RHO0 * G * H, mean


def test_water_stays_still(run):
    ps = run.system.particles
    fluid = ps.kind == 0
    vmax = np.sqrt((ps.v[fluid] ** 2).sum(axis=1)).max()
    assert vmax < 0.01 * math.sqrt(G * H), vmax


def test_nothing_escapes_and_mass_is_exact(run):
    s = run.summary
    assert s["n_escaped"] == 0 and s["n_wall_crossings"] == 0
    assert s["n_fluid_final"] == s["n_fluid"] == 21 * 21
    assert s["mass_error"] == 0.0
