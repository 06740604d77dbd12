"""The implicit incompressible scheme (schemes/iisph.py, registered as experimental, on dfsph's
building blocks): its diagonal the inverse of the DFSPH factor, one projected Jacobi solve to
its tolerance with the error it reports, still water in balance, a coarse dam break against
Martin & Moyce, and the options it refuses (its exact resume: test_dfsph.py)."""
import numpy as np
import pytest

import lisse
from lisse.case import CaseError
from lisse.schemes import SCHEMES
from lisse.schemes.iisph import IISPH
from lisse.validate.reference import dam_break_front_error


def _prepared(**kw):
    sim = lisse.Simulation(lisse.builtin_case("hydrostatic", scheme="iisph", **kw))
    assert isinstance(sim.scheme, IISPH) and SCHEMES["iisph"] is IISPH
    sim.scheme._prepare(sim.system)
    return sim


def _A(sim, dt):
    """A k = -dt^2 D(a^p(k)) on the unknowns, straight from the rows (schemes/solver_rows.py)."""
    sc, ps = sim.scheme, sim.system.particles
    free = sc.free

    def A(k):
        a = sc.rows.pressure_acceleration(ps.x, ps.kind, np.where(free, k, 0.0), sc._dtag, np.zeros((ps.n, 3)))
        return np.where(free, -dt * dt * sc.rows.density_rate(ps.x, a, np.ones(ps.n, dtype=np.bool_), sc._dtag,
                                                               np.zeros(ps.n)), 0.0)
    return A


def test_the_jacobi_diagonal_is_the_inverse_of_the_dfsph_factor():
    """IISPH's a_ii (Ihmsen et al. 2014 eq. 11) is dt^2 / alpha_i: A's diagonal, in the bulk,
    on the floor and in a corner, with the mirrored walls."""
    sim = _prepared(dp=0.05)
    sc, ps = sim.scheme, sim.system.particles
    dt = 0.01
    A = _A(sim, dt)
    x, y = ps.x[:, 0], ps.x[:, 1]
    fluid = ps.kind == 0
    for where in ((np.abs(x - 0.5) < 0.03) & (np.abs(y - 0.5) < 0.03), (np.abs(x - 0.5) < 0.03) & (y < 0.03),
                  (x < 0.03) & (y < 0.03)):
        i = int(np.flatnonzero(fluid & where)[0])
        e = np.zeros(ps.n)
        e[i] = 1.0
        assert A(e)[i] == pytest.approx(dt * dt / sc.alpha[i], rel=1e-10)


def test_one_solve_reaches_its_tolerance_with_non_negative_pressure():
    """The density solve on a column at rest that gravity has kicked for one step, from zero
    pressure: non-negative stiffnesses, and the error it reports (the mean residual, counted at
    zero pressure only where compressed) is the one recomputed from the rows, within the
    tolerance; the velocities it leaves compress nowhere by more than 10 x the tolerance."""
    sim = _prepared(dp=0.05)
    sc, sy, ps = sim.scheme, sim.system, sim.system.particles
    sc.max_iterations = 5000
    fluid = ps.kind == 0
    dt = 0.01
    ps.kappa[:] = 0.0
    ps.v[fluid, 1] -= 9.81 * dt
    b = np.where(sc.free, sc.rho_hat + dt * sc.rows.density_rate(ps.x, ps.v, sc.free, sc._dtag, np.zeros(ps.n)) - 1.0,
                 0.0)
    b = np.where(sc.full | ~sc.free, b, np.maximum(b, 0.0))
    it, err, converged = sc._solve(sy, dt, False)
    assert converged and 0 < it < 5000 and err <= sc.density_error
    k = ps.kappa
    assert k.min() >= 0.0 and k[sc.free].max() > 0.0
    r = b - _A(sim, dt)(k)
    counted = (k > 0) | (r > 0)
    assert np.abs(r[counted]).sum() / fluid.sum() == pytest.approx(err, rel=1e-8)
    predicted = sc.rho_hat + dt * sc.rows.density_rate(ps.x, ps.v, sc.free, sc._dtag, np.zeros(ps.n)) - 1.0
    assert predicted[sc.free].max() < 10 * sc.density_error


