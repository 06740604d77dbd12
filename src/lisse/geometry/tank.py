"""A tank: walls of wall particles around a box-shaped interior, with an open top.

The wall particles are the lattice points (at the fluid's spacing dp and aligned with it) of the
interior grown by `layers` * dp on every side except the top, less those inside the interior.
The wall surfaces are the faces of the interior box: the first layer of wall particles lies
dp/2 behind them, like the first layer of fluid in front of them.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .lattice import lattice


@dataclass(frozen=True)
class Tank:
    lo: tuple  # lower corner of the interior [m]
    hi: tuple  # upper corner of the interior; the top (last axis) is open [m]
    layers: int | None = None  # layers of wall particles; default: enough to fill the kernel support

    def __post_init__(self):
        if len(self.lo) != len(self.hi) or any(not (b > a) for a, b in zip(self.lo, self.hi)):
            raise ValueError(f"tank: each hi must exceed lo, got lo={self.lo!r} hi={self.hi!r}")
        if self.layers is not None and (isinstance(self.layers, bool) or not isinstance(self.layers, int)
                                        or self.layers < 1):
            raise ValueError(f"tank: layers must be an integer >= 1, got {self.layers!r}")

    @property
    def dim(self) -> int:
        return len(self.lo)

    def fill(self, dp: float, layers: int) -> np.ndarray:
        lo = np.asarray(self.lo, dtype=float)
        hi = np.asarray(self.hi, dtype=float)
        grow_lo = lo - layers * dp
        grow_hi = hi + layers * dp
        grow_hi[-1] = hi[-1]
        pts = lattice(grow_lo, grow_hi, dp)
        inside = np.all((pts > lo) & (pts < hi), axis=1)
        return pts[~inside]

    def outer_bounds(self, dp: float, layers: int, headroom: float = 2.0):
        """The domain: the walls' outer box, with the open top raised by `headroom` x height."""
        lo = np.asarray(self.lo, dtype=float) - layers * dp
        hi = np.asarray(self.hi, dtype=float) + layers * dp
        hi[-1] = self.hi[-1] + headroom * (self.hi[-1] - self.lo[-1])
        return lo, hi

    def penetrated(self, x: np.ndarray, dp: float) -> np.ndarray:
        """True for positions deeper inside a wall than its first layer of particles
        (more than dp/2 beyond a wall surface, the open top excepted)."""
        d = self.dim
        lo = np.asarray(self.lo) - 0.5 * dp
        hi = np.asarray(self.hi) + 0.5 * dp
        x = x[:, :d]
        out = np.any(x < lo, axis=1)
        if d > 1:
            out |= np.any(x[:, :-1] > hi[:-1], axis=1)
        else:
            out |= x[:, 0] > hi[0]
        # Above the open top the side walls end: only positions below the rim count.
        below_rim = x[:, -1] <= self.hi[-1] if d > 1 else np.ones(len(x), bool)
        return out & below_rim
