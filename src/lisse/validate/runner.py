"""`lisse validate [NAME ...] [--quick] [--out DIR]`: run the validation cases, write the report,
exit 0 only if every metric passed (1 otherwise; 2 for an unknown case name).

The outcomes are kept in DIR/outcomes.json: validating some cases again into the same folder (at
the same resolution mode) replaces theirs and keeps the others', so the report always lists
every case measured there."""
from __future__ import annotations

import json
import sys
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


def validate(names=(), quick: bool = False, out="validation", threads=None, log=sys.stderr):
    names = list(names) or list(CASES)
    for n in names:
        if n not in CASES:
            raise CaseError(f"validate: unknown case {n!r}; allowed: {', '.join(CASES)}")
    if threads is not None:
        from ..simulation import set_threads

        try:
            set_threads(threads)
        except ValueError as e:
            raise CaseError(str(e)) from None
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    ctx = Context(out, quick, threads)
    known = _load(out, quick)
    outcomes = []
    for n in names:
        print(f"lisse validate: {n} ...", file=log, flush=True)
        o = CASES[n](ctx)
        outcomes.append(o)
        known[n] = o
        for m in o.metrics:
            verdict = "    " if m.threshold is None else ("pass" if m.passed else "FAIL")
            limit = "" if m.threshold is None else f" ({m.op} {m.threshold:g})"
            print(f"  {verdict}  {m.name}: {m.value:.4g} {m.unit}{limit}", file=log, flush=True)
        every = [known[c] for c in CASES if c in known]
        write_report(out, every, quick)  # after every case: a stopped validation keeps what it measured
        _save(out, quick, every)
    print(f"lisse validate: report in {out / 'report.md'} and {out / 'report.html'}", file=log)
    return outcomes


def main(args) -> int:
    outcomes = validate(args.names, args.quick, args.out, args.threads)
    return 0 if all(o.passed for o in outcomes) else 1
