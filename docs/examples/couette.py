"""The built-in `couette` case, written with the Python API (same Case as its TOML file).

    python docs/examples/couette.py            # runs it into runs/couette-py
"""
import lisse
from lisse.geometry import Box

L, length = 1e-3, 4e-4  # plate spacing and channel length [m]
case = lisse.Case(
    name="couette", dim=2, dp=L / 40, t_end=0.9,
    description="2D start-up Couette flow (sliding top plate) against the series solution",
    fluids=(lisse.FluidBlock(Box((0.0, 0.0), (length, L)), hydrostatic=False),),
    walls=(Box((0.0, -1.5e-4), (length, 0.0)),  # the fixed bottom plate
           lisse.Wall(Box((0.0, L), (length, 1.15e-3)), velocity=(1.25e-5, 0.0))),  # the sliding top plate
    periodic=("x",), domain=Box((0.0, -2e-4), (length, 1.2e-3)),
    gravity=(0.0, 0.0), c0=5e-3, viscosity="laminar", nu=1e-6, alpha=0.0, delta=0.0, frames=40,
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/couette-py")
