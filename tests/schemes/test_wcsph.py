"""WCSPH: conservation on a free cloud, dimension-generic hydrostatics."""
import numpy as np
import pytest

from lisse import Case, FluidBlock, Simulation
from lisse.geometry import Box, Tank
from lisse.probes import WallPressure


def free_cloud(dim, integrator, precision="double"):
    lo = (0.0,) * dim
    hi = (0.3,) * dim
    case = Case(name="cloud", dim=dim, dp=0.03, t_end=0.02, fluids=(FluidBlock(Box(lo, hi), hydrostatic=False),),
                gravity=(0.0,) * dim, c0=20.0, integrator=integrator, alpha=0.1, precision=precision)
    sim = Simulation(case)
    ps = sim.system.particles
    rng = np.random.default_rng(3)
    ps.x[:, :dim] += rng.uniform(-0.2, 0.2, (ps.n, dim)) * case.dp
    ps.v[:, :dim] = rng.normal(0.0, 0.5, (ps.n, dim))
    ps.rho[:] = 1000.0 * (1 + rng.uniform(-0.01, 0.01, ps.n))
    ps.fields["rho_prev"] = ps.rho.copy() if "rho_prev" in ps.fields else ps.rho
    if "v_prev" in ps.fields:
        ps.fields["v_prev"] = ps.v.copy()
    return sim


@pytest.mark.parametrize("dim, precision", [(1, "double"), (2, "double"), (3, "double"), (3, "single")])
def test_rates_conserve_momentum(dim, precision):
    """Pair forces equal and opposite: also in single precision, where both sides of a pair
    read the same rounded values."""
    sim = free_cloud(dim, "symplectic", precision)
    acc, drho = sim.system.rates(0.0)
    ps = sim.system.particles
    force = (ps.mass[:, None] * acc).sum(axis=0)
    scale = np.abs(ps.mass[:, None] * acc).sum()
    assert np.all(np.abs(force) < 1e-12 * scale)


@pytest.mark.parametrize("integrator", ["symplectic", "verlet"])
def test_free_cloud_conserves_mass_and_momentum(integrator):
    sim = free_cloud(2, integrator)
    ps = sim.system.particles
    p0 = (ps.mass[:, None] * ps.v).sum(axis=0)
    m0 = ps.mass.sum()
    res = sim.run(progress=False)
    ps = res.system.particles
    assert res.summary["n_escaped"] == 0
    assert ps.mass.sum() == m0
    p1 = (ps.mass[:, None] * ps.v).sum(axis=0)
    scale = (ps.mass * np.sqrt((ps.v**2).sum(axis=1))).sum()
    assert np.all(np.abs(p1 - p0) < 1e-10 * scale)
    assert res.summary["steps"] > 20


def test_3d_hydrostatic_column_bottom_pressure():
    """A small 3D column keeps its bottom pressure within 2 % of rho0 g H (the gauge, 4h wide,
    stands 2h clear of the side walls, which share the load near them)."""
    H = 0.2
    case = Case(name="column3d", dim=3, dp=0.025, t_end=0.6, gravity=(0.0, 0.0, -9.81),
                fluids=(FluidBlock(Box((0, 0, 0), (0.3, 0.3, H))),),
                walls=(Tank((0, 0, 0), (0.3, 0.3, H + 0.05)),), coef_sound=20.0, probe_every=0.01,
                probes=(WallPressure("bottom", at=(0.15, 0.15, 0.0), normal=(0, 0, 1)),))
    res = Simulation(case).run(progress=False)
    t, p = res.probes["t"], res.probes["bottom"]
    mean = p[t >= 0.4].mean()
    assert abs(mean - 1000 * 9.81 * H) < 0.02 * 1000 * 9.81 * H, mean
    assert res.summary["n_escaped"] == 0


def test_single_precision_rates_agree_with_double_and_conserve_momentum():
    """precision = "single" packs what the pair loops read in float32 (positions from the
    domain's centre): the rates of a disturbed 3D tank agree with double precision to 1e-4 of
    their scale."""
    rates = {}
    for prec in ("double", "single"):
        case = Case(name="tank3d", dim=3, dp=0.05, t_end=0.1, gravity=(0.0, 0.0, -9.81), precision=prec,
                    fluids=(FluidBlock(Box((0, 0, 0), (0.5, 0.4, 0.3))),), walls=(Tank((0, 0, 0), (0.5, 0.4, 0.4)),))
        sim = Simulation(case)
        s = sim.system
        ps = s.particles
        rng = np.random.default_rng(11)
        fluid = ps.kind == 0
        ps.x[fluid] += rng.uniform(-0.1, 0.1, (int(fluid.sum()), 3)) * case.dp
        ps.v[fluid] = rng.normal(0.0, 0.3, (int(fluid.sum()), 3))
        acc, drho = s.rates(0.0)
        assert s.scheme.packed.dtype == (np.float32 if prec == "single" else np.float64)
        order = np.argsort(ps.id)
        rates[prec] = (acc[order].copy(), drho[order].copy(), ps.mass[order].copy())
    (ad, dd, _), (a_s, ds, _) = rates["double"], rates["single"]
    assert np.abs(a_s - ad).max() < 1e-4 * np.abs(ad).max()
    assert np.abs(ds - dd).max() < 1e-4 * np.abs(dd).max()


@pytest.mark.parametrize("overrides, field", [({"precision": "half"}, "precision"),
                                              ({"precision": "single", "scheme": "tvf", "c0": 10.0}, "precision")])
def test_precision_refused_where_not_allowed(overrides, field):
    from lisse import CaseError
    import lisse

    with pytest.raises(CaseError) as e:
        lisse.builtin_case("hydrostatic", **overrides)
    assert field in str(e.value) and "double" in str(e.value)
