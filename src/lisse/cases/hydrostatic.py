"""Still water in a tank: the fluid fills [0, 1] x [0, 1] m, 41 x 41 particles (dp = 1/41 m),
water (rho0 = 1000 kg/m^3, g = 9.81 m/s^2), 10 s simulated.

Expected: the pressure on the floor is rho0 g H = 9810 Pa, and the water stays at rest.
Probe `bottom`: a floor gauge at x = 0.5 m (see probes/pressure.py for how it reads).
"""
from ..case import Case, FluidBlock
from ..geometry import Box, Tank
from ..probes import WallPressure

DESCRIPTION = "2D still-water tank, 1 m x 1 m, bottom pressure against rho0 g H"


def build(dim: int = 2) -> Case:
    lo = (0.0,) * dim
    hi = (1.0,) * dim
    centre = (0.5,) * (dim - 1) + (0.0,)
    gravity = (0.0,) * (dim - 1) + (-9.81,)
    return Case(
        name="hydrostatic", dim=dim, dp=1.0 / 41.0, t_end=10.0, description=DESCRIPTION,
        fluids=(FluidBlock(Box(lo, hi)),),
        walls=(Tank(lo, hi[:-1] + (1.2,)),),
        gravity=gravity, coef_sound=20.0,
        probes=(WallPressure("bottom", at=centre, normal=(0.0,) * (dim - 1) + (1.0,)),),
    )
