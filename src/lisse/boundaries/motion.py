"""Prescribed wall motion: a wall body's particles follow a given path, and carry its velocity.

Each motion maps a body point X (its position at t = 0) to its position x(X, t) and velocity at
time t, and starts from rest at its t = 0 position (`acceleration` gives the second derivative, used by
ghost walls):

  Sinusoid(amplitude A [m], period T [s], phase phi [deg]):  translation
      x = X + A (sin(w t + phi) - sin phi),  v = A w cos(w t + phi),  w = 2 pi / T
      (phase 90: x = X + A (cos w t - 1), the tank motion of Faltinsen et al. 2000, at rest at t = 0);
  Table(times [s], positions [m]): translation by the displacement interpolated linearly between
      the table rows (the first row's displacement is subtracted, so the body starts where it is),
      the velocity the slope of the row interval; held at the last row after it;
  Rotation(centre [m], amplitude [deg], period [s], phase [deg]): 2D rotation about `centre` by
      theta = theta_A (sin(w t + phi) - sin phi), v = theta' e_z x (x - centre).

The wall model (dynamic boundary particles) is unchanged: moving wall particles take part in the
continuity equation with their velocity, so a wall that approaches the fluid compresses it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Sinusoid:
    amplitude: tuple
    period: float
    phase: float = 0.0

    def __post_init__(self):
        if not (math.isfinite(self.period) and self.period > 0):
            raise ValueError(f"motion.period: got {self.period!r}; allowed: a number > 0")

    def _w(self):
        return 2 * math.pi / self.period, math.radians(self.phase)

    def position(self, X, t):
        w, ph = self._w()
        out = np.array(X, dtype=float, copy=True)
        out[:, : len(self.amplitude)] += np.asarray(self.amplitude) * (math.sin(w * t + ph) - math.sin(ph))
        return out

    def velocity(self, X, t):
        w, ph = self._w()
        out = np.zeros_like(np.asarray(X, dtype=float))
        out[:, : len(self.amplitude)] = np.asarray(self.amplitude) * w * math.cos(w * t + ph)
        return out

    def acceleration(self, X, t):
        w, ph = self._w()
        out = np.zeros_like(np.asarray(X, dtype=float))
        out[:, : len(self.amplitude)] = -np.asarray(self.amplitude) * w * w * math.sin(w * t + ph)
        return out

    def to_body(self, x, t):
        """The body point now at x (the inverse of `position`)."""
        w, ph = self._w()
        out = np.array(x, dtype=float, copy=True)
        out[:, : len(self.amplitude)] -= np.asarray(self.amplitude) * (math.sin(w * t + ph) - math.sin(ph))
        return out

    def reach(self) -> float:
        """The largest distance a body point moves [m]."""
        return 2.0 * float(np.linalg.norm(self.amplitude))


@dataclass(frozen=True)
class Table:
    times: tuple
    positions: tuple

    def __post_init__(self):
        t = np.asarray(self.times, dtype=float)
        if t.ndim != 1 or len(t) < 2 or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
            raise ValueError(f"motion.times: got {list(self.times)!r}; allowed: at least 2 increasing times")
        p = np.asarray(self.positions, dtype=float)
        if p.ndim != 2 or p.shape[0] != len(t) or not np.all(np.isfinite(p)):
            raise ValueError(f"motion.positions: got {len(self.positions)} rows; allowed: one [x, y(, z)] row per "
                             f"time ({len(t)})")

    def _disp(self, t):
        ts = np.asarray(self.times, float)
        ps = np.asarray(self.positions, float) - np.asarray(self.positions[0], float)
        d = np.array([np.interp(t, ts, ps[:, k]) for k in range(ps.shape[1])])
        k = int(np.clip(np.searchsorted(ts, t, side="right") - 1, 0, len(ts) - 2))
        v = (ps[k + 1] - ps[k]) / (ts[k + 1] - ts[k]) if ts[0] <= t < ts[-1] else np.zeros(ps.shape[1])
        return d, v

    def position(self, X, t):
        d, _ = self._disp(t)
        out = np.array(X, dtype=float, copy=True)
        out[:, : len(d)] += d
        return out

    def velocity(self, X, t):
        _, v = self._disp(t)
        out = np.zeros_like(np.asarray(X, dtype=float))
        out[:, : len(v)] = v
        return out

    def acceleration(self, X, t):
        return np.zeros_like(np.asarray(X, dtype=float))  # piecewise-linear path: 0 between rows

    def to_body(self, x, t):
        d, _ = self._disp(t)
        out = np.array(x, dtype=float, copy=True)
        out[:, : len(d)] -= d
        return out

    def reach(self) -> float:
        ps = np.asarray(self.positions, float) - np.asarray(self.positions[0], float)
        return float(np.linalg.norm(ps, axis=1).max())


@dataclass(frozen=True)
class Rotation:
    centre: tuple
    amplitude: float  # [deg]
    period: float
    phase: float = 0.0

    def __post_init__(self):
        if not (math.isfinite(self.period) and self.period > 0):
            raise ValueError(f"motion.period: got {self.period!r}; allowed: a number > 0")
        if len(self.centre) != 2:
            raise ValueError(f"motion.centre: got {self.centre!r}; allowed: a 2D point (rotation is 2D)")

    def _angle(self, t):
        w, ph = 2 * math.pi / self.period, math.radians(self.phase)
        a = math.radians(self.amplitude)
        return a * (math.sin(w * t + ph) - math.sin(ph)), a * w * math.cos(w * t + ph)

    def _rotate(self, x, th):
        c = np.asarray(self.centre, float)
        out = np.array(x, dtype=float, copy=True)
        r = out[:, :2] - c
        cs, sn = math.cos(th), math.sin(th)
        out[:, 0] = c[0] + cs * r[:, 0] - sn * r[:, 1]
        out[:, 1] = c[1] + sn * r[:, 0] + cs * r[:, 1]
        return out

    def position(self, X, t):
        return self._rotate(X, self._angle(t)[0])

    def velocity(self, X, t):
        th, om = self._angle(t)
        x = self._rotate(X, th)
        c = np.asarray(self.centre, float)
        out = np.zeros_like(x)
        out[:, 0] = -om * (x[:, 1] - c[1])
        out[:, 1] = om * (x[:, 0] - c[0])
        return out

    def acceleration(self, X, t):
        th, om = self._angle(t)
        w, ph = 2 * math.pi / self.period, math.radians(self.phase)
        alpha = -math.radians(self.amplitude) * w * w * math.sin(w * t + ph)
        x = self._rotate(X, th)
        c = np.asarray(self.centre, float)
        r0, r1 = x[:, 0] - c[0], x[:, 1] - c[1]
        out = np.zeros_like(x)
        out[:, 0] = -alpha * r1 - om * om * r0
        out[:, 1] = alpha * r0 - om * om * r1
        return out

    def to_body(self, x, t):
        return self._rotate(x, -self._angle(t)[0])

    def rotate_vectors(self, vec, t):
        """Vectors (N, 3) turned with the body (the wall particles' mirror offsets)."""
        th = self._angle(t)[0]
        cs, sn = math.cos(th), math.sin(th)
        out = np.array(vec, dtype=float, copy=True)
        out[:, 0] = cs * vec[:, 0] - sn * vec[:, 1]
        out[:, 1] = sn * vec[:, 0] + cs * vec[:, 1]
        return out

    def reach(self) -> float:
        return float("inf")  # bounded by the body's size: the domain takes the body's radius


MOTIONS = {"sinusoid": Sinusoid, "table": Table, "rotation": Rotation}
