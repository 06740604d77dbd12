"""Mirror (image) walls: images at the mirrored positions with free- or no-slip velocities, a
still column that keeps its hydrostatic pressure, and a dam break that stays in its tank."""
import numpy as np
import pytest

import lisse
from lisse.boundaries.mirror import MirrorImages, MirrorTank
from lisse.case import CaseError, case_from_dict
from lisse.geometry import Tank
from lisse.neighbours import Grid
from lisse.particles import FLUID, ParticleSet

RHO0, G = 1000.0, 9.81


class _Still:
    """The little a MirrorImages asks of its system: a tank at rest, or sliding at velocity u."""

    def __init__(self, u=(0.0, 0.0, 0.0)):
        self.u = np.asarray(u, float)

    def to_wall_frame(self, k, x):
        return x

    def from_wall_frame(self, k, x):
        return x

    def wall_velocity(self, k, X):
        return np.tile(self.u, (len(X), 1))


def _images(no_slip, u=(0.0, 0.0, 0.0)):
    tank = Tank((0.0, 0.0), (1.0, 1.0))
    x = np.array([[0.05, 0.08, 0.0], [0.5, 0.5, 0.0], [0.97, 0.5, 0.0], [0.02, 1.5, 0.0]])
    v = np.array([[1.0, 2.0, 0.0], [1.0, 1.0, 0.0], [3.0, 1.0, 0.0], [1.0, 1.0, 0.0]])
    ps = ParticleSet(2, x, v, np.full(4, RHO0), np.ones(4), np.full(4, FLUID))
    m = MirrorImages([MirrorTank(0, tank, no_slip)], 0.1, 2, Grid.covering((-0.2, -0.2), (1.2, 2.0), 0.1, 2))
    return m.images(ps, _Still(u))


def test_images_mirror_positions_and_corners():
    src, xi, vi = _images(no_slip=False)
    got = {(int(s), round(a, 9), round(b, 9)) for s, (a, b) in zip(src, xi[:, :2])}
    # the corner particle: images through the left wall, the floor, and both (the corner)
    assert got == {(0, -0.05, 0.08), (0, 0.05, -0.08), (0, -0.05, -0.08), (2, 1.03, 0.5)}
    # particle 1 is far from every face; particle 3 is above the rim, where there is no wall


def test_free_slip_reverses_the_normal_component_and_no_slip_all_of_it():
    src, xi, vi = _images(no_slip=False)
    by = {(round(a, 9), round(b, 9)): v[:2] for (a, b), v in zip(xi[:, :2], vi)}
    assert np.allclose(by[(-0.05, 0.08)], [-1.0, 2.0]) and np.allclose(by[(0.05, -0.08)], [1.0, -2.0])
    assert np.allclose(by[(-0.05, -0.08)], [-1.0, -2.0]) and np.allclose(by[(1.03, 0.5)], [-3.0, 1.0])
    src, xi, vi = _images(no_slip=True, u=(0.5, 0.0, 0.0))  # a wall sliding at 0.5 m/s along x
    by = {(round(a, 9), round(b, 9)): v[:2] for (a, b), v in zip(xi[:, :2], vi)}
    assert np.allclose(by[(0.05, -0.08)], [0.0, -2.0])  # 2 v_w - v
    assert np.allclose(by[(-0.05, -0.08)], [1.0, 2.0])  # reflected twice: v itself


@pytest.fixture(scope="module")
def column():
    case = lisse.builtin_case("hydrostatic", dp=1 / 15, t_end=3.0, boundary="mirror")
    return lisse.Simulation(case).run(None)


def test_column_has_no_wall_particles_and_stays_put(column):
    s = column.summary
    assert s["n_boundary"] == 0 and s["n_escaped"] == 0 and s["n_wall_crossings"] == 0
    assert s["n_mirror_bounces"] == 0  # nothing reaches a face in still water
    ps = column.system.particles
    assert np.sqrt((ps.v**2).sum(axis=1)).max() < 0.01 * np.sqrt(G * 1.0)


def test_column_pressure_is_hydrostatic(column, hydrostatic_error):
    err = hydrostatic_error(column)
    assert err < 0.03, err  # within 3 % of rho0 g H, walls included
    # the floor gauge reads the load on the images; the images lack the hydrostatic increment
    # between a particle and its image, which biases the reading by up to one layer of head
    t, p = column.probes["t"], column.probes["bottom"]
    assert abs(np.mean(p[t > 2.0]) - RHO0 * G) < RHO0 * G / 15


def test_mirror_dam_break_stays_in_the_tank():
    res = lisse.Simulation(lisse.builtin_case("dam-break", dp=0.05, t_end=0.7, boundary="mirror")).run(None)
    assert res.summary["n_escaped"] == 0 and res.summary["n_wall_crossings"] == 0
    assert res.probes["front"][-1] > 3.5  # the surge has reached the far wall (4 m)


def test_mirror_needs_a_tank_and_no_periodic_axes():
    base = {"dim": 2, "dp": 0.05, "t_end": 0.1, "fluid": [{"box": {"lo": [0, 0], "hi": [0.5, 0.3]}}]}
    with pytest.raises(CaseError, match="mirror"):
        case_from_dict(dict(base, wall=[{"box": {"lo": [0.7, 0], "hi": [0.8, 0.1]}, "boundary": "mirror"}]))
    with pytest.raises(CaseError, match="slip"):
        case_from_dict(dict(base, wall=[{"tank": {"lo": [0, 0], "hi": [1, 1]}, "boundary": "mirror",
                                         "slip": "sticky"}]))
    with pytest.raises(CaseError, match="mirror"):
        lisse.builtin_case("poiseuille", boundary="mirror")


def test_mirror_walls_with_summation_density_complete_the_support_at_the_walls():
    """Mirror walls and summation density together (this combination used to fail: the
    recomputed densities were kept through the periodic images, which it has none of): the
    densities are summed over the fluid and its images, then kept for the fluid, so a particle
    next to a wall or the floor has a full kernel support and a density near rho0 (without the
    images about 0.6 rho0). Short run: with a free surface, summation density does not keep
    the column still for long (its surface deficit), whatever the walls."""
    case = lisse.builtin_case("hydrostatic", dp=1 / 15, t_end=0.05, boundary="mirror", density="summation")
    res = lisse.Simulation(case).run(None)
    ps = res.system.particles
    assert res.summary["n_escaped"] == 0 and res.summary["mass_error"] == 0.0
    dp = 1 / 15
    near = (ps.kind == FLUID) & ((ps.x[:, 1] < 1.5 * dp) | (ps.x[:, 0] < 1.5 * dp)) & (ps.x[:, 1] < 0.8)
    assert near.sum() > 20
    rho = ps.rho[near] / RHO0
    assert rho.min() > 0.98 and rho.max() < 1.04, (rho.min(), rho.max())  # measured 0.994 .. 1.026
