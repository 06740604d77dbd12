"""The exact Riemann solver against the shipped Sod solution and Toro's (2009) tabulated star states."""
import numpy as np
import pytest

from lisse.validate.reference import load_reference
from lisse.validate.riemann import State, sample, star_state


def test_sod_profiles_match_the_shipped_exact_solution():
    ref = load_reference("sod_shock_tube_exact_t0.2_500pts.csv")
    rho, u, p, e = sample(ref["x"], 0.2, State(1.0, 0.0, 1.0), State(0.125, 0.0, 0.1))
    for mine, name in ((rho, "rho"), (u, "u"), (p, "p"), (e, "e")):
        assert np.abs(mine - ref[name]).max() < 1e-8, name


@pytest.mark.parametrize("left, right, p_star, u_star", [
    (State(1.0, 0.0, 1.0), State(0.125, 0.0, 0.1), 0.30313, 0.92745),  # Toro test 1 (Sod)
    (State(1.0, -2.0, 0.4), State(1.0, 2.0, 0.4), 0.00189, 0.0),  # test 2: two rarefactions
    (State(1.0, 0.0, 1000.0), State(1.0, 0.0, 0.01), 460.894, 19.5975),  # test 3: strong shock
    (State(5.99924, 19.5975, 460.894), State(5.99242, -6.19633, 46.0950), 1691.64, 8.68975),  # test 5: two shocks
])
def test_star_states_match_toro_table_4_2(left, right, p_star, u_star):
    p, u = star_state(left, right)
    assert p == pytest.approx(p_star, rel=2e-5, abs=1e-5)
    assert u == pytest.approx(u_star, rel=2e-5, abs=1e-5)


def test_a_vacuum_is_refused():
    with pytest.raises(ValueError, match="vacuum"):
        star_state(State(1.0, -20.0, 0.4), State(1.0, 20.0, 0.4))
