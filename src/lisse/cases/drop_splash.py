"""A water drop falling onto a pool (2D): a drop of 0.1 m diameter released with its centre
0.15 m above a 0.3 m deep pool, falling at 2 m/s, in a tank 1 m wide; dp = 0.005 m (about
12.3 k fluid particles), 1 s simulated (it hits the pool at about 2.4 m/s after 0.04 s).

Expected: mass conserved exactly, no escapes, and a crown: the highest fluid point (probe
`top`) falls with the drop, rises above the pool as the crown sheets shoot up after impact,
then falls back. c0 = 25 sqrt(g H) = 42.9 m/s (H = 0.3 m) keeps the Mach number near 0.06.
"""
from ..case import Case, FluidBlock
from ..geometry import Box, Circle, Tank
from ..probes import MaxHeight

DESCRIPTION = "2D drop falling onto a pool: a crown rises and falls, mass exact"


def build() -> Case:
    return Case(
        name="drop-splash", dim=2, dp=0.005, t_end=1.0, description=DESCRIPTION,
        fluids=(FluidBlock(Box((0.0, 0.0), (1.0, 0.3))),
                FluidBlock(Circle((0.5, 0.45), 0.05), velocity=(0.0, -2.0), hydrostatic=False)),
        walls=(Tank((0.0, 0.0), (1.0, 1.0)),),
        gravity=(0.0, -9.81), coef_sound=25.0,
        probes=(MaxHeight("top"),),
    )
