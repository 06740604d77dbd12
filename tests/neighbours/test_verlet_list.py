"""The Verlet list: exactly the all-pairs sets within its reach, each pair once, still complete
after moves up to half the skin, refused beyond; the WCSPH rates over it (each pair computed once,
added to both particles) equal the rates over cell rows up to rounding, for any number of threads."""
import numba
import numpy as np
import pytest

import lisse
from lisse.neighbours import CellList, Grid, all_pairs
from lisse.neighbours.verlet_list import VerletList, block_count
from lisse.simulation import Simulation


def listed(x3, kind, radius, dim, skin=0.1):
    vl = VerletList(radius, skin)
    cl = CellList(Grid.covering(np.zeros(dim), np.ones(dim), vl.reach, dim))
    order = cl.build(x3)
    order = np.arange(len(x3)) if order is None else order
    xs, ks = x3[order].copy(), kind[order].copy()
    vl.build(xs, ks, cl)
    rows = [vl.pairs(i) for i in range(len(xs))]
    assert all((row > i).all() and (np.diff(row) > 0).all() for i, row in enumerate(rows))  # j > i, once each
    pairs = {frozenset((int(order[i]), int(order[j]))) for i in range(len(xs)) for j in rows[i]}
    assert len(pairs) == sum(len(r) for r in rows)
    return vl, xs, order, pairs


@pytest.mark.parametrize("dim,n", [(1, 300), (2, 700), (3, 900)])
def test_lists_all_pairs_within_reach_but_wall_wall(dim, n):
    rng = np.random.default_rng(7 + dim)
    x = rng.random((n, dim))
    x3 = np.zeros((n, 3))
    x3[:, :dim] = x
    kind = (rng.random(n) < 0.3).astype(np.int8)  # 30 % wall particles
    radius = 0.1 if dim > 1 else 0.02
    vl, _, _, pairs = listed(x3, kind, radius, dim)
    expected = {frozenset((i, j)) for i, j in all_pairs(x, vl.reach) if kind[i] == 0 or kind[j] == 0}
    assert pairs == expected



@pytest.mark.parametrize("dim,n", [(2, 700), (3, 900)])
def test_rows_lie_end_to_end_and_chunks_with_longer_rows_fill_again(dim, n, monkeypatch):
    """The list holds its pairs and nothing else (rows end to end, at most GROW x the pairs
    allocated), built a chunk at a time; a chunk with a row longer than its scratch room
    (rows made denser between builds) is counted and filled again: the pairs stay exactly the
    all-pairs set."""
    import lisse.neighbours.verlet_list as verlet_list

    monkeypatch.setattr(verlet_list, "CHUNK", 64)  # many chunks, so rows straddle none and all pack
    rng = np.random.default_rng(5 + dim)
    x3 = np.zeros((n, 3))
    x3[:, :dim] = rng.random((n, dim))
    kind = np.zeros(n, dtype=np.int8)
    radius = 0.1 if dim == 2 else 0.15
    vl, xs, order, pairs = listed(x3, kind, radius, dim)
    assert vl.longest > verlet_list.ROOM_EXTRA + 2
    assert vl.builds == 1 and vl.overflows >= 1  # the first chunk's room (9) is too small: filled again
    assert vl.longest == vl.counts.max()
    assert np.all(np.diff(vl.offs) >= vl.counts)
    assert vl.nbrs.shape[0] <= 2 * verlet_list.GROW * vl.offs[-1] + 1024
    cl = CellList(Grid.covering(np.zeros(dim), np.ones(dim), vl.reach, dim))
    cl.build(xs)
    before = vl.overflows
    vl.build(xs, kind, cl)  # again, with room from the first build's longest row: no chunk fills twice
    assert vl.overflows == before and np.all(np.diff(vl.offs) >= vl.counts)
    assert {frozenset((int(order[i]), int(order[j]))) for i in range(n) for j in vl.pairs(i)} == pairs
    vl.longest = 1  # as if the last build had only short rows: every chunk's first fill is too small
    vl.build(xs, kind, cl)
    assert vl.overflows == before + 1 and np.all(np.diff(vl.offs) >= vl.counts)
    assert {frozenset((int(order[i]), int(order[j]))) for i in range(n) for j in vl.pairs(i)} == pairs


