"""Throughput of the WCSPH core on the dam break (BENCHMARKS.md): microseconds per particle-step.

    python benchmarks/bench_wcsph.py                 # all three resolutions, 1 and 2 threads
    python benchmarks/bench_wcsph.py --dp 0.00875 --integrator verlet

For each resolution, a fresh process builds the dam break, runs it untimed to t = --t-warm
(default 0.1 s: the column is collapsing and the particles have left their initial lattice,
where branch prediction makes the loops unrealistically fast), then times a fixed number of
steps from there, `--repeats` times per thread count (each repeat from the same state), and
prints the median.
Microseconds per particle-step = loop wall time / steps / all particles (fluid and wall), as the
peers are counted. Also printed: peak resident memory of that process, and the JIT time of the
first step with an empty on-disk cache (cold) and with the cache filled (cached).
Run it on a quiet machine: `uptime` is printed before and after, and with each line the share of
CPU time a virtual machine's host gave to other guests meanwhile (steal), which slows every
timing by about that share. `--full-run` also times the whole `lisse run dam-break`.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

CHILD = r"""
import json, resource, sys, time
import numpy as np, numba
import lisse
from lisse.simulation import Simulation
import copy
dp, integrator, steps, repeats, threads, t_warm = float(sys.argv[1]), sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), [int(t) for t in sys.argv[5].split(',')], float(sys.argv[6])
case = lisse.builtin_case('dam-break', dp=dp, integrator=integrator)
t0 = time.perf_counter()
sim = Simulation(case)
sim.system.begin_step(); sim.integrator.step(sim.system, 0.0, 1.0)
first = time.perf_counter() - t0
out = {'dp': dp, 'n_fluid': sim.system.n_fluid0, 'n_wall': sim.system.n_wall, 'first_step_s': first, 'us': {}}
n = sim.system.n_fluid0 + sim.system.n_wall
t = 0.0
while t < t_warm:
    sim.system.begin_step(); t += sim.integrator.step(sim.system, t, 1.0)
fields = {k: a.copy() for k, a in sim.system.particles.fields.items()}
istate = copy.deepcopy(sim.integrator.state())
for th in threads:
    numba.set_num_threads(th)
    res = []
    for r in range(repeats):
        for k, a in fields.items():
            sim.system.particles.fields[k] = a.copy()
        sim.system.restored()  # as after a checkpoint: cells and neighbour list from the saved state
        sim.integrator.set_state(copy.deepcopy(istate))
        tt = t
        t1 = time.perf_counter()
        for k in range(steps):
            sim.system.begin_step()
            tt += sim.integrator.step(sim.system, tt, 1.0)
        res.append((time.perf_counter() - t1) / steps / n * 1e6)
    out['us'][th] = res
out['t_warm'] = t
out['peak_rss_mb'] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(json.dumps(out))
"""


def cpu_times():
    """The machine's CPU time counters (/proc/stat: user, nice, system, idle, iowait, irq,
    softirq, steal, ...), or None where there is no /proc."""
    try:
        with open("/proc/stat") as f:
            return [int(v) for v in f.readline().split()[1:]]
    except OSError:
        return None


def steal_share(before, after) -> str:
    """The share of CPU time the hypervisor gave to other guests between two readings (a
    virtual machine's hidden load: the timings are slower by about that much)."""
    if before is None or after is None:
        return "n/a"
    d = [b - a for a, b in zip(before, after)]
    return f"{100.0 * d[7] / max(sum(d), 1):.0f} %" if len(d) > 7 else "n/a"


def child(args, dp, threads, env=None):
    cmd = [sys.executable, "-c", CHILD, str(dp), args.integrator, str(args.steps_for(dp)), str(args.repeats), threads,
           str(args.t_warm)]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit(r.stderr)
    return json.loads(r.stdout.strip().splitlines()[-1])


def full_run(threads: str) -> None:
    """The whole `lisse run dam-break` (1.5 s, probes and frames written), as a user runs it."""
    for th in threads.split(","):
        with tempfile.TemporaryDirectory() as out:
            c0 = cpu_times()
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-m", "lisse", "run", "dam-break", "--out", out, "--quiet",
                            "--threads", th], check=True)
            wall = time.perf_counter() - t0
            steal = steal_share(c0, cpu_times())
            with open(os.path.join(out, "summary.json")) as f:
                s = json.load(f)
        print(f"full dam break, {th} thread(s): {wall:.1f} s for the command, time loop {s['wall_s']:.1f} s, "
              f"{s['steps']} steps, {s['us_per_particle_step']:.3f} us per particle-step, escapes {s['n_escaped']}, "
              f"steal {steal}", flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--dp", type=float, nargs="*", default=[0.0175, 0.00875, 0.004375])
    p.add_argument("--integrator", default="leapfrog")
    p.add_argument("--threads", default="1,2")
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--steps", type=int, default=None, help="timed steps (default: about 2e7 particle-steps)")
    p.add_argument("--no-jit", action="store_true", help="skip the cold/cached JIT measurement")
    p.add_argument("--t-warm", type=float, default=0.1, help="simulated time run untimed before timing [s]")
    p.add_argument("--full-run", action="store_true", help="also time the whole `lisse run dam-break`")
    args = p.parse_args()
    args.steps_for = lambda dp: args.steps or max(20, int(2e7 / (6500 * (0.0175 / dp) ** 2 * 1.2)))
    print(f"# lisse WCSPH benchmark: dam break, integrator {args.integrator}, h/dp 1.5, timed after t = {args.t_warm} s; "
          f"uptime: {os.popen('uptime').read().strip()}")
    if not args.no_jit:
        with tempfile.TemporaryDirectory() as cache:
            env = dict(os.environ, NUMBA_CACHE_DIR=cache)
            quick = argparse.Namespace(**{**vars(args), "repeats": 1, "steps": 1, "t_warm": 0.0})
            quick.steps_for = lambda dp: 1
            cold = child(quick, 0.05, "1", env)
            warm = child(quick, 0.05, "1", env)
        print(f"JIT (first step incl. compile): cold {cold['first_step_s']:.1f} s, from on-disk cache {warm['first_step_s']:.2f} s")
    print(f"{'dp [m]':>9} {'fluid':>7} {'wall':>6} {'steps':>6} " + " ".join(f"{'us/ps ' + t + 'T':>12}" for t in args.threads.split(",")) + f" {'peak MB':>8}")
    for dp in args.dp:
        c0 = cpu_times()
        r = child(args, dp, args.threads)
        meds = " ".join(f"{sorted(v)[len(v) // 2]:12.3f}" for v in r["us"].values())
        print(f"{dp:9.6f} {r['n_fluid']:7d} {r['n_wall']:6d} {args.steps_for(dp):6d} {meds} {r['peak_rss_mb']:8.0f}"
              f"   (all repeats: {json.dumps(r['us'])}; steal {steal_share(c0, cpu_times())})", flush=True)
    if args.full_run:
        full_run(args.threads)
    print(f"# uptime after: {os.popen('uptime').read().strip()}")


if __name__ == "__main__":
    main()
