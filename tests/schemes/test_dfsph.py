"""The incompressible scheme (schemes/dfsph.py, registered as experimental): the step's
neighbour rows against the sums over every pair, rest density of the starting lattice, the pressure force as the adjoint of the density's rate (no work on a
divergence-free flow) and equal and opposite with the walls (momentum), the solve's matrix
symmetric and positive with the wall particles' rows, the density prediction of second order,
one solve to its tolerance on a still column, still water in balance, a coarse dam break
against Martin & Moyce, and an exact resume."""
import math

import numpy as np
import pytest

import lisse
from lisse.schemes import SCHEMES
from lisse.schemes.dfsph import DFSPH, lattice_sum
from lisse.validate.reference import dam_break_front_error


@pytest.fixture
def dfsph():
    assert SCHEMES["dfsph"] is DFSPH  # registered (experimental)
    return DFSPH


def _prepared(name="hydrostatic", wall_unknowns=True, **kw):
    """A Simulation of the case under dfsph with its densities and factors at t = 0."""
    sim = lisse.Simulation(lisse.builtin_case(name, scheme="dfsph", **kw))
    sim.scheme.wall_unknowns = wall_unknowns
    sim.scheme._prepare(sim.system)
    return sim


def _operators(sim):
    """The solve's two passes over the step's neighbour rows (schemes/solver_rows.py)."""
    sc = sim.scheme
    ps = sim.system.particles

    def acc(k):
        return sc.rows.pressure_acceleration(ps.x, ps.kind, k, sc._dtag, np.zeros((ps.n, 3)))

    def rate(v):
        return sc.rows.density_rate(ps.x, v, np.ones(ps.n, dtype=np.bool_), sc._dtag, np.zeros(ps.n))

    return ps, acc, rate


def test_the_neighbour_rows_give_the_operators_summed_over_all_pairs(dfsph):
    """The step's rows against the sums over every pair of particles (a dense matrix of
    distances): a^p_i = -sum_j V_j (k_i + k_j) grad W_ij for fluid i, D_i = sum_j V_j (v_i - v_j)
    . grad W_ij for the unknowns' rows (the fluid and the wall unknowns), for random k and v."""
    sim = _prepared(dp=0.1)
    sc = sim.scheme
    ps, acc, rate = _operators(sim)
    listed = (ps.kind == 0) | sc.free
    rng = np.random.default_rng(4)
    k = np.where(listed, rng.normal(size=ps.n), 0.0)
    v = rng.normal(size=(ps.n, 3))
    v[:, 2] = 0.0
    r = ps.x[:, None, :2] - ps.x[None, :, :2]
    d = np.sqrt((r**2).sum(axis=2))
    near = (d > 0) & (d < sc.radius)
    dw = np.zeros_like(d)
    dw[near] = sc.kernel.dwdr(d[near], sc.h, 2) / d[near]
    g = sc.vol[None, :, None] * dw[:, :, None] * r  # V_j grad_i W_ij
    a_ref = -np.sum((k[:, None] + k[None, :])[:, :, None] * g, axis=1)
    d_ref = np.sum(((v[:, None, :2] - v[None, :, :2]) * g).sum(axis=2), axis=1)
    fluid = ps.kind == 0
    scale = np.abs(a_ref[fluid]).max()
    assert np.abs(acc(k)[fluid, :2] - a_ref[fluid]).max() < 1e-12 * scale
    assert np.abs(acc(k)[~fluid]).max() == 0.0
    assert np.abs(rate(v)[listed] - d_ref[listed]).max() < 1e-12 * np.abs(d_ref[listed]).max()
    # every fluid row is listed, and with the wall unknowns every wall row (the search lists them
    # before the unknowns among them are known)
    assert sc.wall_unknowns and sc.rows.pairs == near.sum()


def test_the_lattice_sum_is_the_summed_density_of_a_bulk_particle():
    k = lisse.kernels.get_kernel("wendland_c2")
    assert lattice_sum(k, 1.5, 1.0, 2) == pytest.approx(1.00514, abs=1e-5)
    assert lattice_sum(k, 0.015, 0.01, 3) == pytest.approx(lattice_sum(k, 1.5, 1.0, 3), rel=1e-12)  # scale-free


