"""The built-in `static-drop` case, written with the Python API (same Case as its TOML file).

    python docs/examples/static_drop.py    # runs it into runs/static-drop-py
"""
import lisse
from lisse.geometry import Box, Circle, Difference, Tank
from lisse.physics.surface_tension import Tension

drop = Circle((0.5, 0.5), 0.2)
case = lisse.Case(
    name="static-drop", dim=2, dp=0.02, t_end=2.0,
    description="2D drop held by surface tension: the pressure jump against Laplace's sigma / R",
    scheme="multiphase", phases=(lisse.Phase("outer", 1000.0), lisse.Phase("drop", 1000.0)),
    tensions=(Tension(("outer", "drop"), 1.0),),  # sigma = 1 N/m between them
    fluids=(lisse.FluidBlock(Difference(Box((0.0, 0.0), (1.0, 1.0)), (drop,)), phase="outer"),
            lisse.FluidBlock(drop, phase="drop")),
    walls=(lisse.Wall(Tank((0.0, 0.0), (1.0, 1.0))), lisse.Wall(Box((-0.06, 1.0), (1.06, 1.06)))),  # a closed box
    gravity=(0.0, 0.0), c0=5.0, alpha=0.0, viscosity="laminar", nu=0.01, background_pressure=10.0, frames=20,
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/static-drop-py")
