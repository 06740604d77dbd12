"""The built-in `heat-1d` case, written with the Python API (same Case as its TOML file).

    python docs/examples/heat_1d.py            # runs it into runs/heat-1d-py
"""
import lisse
from lisse.geometry import Box

case = lisse.Case(
    name="heat-1d", dim=1, dp=0.01, t_end=4.0,
    description="1D heat conduction between two halves of a bar against the erf solution",
    fluids=(lisse.FluidBlock(Box((0.0,), (0.5,)), temperature=1.0),   # the cold half
            lisse.FluidBlock(Box((0.5,), (1.0,)), temperature=2.0)),  # the hot half
    walls=(lisse.Wall(Box((-0.03,), (0.0,)), temperature=1.0),        # ends held at their temperatures
           lisse.Wall(Box((1.0,), (1.03,)), temperature=2.0)),
    gravity=(0.0,), rho0=10.0, c0=0.12, diffusivity=1e-4, alpha=0.0, delta=0.0,
    kernel="cubic", h_over_dp=1.2, frames=4,
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/heat-1d-py")