def test_the_starting_lattice_is_at_rest_density(dfsph):
    sim = _prepared(dp=0.05)
    sc, ps = sim.scheme, sim.system.particles
    fluid = ps.kind == 0
    full = fluid & (ps.x[:, 1] < 1.0 - sc.radius)  # supports below the free surface: complete (walls included)
    assert np.abs(sc.rho_hat[full] - 1.0).max() < 1e-9
    assert sc.rho_hat[fluid & ~full].min() < 0.8  # the top row lacks its support above


def test_the_pressure_force_does_no_work_on_a_divergence_free_flow(dfsph):
    """sum_i m v_i . a^p_i = -m sum_i kappa_i D_i(v) for any v and kappa, the sum on the right over
    fluid and wall particles (walls at rest): the pressure force is the adjoint of the density's
    rate, the wall particles' stiffnesses included."""
    sim = _prepared(dp=0.05)
    ps, acc, rate = _operators(sim)
    fluid = ps.kind == 0
    rng = np.random.default_rng(1)
    v = np.zeros((ps.n, 3))
    v[fluid, :2] = rng.normal(size=(fluid.sum(), 2))
    k = rng.normal(size=ps.n)
    k = np.where(fluid | sim.scheme.free, k, 0.0)  # the solve's unknowns (every other stiffness is 0)
    m = ps.mass[fluid][0]
    work = float(np.sum(ps.mass[fluid, None] * v[fluid] * acc(k)[fluid]))
    assert work == pytest.approx(-m * float(k @ rate(v)), rel=1e-10)


def test_the_pressure_conserves_momentum_with_the_walls(dfsph):
    """Between fluid particles the pressure force is equal and opposite (m_i V_j = m_j V_i), so
    the fluid's total pressure force is what the walls receive, with the sign turned: the wall
    load the gauges read (DFSPH.wall_forces) balances sum_i m_i a^p_i to rounding, for any
    stiffnesses of the fluid and of the wall unknowns."""
    sim = _prepared(dp=0.05)
    sc, sy = sim.scheme, sim.system
    ps, acc, rate = _operators(sim)
    fluid = ps.kind == 0
    rng = np.random.default_rng(5)
    ps.kappa[:] = np.where(fluid | sc.free, rng.normal(size=ps.n), 0.0)
    ps.kappa_v[:] = np.where(fluid | sc.free, rng.normal(scale=0.1, size=ps.n), 0.0)
    on_fluid = (ps.mass[fluid, None] * acc(ps.kappa + ps.kappa_v)[fluid]).sum(axis=0)
    walls = np.flatnonzero(~fluid)
    load = np.zeros((walls.size, 3))
    sc.wall_forces(ps, sy.cell_list, walls, None, load)
    scale = np.abs(ps.mass[fluid, None] * acc(ps.kappa + ps.kappa_v)[fluid]).sum()
    assert np.abs(on_fluid + load.sum(axis=0)).max() < 1e-12 * scale
    assert np.abs(on_fluid[:2]).max() > 1e-3 * scale  # the walls do take a load: the test can fail


def test_the_solve_matrix_is_symmetric_and_positive(dfsph):
    """A = -D a^p over the unknowns: the fluid particles and the wall particles beside the water
    (the first layer: the tank's floor and sides below the surface, not the deeper layers nor
    the dry wall above)."""
    sim = _prepared(dp=0.05)
    ps, acc, rate = _operators(sim)
    fluid = ps.kind == 0
    free = sim.scheme.free
    walls = free & ~fluid
    first = (np.abs(ps.x[:, 1] + 0.025) < 1e-9) | (np.abs(ps.x[:, 0] + 0.025) < 1e-9) | (np.abs(ps.x[:, 0] - 1.025) < 1e-9)
    assert walls.any() and np.all(first[walls]) and np.all(ps.x[walls, 1] < 1.0)

    def A(k):
        return np.where(free, -rate(acc(np.where(free, k, 0.0))), 0.0)

    rng = np.random.default_rng(2)
    u, w = (np.where(free, rng.normal(size=ps.n), 0.0) for _ in range(2))
    assert u @ A(w) == pytest.approx(w @ A(u), rel=1e-10)
    for _ in range(5):
        u = np.where(free, rng.normal(size=ps.n), 0.0)
        assert u @ A(u) > 0
    # the factor alpha is the inverse of A's diagonal (a particle's own stiffness on its own compression)
    mid = fluid & (np.abs(ps.x[:, 0] - 0.5) < 0.03) & (np.abs(ps.x[:, 1] - 0.5) < 0.03)
    for i in (int(np.flatnonzero(mid)[0]), int(np.flatnonzero(walls)[0])):
        e = np.zeros(ps.n)
        e[i] = 1.0
        assert A(e)[i] == pytest.approx(1.0 / sim.scheme.alpha[i], rel=1e-10)


