"""The built-in `hydrostatic` case, written with the Python API (same Case as its TOML file).

    python docs/examples/hydrostatic.py            # runs it into runs/hydrostatic-py
"""
import lisse
from lisse.geometry import Box, Tank
from lisse.probes import WallPressure

dp = 1.0 / 41.0  # particle spacing [m]: 41 x 41 fluid particles
case = lisse.Case(
    name="hydrostatic", dim=2, dp=dp, t_end=10.0,
    description="2D still-water tank, 1 m x 1 m, bottom pressure against rho0 g H",
    fluids=(lisse.FluidBlock(Box((0.0, 0.0), (1.0, 1.0))),),  # water at rest, hydrostatic start
    walls=(Tank((0.0, 0.0), (1.0, 1.2)),),  # open-top tank, walls 1.2 m high
    gravity=(0.0, -9.81), coef_sound=20.0,
    probes=(WallPressure("bottom", at=(0.5, 0.0), normal=(0.0, 1.0)),),  # a gauge in the floor
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/hydrostatic-py")
