"""Callbacks the time loop calls after each step: output frames, probes, progress.

Each callback has `start(sim)`, `after_step(sim)` and `finish(sim)`; each keeps its own schedule,
so the solver has no output or probe branches.
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np

from .io import write_probes_csv
from .io.frames import FRAME_FORMATS
from .io.xdmf import Rows

SCALAR_NAMES = {"T": "temperature", "e": "energy"}


class Callback:
    """Each callback may carry state that a checkpoint saves (`state`) and a resume restores."""

    def state(self) -> dict:
        return {}

    def set_state(self, state: dict) -> None:
        pass

    def start(self, sim) -> None:
        pass

    def after_step(self, sim) -> None:
        pass

    def finish(self, sim) -> None:
        pass


class Every:
    """A schedule: fires at t = 0, interval, 2 interval, ... (at the first step past each)."""

    def __init__(self, interval: float):
        self.interval = interval
        self.k = 0

    def due(self, t: float) -> bool:
        if t >= self.k * self.interval - 1e-12 * max(1.0, abs(t)):
            self.k = int(math.floor(t / self.interval + 1e-9)) + 1
            return True
        return False


class FrameWriter(Callback):
    """Frames and their index, about `frames` over the run plus the first and last, in the
    case's frame format (io/frames.py), fields and precision.

    Each frame lists the particles by creation number. Fields: velocity (3 components), density,
    pressure, kind, id, and temperature / energy where the run has them (`fields`: a subset);
    real fields as float32 with precision "single", positions always as float64; kind as uint8,
    id as int32 while the ids fit."""

    def __init__(self, out: Path, frames: int, t_end: float, fmt: str = "xdmf", fields: tuple = (),
                 precision: str = "single", level: int = 1):
        self.out = Path(out)
        self.every = Every(t_end / frames)
        self.format = FRAME_FORMATS[fmt](level)
        self.fields = tuple(fields)
        self.real = np.float32 if precision == "single" else np.float64
        self.entries: list[dict] = []
        self.io_s = 0.0

    def frame_data(self, system) -> tuple:
        """(points, fields) of a frame in id order, as Rows (io/xdmf.py): each makes the rows of a
        slice when the format asks, so a frame holds a block's copy of a field at a time."""
        ps = system.particles
        order = ps.by_id()
        real = self.real
        n = ps.n
        ids = np.int32 if ps.n == 0 or ps.id.max() < 2**31 else np.int64
        p = np.asarray(system.scheme.p)
        data = {"velocity": lambda sl: ps.v[order[sl]].astype(real),
                "density": lambda sl: ps.rho[order[sl]].astype(real),
                "pressure": lambda sl: p[order[sl]].astype(real),
                "kind": lambda sl: ps.kind[order[sl]].astype(np.uint8),
                "id": lambda sl: ps.id[order[sl]].astype(ids)}
        if system.bodies is not None:  # which body a particle belongs to (-1: none)
            first = system.bodies.first
            data["body"] = lambda sl: np.where(ps.motion[order[sl]] >= first, ps.motion[order[sl]] - first,
                                               -1).astype(np.int32)
        if "phase" in ps.fields:  # each particle's phase number (multiphase cases; walls: the wall phase)
            data["phase"] = lambda sl: ps.phase[order[sl]].astype(np.int8)
        for f in system.scalars:  # temperature "T", specific internal energy "e"
            data[SCALAR_NAMES.get(f, f)] = lambda sl, f=f: ps.fields[f][order[sl]].astype(real)
        wanted = [k for k in data if not self.fields or k in self.fields]
        return Rows(n, lambda sl: ps.x[order[sl], : system.dim]), {k: Rows(n, data[k]) for k in wanted}

    def write(self, sim) -> None:
        t0 = time.perf_counter()
        system = sim.system
        system.refresh()
        points, data = self.frame_data(system)
        self.entries.append(self.format.write(self.out, len(self.entries), sim.t, points, data))
        self.format.write_index(self.out, self.entries)
        self.io_s += time.perf_counter() - t0

    def state(self) -> dict:
        return {"entries": self.entries, "k": self.every.k}

    def set_state(self, state: dict) -> None:
        self.entries = [dict(e) if isinstance(e, dict) else {"t": float(e[0]), "file": str(e[1])}
                        for e in state["entries"]]
        self.every.k = int(state["k"])

    def start(self, sim) -> None:
        if not self.entries:
            self.every.due(sim.t)
            self.write(sim)

    def after_step(self, sim) -> None:
        if self.every.due(sim.t):
            self.write(sim)

    def finish(self, sim) -> None:
        if self.entries[-1]["t"] < sim.t:
            self.write(sim)


