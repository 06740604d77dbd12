"""The memory estimate of lisse check: every array held counted once, views by what they view,
the good-state copy and the sort's spares added until a run has made them."""
import numpy as np

import lisse
from lisse.memory import TRANSIENT, held_arrays, run_bytes
from lisse.simulation import Simulation


def test_arrays_are_counted_once_and_views_by_their_base():
    class Holder:
        pass

    a = np.zeros(1000)
    h = Holder()
    h.a, h.view, h.more = a, a[10:20], {"again": a, "list": [np.ones(10), a[::2]]}
    found = held_arrays(h)
    assert sorted(x.nbytes for x in found.values()) == [80, 8000]


def test_run_bytes_adds_what_a_run_will_make():
    sim = Simulation(lisse.builtin_case("hydrostatic", dp=1 / 15, t_end=0.01))
    s = sim.system
    ps = s.particles
    fields = sum(a.nbytes for a in ps.fields.values())
    held = sum(a.nbytes for a in held_arrays(s).values())
    assert held >= fields
    est = run_bytes(s)
    # nothing sorted yet and no good state: a spare per kind of array and a copy of the fields
    spares = sum({(a.shape, a.dtype.str): a.nbytes for a in ps.fields.values()}.values())
    assert est == held + fields + spares + TRANSIENT * ps.n
    sim.run(progress=False)  # now the good state and the spares exist: counted as held
    assert run_bytes(s) == sum(a.nbytes for a in held_arrays(s).values()) + TRANSIENT * s.particles.n
