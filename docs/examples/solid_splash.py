"""The built-in `solid-splash` case, written with the Python API (same Case as its TOML file).

    python docs/examples/solid_splash.py        # runs it into runs/solid-splash-py
"""
import lisse
from lisse.geometry import Box, Circle, Tank
from lisse.probes import BodyQuantity, MaxHeight

case = lisse.Case(
    name="solid-splash", dim=2, dp=0.005, t_end=1.0,
    description="2D rigid disc falling onto a pool (the drop-splash case with a solid drop)",
    fluids=(lisse.FluidBlock(Box((0.0, 0.0), (1.0, 0.3))),),  # the pool
    walls=(lisse.Wall(Tank((0.0, 0.0), (1.0, 1.0))),),
    bodies=(lisse.Body(Circle((0.5, 0.45), 0.05), density=1000.0, velocity=(0.0, -2.0)),),  # the solid drop
    gravity=(0.0, -9.81), coef_sound=25.0, boundary="ghost",
    probes=(MaxHeight("top", min_fraction=0.25), BodyQuantity("disc", quantity="y")),
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/solid-splash-py")
