"""The 3D dam break (dam-break-3d, WCSPH) at a chosen number of particles: microseconds per
particle-step, peak memory, bytes per particle, the time to write one frame.

Each size and thread count runs in a fresh process: the case at the dp that gives about N
particles (all particles counted: n(dp) = A / dp^3 + B / dp^2, fluid and walls, fitted to the
counts at dp = 0.04 and 0.03 m; dp = 0.02 m gives 176,786), `--warm` steps to compile and
settle, then `--steps` timed steps; peak resident memory minus what the process held before the
case was built; one frame written as a run writes it (FrameWriter: the default xdmf format, deflate
level 1, every field).

    python benchmarks/bench_3d.py [--sizes 1e5 1e6 4e6] [--threads 1 2] [--steps 20] [--set precision=single]
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

CHILD = r"""
import json, resource, sys, tempfile, time
from pathlib import Path
import numba
import lisse
from lisse.callbacks import FrameWriter
from lisse.simulation import Simulation
dp, threads, warm, steps = float(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
overrides = json.loads(sys.argv[5])
numba.set_num_threads(threads)
rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
t0 = time.perf_counter()
sim = Simulation(lisse.builtin_case("dam-break-3d", dp=dp, t_end=10.0, **overrides))
setup = time.perf_counter() - t0
rss_setup = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
s = sim.system
sch = s.scheme
t, k = 0.0, 0
t0 = time.perf_counter()
while k < warm:
    s.begin_step(); dt = sch.step(s, t, 1.0); s.end_step(dt); t += dt; k += 1
first = time.perf_counter() - t0
t0 = time.perf_counter()
for _ in range(steps):
    s.begin_step(); dt = sch.step(s, t, 1.0); s.end_step(dt); t += dt
loop = time.perf_counter() - t0
rss_steps = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
n = s.particles.n
ps = s.particles
with tempfile.TemporaryDirectory() as d:  # one frame as a run writes it (FrameWriter: id order, fields one at a time)
    sim.t = t
    t0 = time.perf_counter()
    FrameWriter(Path(d), 1, 10.0).write(sim)
    frame = time.perf_counter() - t0
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(json.dumps({"n": n, "dp": dp, "threads": threads, "setup_s": setup, "warm_s": first,
                  "us_per_particle_step": loop / steps / n * 1e6, "peak_mib": peak / 2**20,
                  "bytes_per_particle": (peak - rss0) / n, "frame_s": frame,
                  "b_setup": (rss_setup - rss0) / n, "b_steps": (rss_steps - rss0) / n}))
"""


def dp_for(n_target: float, overrides: dict) -> float:
    """The dp at which dam-break-3d has about n_target particles: n(dp) = A / dp^3 + B / dp^2
    (fluid and walls) through the counts at dp = 0.04 and 0.03 m."""
    import lisse
    from lisse.system import System

    d = (0.04, 0.03)
    n = [System(lisse.builtin_case("dam-break-3d", dp=x, **overrides)).particles.n for x in d]
    # n_k dp_k^3 = A + B dp_k: a line in dp
    y = [nk * x**3 for nk, x in zip(n, d)]
    B = (y[0] - y[1]) / (d[0] - d[1])
    A = y[0] - B * d[0]
    lo, hi = 1e-4, 0.2
    for _ in range(100):  # n(dp) falls with dp: bisect
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if A / mid**3 + B / mid**2 > n_target else (lo, mid)
    return 0.5 * (lo + hi)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", nargs="+", type=float, default=[1e5, 1e6, 4e6])
    ap.add_argument("--threads", nargs="+", type=int, default=[1, 2])
    ap.add_argument("--warm", type=int, default=5)
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a case override, e.g. precision=single")
    a = ap.parse_args()
    overrides = {k: json.loads(v) if v[:1] in "0123456789-[{" else v for k, v in (kv.split("=", 1) for kv in a.set)}
    print(f"host: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}; {' '.join(a.set)}")
    print(f"{'particles':>10} {'threads':>7} {'us/p-step':>9} {'peak MiB':>9} {'B/particle':>10} {'frame s':>7} "
          f"{'set-up s':>8} {'warm-up s':>9} {'B/p set-up':>10} {'B/p steps':>9}")
    for n in a.sizes:
        for th in a.threads:
            r = subprocess.run([sys.executable, "-c", CHILD, repr(dp_for(n, overrides)), str(th), str(a.warm),
                                str(a.steps), json.dumps(overrides)],
                               capture_output=True, text=True, check=False)
            if r.returncode != 0:
                print(f"{int(n):>10} {th:>7} failed: {r.stderr.strip().splitlines()[-1:]}")
                continue
            d = json.loads(r.stdout.strip().splitlines()[-1])
            print(f"{d['n']:>10} {th:>7} {d['us_per_particle_step']:>9.3f} {d['peak_mib']:>9.0f} "
                  f"{d['bytes_per_particle']:>10.0f} {d['frame_s']:>7.2f} {d['setup_s']:>8.1f} {d['warm_s']:>9.1f} "
                  f"{d['b_setup']:>10.0f} {d['b_steps']:>9.0f}",
                  flush=True)


if __name__ == "__main__":
    main()
