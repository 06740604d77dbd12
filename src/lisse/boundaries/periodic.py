"""Periodic boundaries by image particles (the periodic images of Allen & Tildesley 1987, as
PySPH and DualSPHysics use them for SPH).

Along each periodic axis d of a domain [lo, hi] (period L = hi - lo), positions are wrapped into
[lo, hi); every particle within one support radius r of a periodic face gets an image shifted by
+-L, a copy of all its fields. Images of images cover the corners when two or three axes are
periodic. The rates are then computed over the real particles and their images together, with
the same compiled loops as without periodicity, and kept for the real particles only: a particle
near x = lo sees its neighbours near x = hi through their images, at the right distance.

The period must be at least 2 r (an image must never be its own neighbour twice).
"""
from __future__ import annotations

import numpy as np

from ..neighbours import CellList, Grid
from .image_set import FieldView, ImageSet

AXIS_INDEX = {"x": 0, "y": 1, "z": 2}


class PeriodicImages(ImageSet):
    """Wraps positions into the domain and builds the real + image particle set."""

    def __init__(self, axes, lo, hi, radius: float, dim: int, cell_list=CellList):
        """cell_list(grid): makes the image set's cell list (the System passes its backend's)."""
        self.axes = tuple(AXIS_INDEX[a] if isinstance(a, str) else int(a) for a in axes)
        self.lo = np.zeros(3)
        self.hi = np.zeros(3)
        self.lo[:dim] = lo
        self.hi[:dim] = hi
        self.period = self.hi - self.lo
        self.radius = radius
        for d in self.axes:
            if self.period[d] < 2 * radius:
                raise ValueError(f"periodic: the period along {'xyz'[d]} ({self.period[d]:g} m) is shorter than two "
                                 f"kernel supports ({2 * radius:g} m)")
        glo, ghi = self.lo[:dim].copy(), self.hi[:dim].copy()
        for d in self.axes:
            glo[d] -= radius
            ghi[d] += radius
        self.cell_list = cell_list(Grid.covering(glo, ghi, radius, dim))
        super().__init__()

    def wrap(self, x: np.ndarray) -> None:
        """Positions into [lo, hi) along every periodic axis (in place)."""
        for d in self.axes:
            x[:, d] = self.lo[d] + np.mod(x[:, d] - self.lo[d], self.period[d])

    def before_sort(self, ps) -> None:
        self.wrap(ps.x)

    def extend(self, ps, names, system=None) -> FieldView:
        """The real particles of `ps` and their images, sorted by cell: fields `names` and x
        (`system` is not needed: the period is fixed)."""
        n = ps.n
        x = ps.x
        idx = np.arange(n)
        shift = np.zeros((n, 3))
        r = self.radius
        for d in self.axes:
            xd = x[idx, d] + shift[:, d]
            low = xd < self.lo[d] + r
            high = xd >= self.hi[d] - r
            up = shift[low].copy()
            up[:, d] += self.period[d]
            down = shift[high].copy()
            down[:, d] -= self.period[d]
            idx = np.concatenate([idx, idx[low], idx[high]])
            shift = np.concatenate([shift, up, down])
        xe = x[idx] + shift
        real = np.arange(len(idx)) < n
        order = self.cell_list.build(xe)
        if order is not None:
            idx, xe, real = idx[order], xe[order], real[order]
        fields = {name: ps.fields[name][idx] for name in names if name != "x"}
        fields["x"] = xe
        self._index(idx, real)
        return FieldView(fields)