def test_a_list_without_pairs_builds_again_without_pairs():
    """Rows that were all empty give no room to go by: the next build counts the rows again."""
    x3 = np.zeros((50, 3))
    x3[:, 0] = np.linspace(0.0, 1.0, 50)  # 0.02 apart, the reach 0.011
    kind = np.zeros(50, dtype=np.int8)
    vl, xs, _, pairs = listed(x3, kind, 0.01, 1)
    assert not pairs and vl.longest == 0
    cl = CellList(Grid.covering(np.zeros(1), np.ones(1), vl.reach, 1))
    cl.build(xs)
    vl.build(xs, kind, cl)
    assert np.all(vl.counts == 0) and vl.offs[-1] == 0


@pytest.mark.parametrize("dim,n", [(1, 300), (2, 3000), (3, 2000)])
def test_blocks_share_the_pairs_evenly_and_spill_no_further_than_said(dim, n):
    rng = np.random.default_rng(11 + dim)
    x3 = np.zeros((n, 3))
    x3[:, :dim] = rng.random((n, dim))
    kind = (rng.random(n) < 0.2).astype(np.int8)
    vl, _, _, _ = listed(x3, kind, 0.1 if dim > 1 else 0.02, dim)
    b = vl.bounds
    assert b[0] == 0 and b[-1] == n and (np.diff(b) > 0).all() and len(b) - 1 <= block_count()
    assert len(b) - 1 == block_count()  # rows enough for every block
    per = np.add.reduceat(vl.counts, b[:-1])
    # cut at the quantiles of the pairs: each block within one row's pairs of an even share
    assert np.abs(per - per.sum() / (len(b) - 1)).max() <= vl.counts.max()
    for k in range(len(b) - 1):
        lo, hi = b[k], b[k + 1]
        last = max((int(vl.pairs(i).max()) for i in range(lo, hi) if vl.counts[i]), default=-1)
        assert vl.spill[k] == max(last + 1 - hi, 0)  # exactly how far the block's pairs reach past it
    assert vl.spill.max() > np.diff(b).min()  # some block's pairs reach past the next block


def test_complete_after_moves_within_half_the_skin_and_refused_beyond():
    rng = np.random.default_rng(3)
    n, radius, skin = 800, 0.08, 0.2
    x3 = np.zeros((n, 3))
    x3[:, :2] = 0.1 + 0.8 * rng.random((n, 2))
    kind = np.zeros(n, dtype=np.int8)
    vl, xs, order, pairs = listed(x3, kind, radius, 2, skin)
    # every particle moves by just under skin / 2 x radius, in a random direction
    ang = rng.random(n) * 2 * np.pi
    step = 0.4999 * skin * radius
    moved = xs.copy()
    moved[:, 0] += step * np.cos(ang)
    moved[:, 1] += step * np.sin(ang)
    assert vl.holds(moved, xs)
    now = {frozenset((int(order[i]), int(order[j]))) for i, j in all_pairs(moved[:, :2], radius)}
    assert now <= pairs
    moved[5, 0] += 0.01 * skin * radius  # one particle a little further: the list no longer holds
    assert not vl.holds(moved, xs)
    assert not vl.holds(moved[:-1], xs[:-1])  # a particle taken out: rebuild (indices changed)
    moved[5, 0] = xs[5, 0]
    assert vl.holds(moved, xs)
    assert not vl.holds(moved, xs.copy())  # fields replaced wholesale (a checkpoint): rebuild


