"""The built-in `dam-break` case, written with the Python API (same Case as its TOML file).

    python docs/examples/dam_break.py              # runs it into runs/dam-break-py
"""
import lisse
from lisse.geometry import Box, Tank
from lisse.probes import ColumnHeight, SurgeFront

dp = 0.0175  # particle spacing [m]
case = lisse.Case(
    name="dam-break", dim=2, dp=dp, t_end=1.5,
    description="2D dam break (Koshizuka & Oka 1996), surge front against Martin & Moyce 1952",
    fluids=(lisse.FluidBlock(Box((0.0, 0.0), (1.0, 2.0))),),  # the water column
    walls=(Tank((0.0, 0.0), (4.0, 3.0)),),  # the tank
    gravity=(0.0, -9.81), coef_sound=20.0,
    probes=(SurgeFront("front", floor=0.0), ColumnHeight("height_left", wall=0.0)),
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/dam-break-py")