def test_the_mirrored_walls_keep_the_matrix_symmetric_and_conserve_momentum(dfsph):
    """Mirrored walls (the default): a wall neighbour counts twice in both operators, so A stays
    symmetric and positive, its diagonal the inverse of alpha (in the bulk, on the floor, in a
    corner); the walls' hydrostatic offset is a fixed force, and the wall load balances the
    fluid's pressure force plus that offset to rounding."""
    sim = _prepared(dp=0.05, wall_unknowns=False)
    sc, sy = sim.scheme, sim.system
    ps, acc, rate = _operators(sim)
    fluid = ps.kind == 0
    free = sc.free
    assert sc._mirror == 2.0 and not (free & ~fluid).any()

    def A(k):
        return np.where(free, -rate(acc(np.where(free, k, 0.0))), 0.0)

    rng = np.random.default_rng(6)
    u, w = (np.where(free, rng.normal(size=ps.n), 0.0) for _ in range(2))
    assert u @ A(w) == pytest.approx(w @ A(u), rel=1e-10)
    assert all(z @ A(z) > 0 for z in (np.where(free, rng.normal(size=ps.n), 0.0) for _ in range(3)))
    x, y = ps.x[:, 0], ps.x[:, 1]
    for where in ((np.abs(x - 0.5) < 0.03) & (np.abs(y - 0.5) < 0.03), (np.abs(x - 0.5) < 0.03) & (y < 0.03),
                  (x < 0.03) & (y < 0.03)):
        i = int(np.flatnonzero(fluid & where)[0])
        e = np.zeros(ps.n)
        e[i] = 1.0
        assert A(e)[i] == pytest.approx(1.0 / sc.alpha[i], rel=1e-10)
    # momentum: the fluid's pressure force and the walls' offset (explicit_forces with and
    # without it, at rest and without viscosity) against the wall load
    from lisse.schemes.dfsph import explicit_forces

    def offset():
        r = sc.rows
        out = [np.zeros((ps.n, 3)), np.zeros((ps.n, 3))]
        for hydro, a in zip((sc.gravity, np.zeros(3)), out):
            explicit_forces(ps.x, np.zeros((ps.n, 3)), ps.kind, sc.rho_hat, r.offs, r.nbrs, r.w, 1.0 / sc._mirror,
                            sc._dtag, sc.h, 0.0, 0.0, 0.0, 1e-6 * sc.h**2, *sc.gravity, *hydro, a)
        return out[0] - out[1]

    ps.kappa[:] = np.where(free, rng.normal(size=ps.n), 0.0)
    ps.kappa_v[:] = 0.0
    force = ps.mass[fluid, None] * (acc(ps.kappa)[fluid] + offset()[fluid])
    walls = np.flatnonzero(~fluid)
    load = np.zeros((walls.size, 3))
    sc.wall_forces(ps, sy.cell_list, walls, None, load)
    assert np.abs(force.sum(axis=0) + load.sum(axis=0)).max() < 1e-12 * np.abs(force).sum()
    assert np.abs(offset()[fluid]).max() > 0.1  # the offset does act beside the walls


def test_the_density_prediction_is_of_second_order(dfsph):
    """rho^ + dt D(v) against the density summed after moving the fluid by dt v: the error falls
    about 4x when dt halves."""
    sim = _prepared(dp=0.05)
    sc = sim.scheme
    ps, acc, rate = _operators(sim)
    fluid = ps.kind == 0
    rng = np.random.default_rng(3)
    ps.v[fluid, :2] = rng.normal(scale=0.2, size=(fluid.sum(), 2))
    ids = ps.id.copy()  # rows of these arrays by id, whatever order the sorts leave
    by_id = np.empty(ids.max() + 1, dtype=np.int64)
    by_id[ids] = np.arange(ps.n)
    rho0, d, x0, v0 = sc.rho_hat.copy(), rate(ps.v), ps.x.copy(), ps.v.copy()
    errors = []
    for dt in (2e-3, 1e-3):
        rows = by_id[ps.id]  # each current row's row in the arrays above
        ps.x[:] = x0[rows] + dt * v0[rows] * (ps.kind == 0)[:, None]
        sc._prepare(sim.system)
        rows = by_id[ps.id]
        f = ps.kind == 0
        errors.append(np.abs(sc.rho_hat[f] - (rho0 + dt * d)[rows[f]]).max())
    assert errors[1] < 0.3 * errors[0]


