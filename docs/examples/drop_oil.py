"""The built-in `drop-oil` case, written with the Python API (same Case as its TOML file).

    python docs/examples/drop_oil.py    # runs it into runs/drop-oil-py
"""
import lisse
from lisse.geometry import Box, Circle, Tank
from lisse.probes import MaxHeight

case = lisse.Case(
    name="drop-oil", dim=2, dp=0.005, t_end=1.0,
    description="2D oil drop (900 kg/m^3, immiscible) falling onto water: it splashes, rises back and floats",
    scheme="multiphase", phases=(lisse.Phase("water", 1000.0), lisse.Phase("oil", 900.0)),
    fluids=(lisse.FluidBlock(Box((0.0, 0.0), (1.0, 0.3)), phase="water"),  # the pool, at rest
            lisse.FluidBlock(Circle((0.5, 0.45), 0.05), velocity=(0.0, -2.0), hydrostatic=False, phase="oil")),
    walls=(lisse.Wall(Tank((0.0, 0.0), (1.0, 1.0))),),
    probes=(MaxHeight("top", min_fraction=0.25),),
    gravity=(0.0, -9.81), coef_sound=25.0,
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/drop-oil-py")
