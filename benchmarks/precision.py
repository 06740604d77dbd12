"""precision = "single" against "double": the validation metrics of the quick report, both ways.

Runs the validation cases (src/lisse/validate/cases.py) at their quick resolutions, or with
--full at the report's, once in double and once in single precision, and prints each metric
side by side with its threshold. Speed is measured apart, paired in one run:

    python benchmarks/precision.py [--cases hydrostatic-3d dam-break dam-break-3d] [--full]
    python benchmarks/paired_ab.py WORKTREE WORKTREE --case dam-break-3d --set dp=0.03 --set-b precision=single
"""
from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import lisse.validate.cases as cases

CASES = {"hydrostatic": cases.hydrostatic, "hydrostatic-3d": cases.hydrostatic_3d, "dam-break": cases.dam_break,
         "dam-break-3d": cases.dam_break_3d}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", nargs="+", default=["hydrostatic-3d", "dam-break", "dam-break-3d"], choices=list(CASES))
    ap.add_argument("--full", action="store_true", help="the report's resolutions (default: the quick ones)")
    ap.add_argument("--threads", type=int, default=None)
    a = ap.parse_args()
    builtin = cases.builtin_case
    with tempfile.TemporaryDirectory() as tmp:
        for name in a.cases:
            got = {}
            for prec in ("double", "single"):
                cases.builtin_case = lambda n, _p=prec, **kw: builtin(n, precision=_p, **kw)
                ctx = cases.Context(out=Path(tmp) / prec, quick=not a.full, threads=a.threads)
                got[prec] = CASES[name](ctx)
            cases.builtin_case = builtin
            d, s = got["double"], got["single"]
            print(f"\n{name} ({d.resolution}; {d.particles} particles): wall time double {d.wall_s:.0f} s, "
                  f"single {s.wall_s:.0f} s (not paired)")
            for md, ms in zip(d.metrics, s.metrics):
                limit = f"{md.op} {md.threshold:g}" if md.threshold is not None else "reported"
                print(f"  {md.name}: double {md.value:.4g}, single {ms.value:.4g} {md.unit} ({limit})")


if __name__ == "__main__":
    main()
