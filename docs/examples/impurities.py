"""The built-in `impurities` case, written with the Python API (same Case as its TOML file).

    python docs/examples/impurities.py          # runs it into runs/impurities-py
"""
import lisse
from lisse.geometry import Box, Circle, Tank

discs = tuple(lisse.Body(Circle((round(0.075 + 0.05 * i, 3), round(0.2 + 0.05 * j, 3)), 0.02), density=1500.0)
              for j in range(5) for i in range(10))  # 10 columns, 5 rows, 0.05 m apart, under water

case = lisse.Case(
    name="impurities", dim=2, dp=0.0075, t_end=6.0,
    description="50 discs of density 1500 kg/m^3 released under water: they sink, collide and settle",
    fluids=(lisse.FluidBlock(Box((0.0, 0.0), (0.6, 0.45))),),
    walls=(lisse.Wall(Tank((0.0, 0.0), (0.6, 0.6))),),
    bodies=discs, gravity=(0.0, -9.81), boundary="ghost", frames=60,
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/impurities-py")
