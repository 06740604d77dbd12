"""The particle set (particles.py): sorting permutes every field, and assigning a field (also
by `+=`) replaces the field itself, so a later sort moves it too."""
import numpy as np
import pytest

import lisse
from lisse.particles import ParticleSet
from lisse.simulation import Simulation


def test_an_assigned_field_is_still_sorted():
    ps = ParticleSet(2, np.arange(8.0).reshape(4, 2), np.zeros((4, 2)), np.ones(4), np.ones(4), np.zeros(4))
    ps.x += 1.0  # ends in ps.x = (the same array): must not become an attribute beside the field
    order = np.array([3, 2, 1, 0])
    ps.reorder(order)
    assert ps.x is ps.fields["x"]
    assert ps.x[0, :2].tolist() == [7.0, 8.0]
    with pytest.raises(ValueError, match="field 'rho': got shape"):
        ps.rho = np.ones(3)


def test_a_still_tank_with_particle_shifting_stays_still():
    """Shifting moves the particles after each step (physics/shifting.py): a still tank stays at
    rest (largest speed below 1 % of sqrt(g H)), nothing escapes, the floor pressure holds."""
    case = lisse.builtin_case("hydrostatic", dp=1 / 21, t_end=0.5, shifting=2.0)
    res = Simulation(case).run(progress=False)
    ps = res.system.particles
    assert res.summary["n_escaped"] == 0
    assert np.abs(ps.v[ps.kind == 0]).max() < 0.01 * np.sqrt(9.81 * 1.0)
    assert np.mean(res.probes["bottom"][-10:]) == pytest.approx(9810.0, rel=0.02)