def test_one_solve_reaches_its_tolerance_on_a_still_column(dfsph):
    """The density solve on water at rest that gravity has kicked for one step: the mean error
    left within the tolerance and the compression predicted for the step nowhere above 10 x it. (One solve does not make the hydrostatic pressure: a
    column falling as a whole does not compress, only its bottom rows would within the step.)"""
    sim = _prepared(dp=0.05)
    sc, sy = sim.scheme, sim.system
    ps, acc, rate = _operators(sim)
    sc.max_iterations = 2000
    fluid = ps.kind == 0
    dt = 0.01
    ps.v[fluid, 1] -= 9.81 * dt
    it, err, converged = sc._solve(sy, dt, False)
    assert converged and err <= sc.density_error and it < 2000
    predicted = sc.rho_hat + dt * rate(ps.v) - 1.0
    assert predicted[sc.free].max() < 10 * sc.density_error


@pytest.mark.parametrize("walls", ["mirrored", "unknowns"])
def test_still_water_stays_in_balance(dfsph, tmp_path, walls):
    """The hydrostatic tank at dp = 0.05 m (400 fluid particles), 3 s, with the mirrored walls
    (the default) and with the wall unknowns: the floor gauge within 0.5 % of rho0 g H over
    [2, 3] s and its standard deviation there below 2 % (Akinci's wall term alone left 9 % at
    the case's dp = 1/41 m), the water at rest, every solve converged, and at least 20 x fewer
    steps than WCSPH's acoustic step would take."""
    case = lisse.builtin_case("hydrostatic", scheme="dfsph", dp=0.05, t_end=3.0, frames=1)
    sim = lisse.Simulation(case)
    sim.scheme.wall_unknowns = walls == "unknowns"
    res = sim.run(tmp_path / "run")
    run = lisse.load_run(tmp_path / "run")
    t, p = run.probes["t"], run.probes["bottom"]
    late = t >= 2.0
    rgh = case.rho0 * 9.81 * 1.0
    assert abs(p[late].mean() / rgh - 1) < 0.005
    assert p[late].std() / rgh < 0.02
    ps = res.system.particles
    assert np.sqrt((ps.v[ps.kind == 0] ** 2).sum(axis=1)).max() < 0.02 * np.sqrt(9.81 * 1.0)
    s = res.summary
    assert s["density_unconverged_steps"] == 0 and s["divergence_unconverged_steps"] == 0
    assert s["n_escaped"] == 0 and s["n_wall_crossings"] == 0
    acoustic = case.t_end / (case.cfl * case.h / lisse.builtin_case("hydrostatic", dp=0.05).sound_speed)
    assert s["steps"] < acoustic / 20


def test_a_coarse_dam_break_follows_martin_and_moyce(dfsph, tmp_path):
    """dp = 0.05 m (about 290 fluid particles), 1 s: the surge front within 12 % RMS of the
    experiment (WCSPH's 11.7 % at dp = 0.0175 m is the bar), nothing escapes or crosses a wall,
    mass exact, and many fewer steps than the acoustic step would take."""
    case = lisse.builtin_case("dam-break", scheme="dfsph", dp=0.05, t_end=1.0, frames=2)
    res = lisse.Simulation(case).run(tmp_path / "run")
    run = lisse.load_run(tmp_path / "run")
    s = res.summary
    err = dam_break_front_error(run.probes["t"], run.probes["front"])
    assert err["rms_rel"] < 0.12
    assert s["n_escaped"] == 0 and s["n_wall_crossings"] == 0 and s["mass_error"] == 0.0
    acoustic = case.t_end / (case.cfl * case.h / case.sound_speed)
    assert s["steps"] < acoustic / 10
    assert s["density_unconverged_steps"] == 0 and s["divergence_unconverged_steps"] == 0


