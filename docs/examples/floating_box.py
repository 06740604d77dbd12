"""The built-in `floating-box` case, written with the Python API (same Case as its TOML file).

    python docs/examples/floating_box.py        # runs it into runs/floating-box-py
"""
import lisse
from lisse.geometry import Box, Tank
from lisse.probes import BodyQuantity, SurfaceElevation

case = lisse.Case(
    name="floating-box", dim=2, dp=0.01, t_end=5.0,
    description="2D box of density 500 kg/m^3 released on still water: heave about the Archimedes draft",
    fluids=(lisse.FluidBlock(Box((0.0, 0.0), (1.2, 0.4))),),  # water 0.4 m deep, at rest
    walls=(lisse.Wall(Tank((0.0, 0.0), (1.2, 0.7))),),
    bodies=(lisse.Body(Box((0.45, 0.36), (0.75, 0.46)), density=500.0),),  # 1 cm above its draft at rest
    gravity=(0.0, -9.81), boundary="ghost", frames=50, probe_every=0.01,
    probes=(SurfaceElevation("eta_left", at=(0.15,), still=0.4), SurfaceElevation("eta_right", at=(1.05,), still=0.4),
            BodyQuantity("bottom", quantity="bottom"), BodyQuantity("angle", quantity="angle")),
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/floating-box-py")
