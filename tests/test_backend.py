"""The CPU backend and the integrators' wall-density floor: the health check and the good-state
copy behave as the run expects, and dynamic walls never drop below rho0 whichever integrator
updates them (the floor is applied in the integrators' own pass)."""
import numpy as np
import pytest

import lisse
from lisse.simulation import Simulation


@pytest.mark.parametrize("integrator", ["leapfrog", "symplectic", "verlet"])
def test_dynamic_walls_stay_at_or_above_rho0(integrator):
    sim = Simulation(lisse.builtin_case("dam-break", dp=0.05, t_end=1.0, integrator=integrator))
    s = sim.system
    assert s.wall_rho_floor == sim.case.rho0
    t = 0.0
    lowest = np.inf
    for _ in range(60):
        s.begin_step()
        t += sim.scheme.step(s, t, 1.0 - t)
        lowest = min(lowest, s.particles.rho[s.particles.kind != 0].min())
    assert lowest >= sim.case.rho0


def test_no_floor_without_dynamic_walls():
    sim = Simulation(lisse.builtin_case("dam-break", dp=0.05, t_end=1.0, boundary="ghost"))
    assert sim.system.wall_rho_floor == -np.inf


def test_health_check_flags_and_good_state_reuses_its_buffers():
    sim = Simulation(lisse.builtin_case("hydrostatic", dp=0.1, t_end=0.1))
    b, ps = sim.system.backend, sim.system.particles
    bounds = sim.system.density_bounds()
    assert b.health(ps, bounds) is None
    good = b.save_good(ps.fields)
    first = {k: a for k, a in good.items()}
    ps.rho[0] = np.nan
    report = b.health(ps, bounds)
    assert report["n_bad"] == 1 and report["cause"] == "non-finite density"
    again = b.save_good(ps.fields)
    assert all(again[k] is first[k] for k in first) and np.isnan(again["rho"][0])
    assert b.count_outside(ps, *sim.system.domain) == 0


def test_health_check_counts_the_domain_for_the_next_step_once():
    """The health pass also counts fluid outside the domain; the next begin_step uses that count
    once (the positions have not moved since), then counts itself again."""
    sim = Simulation(lisse.builtin_case("hydrostatic", dp=0.1, t_end=0.1))
    s = sim.system
    b, ps = s.backend, s.particles
    lo, hi = s.domain
    fluid = np.nonzero(ps.kind == 0)[0]
    ps.x[fluid[:3], 0] = hi[0] + 1.0  # three fluid particles beyond the domain
    assert b.health(ps, s.density_bounds()) is None
    assert b._outside == 3
    n0 = ps.n
    s.begin_step()  # uses the fused count: takes the three out
    assert s.n_escaped == 3 and s.particles.n == n0 - 3
    assert b._outside is None  # used once
    assert b.count_outside(s.particles, lo, hi) == 0  # counted again, directly


def test_fused_state_and_rows_match_the_two_passes():
    """tait_particle_terms gives the same bits as the equation of state and particle_terms, and
    the pressures alone (Tait.pressure_into) the same bits as the full state."""
    from lisse.schemes.wcsph import packed_rows, particle_terms, tait_particle_terms

    sim = Simulation(lisse.builtin_case("dam-break", dp=0.05, t_end=1.0))
    ps, e = sim.system.particles, sim.system.scheme.eos
    rng = np.random.default_rng(1)
    rho = ps.rho * (1 + 0.01 * rng.standard_normal(ps.n))
    p1, c1, p2, c2 = (np.zeros(ps.n) for _ in range(4))
    P1, P2 = packed_rows(ps.n), packed_rows(ps.n)
    e.state(rho, p1, c1)
    origin = (0.5, 0.25, 0.0)
    particle_terms(ps.x, ps.v, p1, rho, ps.mass, P1, origin)
    tait_particle_terms(ps.x, ps.v, rho, ps.mass, e.rho0, e.b, e.gamma, e.background, p2, P2, origin)
    e.pressure_into(rho, c2)
    assert np.array_equal(p1, p2) and np.array_equal(p1, c2) and np.array_equal(P1, P2)


PER_STEP = {"leapfrog": ("sort", "leapfrog_kick_drift", "leapfrog_kick"),
            "symplectic": ("sort", "symplectic_predict", "symplectic_correct"),
            "verlet": ("sort", "verlet_update")}


@pytest.mark.parametrize("integrator", sorted(PER_STEP))
def test_the_per_step_passes_go_through_the_backend(integrator):
    """A backend put in place of the CPU one sees the sort and list, the integrator's kicks and
    drifts and the health check of every step: what a GPU or domain-decomposed backend replaces."""
    from collections import Counter

    from lisse.backends import CpuBackend

    calls = Counter()

    class Recording(CpuBackend):
        pass

    for name in set(sum(PER_STEP.values(), ())) | {"health"}:
        def recorded(self, *args, _name=name, **kw):
            calls[_name] += 1
            return getattr(CpuBackend, _name)(self, *args, **kw)
        setattr(Recording, name, recorded)
    sim = Simulation(lisse.builtin_case("dam-break", dp=0.05, t_end=1.0, integrator=integrator))
    s = sim.system
    s.backend = Recording(s)
    t = 0.0
    for _ in range(5):
        s.begin_step()
        t += sim.scheme.step(s, t, 1.0 - t)
        s.backend.health(s.particles, s.density_bounds())
    evaluations = sim.scheme.integrator.evaluations_per_step
    assert calls["sort"] >= 5 * evaluations
    for name in PER_STEP[integrator][1:] + ("health",):
        assert calls[name] == 5, name


@pytest.mark.parametrize("name, overrides", [("taylor-green", dict(dp=0.05, t_end=0.01)),
                                             ("hydrostatic", dict(dp=0.1, t_end=0.01, boundary="mirror"))])
def test_the_image_sets_cell_lists_come_from_the_backend(monkeypatch, name, overrides):
    """Periodic and mirror images are sorted on cell lists the backend makes, as the particles
    are: a backend that replaces the CPU one replaces theirs too."""
    import lisse.system
    from lisse.backends import CpuBackend

    made = []

    class Recording(CpuBackend):
        def cell_list(self, grid):
            cl = super().cell_list(grid)
            made.append(cl)
            return cl

    monkeypatch.setattr(lisse.system, "CpuBackend", Recording)
    sim = Simulation(lisse.builtin_case(name, **overrides))
    s = sim.system
    images = s.periodic if s.periodic is not None else s.wall_images
    assert images is not None and s.cell_list in made
    assert any(cl is images.cell_list for cl in made) and images.cell_list is not s.cell_list
    s.begin_step()
    sim.scheme.step(s, 0.0, overrides["t_end"])  # the images sort on it
