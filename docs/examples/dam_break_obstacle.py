"""The tutorial's case (docs/tutorial.md) with the Python API: a dam break hitting an obstacle.

    python docs/examples/dam_break_obstacle.py
"""
import lisse
from lisse.geometry import Box, Tank
from lisse.probes import SurgeFront, WallPressure

dp = 0.02  # particle spacing [m]
case = lisse.Case(
    name="dam-break-obstacle", dim=2, dp=dp, t_end=1.0,
    description="dam break against a block on the floor, pressure on its front face",
    fluids=(lisse.FluidBlock(Box((0.0, 0.0), (0.6, 1.0))),),          # the water column
    walls=(Tank((0.0, 0.0), (2.0, 1.2)),                              # the tank, open at the top
           Box((1.2, 0.0), (1.32, 0.2))),                             # the obstacle on the floor
    gravity=(0.0, -9.81), coef_sound=20.0,
    probes=(WallPressure("p_front", at=(1.2, 0.05), normal=(-1.0, 0.0)),  # gauge on its front face
            SurgeFront("front")),
)

if __name__ == "__main__":
    from lisse.check import preflight

    sim = lisse.Simulation(case)
    print(preflight(sim.system).text())
    sim.run("runs/dam-break-obstacle")
    run = lisse.load_run("runs/dam-break-obstacle")
    print("peak pressure on the obstacle:", run.probes["p_front"].max(), "Pa")