def test_wcsph_rates_over_the_list_equal_the_rates_over_cell_rows_for_any_threads():
    case = lisse.builtin_case("dam-break", dp=0.05, t_end=0.1)
    sim = Simulation(case, threads=1)
    sim.run(None)  # a collapsing column: particles out of lattice order, walls and fluid mixed
    s = sim.system
    assert s.pairs is not None and 0 < s.pairs.builds < sim.step  # kept for several steps
    b = s.pairs.bounds  # blocks side by side, some with pairs reaching past the next block
    assert len(b) > 3 and s.pairs.spill.max() > np.diff(b).min()
    s.sort()
    cl = s.cell_list
    listed = {}
    for threads in (1, 2):
        numba.set_num_threads(threads)
        listed[threads] = [a.copy() for a in s.scheme.rates(s.particles, cl)] + [s.scheme.mu_max.copy()]
    numba.set_num_threads(1)
    # each particle's sums in a fixed order: the same to the last bit on 1 and 2 threads
    assert all(np.array_equal(a, b) for a, b in zip(listed[1], listed[2]))
    pairs, cl.pairs = cl.pairs, None
    try:
        rows = [a.copy() for a in s.scheme.rates(s.particles, cl)] + [s.scheme.mu_max.copy()]
    finally:
        cl.pairs = pairs
    # the same terms summed in another order: equal up to rounding (1e-12 of the largest term)
    for a, b in zip(listed[1], rows):
        assert np.abs(a - b).max() <= 1e-12 * np.abs(b).max()
    assert np.array_equal(listed[1][2], rows[2])  # a maximum is exact in any order
    assert np.abs(rows[0]).max() > 1.0  # a non-trivial state


def test_memory_estimate_and_the_cell_row_fallback(monkeypatch):
    import lisse.system
    from lisse.neighbours.verlet_list import list_bytes

    case = lisse.builtin_case("dam-break", dp=0.05, t_end=0.05)
    listed_run = Simulation(case, threads=1)
    s = listed_run.system
    listed_run.run(None)
    held = s.pairs.nbrs.nbytes + s.pairs.offs.nbytes + s.pairs.counts.nbytes
    est = list_bytes(s.particles.n, 2, s.scheme.radius, case.dp)  # at most: wall-wall pairs not taken off
    assert 0.5 * est < held <= est
    # a list over the memory budget is not kept: the loop runs over cell rows, same physics
    monkeypatch.setattr(lisse.system, "LIST_MAX_BYTES_PER_PARTICLE", 10.0)
    rows_run = Simulation(case, threads=1)
    assert rows_run.system.pairs is None and rows_run.system.cell_list.pairs is None
    rows_run.run(None)
    a, b = listed_run.system.particles, rows_run.system.particles
    xa, xb = a.x[np.argsort(a.id)], b.x[np.argsort(b.id)]
    assert listed_run.step == rows_run.step
    # the same sums in another order (the cell-row run sorts at every step): rounding apart
    assert np.abs(xa - xb).max() < 1e-9


def test_a_step_of_2_16_or_more_is_listed_in_three_entries():
    """A neighbour more than 2^16 places ahead in the sorted order (here: 70,000 wall particles on
    a long line lie between two fluid particles one cell row apart) takes an escape and two
    entries; the row reads back exactly."""
    from lisse.neighbours.verlet_list import STEP_MAX

    n_wall = 70_000
    x3 = np.zeros((n_wall + 2, 3))
    x3[:n_wall, 0] = 1.0 + 0.12 * np.arange(n_wall)  # farther apart than the reach: no wall has a neighbour
    x3[:n_wall, 1] = 0.05
    x3[n_wall] = (0.05, 0.05, 0.0)  # fluid A, in the first cell row
    x3[n_wall + 1] = (0.05, 0.13, 0.0)  # fluid B, 0.08 above it, in the next cell row
    kind = np.ones(n_wall + 2, dtype=np.int8)
    kind[n_wall:] = 0
    vl = VerletList(0.1, 0.1)
    cl = CellList(Grid.covering(np.zeros(2), np.array([x3[:, 0].max() + 1.0, 0.3]), vl.reach, 2))
    order = cl.build(x3)
    xs, ks = x3[order].copy(), kind[order].copy()
    vl.build(xs, ks, cl)
    a, b = (int(np.nonzero(order == k)[0][0]) for k in (n_wall, n_wall + 1))
    assert b - a >= STEP_MAX
    assert vl.pairs(a).tolist() == [b] and vl.offs[a + 1] - vl.offs[a] == 3
    assert sum(len(vl.pairs(i)) for i in range(len(xs))) == 1
