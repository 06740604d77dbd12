"""The scheme registry: the built-in schemes, a toy scheme added by a test alone, and the case
refusing a name the registry does not hold."""
from dataclasses import dataclass

import numpy as np
import pytest

import lisse
from lisse.case import CaseError
from lisse.schemes import SCHEMES, Scheme, register_scheme


def test_the_registry_lists_the_built_in_schemes():
    assert list(SCHEMES) == ["wcsph", "gas", "tvf", "multiphase", "dfsph", "iisph"]
    for name, cls in SCHEMES.items():
        assert cls.name == name and issubclass(cls, Scheme)
        assert "dynamic" in cls.wall_treatments


@dataclass
class Frozen(Scheme):
    """A scheme whose step moves nothing: the smallest thing the protocol asks for."""

    radius: float

    name = "frozen"

    @classmethod
    def from_case(cls, case, treatments):
        return cls(radius=2.0 * case.h)

    def update_pressure(self, ps):
        self.p = np.zeros(ps.n)

    def step(self, system, t, dt_max):
        return min(0.01, dt_max)


@pytest.fixture
def frozen():
    register_scheme(Frozen)
    yield Frozen
    del SCHEMES["frozen"]


def test_a_toy_scheme_runs_with_a_registry_call_only(frozen, tmp_path):
    case = lisse.builtin_case("hydrostatic", dp=0.1, t_end=0.1, scheme="frozen")
    sim = lisse.Simulation(case)
    x0 = sim.system.particles.x.copy()
    res = sim.run(tmp_path / "run")
    assert res.summary["steps"] == 10 and res.summary["scheme"] == "frozen"
    assert np.array_equal(sim.system.particles.x[np.argsort(sim.system.particles.id)], x0)
    assert (tmp_path / "run" / "summary.json").is_file() and (tmp_path / "run" / "checkpoint.h5").is_file()


def test_a_name_outside_the_registry_is_refused():
    with pytest.raises(CaseError, match="scheme: got 'frozen'; allowed: wcsph, gas, tvf"):
        lisse.builtin_case("hydrostatic", scheme="frozen")


def test_a_scheme_refuses_wall_treatments_it_does_not_accept():
    with pytest.raises(CaseError, match="boundary: got 'ghost'; allowed: dynamic with scheme = 'tvf'"):
        lisse.builtin_case("poiseuille", scheme="tvf", boundary="ghost")
