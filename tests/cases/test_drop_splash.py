"""The drop splash at reduced resolution (CI): mass exact, nothing escapes, a crown rises and
falls back. Full resolution (dp = 0.005 m) runs with `lisse run drop-splash`."""
import numpy as np
import pytest

import lisse


@pytest.fixture(scope="module")
def run():
    return lisse.run("drop-splash", dp=0.01, t_end=0.4, probe_every=0.01)


def test_mass_exact_and_nothing_escapes(run):
    s = run.summary
    assert s["mass_error"] == 0.0
    assert s["n_escaped"] == 0 and s["n_wall_crossings"] == 0
    assert s["n_fluid_final"] == s["n_fluid"]


def test_a_crown_rises_after_impact_then_falls_back(run):
    t, top = run.probes["t"], run.probes["top"]
    assert top[0] == pytest.approx(0.5, abs=0.01)  # the drop's top
    impact = np.argmin(np.where(t <= 0.15, top, np.inf))  # the drop has merged with the pool
    peak = impact + np.argmax(top[impact:])
    assert t[peak] > t[impact]
    rise = top[peak] - top[impact]
    fall = top[peak] - top[peak:].min()
    assert rise > 0.04 and fall > 0.04, (rise, fall)  # 4 dp up, 4 dp down
    assert top[impact] < 0.3 + 0.1  # the drop (0.1 m) has gone into the 0.3 m pool
