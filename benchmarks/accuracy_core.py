"""Full-resolution accuracy of the core cases (what docs/results.md reports).

    python benchmarks/accuracy_core.py [--threads 2] [--case hydrostatic|dam-break] [--set key=value ...]

hydrostatic: the floor gauge averaged over t in [9, 10] s against rho0 g H = 9810 Pa, the
largest fluid speed at 10 s against sqrt(g H), escapes.
dam-break: the surge front against Martin & Moyce (1952) Table 2 for T <= 3 (relative RMS),
escapes, wall time.
"""
import argparse
import json
import math

import numpy as np

import lisse
from lisse.case import apply_overrides
from lisse.validate import dam_break_front_error


def run(name, threads, sets):
    from lisse.simulation import Simulation

    return Simulation(apply_overrides(lisse.builtin_case(name), sets), threads=threads).run(progress=False)


def hydrostatic(threads, overrides):
    r = run("hydrostatic", threads, overrides)
    t, p = r.probes["t"], r.probes["bottom"]
    t_end = r.summary["t_end"]
    mean = float(p[t >= t_end - 1.0].mean())
    ps = r.system.particles
    fluid = ps.kind == 0
    vmax = float(np.sqrt((ps.v[fluid] ** 2).sum(axis=1)).max())
    return {"bottom_mean_last_1s_Pa": mean, "bottom_error": (mean - 9810.0) / 9810.0,
            "vmax_over_sqrt_gH": vmax / math.sqrt(9.81), **pick(r.summary)}


def dam_break(threads, overrides):
    r = run("dam-break", threads, overrides)
    e = dam_break_front_error(r.probes["t"], r.probes["front"])
    return {"front_rms_rel": e["rms_rel"], "front_mean_rel": e["mean_rel"],
            "front_Z": dict(zip(np.round(e["T"], 2).tolist(), np.round(e["Z_sim"], 3).tolist())), **pick(r.summary)}


def pick(s):
    keys = ("dp", "n_fluid", "n_boundary", "steps", "wall_s", "us_per_particle_step", "n_escaped",
            "n_wall_crossings", "mass_error", "integrator", "threads")
    return {k: s[k] for k in keys}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--case", choices=["hydrostatic", "dam-break"], action="append")
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    overrides = a.set
    for name in a.case or ["hydrostatic", "dam-break"]:
        fn = hydrostatic if name == "hydrostatic" else dam_break
        print(name, json.dumps(fn(a.threads, overrides)), flush=True)


if __name__ == "__main__":
    main()
