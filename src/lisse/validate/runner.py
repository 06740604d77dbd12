"""`lisse validate [NAME ...] [--quick] [--out DIR]`: run the validation cases, write the report,
exit 0 only if every metric passed (1 otherwise; 2 for an unknown case name)."""
from __future__ import annotations

import sys
from pathlib import Path

from ..case import CaseError
from .cases import CASES, Context
from .report import write_report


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
    outcomes = []
    for n in names:
        print(f"lisse validate: {n} ...", file=log, flush=True)
        o = CASES[n](ctx)
        outcomes.append(o)
        for m in o.metrics:
            verdict = "    " if m.threshold is None else ("pass" if m.passed else "FAIL")
            limit = "" if m.threshold is None else f" ({m.op} {m.threshold:g})"
            print(f"  {verdict}  {m.name}: {m.value:.4g} {m.unit}{limit}", file=log, flush=True)
        write_report(out, outcomes, quick)  # after every case: a stopped validation keeps what it measured
    print(f"lisse validate: report in {out / 'report.md'} and {out / 'report.html'}", file=log)
    return outcomes


def main(args) -> int:
    outcomes = validate(args.names, args.quick, args.out, args.threads)
    return 0 if all(o.passed for o in outcomes) else 1
