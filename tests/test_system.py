"""The system between steps: particles taken out of the domain, and how each one left."""
import csv

import numpy as np
import pytest

import lisse
from lisse.case import FluidBlock, Wall
from lisse.errors import Interrupted
from lisse.geometry import Box, Tank
from lisse.io.checkpoint import read_checkpoint


def _case(**kw):
    base = dict(name="jet", dim=2, dp=0.05, t_end=0.05, gravity=(0.0, -9.81), frames=1,
                fluids=(FluidBlock(Box((0.3, 0.1), (0.7, 0.3)), velocity=(0.0, 40.0), hydrostatic=False),),
                walls=(Wall(Tank((0.0, 0.0), (1.0, 0.5))),))
    base.update(kw)
    return lisse.Case(**base)


def test_a_splash_over_the_top_is_told_from_a_leak(tmp_path):
    """A block shot upwards at 40 m/s leaves through the raised top of the domain within 0.05 s:
    every escape is listed in escaped.csv with its time, position and velocity, as over the top."""
    res = lisse.Simulation(_case()).run(tmp_path / "jet")
    with open(tmp_path / "jet" / "escaped.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    n_block = 8 * 4  # 0.4 x 0.2 m at dp = 0.05
    assert res.summary["n_escaped"] == len(rows) == n_block  # the top (1.5 m) is reached at about 0.03 s
    assert res.summary["escaped_how"] == {"over the top": len(rows)}
    top = res.system.domain[1][1]
    for r in rows:
        assert r["side"] == "y+" and r["how"] == "over the top"
        assert float(r["y"]) > top and float(r["vy"]) > 30.0  # left upwards, above the domain
        assert 0.0 < float(r["t"]) <= 0.05
    assert sorted(int(r["id"]) for r in rows) == sorted(res.system.escaped_ids)


def test_escape_rows_name_the_face_and_how(tmp_path):
    """Below the tank's rim a side face of the domain is a wall (a particle there leaked); above
    the rim, or through the top, it splashed over; a case with its own domain box has open faces."""
    sim = lisse.Simulation(_case(t_end=1e-4))
    s = sim.system
    lo, hi = s.domain
    s.t_now = 0.5
    s.escapes = [[1, 0.5, lo[0] - 0.01, 0.2, -1.0, 0.0],   # left side, below the rim: a leak
                 [2, 0.5, hi[0] + 0.01, 0.8, 1.0, 0.0],    # right side, above the rim: over the wall
                 [3, 0.5, 0.5, hi[1] + 0.01, 0.0, 5.0],    # top
                 [4, 0.5, 0.5, lo[1] - 0.01, 0.0, -1.0]]   # floor: a leak
    rows = s.escape_rows()
    assert [(r[0], r[4], r[5]) for r in rows] == [(1, "x-", "through a wall"), (2, "x+", "over the top"),
                                                  (3, "y+", "over the top"), (4, "y-", "through a wall")]
    s.crossed_ids = {3}  # noted inside a wall before it left: a leak whatever the face
    assert s.escape_rows()[2][5] == "through a wall"
    open_case = _case(t_end=1e-4, domain=Box((-1.0, -1.0), (2.0, 2.0)))
    s2 = lisse.Simulation(open_case).system
    s2.escapes = [[1, 0.1, -1.01, 0.2, -1.0, 0.0]]
    assert s2.escape_rows()[0][4:] == ("x-", "out of the domain")


def test_escapes_survive_a_resume(tmp_path, interrupt_at):
    """The escape records are part of the checkpoint: a run stopped after some particles left and
    resumed lists the same escapes as one that ran through."""
    fast = FluidBlock(Box((0.1, 0.1), (0.4, 0.3)), velocity=(0.0, 40.0), hydrostatic=False)  # out at 0.03 s
    slow = FluidBlock(Box((0.6, 0.1), (0.9, 0.3)), velocity=(0.0, 20.0), hydrostatic=False)  # at 0.065 s
    case = _case(t_end=0.08, fluids=(fast, slow))
    full = lisse.Simulation(case).run(tmp_path / "full")
    assert full.summary["n_escaped"] == 2 * 6 * 4
    with pytest.raises(Interrupted):
        lisse.Simulation(case).run(tmp_path / "part", callbacks=[interrupt_at(0.045)])
    assert 0 < read_checkpoint(tmp_path / "part" / "checkpoint.h5")[1]["n_escaped"] < full.summary["n_escaped"]
    resumed = lisse.Simulation(case).run(tmp_path / "part", resume=True)
    a = (tmp_path / "full" / "escaped.csv").read_text()
    b = (tmp_path / "part" / "escaped.csv").read_text()
    assert a == b and resumed.summary["n_escaped"] == full.summary["n_escaped"]
    assert np.array_equal(np.sort(resumed.system.escaped_ids), np.sort(full.system.escaped_ids))
