"""The built-in `floating-box-3d` case, written with the Python API (same Case as its TOML file).

    python docs/examples/floating_box_3d.py     # runs it into runs/floating-box-3d-py
"""
import lisse
from lisse.geometry import Box, Tank
from lisse.probes import BodyQuantity, SurfaceElevation

case = lisse.Case(
    name="floating-box-3d", dim=3, dp=0.02, t_end=3.0,
    description="3D box of density 500 kg/m^3 released on still water: heave about the Archimedes draft",
    fluids=(lisse.FluidBlock(Box((0.0, 0.0, 0.0), (1.0, 1.0, 0.4))),),  # water 0.4 m deep
    walls=(lisse.Wall(Tank((0.0, 0.0, 0.0), (1.0, 1.0, 0.7))),),
    bodies=(lisse.Body(Box((0.32, 0.32, 0.32), (0.68, 0.68, 0.52)), density=500.0),),  # 2 cm above its draft
    gravity=(0.0, 0.0, -9.81), boundary="ghost", frames=30, probe_every=0.01,
    probes=(SurfaceElevation("eta", at=(0.15, 0.15), still=0.4), BodyQuantity("bottom", quantity="bottom")),
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/floating-box-3d-py")
