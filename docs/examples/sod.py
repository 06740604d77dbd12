"""The built-in `sod` case, written with the Python API (same Case as its TOML file).

    python docs/examples/sod.py            # runs it into runs/sod-py
"""
import lisse
from lisse.geometry import Box

case = lisse.Case(
    name="sod", dim=1, dp=0.0014, t_end=0.2,
    description="1D Sod shock tube (gas scheme) against the exact Riemann solution at t = 0.2",
    fluids=(lisse.FluidBlock(Box((-1.0,), (0.0,)), hydrostatic=False, density=1.0, pressure=1.0),     # left state
            lisse.FluidBlock(Box((0.0,), (1.0,)), hydrostatic=False, density=0.125, pressure=0.1)),  # right state
    domain=Box((-3.0,), (3.0,)), gravity=(0.0,), scheme="gas", rho0=1.0, gamma=1.4,
    kernel="cubic", h_over_dp=1.2, adaptive_h=True, alpha=1.0, beta=2.0, heat_g1=0.1, heat_g2=1.0, delta=0.0,
    cfl=0.3, frames=20,
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/sod-py")
