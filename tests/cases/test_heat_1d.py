"""Heat conduction between two halves of a bar (heat-1d) against the erf solution, and the
conduction term's conservation of heat."""
import numpy as np
import pytest

import lisse
from lisse.validate.heat import two_halves
from lisse.validate.reference import load_reference

D = 1e-4


def _errors(tmp_path, **overrides):
    lisse.Simulation(lisse.builtin_case("heat-1d", **overrides)).run(tmp_path)
    run = lisse.load_run(tmp_path)
    out = {}
    for k, t in enumerate(run.times):
        if t > 0:
            f = run.frame(k)
            fluid = f["kind"] == 0
            out[round(t, 6)] = float(np.abs(f["T"][fluid] - two_halves(f["x"][fluid, 0], t, D)).max())
    return run, out


def test_erf_solution_matches_the_shipped_reference():
    ref = load_reference("heat_conduction_1d_two_halves_analytic_LAMMPS_setup.csv")
    for t in (1, 2, 4):
        assert np.abs(two_halves(ref["x_m"], t, D) - ref[f"e_t{t}"]).max() < 1e-8


def test_temperature_within_one_percent_of_the_jump_at_4_s(tmp_path):
    run, err = _errors(tmp_path)
    assert err[4.0] <= 0.01, err
    assert np.abs(run.frame(-1)["v"]).max() == 0.0  # the bar stays at rest


def test_error_falls_with_resolution(tmp_path):
    _, coarse = _errors(tmp_path / "coarse")
    _, fine = _errors(tmp_path / "fine", dp=0.005, c0=0.06)
    assert fine[4.0] < 0.7 * coarse[4.0], (coarse, fine)


def test_conduction_conserves_heat_between_insulated_ends():
    case = lisse.builtin_case("heat-1d", walls=(), t_end=20.0)
    sim = lisse.Simulation(case)
    ps = sim.system.particles
    q0 = np.sum(ps.mass * ps.T)
    sim.run(None)
    ps = sim.system.particles
    assert np.sum(ps.mass * ps.T) == pytest.approx(q0, rel=1e-12)
    assert ps.T.min() >= 1.0 - 1e-12 and ps.T.max() <= 2.0 + 1e-12  # no new extremes (maximum principle)