@pytest.mark.parametrize("scheme", ["dfsph", "iisph"])
def test_resume_is_bit_identical(scheme, tmp_path, interrupt_at):
    """The solves' stiffnesses are particle fields of the checkpoint, the Jacobi relaxation is
    the scheme's state: a resumed run is the same run (iisph, dfsph without the divergence
    solve, too)."""
    from lisse.errors import Interrupted
    from lisse.io.checkpoint import read_checkpoint

    case = lisse.builtin_case("dam-break", scheme=scheme, dp=0.05, t_end=0.3, frames=2, checkpoint_every=0.05)
    lisse.Simulation(case).run(tmp_path / "unbroken")
    with pytest.raises(Interrupted):
        lisse.Simulation(case).run(tmp_path / "broken", callbacks=[interrupt_at(0.15)])
    lisse.Simulation(case, threads=1).run(tmp_path / "broken", resume=True)
    (fa, ma, _), (fb, mb, _) = (read_checkpoint(tmp_path / r / "checkpoint.h5") for r in ("broken", "unbroken"))
    assert ma["t"] == mb["t"] and ma["step"] == mb["step"]
    oa, ob = np.argsort(fa["id"]), np.argsort(fb["id"])
    for k in ("x", "v", "rho", "kappa", "kappa_v"):
        assert np.array_equal(fa[k][oa], fb[k][ob]), k


def test_it_refuses_what_it_does_not_do(dfsph):
    from lisse.case import CaseError

    with pytest.raises(CaseError, match="integrator: got 'symplectic'"):
        lisse.builtin_case("dam-break", scheme="dfsph", integrator="symplectic")
    with pytest.raises(CaseError, match="boundary: got 'ghost'; allowed: dynamic with scheme = 'dfsph'"):
        lisse.builtin_case("dam-break", scheme="dfsph", boundary="ghost")
    with pytest.raises(CaseError, match=r"density_error: got 0.0; allowed: a number in \(0, 0.1\)"):
        lisse.builtin_case("dam-break", scheme="dfsph", density_error=0.0)
    with pytest.raises(CaseError, match=r"max_iterations: got 1; allowed: an integer >= max\(1, min_iterations = 2\)"):
        lisse.builtin_case("dam-break", scheme="dfsph", max_iterations=1)
    with pytest.raises(CaseError, match="density_error: got 1e-05; allowed: the default .* an option of dfsph"):
        lisse.builtin_case("dam-break", density_error=1e-5)  # a WCSPH case
    with pytest.raises(CaseError, match=r"bodies: got '1 \[\[body\]\] tables'; allowed: none with scheme = 'dfsph'"):
        lisse.builtin_case("floating-box", scheme="dfsph")


def test_its_solver_options_come_from_the_case(dfsph):
    case = lisse.builtin_case("hydrostatic", scheme="dfsph", dp=0.1, density_error=2e-5, divergence_error=5e-4,
                              min_iterations=3, max_iterations=40)
    sc = lisse.Simulation(case).scheme
    assert (sc.density_error, sc.divergence_error, sc.min_iterations, sc.max_iterations) == (2e-5, 5e-4, 3, 40)
    assert sc.wall_mirror and not sc.wall_unknowns


@pytest.mark.parametrize("named", [True, False])
def test_deep_still_water_holds_at_the_cfl_the_check_names(dfsph, named):
    """Still water 6 m deep (80 h at dp = 0.05 m) under dfsph: at the cfl that `lisse check`
    names for it (sqrt(h / H), tests/test_check.py) its fastest particle stays within 2 % of
    sqrt(g H) over 1.5 s (0.4-1.5 % measured); at the default cfl, whose step at rest is 1.8 h /
    sqrt(g H), the water churns (4-30 %): the pressure level's own stiffness (dfsph.py)."""
    from lisse.case import FluidBlock, Wall
    from lisse.geometry import Box, Tank

    depth, dp = 6.0, 0.05
    kw = dict(cfl=math.sqrt(1.5 * dp / depth)) if named else {}
    case = lisse.builtin_case("hydrostatic", scheme="dfsph", dp=dp, t_end=1.5, frames=1, **kw,
                              fluids=(FluidBlock(Box((0.0, 0.0), (1.0, depth))),),
                              walls=(Wall(Tank((0.0, 0.0), (1.0, depth + 0.2))),))
    res = lisse.Simulation(case).run(None, progress=False)
    ps = res.system.particles
    fastest = np.sqrt((ps.v[ps.kind == 0] ** 2).sum(axis=1)).max() / np.sqrt(9.81 * depth)
    assert (fastest < 0.02) == named, fastest
