"""Each built-in case runs from its TOML file and from the equivalent Python script in
docs/examples, with the same Case and the same results."""
import runpy
from pathlib import Path

import numpy as np
import pytest

import lisse
from lisse.simulation import Simulation

EXAMPLES = Path(__file__).parents[2] / "docs" / "examples"


@pytest.mark.parametrize("name", list(lisse.BUILTIN))
def test_python_example_builds_the_builtin_case(name):
    script = EXAMPLES / (name.replace("-", "_") + ".py")
    case = runpy.run_path(str(script))["case"]
    assert case == lisse.builtin_case(name)


def test_same_results_from_toml_and_python():
    script = EXAMPLES / "dam_break.py"
    py = runpy.run_path(str(script))["case"].with_overrides(dp=0.1, t_end=0.05)
    toml = lisse.builtin_case("dam-break", dp=0.1, t_end=0.05)
    a = Simulation(py).run(progress=False)
    b = Simulation(toml).run(progress=False)
    assert a.summary["steps"] == b.summary["steps"]
    for k in ("front", "height_left"):
        assert np.array_equal(a.probes[k], b.probes[k])
    pa, pb = a.system.particles, b.system.particles
    assert np.array_equal(pa.x[pa.by_id()], pb.x[pb.by_id()])


def test_tutorial_case_toml_equals_python():
    toml = lisse.load_case(EXAMPLES / "dam_break_obstacle.toml")
    py = runpy.run_path(str(EXAMPLES / "dam_break_obstacle.py"))["case"]
    assert toml == py
    from lisse.check import preflight

    sim = Simulation(toml.with_overrides(dp=0.04, t_end=0.02))
    assert preflight(sim.system, time_it=False).ok
    res = sim.run(progress=False)
    assert res.summary["n_escaped"] == 0 and np.all(np.isfinite(res.probes["p_front"]))
