"""The built-in `sinking-cylinder` case, written with the Python API (same Case as its TOML file).

    python docs/examples/sinking_cylinder.py    # runs it into runs/sinking-cylinder-py
"""
import lisse
from lisse.geometry import Box, Circle, Tank

case = lisse.Case(
    name="sinking-cylinder", dim=2, dp=0.01, t_end=0.4,
    description="2D disc of density 2000 kg/m^3 released in still water: the added-mass acceleration g / 3",
    fluids=(lisse.FluidBlock(Box((0.0, 0.0), (1.0, 1.2))),),  # water 1.2 m deep, at rest
    walls=(lisse.Wall(Tank((0.0, 0.0), (1.0, 1.4))),),
    bodies=(lisse.Body(Circle((0.5, 0.8), 0.1), density=2000.0),),  # released from rest; it displaces the water
    gravity=(0.0, -9.81), boundary="ghost", frames=20, probe_every=0.002,
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/sinking-cylinder-py")
