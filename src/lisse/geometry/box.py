"""A box (rectangle in 2D, interval in 1D, cuboid in 3D) filled with particles."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .lattice import lattice


@dataclass(frozen=True)
class Box:
    """The axis-aligned box [lo, hi] [m]."""

    lo: tuple
    hi: tuple

    def __post_init__(self):
        if len(self.lo) != len(self.hi):
            raise ValueError(f"box: lo {self.lo!r} and hi {self.hi!r} have different lengths")
        if any(not (b > a) for a, b in zip(self.lo, self.hi)):
            raise ValueError(f"box: each hi must exceed lo, got lo={self.lo!r} hi={self.hi!r}")

    @property
    def dim(self) -> int:
        return len(self.lo)

    def fill(self, dp: float) -> np.ndarray:
        return lattice(self.lo, self.hi, dp)

    def contains(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x)[:, : self.dim]
        return np.all((x >= np.asarray(self.lo)) & (x <= np.asarray(self.hi)), axis=1)

    def bounds(self):
        return np.asarray(self.lo, dtype=float), np.asarray(self.hi, dtype=float)
