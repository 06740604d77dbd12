"""A run gives the same bits whether its compiled loops were just compiled or loaded from Numba's
cache: the condition for a run resumed in a new process to match an uninterrupted one.
Summation density found it broken (its rows function with fastmath: 1.4e-9 m apart)."""
import json
import os
import subprocess
import sys

import pytest

RUN = """
import json, sys, numpy as np, lisse
from lisse.simulation import Simulation
case = lisse.builtin_case("hydrostatic", t_end=0.02, dp=0.05, density="summation")
sim = Simulation(case, threads=2)
sim.run(progress=False)
ps = sim.system.particles
o = ps.by_id()
print(json.dumps({"x": ps.x[o].tolist(), "v": ps.v[o].tolist(), "rho": ps.rho[o].tolist()}))
"""


@pytest.mark.slow
def test_fresh_compile_and_cache_give_the_same_bits(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    runs = [json.loads(subprocess.run([sys.executable, "-c", RUN], env=env, capture_output=True, text=True,
                                      check=True).stdout.splitlines()[-1]) for _ in range(2)]
    assert runs[0] == runs[1]
