"""The built-in `taylor-green` case, written with the Python API (same Case as its TOML file).

    python docs/examples/taylor_green.py            # runs it into runs/taylor-green-py
"""
import lisse
from lisse.geometry import Box
from lisse.probes import KineticEnergy, MaxSpeed

case = lisse.Case(
    name="taylor-green", dim=2, dp=0.01, t_end=1.0,
    description="2D periodic Taylor-Green vortex at Re = 100: decay of the largest speed",
    fluids=(lisse.FluidBlock(Box((0.0, 0.0), (1.0, 1.0)), hydrostatic=False, flow="taylor_green", flow_speed=1.0),),
    periodic=("x", "y"), domain=Box((0.0, 0.0), (1.0, 1.0)),
    gravity=(0.0, 0.0), rho0=1.0, c0=10.0, scheme="tvf", viscosity="laminar", nu=0.01, alpha=0.0, delta=0.0,
    h_over_dp=2.0, jitter=0.05, frames=20, probe_every=0.01,
    probes=(MaxSpeed("u_max"), KineticEnergy("e_kin")),
)

if __name__ == "__main__":
    lisse.Simulation(case).run("runs/taylor-green-py")
