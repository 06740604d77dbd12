"""The cell list finds exactly the all-pairs neighbour sets, in 1D, 2D and 3D."""
import numpy as np
import pytest

from lisse.neighbours import CellList, Grid, all_pairs, neighbour_lists


def cell_pairs(x, radius, dim, lo, hi, reach):
    x3 = np.zeros((len(x), 3))
    x3[:, :dim] = x
    cl = CellList(Grid.covering(lo, hi, radius, dim, reach))
    order = cl.build(x3)
    if order is None:  # already sorted
        order = np.arange(len(x3))
    xs = x3[order]
    offs, nbrs = neighbour_lists(cl, xs, radius)
    pairs = set()
    for i in range(len(xs)):
        for j in nbrs[offs[i]:offs[i + 1]]:
            pairs.add((int(order[i]), int(order[j])))
    return pairs


@pytest.mark.parametrize("dim,n", [(1, 300), (2, 700), (3, 900)])
@pytest.mark.parametrize("reach", [1, 2, 3])
def test_random_cloud(dim, n, reach):
    rng = np.random.default_rng(dim * 10 + reach)
    lo, hi = np.zeros(dim), np.ones(dim)
    x = rng.random((n, dim))
    radius = 0.11 if dim > 1 else 0.02
    assert cell_pairs(x, radius, dim, lo, hi, reach) == all_pairs(x, radius)


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_particles_on_cell_edges(dim):
    # A lattice whose spacing divides the cell size: many particles sit exactly on cell faces
    # and many pairs sit exactly at the support radius (which is excluded: r < radius).
    radius = 0.2
    k = 0.05 * np.arange(0, 21 if dim < 3 else 11)
    mesh = np.meshgrid(*([k] * dim), indexing="ij")
    x = np.stack([m.ravel() for m in mesh], axis=1)
    lo, hi = np.zeros(dim), np.ones(dim)
    for reach in (1, 2):
        got = cell_pairs(x, radius, dim, lo, hi, reach)
        assert got == all_pairs(x, radius)
        # also a radius just above a lattice distance
        assert cell_pairs(x, 0.1000001, dim, lo, hi, reach) == all_pairs(x, 0.1000001)


def test_sort_is_stable_and_complete():
    rng = np.random.default_rng(1)
    x = np.zeros((500, 3))
    x[:, :2] = rng.random((500, 2))
    cl = CellList(Grid.covering([0, 0], [1, 1], 0.1, 2))
    order = cl.build(x)
    assert order is not None
    assert sorted(order.tolist()) == list(range(500))
    assert np.all(np.diff(cl.cells) >= 0)
    for c in np.unique(cl.cells):  # within a cell, the original order is kept
        assert np.all(np.diff(order[cl.cells == c]) > 0)
