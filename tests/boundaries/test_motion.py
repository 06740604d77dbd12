"""Prescribed wall motion: walls follow their path exactly, in case files and in runs."""
import math

import numpy as np
import pytest

import lisse
from lisse.boundaries.motion import Rotation, Sinusoid, Table
from lisse.case import CaseError, case_from_dict


def _tank_case(motion, t_end=0.05):
    return lisse.Case(name="moving", dim=2, dp=0.05, t_end=t_end,
                      fluids=(lisse.FluidBlock(lisse.geometry.Box((0, 0), (0.5, 0.3))),),
                      walls=(lisse.Wall(lisse.geometry.Tank((0, 0), (0.5, 0.6)), motion=motion),))


@pytest.mark.parametrize("motion", [
    Sinusoid((0.02, 0.01), period=0.1, phase=90.0),
    Table(times=(0.0, 0.02, 0.04, 1.0), positions=((1.0, 0.0), (1.01, 0.0), (1.01, 0.005), (1.01, 0.005))),
    Rotation(centre=(0.25, 0.0), amplitude=3.0, period=0.08),
])
def test_walls_follow_their_path_exactly(motion):
    sim = lisse.Simulation(_tank_case(motion))
    X = sim.system.particles
    walls0 = {int(i): x.copy() for i, x, k in zip(X.id, X.x, X.kind) if k == 1}
    res = sim.run(None)
    ps = res.system.particles
    t = res.summary["t_end"]
    w = ps.kind == 1
    x0 = np.array([walls0[int(i)] for i in ps.id[w]])
    assert np.allclose(ps.x[w], motion.position(x0, t), rtol=0, atol=1e-12)
    assert np.allclose(ps.v[w], motion.velocity(x0, t), rtol=0, atol=1e-12)
    assert np.allclose(motion.to_body(ps.x[w], t), x0, atol=1e-12)
    assert res.summary["n_escaped"] == 0 and res.summary["n_wall_crossings"] == 0


def test_motions_start_at_rest_where_the_body_is():
    X = np.array([[1.0, 2.0, 0.0]])
    s = Sinusoid((0.1, 0.0), 2.0, phase=90.0)
    assert np.allclose(s.position(X, 0.0), X) and np.allclose(s.velocity(X, 0.0), 0.0)
    assert np.allclose(s.position(X, 1.0), X + [[-0.2, 0, 0]])  # x = A (cos(w t) - 1), half a period
    r = Rotation((0.0, 0.0), 90.0, 4.0)  # theta = (pi/2) sin(pi t / 2): a quarter turn at t = 1
    assert np.allclose(r.position(X, 1.0), [[-2.0, 1.0, 0.0]])
    v = r.velocity(X, 0.0)  # omega = (pi / 2) (pi / 2) at t = 0
    assert np.allclose(v, [[-2.0 * math.pi**2 / 4, 1.0 * math.pi**2 / 4, 0.0]])


def test_motion_in_a_case_file_and_its_errors():
    base = {"dim": 2, "dp": 0.05, "t_end": 0.1, "fluid": [{"box": {"lo": [0, 0], "hi": [0.5, 0.3]}}]}
    good = dict(base, wall=[{"tank": {"lo": [0, 0], "hi": [0.5, 0.6]},
                             "motion": {"kind": "sinusoid", "amplitude": [0.01, 0.0], "period": 1.0}}])
    assert case_from_dict(good).walls[0].motion == Sinusoid((0.01, 0.0), 1.0)
    for motion, word in (({"kind": "spin"}, "kind"), ({"kind": "sinusoid", "amplitude": [0.01, 0.0]}, "period"),
                         ({"kind": "sinusoid", "amplitude": [0.01, 0.0], "period": -1.0}, "period"),
                         ({"kind": "table", "times": [0.0, 0.0], "positions": [[0, 0], [1, 0]]}, "times")):
        bad = dict(base, wall=[{"tank": {"lo": [0, 0], "hi": [0.5, 0.6]}, "motion": motion}])
        with pytest.raises(CaseError, match=word):
            case_from_dict(bad)


def test_sloshing_gauge_moves_with_the_tank():
    res = lisse.Simulation(lisse.builtin_case("sloshing", dp=0.05, t_end=0.7, frames=2)).run(None)
    s = res.system
    assert res.summary["n_escaped"] == 0
    eta = res.probes["eta"]
    assert abs(eta[0]) < 0.5 * 0.05  # still water at the start (within half a spacing)
    # the gauge sits 0.05 m from the left wall wherever the tank is
    x_gauge = s.from_wall_frame(0, np.array([[0.05, 0.0, 0.0]]))[0, 0]
    ps = s.particles
    wall_x = ps.x[(ps.kind == 1) & (ps.body_x[:, 0] < 0) & (ps.body_x[:, 1] > 0.1), 0].max()  # first wall layer
    assert x_gauge - (wall_x + 0.5 * 0.05) == pytest.approx(0.05, abs=1e-9)
