"""The density solve's two solvers (schemes/accelerated_projection.py, schemes/projected_jacobi.py)
on bound-constrained systems A x = b, x >= 0 with A symmetric positive definite, applied through
the same `apply` contract as dfsph's solve: both reach the one solution (its optimality
conditions, and each other's), the accelerated one in fewer iterations where smooth modes
dominate, and both leave the pressure acceleration of their solution."""
import numpy as np
import pytest

import lisse
from lisse.case import CaseError
from lisse.schemes.accelerated_projection import AcceleratedProjection
from lisse.schemes.dfsph import DENSITY_SOLVERS
from lisse.schemes.projected_jacobi import ProjectedJacobi


def _problem(n=400, seed=0):
    """A 1D column's pressure operator (a Laplacian with a free end, diagonally varied), a
    linear map B standing for the pressure acceleration, and a target b that compresses the
    lower part and expands the upper one (so that the upper rows end on the bound)."""
    rng = np.random.default_rng(seed)
    d = 2.0 + 0.2 * rng.random(n)
    A = np.diag(d) - np.diag(np.ones(n - 1), 1) - np.diag(np.ones(n - 1), -1)
    A[0, 0] -= 0.9  # a nearly Neumann bottom: a smooth, slow mode
    B = rng.standard_normal((n, 3))
    b = np.linspace(1.0, -0.5, n) * 1e-3 + 1e-4 * rng.standard_normal(n)
    return A, B, b


def _solve(solver, A, B, b, tol, x0=None):
    n = b.shape[0]
    acc = np.zeros((n, 3))

    def apply(k, out):
        out[:] = A @ k
        acc[:] = k[:, None] * B
        return out

    x = np.zeros(n) if x0 is None else x0.copy()
    r = b - A @ x
    acc[:] = x[:, None] * B
    a_total = np.zeros((n, 3))
    m = 1.0 / np.diag(A)
    it, err = solver.iterate(apply, x, b, r, m, a_total, acc, tol, 1, 100000, n)
    return x, it, err, a_total, r


@pytest.mark.parametrize("solver", [AcceleratedProjection, ProjectedJacobi])
def test_each_solver_reaches_the_bound_constrained_solution(solver):
    A, B, b = _problem()
    x, it, err, a_total, r = _solve(solver(), A, B, b, 1e-9)
    g = A @ x - b
    assert err <= 1e-9
    assert x.min() >= 0.0 and (x == 0).any() and (x > 0).any()  # both kinds of row
    assert np.abs(g[x > 0]).max() < 1e-7  # A x = b where the pressure acts
    assert g[x == 0].min() > -1e-7  # and no compression left where it does not
    np.testing.assert_allclose(r, -g, atol=1e-12)
    np.testing.assert_allclose(a_total, x[:, None] * B, atol=1e-12)  # the acceleration of the solution


def test_both_give_the_same_solution_and_momentum_is_faster():
    A, B, b = _problem(seed=1)
    xa, ita, _, _, _ = _solve(AcceleratedProjection(), A, B, b, 1e-10)
    xj, itj, _, _, _ = _solve(ProjectedJacobi(), A, B, b, 1e-10)
    scale = np.abs(xj).max()
    assert np.abs(xa - xj).max() < 1e-5 * scale
    assert ita < itj / 5  # 400 rows with a smooth slow mode: Jacobi's error falls slowly


def test_a_warm_start_at_the_solution_stops_at_once():
    A, B, b = _problem(seed=2)
    x, _, _, _, _ = _solve(AcceleratedProjection(), A, B, b, 1e-12)
    solver = AcceleratedProjection()
    _, it, err, a_total, _ = _solve(solver, A, B, b, 1e-9, x0=x)
    assert it == 1 and err <= 1e-9  # `least` = 1 iteration
    assert solver.restarts == 0


def test_the_case_chooses_the_solver():
    assert set(DENSITY_SOLVERS) == {"accelerated", "jacobi"}
    for scheme in ("dfsph", "iisph"):
        assert isinstance(lisse.Simulation(lisse.builtin_case("hydrostatic", scheme=scheme, dp=0.1)).scheme.solver,
                          ProjectedJacobi)
        case = lisse.builtin_case("hydrostatic", scheme=scheme, dp=0.1, density_solver="accelerated")
        assert isinstance(lisse.Simulation(case).scheme.solver, AcceleratedProjection)
    with pytest.raises(CaseError, match="density_solver: got 'cg'; allowed: 'accelerated', 'jacobi'"):
        lisse.builtin_case("hydrostatic", scheme="dfsph", density_solver="cg")
    with pytest.raises(CaseError, match="density_solver: got 'accelerated'; allowed: the default .* an option of dfsph"):
        lisse.builtin_case("hydrostatic", density_solver="accelerated")  # a WCSPH case
