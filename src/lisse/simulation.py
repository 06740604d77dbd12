"""The Simulation: a Case, its System, an integrator, and the time loop with its callbacks."""
from __future__ import annotations

import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numba
import numpy as np

from . import __version__
from .callbacks import FrameWriter, ProbeRecorder, Progress
from .case import Case
from .integrators import INTEGRATORS, AdaptiveTimeStep
from .io import write_summary
from .system import System


@dataclass
class Result:
    """What a run returns: its summary, its probe series and the final system."""

    summary: dict
    probes: dict
    system: System


def set_threads(n: int | None) -> int:
    """Use n threads for the compiled loops (default: all cores); returns the number used."""
    if n is not None:
        if n < 1 or n > numba.config.NUMBA_NUM_THREADS:
            raise ValueError(f"threads: got {n}; allowed: 1 to {numba.config.NUMBA_NUM_THREADS}")
        numba.set_num_threads(n)
    return numba.get_num_threads()


class Simulation:
    def __init__(self, case: Case, threads: int | None = None):
        self.case = case
        self.threads = set_threads(threads)
        self.system = System(case)
        ts = AdaptiveTimeStep(cfl=case.cfl, h=case.h)
        self.integrator = INTEGRATORS[case.integrator](ts)
        self.integrator.setup(self.system)
        self.t = 0.0
        self.step = 0
        self.dt = 0.0

    def run(self, out: str | os.PathLike | None = None, progress: bool | None = None,
            overwrite: bool = True) -> Result:
        """Run to t_end; write the run folder `out` if given. `progress` None: on a terminal."""
        case, system = self.case, self.system
        out_path = Path(out) if out is not None else None
        if out_path is not None:
            out_path.mkdir(parents=True, exist_ok=True)
        if progress is None:
            progress = sys.stderr.isatty()
        probe_every = case.probe_every or case.t_end / 300.0
        recorder = ProbeRecorder(case.probes, probe_every, out_path)
        callbacks = [recorder]
        writer = None
        if out_path is not None:
            writer = FrameWriter(out_path, case.frames, case.t_end)
            callbacks.append(writer)
        if progress:
            callbacks.append(Progress())
        for cb in callbacks:
            cb.start(self)
        recorder.io_s = 0.0
        if writer is not None:
            writer.io_s = 0.0

        dts = []
        t_wall0 = time.perf_counter()
        t_first = None
        while self.t < case.t_end * (1 - 1e-12):
            system.begin_step()
            self.dt = self.integrator.step(system, self.t, case.t_end - self.t)
            if not np.isfinite(self.dt) or self.dt <= 0:
                raise FloatingPointError(f"time step collapsed to {self.dt!r} at t = {self.t:.6g} s")
            self.t += self.dt
            self.step += 1
            dts.append(self.dt)
            if t_first is None:
                t_first = time.perf_counter()
            for cb in callbacks:
                cb.after_step(self)
        t_wall1 = time.perf_counter()
        for cb in callbacks:
            cb.finish(self)

        loop_s = t_wall1 - t_wall0
        first_s = (t_first or t_wall1) - t_wall0
        n_all = system.n_fluid0 + system.n_wall
        steady_steps = max(self.step - 1, 1)
        steady_s = t_wall1 - (t_first or t_wall0)
        io_s = recorder.io_s + (writer.io_s if writer else 0.0)
        ps = system.particles
        summary = {
            "case": case.name, "dim": case.dim, "dp": case.dp, "h": case.h, "kernel": case.kernel,
            "integrator": case.integrator, "evaluations_per_step": self.integrator.evaluations_per_step,
            "c0": case.sound_speed, "cfl": case.cfl, "alpha": case.alpha, "delta": case.delta,
            "density": case.density, "boundary": case.boundary,
            "n_fluid": system.n_fluid0, "n_boundary": system.n_wall, "n_fluid_final": system.n_fluid,
            "steps": self.step, "t_end": self.t, "dt_min": float(min(dts)) if dts else 0.0,
            "dt_max": float(max(dts)) if dts else 0.0,
            "wall_s": loop_s, "first_step_s": first_s, "io_s": io_s,
            "us_per_particle_step": 1e6 * (steady_s - io_s) / steady_steps / n_all if n_all else 0.0,
            "n_escaped": system.n_escaped, "n_wall_crossings": len(system.crossed_ids),
            "mass_error": float(abs(ps.mass.sum() - system.total_mass0) / system.total_mass0),
            "threads": self.threads, "lisse_version": __version__,
        }
        if out_path is not None:
            write_summary(out_path / "summary.json", summary)
        return Result(summary, recorder.series(), system)
