"""The built-in `drop-splash` case, written with the Python API (same Case as its TOML file).

    python docs/examples/drop_splash.py            # runs it into runs/drop-splash-py
"""
import lisse
from lisse.geometry import Box, Circle, Tank
from lisse.probes import MaxHeight

dp = 0.005  # particle spacing [m]
case = lisse.Case(
    name="drop-splash", dim=2, dp=dp, t_end=1.0,
    description="2D drop falling onto a pool: a crown rises and falls, mass exact",
    fluids=(lisse.FluidBlock(Box((0.0, 0.0), (1.0, 0.3))),  # the pool, 0.3 m deep
            lisse.FluidBlock(Circle((0.5, 0.45), 0.05), velocity=(0.0, -2.0), hydrostatic=False)),  # the drop
    walls=(Tank((0.0, 0.0), (1.0, 1.0)),),
    gravity=(0.0, -9.81), coef_sound=25.0,
    probes=(MaxHeight("top"),),
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/drop-splash-py")
