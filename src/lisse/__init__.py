"""lisse: Smoothed Particle Hydrodynamics for free-surface flows.

    import lisse
    result = lisse.run("dam-break", out="runs/dam-break", dp=0.02)
    run = lisse.load_run("runs/dam-break")
"""
__version__ = "0.1.0"

from .bodies import Body  # noqa: E402
from .case import Case, CaseError, FluidBlock, Wall, load_case  # noqa: E402
from .cases import BUILTIN, builtin_case  # noqa: E402
from .io import load_run  # noqa: E402
from .physics.phases import Phase  # noqa: E402
from .physics.surface_tension import Tension  # noqa: E402
from .simulation import Result, Simulation  # noqa: E402


def run(name: str, out=None, threads=None, progress=False, **overrides) -> Result:
    """Run the built-in case `name` with fields replaced by `overrides`."""
    return Simulation(builtin_case(name, **overrides), threads=threads).run(out, progress=progress)


__all__ = ["BUILTIN", "Body", "Case", "CaseError", "FluidBlock", "Result", "Simulation", "builtin_case", "load_case", "load_run",
           "Phase", "run", "Tension", "Wall"]