class ProbeRecorder(Callback):
    """Samples every probe of the case at a fixed interval of simulated time, and the state of
    each rigid body (bodies.csv: Bodies.COLUMNS, one row per body and sample)."""

    def __init__(self, probes, interval: float, out: Path | None, bodies=None):
        self.probes = list(probes)
        self.every = Every(interval)
        self.rows: list[list[float]] = []
        self.bodies = bodies  # the system's rigid bodies (bodies/coupling.py), or None
        self.body_rows: list[list[float]] = []
        self.out = Path(out) if out is not None else None
        self.io_s = 0.0

    def sample(self, sim) -> None:
        t0 = time.perf_counter()
        sim.system.refresh()
        sim.system.note_wall_crossings()
        self.rows.append([sim.t] + [p.sample(sim.system) for p in self.probes])
        if self.bodies is not None:
            self.body_rows.extend(self.bodies.rows(sim.t))
        self.io_s += time.perf_counter() - t0

    def state(self) -> dict:
        return {"k": self.every.k}

    def set_state(self, state: dict) -> None:
        self.every.k = int(state["k"])

    def start(self, sim) -> None:
        if not self.rows:
            self.every.due(sim.t)
            self.sample(sim)

    def after_step(self, sim) -> None:
        if self.every.due(sim.t):
            self.sample(sim)

    def save(self) -> None:
        if self.out is not None:
            write_probes_csv(self.out / "probes.csv", [p.name for p in self.probes], self.rows)
            if self.bodies is not None:
                write_probes_csv(self.out / "bodies.csv", list(self.bodies.COLUMNS), self.body_rows)

    def finish(self, sim) -> None:
        if self.rows[-1][0] < sim.t:
            self.sample(sim)
        self.save()

    def series(self) -> dict[str, np.ndarray]:
        a = np.array(self.rows, dtype=float)
        out = {"t": a[:, 0]}
        for k, p in enumerate(self.probes):
            out[p.name] = a[:, k + 1]
        return out


class Checkpointer(Callback):
    """Writes checkpoint.h5 (and probes.csv) every `interval` of simulated time and at the end."""

    def __init__(self, out: Path, interval: float):
        self.out = Path(out)
        self.every = Every(interval)
        self.io_s = 0.0
        self.every.due(0.0)

    def state(self) -> dict:
        return {"k": self.every.k}

    def set_state(self, state: dict) -> None:
        self.every.k = int(state["k"])

    def after_step(self, sim) -> None:
        if self.every.due(sim.t):
            t0 = time.perf_counter()
            sim.save_checkpoint(self.out / "checkpoint.h5")
            self.io_s += time.perf_counter() - t0

    def finish(self, sim) -> None:
        sim.save_checkpoint(self.out / "checkpoint.h5")


class Progress(Callback):
    """A one-line progress bar on a terminal: simulated time, dt, steps per second, ETA."""

    def __init__(self, stream=None, every_s: float = 0.25):
        self.stream = stream or sys.stderr
        self.every_s = every_s
        self._last = 0.0

    def start(self, sim) -> None:
        self._t0 = time.perf_counter()
        self._last = self._t0

    def after_step(self, sim) -> None:
        now = time.perf_counter()
        if now - self._last < self.every_s:
            return
        self._last = now
        self._draw(sim, now)

    def _draw(self, sim, now) -> None:
        el = now - self._t0
        frac = min(1.0, sim.t / sim.case.t_end)
        rate = sim.step / el if el > 0 else 0.0
        eta = el * (1 - frac) / frac if frac > 0 else float("nan")
        width = 24
        bar = "#" * int(frac * width) + "-" * (width - int(frac * width))
        note = sim.scheme.progress_note()  # an implicit scheme's iterations a step
        self.stream.write(f"\r[{bar}] t = {sim.t:.4g}/{sim.case.t_end:g} s  dt = {sim.dt:.3g} s  "
                          f"{rate:.0f} steps/s  {note + '  ' if note else ''}ETA {_hms(eta)}   ")
        self.stream.flush()

    def finish(self, sim) -> None:
        self._draw(sim, time.perf_counter())
        self.stream.write("\n")
        self.stream.flush()


def _hms(s: float) -> str:
    if not math.isfinite(s):
        return "--:--"
    s = int(round(s))
    return f"{s // 3600:d}:{s % 3600 // 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60:02d}:{s % 60:02d}"
