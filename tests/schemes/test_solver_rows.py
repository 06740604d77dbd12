"""The solves' neighbour rows (schemes/solver_rows.py): built block by block through scratch rows
that grow to the longest row, the same list whatever the block size and the starting room; the
one-thread dot product."""
import numpy as np

import lisse
from lisse.schemes import solver_rows


def _rows(monkeypatch, block=None, room=None):
    if block is not None:
        monkeypatch.setattr(solver_rows, "BLOCK", block)
    if room is not None:
        monkeypatch.setattr(solver_rows, "ROOM_START", room)
    sim = lisse.Simulation(lisse.builtin_case("dam-break", scheme="iisph", dp=0.05))
    sc = sim.scheme
    sc._prepare(sim.system)
    r = sc.rows
    return r.offs.copy(), r.nbrs[: r.pairs].copy(), r.w[: r.pairs].copy(), sc.rho_hat.copy(), sc.alpha.copy(), r.room


def test_blocks_and_a_short_starting_room_give_the_same_rows(monkeypatch):
    """Blocks of 64 rows from scratch rows of 4 entries (every row longer: each block searched
    again with room enough) against one block with room to spare: the same offsets, neighbours,
    weights, densities and factors, bit for bit."""
    ref = _rows(monkeypatch)
    small = _rows(monkeypatch, block=64, room=4)
    for a, b in zip(ref[:5], small[:5]):
        assert np.array_equal(a, b)
    assert small[5] >= np.diff(ref[0]).max()  # the room grew to the longest row
    assert ref[0][-1] > 0


def test_dot_is_the_sum_of_the_products():
    rng = np.random.default_rng(2)
    a, b = rng.normal(size=30001), rng.normal(size=30001)
    assert solver_rows.dot(a, b) == np.float64(sum(float(x) * float(y) for x, y in zip(a, b)))
