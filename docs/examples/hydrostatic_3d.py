"""The built-in `hydrostatic-3d` case, written with the Python API (same Case as its TOML file).

    python docs/examples/hydrostatic_3d.py         # runs it into runs/hydrostatic-3d-py
"""
import lisse
from lisse.geometry import Box, Tank
from lisse.probes import WallPressure

case = lisse.Case(
    name="hydrostatic-3d", dim=3, dp=0.05, t_end=2.0,  # 20 x 20 x 20 fluid particles
    description="3D still-water tank, 1 m x 1 m x 1 m, bottom pressure against rho0 g H",
    fluids=(lisse.FluidBlock(Box((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))),),  # water at rest, hydrostatic start
    walls=(Tank((0.0, 0.0, 0.0), (1.0, 1.0, 1.2)),),  # open-top tank, walls 1.2 m high
    gravity=(0.0, 0.0, -9.81), coef_sound=20.0, frames=20,
    probes=(WallPressure("bottom", at=(0.5, 0.5, 0.0), normal=(0.0, 0.0, 1.0)),),  # a gauge in the floor's centre
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/hydrostatic-3d-py")
