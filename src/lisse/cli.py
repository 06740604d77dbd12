"""The command line: `lisse run NAME`, `lisse check`, `lisse cases`, `lisse validate`, and the
pictures of a run: `lisse plot`, `lisse animate`, `lisse probes`.

Bad input gives one line naming the field, the value and what is allowed, and exit code 2.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import __version__
from .case import CaseError, apply_overrides, case_to_toml, load_case
from .cases import BUILTIN, builtin_case, description
from .errors import RunStopped
from .io import frames
from .viz.snapshot import FIELDS


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="lisse", description="Smoothed Particle Hydrodynamics for free-surface flows.")
    p.add_argument("--version", action="version", version=f"lisse {__version__}")
    sub = p.add_subparsers(dest="command", required=True)

    r = sub.add_parser("run", help="run a built-in case or a TOML case file")
    r.add_argument("case", help="name of a built-in case (see `lisse cases`) or path to a .toml case file")
    r.add_argument("--out", help="run folder (default: runs/NAME)")
    r.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a case field, e.g. --set dp=0.01 --set t_end=0.5 --set fluid.0.velocity=[1,0]")
    r.add_argument("--threads", type=int, default=None, help="threads for the compiled loops (default: all cores)")
    r.add_argument("--quiet", action="store_true", help="no progress bar and no summary")
    r.add_argument("--overwrite", action="store_true", help="replace an existing run folder")
    r.add_argument("--resume", action="store_true", help="continue the run in --out from its latest checkpoint")
    r.add_argument("--force", action="store_true", help="run even if the pre-flight check refuses the case")

    k = sub.add_parser("check", help="check a case before running it: resolution, overlaps, Mach number, cost")
    k.add_argument("case", help="name of a built-in case or path to a .toml case file")
    k.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a case field")
    k.add_argument("--no-timing", action="store_true", help="skip measuring the throughput on this machine")

    v = sub.add_parser("validate", help="run the validation cases against their references; write a report")
    v.add_argument("names", nargs="*", metavar="NAME", help="validation cases (default: all)")
    v.add_argument("--quick", action="store_true", help="reduced resolutions (a few minutes)")
    v.add_argument("--out", default="validation", help="report folder (default: validation)")
    v.add_argument("--threads", type=int, default=None,
                   help="threads for the compiled loops (default: all cores, shared among the jobs)")
    v.add_argument("--jobs", type=int, default=1, help="cases run at once, each in its own process (default: 1)")

    for name, what in (("plot", "a PNG snapshot of a field"), ("animate", "a GIF or MP4 of a field through the run"),
                       ("probes", "a PNG of the probe series")):
        q = sub.add_parser(name, help=f"{what} of a run folder")
        q.add_argument("run", help="run folder (written by `lisse run`)")
        q.add_argument("--out", help="output file (default: in the run folder)")
        if name != "probes":
            q.add_argument("--field", default="pressure" if name == "plot" else "speed",
                           help=", ".join(FIELDS) + " (what the run's frames hold)")
        if name == "plot":
            q.add_argument("--time", type=float, default=None, help="the frame nearest this time [s] (default: last)")
        if name != "probes":
            g = q.add_mutually_exclusive_group()
            g.add_argument("--slice", metavar="AXIS[=POSITION]",
                           help="3D runs: the particles in a slice across AXIS, e.g. y=0.5 (default: y through the "
                                "middle of the fluid)")
            g.add_argument("--projection", metavar="AXIS", help="3D runs: every fluid particle seen along AXIS")

    c = sub.add_parser("cases", help="list the built-in cases")
    c.add_argument("--show", metavar="NAME", help="print the case's TOML, to copy and edit")
    return p


def _case(args):
    case = load_case(args.case) if args.case.endswith(".toml") or Path(args.case).is_file() else builtin_case(args.case)
    return apply_overrides(case, args.set) if args.set else case


def _check(args) -> int:
    from .check import preflight
    from .simulation import Simulation

    sim = Simulation(_case(args))
    report = preflight(sim.system, sim.integrator.evaluations_per_step, time_it=not args.no_timing)
    print(report.text())
    return 0 if report.ok else 2


def _run(args) -> int:
    case = _case(args)
    out = Path(args.out) if args.out else Path("runs") / case.name
    if args.resume and args.overwrite:
        raise CaseError("--resume and --overwrite: choose one (continue the run, or start it again)")
    if not args.resume and out.exists() and any(out.iterdir()):
        if not args.overwrite:
            raise CaseError(f"--out: {str(out)!r} already holds a run; pass --resume to continue it, --overwrite "
                            "to replace it, or choose another folder")
        _clear_run_folder(out)
    from .simulation import Simulation, set_threads

    try:
        set_threads(args.threads)
    except ValueError as e:
        raise CaseError(str(e)) from None
    sim = Simulation(case)
    if not args.resume:
        from .check import preflight

        report = preflight(sim.system, sim.integrator.evaluations_per_step, time_it=False)
        if not report.ok:
            if not args.force:
                raise CaseError("the pre-flight check refuses this case: " + "; ".join(report.problems)
                                + " (see `lisse check`; --force runs it anyway)")
            print("lisse: warning: " + "; ".join(report.problems), file=sys.stderr)
    if not args.quiet:
        s = sim.system
        print(f"lisse {__version__}: {case.name}: {s.n_fluid0} fluid + {s.n_wall} wall particles, dp = {case.dp:g} m, "
              f"t_end = {case.t_end:g} s, "
              + s.scheme.summary_line(case)
              + f", {sim.threads} threads -> {out}",
              file=sys.stderr)
    progress = (not args.quiet) and sys.stderr.isatty()
    result = sim.run(out, progress=progress, resume=args.resume)
    if not args.quiet:
        s = result.summary
        print(json.dumps({k: s[k] for k in ("steps", "wall_s", "us_per_particle_step", "n_escaped",
                                            "n_wall_crossings")}, indent=None), file=sys.stderr)
    return 0


def _picture(args) -> int:
    from .io import load_run
    from .viz import animate_run, plot_frame, plot_probes
    from .viz.snapshot import View

    try:
        run = load_run(args.run)
    except FileNotFoundError as e:
        raise CaseError(f"run: {e}") from None
    folder = Path(args.run)
    try:
        view = View.parse(args.slice, args.projection) if args.command != "probes" else None
        if args.command == "plot":
            t = "last" if args.time is None else f"t{args.time:g}"
            out = plot_frame(run, args.out or folder / f"{args.field}_{t}.png", args.field, args.time, view=view)
        elif args.command == "animate":
            out = animate_run(run, args.out or folder / f"{args.field}.gif", args.field, view=view)
        else:
            out = plot_probes(run, args.out or folder / "probes.png")
    except ValueError as e:
        raise CaseError(str(e)) from None
    print(out)
    return 0


RUN_FILES = ("probes.csv", "summary.json", "checkpoint.h5", "last_good.h5", "blowup.json",
             "escaped.csv")


def _clear_run_folder(out: Path) -> None:
    """Remove what an earlier run wrote (and only that) before --overwrite starts again."""
    for f in out.iterdir():
        if f.name in RUN_FILES or frames.owns(f.name):
            f.unlink()


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "run":
            return _run(args)
        if args.command == "check":
            return _check(args)
        if args.command == "validate":
            from .validate.runner import main as validate_main

            return validate_main(args)
        if args.command in ("plot", "animate", "probes"):
            return _picture(args)
        if args.command == "cases":
            if args.show:
                print(case_to_toml(builtin_case(args.show)), end="")
                return 0
            width = max(len(n) for n in BUILTIN)
            for name in BUILTIN:
                print(f"{name:{width}s}  {description(name)}")
            return 0
    except CaseError as e:
        print(f"lisse: error: {e}", file=sys.stderr)
        return 2
    except RunStopped as e:
        print(f"lisse: {e}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        print("lisse: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into `head` and the like
        sys.stderr.close()
        return 0
    return 1


if __name__ == "__main__":
    sys.exit(main())
