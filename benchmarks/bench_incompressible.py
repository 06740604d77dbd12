"""Schemes side by side on one case, paired in time: weakly-compressible against incompressible.

    python benchmarks/bench_incompressible.py                         # the dam break, wcsph vs dfsph
    python benchmarks/bench_incompressible.py --case hydrostatic --t-end 10 --threads 1
    python benchmarks/bench_incompressible.py --set dp=0.035 --set-b cfl=0.4

One process per scheme (A: --a, default wcsph; B: --b, default dfsph; a lisse from before dfsph
was registered gets it registered in its process), each building the built-in case with its scheme
and advancing it in turns of --turn seconds of simulated time (default 0.05 s), so that both see
the same machine within seconds and over the same stretch of the flow (a shared host drifts by
1.5x within the hour: benchmarks/paired_ab.py). Timed: the whole step of the time loop but the
output (the health check, the good state every 50 steps, the probes, sampled as a run samples
them). The first turn of each compiles or loads the cache and is timed apart. Printed per
scheme: wall time to t_end, steps, time per step, the solver's iterations where it has any, the
wall crossings and escapes, and the case's metric where it has one (the dam break's front
against Martin & Moyce, the hydrostatic floor gauge's mean and standard deviation over the last
second against rho0 g H); then B / A of the totals and the median of the per-turn ratios.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

from paired_ab import _value, ratio_line  # (the script's folder is on the path)

CHILD = r"""
import json, sys, time
import numba
import numpy as np
import lisse
from lisse.schemes import SCHEMES
from lisse.simulation import Simulation
from lisse.callbacks import ProbeRecorder
if "dfsph" not in SCHEMES:  # a lisse from before its registration: this process registers it
    from lisse.schemes.dfsph import DFSPH
    SCHEMES["dfsph"] = DFSPH
threads, t_end, name = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
overrides = json.loads(sys.argv[4])
numba.set_num_threads(threads)
sim = Simulation(lisse.builtin_case(name, t_end=t_end, **overrides))
s = sim.system
check = lambda: s.backend.health(s.particles, s.density_bounds())
rec = ProbeRecorder(sim.case.probes, sim.case.probe_every or t_end / 300.0, None)
sim.callbacks = [rec]
rec.start(sim)
t = 0.0
for line in sys.stdin:
    if line.strip() == "end":
        break
    target = min(float(line), t_end)
    t0 = time.perf_counter()
    steps = 0
    while t < target * (1 - 1e-12):
        s.begin_step()
        dt = sim.scheme.step(s, t, t_end - t)
        t += dt
        steps += 1
        s.end_step(dt)
        sim.t, sim.dt = t, dt
        sim.step += 1
        report = check()
        if report is not None:
            raise SystemExit(f"{name}: blew up at t = {t:.4g} s: {report}")
        if sim.step % 50 == 0:
            sim._snapshot()
        rec.after_step(sim)
    print(json.dumps({"s": time.perf_counter() - t0, "steps": steps, "t": t}), flush=True)
rec.finish(sim)
out = {"n": s.particles.n, "crossings": len(s.crossed_ids), "escaped": len(s.escape_rows())}
series = rec.series()
if "front" in series:
    from lisse.validate.reference import dam_break_front_error
    try:
        out["front_rms"] = dam_break_front_error(series["t"], series["front"])["rms_rel"]
    except ValueError:  # a run shorter than the record
        pass
if "bottom" in series:
    late = series["t"] >= t_end - 1.0
    rgh = sim.case.rho0 * sim.case.g_norm * sim.case.depth
    p = series["bottom"][late]
    out["floor_mean"] = float(np.nanmean(p) / rgh)
    out["floor_std"] = float(np.nanstd(p) / rgh)
if hasattr(sim.scheme, "summary_numbers"):
    out.update({k: v for k, v in sim.scheme.summary_numbers().items() if k.endswith(("mean", "max", "steps"))})
print(json.dumps(out), flush=True)
"""


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--a", default="wcsph", help="scheme A, the reference (default wcsph)")
    ap.add_argument("--b", default="dfsph", help="scheme B (default dfsph)")
    ap.add_argument("--case", default="dam-break")
    ap.add_argument("--t-end", type=float, default=1.5)
    ap.add_argument("--turn", type=float, default=0.05, help="simulated time per turn [s] (default 0.05)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a case override for both")
    ap.add_argument("--set-b", action="append", default=[], metavar="KEY=VALUE", help="a case override for B only")
    args = ap.parse_args(argv)
    procs = {}
    for side, scheme in (("A", args.a), ("B", args.b)):
        sets = dict((k, _value(v)) for k, v in (kv.split("=", 1) for kv in args.set + (args.set_b if side == "B" else [])))
        sets["scheme"] = scheme
        procs[side] = subprocess.Popen([sys.executable, "-c", CHILD, str(args.threads), str(args.t_end), args.case,
                                        json.dumps(sets)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)

    def ask(side, line):
        p = procs[side]
        p.stdin.write(line + "\n")
        p.stdin.flush()
        reply = p.stdout.readline()
        if not reply:
            raise SystemExit(f"bench_incompressible: scheme {side} stopped (see its message above)")
        return json.loads(reply)

    first = {side: ask(side, f"{args.turn}") for side in procs}  # compiles: timed apart
    total = {side: 0.0 for side in procs}
    steps = {side: first[side]["steps"] for side in procs}
    ratios = []
    t = args.turn
    while t < args.t_end * (1 - 1e-12):
        t = min(t + args.turn, args.t_end)
        r = {side: ask(side, f"{t}") for side in procs}
        for side, x in r.items():
            total[side] += x["s"]
            steps[side] += x["steps"]
        ratios.append(r["B"]["s"] / r["A"]["s"])
    final = {side: ask(side, "end") for side in procs}
    for p in procs.values():
        p.wait()
    print(f"# {args.case} {' '.join(args.set)}{' (B: ' + ' '.join(args.set_b) + ')' if args.set_b else ''} to "
          f"t = {args.t_end} s, {args.threads} thread(s), turns of {args.turn} s (the first, compiling, apart); "
          f"load average {os.getloadavg()[0]:.2f}")
    for side, scheme in (("A", args.a), ("B", args.b)):
        f = final[side]
        extra = ", ".join(f"{k} {v:.4g}" for k, v in f.items() if k not in ("n",))
        print(f"{side} {scheme:>6s}: {total[side] + first[side]['s']:.2f} s ({first[side]['s']:.2f} s the first turn), "
              f"{steps[side]} steps, {1e3 * total[side] / max(steps[side] - first[side]['steps'], 1):.3f} ms a step "
              f"after the first turn, {f['n']} particles; {extra}")
    print(ratio_line("B / A after the first turn", total["B"], total["A"], ratios))
    return 0


if __name__ == "__main__":
    sys.exit(main())
