"""WCSPH: conservation on a free cloud, dimension-generic hydrostatics."""
import numpy as np
import pytest

from lisse import Case, FluidBlock, Simulation
from lisse.geometry import Box, Tank
from lisse.probes import WallPressure


def free_cloud(dim, integrator):
    lo = (0.0,) * dim
    hi = (0.3,) * dim
    case = Case(name="cloud", dim=dim, dp=0.03, t_end=0.02, fluids=(FluidBlock(Box(lo, hi), hydrostatic=False),),
                gravity=(0.0,) * dim, c0=20.0, integrator=integrator, alpha=0.1)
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


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_rates_conserve_momentum(dim):
    sim = free_cloud(dim, "symplectic")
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
