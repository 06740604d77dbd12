"""Start-up Poiseuille and Couette flow (Morris et al. 1997) against their series solutions.

CI runs L / 20 (dp = 5e-5 m) and, for Poiseuille, the built-in L / 40; the profiles are compared
at every output frame (every 0.0225 s), each with the series at the frame's own time.
"""
import pytest

import lisse
from lisse.validate.channel_flow import couette, poiseuille, profile_error

EXACT = {"poiseuille": (poiseuille, dict(F=1e-4, nu=1e-6, L=1e-3)),
         "couette": (couette, dict(U=1.25e-5, nu=1e-6, L=1e-3))}


def _errors(name, tmp_path, **overrides):
    lisse.Simulation(lisse.builtin_case(name, **overrides)).run(tmp_path / name)
    run = lisse.load_run(tmp_path / name)
    exact, params = EXACT[name]
    out = []
    for k, t in enumerate(run.times):
        f = run.frame(k)
        fluid = f["kind"] == 0
        out.append((t, profile_error(f["x"][fluid, 1], f["v"][fluid, 0], t, exact, **params)))
    return run, out


@pytest.mark.parametrize("name", ["poiseuille", "couette"])
def test_profiles_follow_the_series(name, tmp_path):
    run, errors = _errors(name, tmp_path, dp=5e-5)
    assert run.summary["n_escaped"] == 0
    start_up = [e for t, e in errors if 0 < t < 0.5]
    assert max(start_up) <= 0.02, errors  # start-up profiles within 2 % of the peak speed
    assert errors[-1][1] <= 0.01, errors  # steady state (t = 0.9 s) within 1 %


def test_poiseuille_error_falls_with_resolution(tmp_path):
    _, coarse = _errors("poiseuille", tmp_path / "coarse", dp=5e-5)
    _, fine = _errors("poiseuille", tmp_path / "fine")
    assert fine[-1][1] < coarse[-1][1], (coarse[-1], fine[-1])
    assert fine[-1][1] <= 0.005, fine[-1]
