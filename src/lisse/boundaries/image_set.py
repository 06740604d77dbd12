"""Extended particle sets: the particles plus images of some of them (periodic images,
boundaries/periodic.py; mirror images, boundaries/mirror.py), as the compiled loops see them.

An image set is built before each evaluation (`before_sort(ps)`, then `extend(ps, names,
system)`) and sorted by cell; `restrict` keeps the rows of
the particles themselves (in their own order), `sync` gives every image its source particle's
value after a pass that computed it for all rows (an image's own sum is truncated).
"""
from __future__ import annotations

import numpy as np


class FieldView:
    """A set of particle arrays (particles and images) that the compiled loops read like a
    ParticleSet: `view.x`, `view.rho`, ..., `view.n`."""

    def __init__(self, fields: dict):
        self.fields = fields

    def __getattr__(self, name):
        try:
            return self.__dict__["fields"][name]
        except KeyError:
            raise AttributeError(name) from None

    @property
    def n(self) -> int:
        return self.fields["rho"].shape[0]


class ImageSet:
    """The bookkeeping of an extended set: which row is which particle."""

    def __init__(self):
        self.real_pos = np.zeros(0, dtype=np.int64)  # rows of the extended set that are the particles
        self.real_idx = np.zeros(0, dtype=np.int64)  # and which particle each is
        self.idx = np.zeros(0, dtype=np.int64)  # the source particle of every row

    def before_sort(self, ps) -> None:
        """Called on the particles before they are sorted for an evaluation (periodic images:
        positions wrapped into the domain)."""

    def _index(self, idx: np.ndarray, real: np.ndarray) -> None:
        """Record the sorted extended set: source particle and is-a-particle flag of every row."""
        self.real_pos = np.nonzero(real)[0]
        self.real_idx = idx[self.real_pos]
        self.idx = idx

    def sync(self, *arrays: np.ndarray) -> None:
        """Give the images the values their source particles have in these extended-set arrays."""
        for a in arrays:
            real = self.restrict(a)
            a[:] = real[self.idx]

    def restrict(self, a: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """The rows of an extended-set array `a` that belong to the particles, in their order."""
        if out is None:
            out = np.empty((len(self.real_idx),) + a.shape[1:], dtype=a.dtype)
        out[self.real_idx] = a[self.real_pos]
        return out
