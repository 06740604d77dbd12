"""The run folder: what `lisse run` writes and `lisse.load_run` reads back.

  particles.xdmf, particles_NNNN.h5   frames (position, velocity, density, pressure, kind, id);
                                      or particles.pvd, particles_NNNN.vtu (io/frames.py)
  probes.csv                          header row `t,<probe>,...`, one row per sample, SI units
  bodies.csv                          rigid bodies: `t,body,x,y,z,qw,...` one row per body and sample
  summary.json                        the run's facts (case, sizes, steps, timings, escapes, ...)
"""
from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .atomic import write_text
from .frames import find_index


def write_probes_csv(path, names: list[str], rows: list[list[float]]) -> None:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["t", *names])
    for r in rows:
        w.writerow([f"{v:.10g}" for v in r])
    write_text(path, buf.getvalue())


def write_summary(path, summary: dict) -> None:
    write_text(path, json.dumps(summary, indent=2, sort_keys=True) + "\n")


@dataclass
class Run:
    """A finished (or stopped) run read from its folder."""

    path: Path
    summary: dict
    probes: dict
    times: np.ndarray
    _files: list
    _format: type | None = None
    bodies: dict | None = None  # bodies.csv by column (t, body, x, y, z, qw, ..., angle, vx, ..., tz), or None

    def body(self, k: int) -> dict:
        """The rows of rigid body k of bodies.csv, by column: t [s], x y z [m], qw qx qy qz,
        angle [deg] (about z), vx vy vz [m/s], wx wy wz [rad/s], fx fy fz [N], tx ty tz [N m]."""
        if not self.bodies:
            raise KeyError(f"{self.path}: the run has no rigid bodies (no bodies.csv)")
        sel = self.bodies["body"] == k
        return {name: col[sel] for name, col in self.bodies.items()}

    def frame(self, k: int) -> dict:
        """Frame k (k = -1 the last): x (N x dim), v, rho, p, kind, id as numpy arrays, and T
        (temperature), e (specific internal energy), body (rigid body number) and phase (phase
        number) where the run has them."""
        points, data = self._format.read_frame(self._files[k])
        dim = int(self.summary.get("dim", 3))
        out = {"x": points[:, :dim], "v": data["velocity"][:, :dim], "rho": data["density"],
               "p": data["pressure"], "kind": data["kind"], "id": data["id"], "t": float(self.times[k])}
        for key, name in (("T", "temperature"), ("e", "energy"), ("body", "body"), ("phase", "phase")):
            if name in data:
                out[key] = data[name]
        return out

    def __len__(self) -> int:
        return len(self._files)


def load_run(path) -> Run:
    """Read a run folder written by `lisse run` / `Simulation.run`."""
    path = Path(path)
    if not (path / "summary.json").is_file():
        raise FileNotFoundError(f"{path}: not a lisse run folder (no summary.json)")
    summary = json.loads((path / "summary.json").read_text())
    probes = _read_columns(path / "probes.csv") or {}
    fmt, index = find_index(path)
    entries = fmt.read_index(index) if fmt is not None else []
    return Run(path, summary, probes, np.array([t for t, _ in entries]), [f for _, f in entries], fmt,
               _read_columns(path / "bodies.csv"))


def _read_columns(file: Path) -> dict | None:
    """A CSV file with a header row, as {column: float array}; None where there is no file."""
    if not file.is_file():
        return None
    out: dict[str, np.ndarray] = {}
    with open(file, newline="") as fh:
        rows = list(csv.reader(fh))
    if rows:
        cols = list(zip(*rows[1:])) if len(rows) > 1 else [[] for _ in rows[0]]
        for name, col in zip(rows[0], cols):
            out[name] = np.array(col, dtype=float)
    return out
