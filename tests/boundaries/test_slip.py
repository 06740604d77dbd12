"""Free-slip and no-slip walls under laminar viscosity: a uniform stream between two plates keeps
its speed at free-slip plates, and is braked by no-slip ones as the analytic Stokes layers are."""
import dataclasses

import numpy as np

import lisse

U = 1e-3  # m/s


def _stream(slip):
    base = lisse.builtin_case("poiseuille", dp=5e-5, t_end=0.1)
    fluid = dataclasses.replace(base.fluids[0], velocity=(U, 0.0))
    walls = tuple(dataclasses.replace(w, slip=slip) for w in base.walls)
    res = lisse.Simulation(base.with_overrides(gravity=(0.0, 0.0), fluids=(fluid,), walls=walls)).run(None)
    ps = res.system.particles
    f = ps.kind == 0
    return ps.x[f, 1], ps.v[f, 0]


def test_free_slip_plates_leave_a_uniform_stream_alone():
    y, u = _stream("free-slip")
    assert np.abs(u - U).max() < 1e-3 * U


def _stokes(y, t, nu=1e-6, H=1e-3, n_max=401):
    """A stream U between plates at rest (y = 0, H) from t = 0 (the heat equation with u = 0 on both):
    u = sum over odd n of 4 U / (n pi) sin(n pi y / H) exp(-nu (n pi / H)^2 t)."""
    n = np.arange(1, n_max + 1, 2)[:, None]
    return (4 * U / (n * np.pi) * np.sin(n * np.pi * y[None, :] / H) * np.exp(-nu * (n * np.pi / H) ** 2 * t)).sum(0)


def test_no_slip_plates_brake_the_stream_as_stokes_layers_do():
    y, u = _stream("no-slip")
    exact = _stokes(y, 0.1)
    assert exact.max() < 0.5 * U  # the layers have grown across the whole channel
    assert np.abs(u - exact).max() < 0.02 * U, np.abs(u - exact).max() / U
