"""`lisse validate [NAME ...] [--quick] [--out DIR] [--jobs N]`: run the validation cases, write the
report, exit 0 only if every metric passed (1 otherwise; 2 for an unknown case name).

With `--jobs N` the cases run in N worker processes, each with (cores / N) threads unless
`--threads` says. Why: most cases are small 2D runs whose compiled loops keep one core of two
busy (the CI's tests, the quick validation one case after another: 20-21.5 min on 2 cores, user
time 1.02 x real); with the quick validation in two processes beside a second pytest worker
for the other tests, its file and its longest cases started first: 9m32s. The longest cases
start first (by their wall time in the folder's last validation, if any), and a case that
reuses another's run (the convergence study, the dam break at its dp) starts once that one has
finished.

The outcomes are kept in DIR/outcomes.json: validating some cases again into the same folder (at
the same resolution mode) replaces theirs and keeps the others', so the report always lists
every case measured there."""
from __future__ import annotations

import json
import multiprocessing
import sys
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import asdict
from pathlib import Path

from ..case import CaseError
from ..io.atomic import write_text
from .bodies import CASES as BODY_CASES
from .cases import CASES as FLOW_CASES
from .multiphase import CASES as MULTIPHASE_CASES
from .cases import Context, Metric, Outcome
from .report import write_report

# the flows, the rigid bodies, several fluids, and the convergence study last
CASES = {**{k: v for k, v in FLOW_CASES.items() if k != "convergence"}, **BODY_CASES, **MULTIPHASE_CASES,
         "convergence": FLOW_CASES["convergence"]}


def _load(out: Path, quick: bool) -> dict:
    f = out / "outcomes.json"
    if not f.is_file():
        return {}
    try:
        data = json.loads(f.read_text())
    except (OSError, ValueError):
        return {}
    if data.get("quick") != quick:
        return {}  # another resolution mode: start afresh
    kept = {}
    for d in data.get("outcomes", []):
        d["metrics"] = [Metric(**m) for m in d["metrics"]]
        d["figures"] = [out / "figures" / name for name in d["figures"]]
        if d["case"] in CASES and all(f.is_file() for f in d["figures"]):
            kept[d["case"]] = Outcome(**d)
    return kept


def _save(out: Path, quick: bool, outcomes) -> None:
    rows = []
    for o in outcomes:
        d = asdict(o)
        d["figures"] = [f.name for f in o.figures]
        rows.append(d)
    write_text(out / "outcomes.json", json.dumps({"quick": quick, "outcomes": rows}, indent=1) + "\n")


# cases that reuse the runs of others (Context.runs): started once those have finished
AFTER = {"convergence": ("dam-break",)}


def _set_threads(threads) -> None:
    from ..simulation import set_threads

    try:
        set_threads(threads)
    except ValueError as e:
        raise CaseError(str(e)) from None


def _measure(name: str, quick: bool, out: Path, threads, runs: dict):
    """One case, in this process or a worker: (its outcome, the runs it recorded for others)."""
    ctx = Context(out, quick, threads, dict(runs))
    return CASES[name](ctx), ctx.runs


def _previous_wall_times(out: Path) -> dict:
    """Each case's wall time in the folder's last validation (either mode: they rank alike)."""
    try:
        return {d["case"]: float(d["wall_s"]) for d in json.loads((out / "outcomes.json").read_text())["outcomes"]}
    except (OSError, ValueError, KeyError, TypeError):
        return {}


def _in_workers(names, quick, out, threads, jobs):
    """Yield (name, outcome) as the cases finish in `jobs` worker processes."""
    import numba

    per_job = threads if threads is not None else max(1, numba.config.NUMBA_NUM_THREADS // jobs)
    walls = _previous_wall_times(out)
    waiting = sorted(names, key=lambda n: -walls.get(n, 0.0))  # longest first; a stable sort keeps the rest in order
    done, runs, running = set(), {}, {}
    with ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context("spawn"), initializer=_set_threads,
                             initargs=(per_job,)) as pool:
        try:
            while waiting or running:
                for n in [n for n in waiting if all(a in done or a not in names for a in AFTER.get(n, ()))]:
                    waiting.remove(n)
                    running[pool.submit(_measure, n, quick, out, per_job, runs)] = n
                finished, _ = wait(running, return_when=FIRST_COMPLETED)
                for f in finished:
                    n = running.pop(f)
                    outcome, recorded = f.result()
                    runs.update(recorded)
                    done.add(n)
                    yield n, outcome
        except BaseException:
            pool.shutdown(wait=False, cancel_futures=True)
            raise


def validate(names=(), quick: bool = False, out="validation", threads=None, log=sys.stderr, jobs: int = 1):
    names = list(names) or list(CASES)
    for n in names:
        if n not in CASES:
            raise CaseError(f"validate: unknown case {n!r}; allowed: {', '.join(CASES)}")
    if not isinstance(jobs, int) or jobs < 1:
        raise CaseError(f"validate: jobs: got {jobs!r}; allowed: a whole number of worker processes, 1 or more")
    if threads is not None:
        _set_threads(threads)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    known = _load(out, quick)
    jobs = min(jobs, len(names))
    if jobs == 1:
        ctx = Context(out, quick, threads)

        def one_by_one():
            for n in names:
                print(f"lisse validate: {n} ...", file=log, flush=True)
                yield n, CASES[n](ctx)
        finished = one_by_one()
    else:
        print(f"lisse validate: {len(names)} cases in {jobs} processes ...", file=log, flush=True)
        finished = _in_workers(names, quick, out, threads, jobs)
    outcomes = {}
    for n, o in finished:
        outcomes[n] = known[n] = o
        if jobs > 1:
            print(f"lisse validate: {n} ({o.wall_s:.0f} s)", file=log, flush=True)
        for m in o.metrics:
            verdict = "    " if m.threshold is None else ("pass" if m.passed else "FAIL")
            limit = "" if m.threshold is None else f" ({m.op} {m.threshold:g})"
            print(f"  {verdict}  {m.name}: {m.value:.4g} {m.unit}{limit}", file=log, flush=True)
        every = [known[c] for c in CASES if c in known]
        write_report(out, every, quick)  # after every case: a stopped validation keeps what it measured
        _save(out, quick, every)
    print(f"lisse validate: report in {out / 'report.md'} and {out / 'report.html'}", file=log)
    return [outcomes[n] for n in names]


def main(args) -> int:
    outcomes = validate(args.names, args.quick, args.out, args.threads, jobs=args.jobs)
    return 0 if all(o.passed for o in outcomes) else 1
