"""The built-in `oscillating-drop` case, written with the Python API (same Case as its TOML file).

    python docs/examples/oscillating_drop.py    # runs it into runs/oscillating-drop-py
"""
import numpy as np

import lisse
from lisse.geometry import Box, Difference, Polygon, Tank
from lisse.physics.surface_tension import Tension

# the drop r = R (1 + 0.1 cos 2 theta) as a 72-gon scaled to the area of the circle of radius R
theta = np.linspace(0.0, 2 * np.pi, 72, endpoint=False)
r = 0.2 * (1 + 0.1 * np.cos(2 * theta))
x, y = 0.5 + r * np.cos(theta), 0.5 + r * np.sin(theta)
area = 0.5 * abs(np.dot(x, np.roll(y, 1)) - np.dot(y, np.roll(x, 1)))
s = np.sqrt(np.pi * 0.2**2 / area)
drop = Polygon(tuple((round(float(0.5 + s * a * np.cos(t)), 5), round(float(0.5 + s * a * np.sin(t)), 5))
                     for a, t in zip(r, theta)))
case = lisse.Case(
    name="oscillating-drop", dim=2, dp=0.01, t_end=7.0,
    description="2D drop oscillating in its mode 2 under surface tension: the period against the linear theory",
    scheme="multiphase", phases=(lisse.Phase("outer", 1000.0), lisse.Phase("drop", 1000.0)),
    tensions=(Tension(("outer", "drop"), 10.0),),
    fluids=(lisse.FluidBlock(Difference(Box((0.0, 0.0), (1.0, 1.0)), (drop,)), phase="outer"),
            lisse.FluidBlock(drop, phase="drop")),
    walls=(lisse.Wall(Tank((0.0, 0.0), (1.0, 1.0))), lisse.Wall(Box((-0.06, 1.0), (1.06, 1.06)))),
    gravity=(0.0, 0.0), c0=5.0, alpha=0.0, viscosity="laminar", nu=0.001, background_pressure=50.0, frames=140,
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/oscillating-drop-py")
