"""One body's motion: mass properties from its particles, and the leapfrog of (c, u) and (q, L)
against closed forms (bodies/rigid_motion.py)."""
import math

import numpy as np
import pytest

from lisse.bodies.rigid_motion import RigidMotion, mass_properties, rotation_matrix
from lisse.geometry import Box


def box_points(lo, hi, dp):
    pts = Box(lo, hi).fill(dp)
    out = np.zeros((len(pts), 3))
    out[:, : pts.shape[1]] = pts
    return out


def test_box_on_the_lattice_has_its_exact_mass_properties():
    dp = 0.01
    c0, inertia = mass_properties(box_points((0.1, 0.2), (0.4, 0.3), dp), dp, 2, 15.0)
    assert np.allclose(c0, [0.25, 0.25, 0.0], atol=1e-12)
    assert inertia[2, 2] == pytest.approx(15.0 * (0.3**2 + 0.1**2) / 12, rel=1e-12)
    c0, inertia = mass_properties(box_points((0, 0, 0), (0.2, 0.1, 0.4), 0.02), 0.02, 3, 8.0)
    a, b, c = 0.2, 0.1, 0.4
    assert np.allclose(np.diag(inertia), 8.0 / 12 * np.array([b * b + c * c, a * a + c * c, a * a + b * b]), rtol=1e-12)
    assert np.allclose(inertia - np.diag(np.diag(inertia)), 0.0, atol=1e-12)


def advance(m, force, torque, dt, n):
    for _ in range(n):
        m.take(np.asarray(force, float), np.asarray(torque, float))
        if _ == 0:
            m.prime()
        m.kick_drift(dt)
        m.take(np.asarray(force, float), np.asarray(torque, float))
        m.kick(dt)


def test_constant_force_gives_the_exact_free_fall():
    m = RigidMotion(box_points((0, 0), (0.2, 0.1), 0.01), 0.01, 2, 2.0, velocity=(0.5, 0.0))
    g = np.array([0.0, -9.81, 0.0])
    dt, n = 1e-3, 400
    advance(m, m.mass * g, np.zeros(3), dt, n)
    t = dt * n
    assert np.allclose(m.c, m.c0 + np.array([0.5, 0.0, 0.0]) * t + 0.5 * g * t * t, rtol=0, atol=1e-12)
    assert np.allclose(m.u, [0.5, -9.81 * t, 0.0], atol=1e-12)


def test_held_axes_and_rotation_stay_put():
    m = RigidMotion(box_points((0, 0), (0.2, 0.1), 0.01), 0.01, 2, 2.0, fixed=("x", "rotation"))
    advance(m, [3.0, -4.0, 0.0], [0.0, 0.0, 1.0], 1e-3, 100)
    assert m.c[0] == m.c0[0] and m.u[0] == 0.0 and m.angle == 0.0
    assert m.c[1] < m.c0[1]


@pytest.mark.parametrize("dim", [2, 3])
def test_torque_free_spin_about_a_principal_axis_keeps_its_rate(dim):
    pts = box_points((0, 0), (0.3, 0.1), 0.01) if dim == 2 else box_points((0, 0, 0), (0.3, 0.1, 0.2), 0.02)
    m = RigidMotion(pts, 0.01 if dim == 2 else 0.02, dim, 1.0, omega=(0.0, 0.0, 2.0))
    dt, n = 1e-3, 1000
    advance(m, np.zeros(3), np.zeros(3), dt, n)
    assert m.omega == pytest.approx([0.0, 0.0, 2.0], abs=1e-12)
    turned = math.remainder(2.0 * dt * n, 2 * math.pi)
    assert math.remainder(m.angle - turned, 2 * math.pi) == pytest.approx(0.0, abs=1e-9)
    X = pts[:3]
    R = rotation_matrix(m.q)
    assert np.allclose(m.position(X), m.c + (X - m.c0) @ R.T)
    assert np.allclose(m.to_body(m.position(X)), X)
    # a point's velocity is omega x r
    r = m.position(X) - m.c
    assert np.allclose(m.velocity(X), np.cross([0, 0, 2.0], r))


def test_torque_free_tumbling_keeps_energy_and_momentum():
    """3D, spin about no principal axis: L is exact (no torque) and the kinetic energy L . omega
    / 2 holds to second order in dt (the orientation turned by the rate at the half step)."""
    m = RigidMotion(box_points((0, 0, 0), (0.3, 0.1, 0.2), 0.02), 0.02, 3, 1.0, omega=(1.0, 2.0, 0.5))
    L0 = m.L.copy()
    e0 = 0.5 * L0 @ m.omega
    advance(m, np.zeros(3), np.zeros(3), 1e-3, 2000)
    assert np.array_equal(m.L, L0)
    assert 0.5 * m.L @ m.omega == pytest.approx(e0, rel=1e-6)  # 2e-8 here; second order in dt
    assert np.linalg.norm(m.q) == pytest.approx(1.0, abs=1e-14)


def test_state_round_trips():
    m = RigidMotion(box_points((0, 0), (0.2, 0.1), 0.01), 0.01, 2, 2.0, omega=(0, 0, 1.0))
    advance(m, [0.0, -19.62, 0.0], [0.0, 0.0, 0.3], 1e-3, 10)
    m2 = RigidMotion(box_points((0, 0), (0.2, 0.1), 0.01), 0.01, 2, 2.0)
    m2.set_state(m.state())
    for k in m._STATE:
        assert np.array_equal(getattr(m, k), getattr(m2, k))