def test_still_water_stays_in_balance(tmp_path):
    """The hydrostatic tank at dp = 0.05 m (400 fluid particles), 3 s: the floor gauge within
    0.5 % of rho0 g H over [2, 3] s and its standard deviation there below 2 %, the water's RMS
    speed below 1 % of sqrt(g H) (without a divergence solve a few particles below the surface
    near the walls keep up to about 3.5 % of it: measured 0.11 m/s), every solve converged, and
    at least 20 x fewer steps than WCSPH's acoustic step would take."""
    case = lisse.builtin_case("hydrostatic", scheme="iisph", dp=0.05, t_end=3.0, frames=1)
    res = lisse.Simulation(case).run(tmp_path / "run")
    run = lisse.load_run(tmp_path / "run")
    t, p = run.probes["t"], run.probes["bottom"]
    late = t >= 2.0
    rgh = case.rho0 * 9.81 * 1.0
    assert abs(p[late].mean() / rgh - 1) < 0.005
    assert p[late].std() / rgh < 0.02
    ps = res.system.particles
    speed2 = (ps.v[ps.kind == 0] ** 2).sum(axis=1)
    assert np.sqrt(speed2.mean()) < 0.01 * np.sqrt(9.81 * 1.0)
    s = res.summary
    assert s["density_unconverged_steps"] == 0 and "divergence_iterations_mean" not in s
    assert s["n_escaped"] == 0 and s["n_wall_crossings"] == 0
    acoustic = case.t_end / (case.cfl * case.h / lisse.builtin_case("hydrostatic", dp=0.05).sound_speed)
    assert s["steps"] < acoustic / 20
    assert np.all(res.system.particles.kappa_v == 0.0)  # one solve a step


def test_a_coarse_dam_break_follows_martin_and_moyce(tmp_path):
    """dp = 0.05 m, 1 s: the surge front within 12 % RMS of the experiment, nothing escapes or
    crosses a wall, mass exact, many fewer steps than the acoustic step would take."""
    case = lisse.builtin_case("dam-break", scheme="iisph", dp=0.05, t_end=1.0, frames=2)
    res = lisse.Simulation(case).run(tmp_path / "run")
    run = lisse.load_run(tmp_path / "run")
    s = res.summary
    assert dam_break_front_error(run.probes["t"], run.probes["front"])["rms_rel"] < 0.12
    assert s["n_escaped"] == 0 and s["n_wall_crossings"] == 0 and s["mass_error"] == 0.0
    assert s["steps"] < case.t_end / (case.cfl * case.h / case.sound_speed) / 10
    assert s["density_unconverged_steps"] == 0


def test_it_refuses_what_it_does_not_do():
    with pytest.raises(CaseError, match="divergence_error: got 0.002; allowed: the default .* an option of dfsph"):
        lisse.builtin_case("dam-break", scheme="iisph", divergence_error=2e-3)
    with pytest.raises(CaseError, match=r"bodies: got '1 \[\[body\]\] tables'; allowed: none with scheme = 'iisph'"):
        lisse.builtin_case("floating-box", scheme="iisph")
    with pytest.raises(CaseError, match="boundary: got 'ghost'; allowed: dynamic with scheme = 'iisph'"):
        lisse.builtin_case("dam-break", scheme="iisph", boundary="ghost")
    case = lisse.builtin_case("hydrostatic", scheme="iisph", dp=0.1, density_error=2e-4, max_iterations=300)
    sc = lisse.Simulation(case).scheme
    assert (sc.density_error, sc.max_iterations, sc.solver.relaxation) == (2e-4, 300, 0.5)
