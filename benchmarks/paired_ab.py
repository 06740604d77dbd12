"""Paired comparison of two revisions on the whole dam break, for a machine whose speed drifts.

    python benchmarks/paired_ab.py 8fea61a HEAD              # 2 threads, the full 1.5 s
    python benchmarks/paired_ab.py main WORKTREE --threads 1 --t-end 0.5
    python benchmarks/paired_ab.py main WORKTREE --case hydrostatic --t-end 1 --whole
    python benchmarks/paired_ab.py WORKTREE WORKTREE --case dam-break-3d --set dp=0.03 --set-b precision=single

Separate full runs of two revisions, one after the other, compare the machine's speed at two
times as much as the code: on a virtual machine whose host speed changes by 1.5x within the hour
(at 0 % reported steal), alternating full runs of a minute each did not show a 5 % change. Here
two processes, one per revision (`git archive REV src`, or WORKTREE for the working tree), each
build the built-in dam break and advance it in turns of --chunk steps (default 200), so both see
the same machine within seconds and over the same stretch of the flow. Printed: each revision's
time per step and per particle-step over the whole run, the ratio of the totals (B / A) and the
median and quartiles of the per-turn ratios. Only the time loop's compute is timed (no output,
no probes, no health check), or with --whole the whole step of the time loop but the output
(the health check, the good state every 50 steps, the probes). The first turn of each process compiles (or loads the on-disk cache
of its copy) and is not counted.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

CHILD = r"""
import json, sys, time
import numba
import lisse
from lisse.simulation import Simulation
threads, t_end, name, whole = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3], sys.argv[4] == '1'
overrides = json.loads(sys.argv[5])
numba.set_num_threads(threads)
sim = Simulation(lisse.builtin_case(name, t_end=t_end, **overrides))
s = sim.system
step = sim.scheme.step if hasattr(sim, 'scheme') else sim.integrator.step  # (revisions before the scheme seam)
if hasattr(s, 'backend'):
    check = lambda: s.backend.health(s.particles, s.density_bounds())
else:
    from lisse import health
    check = lambda: health.check(s.particles, sim.case.rho0, s.density_bounds())
if whole:  # the whole step of the time loop: health check, good state every 50 steps, probes
    from lisse.callbacks import ProbeRecorder
    rec = ProbeRecorder(sim.case.probes, sim.case.probe_every or t_end / 300.0, None)
    sim.callbacks = [rec]
    rec.start(sim)
t = 0.0
for line in sys.stdin:
    k = int(line)
    t0 = time.perf_counter()
    steps = 0
    while steps < k and t < t_end * (1 - 1e-12):
        s.begin_step()
        dt = step(s, t, t_end - t)
        t += dt
        steps += 1
        if whole:
            s.end_step(dt)
            sim.t, sim.dt = t, dt
            sim.step += 1
            check()
            if sim.step % 50 == 0:
                sim._snapshot()
            rec.after_step(sim)
    print(json.dumps({'s': time.perf_counter() - t0, 'steps': steps, 't': t, 'n': s.n_fluid0 + s.n_wall,
                      'from': lisse.__file__}), flush=True)
"""


def source_tree(rev: str, root: Path, tmp: Path) -> Path:
    """The src folder of revision `rev` (WORKTREE: the working tree as it is)."""
    if rev == "WORKTREE":
        return root / "src"
    out = tmp / rev.replace("/", "_")
    out.mkdir()
    archive = subprocess.run(["git", "-C", str(root), "archive", rev, "src"], check=True, capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(out)], input=archive, check=True)
    return out / "src"


def ratio_line(label: str, b: float, a: float, ratios) -> str:
    """The summary line of a paired run: the ratio of the totals b / a and the median and
    quartiles of the per-turn ratios."""
    q = np.percentile(ratios, [25, 50, 75]) if ratios else [float("nan")] * 3
    return (f"{label}: total {b / a:.3f}; per turn median {q[1]:.3f} (quartiles {q[0]:.3f}, {q[2]:.3f}; "
            f"{len(ratios)} turns)")


def _value(text: str):
    """A --set value: JSON (numbers, lists, quoted strings) or else the text itself."""
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a", help="revision A (the reference), or WORKTREE")
    ap.add_argument("b", help="revision B, or WORKTREE")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--t-end", type=float, default=1.5, help="simulated time [s] (default 1.5, the whole case)")
    ap.add_argument("--chunk", type=int, default=200, help="steps per turn (default 200)")
    ap.add_argument("--case", default="dam-break", help="the built-in case (default dam-break)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a case override, e.g. dp=0.00875")
    ap.add_argument("--set-b", action="append", default=[], metavar="KEY=VALUE",
                    help="a case override for B only (A and B may then be the same revision)")
    ap.add_argument("--whole", action="store_true", help="time the whole step of the time loop (health check, "
                    "good state, probes), not only the scheme's step")
    args = ap.parse_args(argv)
    root = Path(__file__).resolve().parent.parent
    with tempfile.TemporaryDirectory() as tmp:
        procs = {}
        trees = {}
        label = {"A": args.a, "B": args.b}
        for side, rev in label.items():
            if rev not in trees:
                trees[rev] = source_tree(rev, root, Path(tmp))
            env = dict(os.environ, PYTHONPATH=str(trees[rev]))
            sets = args.set + (args.set_b if side == "B" else [])
            overrides = json.dumps({k: _value(v) for k, v in (kv.split("=", 1) for kv in sets)})
            procs[side] = subprocess.Popen([sys.executable, "-c", CHILD, str(args.threads), str(args.t_end), args.case,
                                           "1" if args.whole else "0", overrides], env=env,
                                          stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)

        def turn(rev, k):
            p = procs[rev]
            p.stdin.write(f"{k}\n")
            p.stdin.flush()
            return json.loads(p.stdout.readline())

        for side in procs:  # compile, or load the cache: not counted
            where = turn(side, 1)["from"]
            if label[side] != "WORKTREE" and not where.startswith(tmp):  # an installed lisse shadowed the copy
                raise SystemExit(f"paired_ab: revision {label[side]} ran the lisse at {where}, not its copy")
        total = {rev: 0.0 for rev in procs}
        steps = {rev: 0 for rev in procs}
        ratios = []
        done = False
        while not done:
            r = {rev: turn(rev, args.chunk) for rev in procs}
            for rev, x in r.items():
                total[rev] += x["s"]
                steps[rev] += x["steps"]
            if all(x["steps"] == args.chunk for x in r.values()):
                ratios.append(r["B"]["s"] / r["A"]["s"])
            done = any(x["steps"] < args.chunk for x in r.values())
        n = r["A"]["n"]
        for p in procs.values():
            p.stdin.close()
            p.wait()
    print(f"# paired {args.case} {' '.join(args.set)}{' (B: ' + ' '.join(args.set_b) + ')' if args.set_b else ''} to t = {args.t_end} s, {args.threads} thread(s), turns of "
          f"{args.chunk} steps{', whole steps' if args.whole else ''}; "
          f"load average {os.getloadavg()[0]:.2f}")
    for side, rev in label.items():
        print(f"{side} {rev:>12s}: {total[side]:.2f} s over {steps[side]} steps, {1e3 * total[side] / steps[side]:.3f} "
              f"ms per step, {1e6 * total[side] / steps[side] / n:.3f} us per particle-step")
    print(ratio_line("B / A", total["B"], total["A"], ratios))
    return 0


if __name__ == "__main__":
    sys.exit(main())
