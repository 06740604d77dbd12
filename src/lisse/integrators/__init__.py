"""Time integrators (symplectic, Verlet) and the adaptive time step."""
from .symplectic import Symplectic
from .timestep import AdaptiveTimeStep
from .verlet import Verlet

INTEGRATORS = {"symplectic": Symplectic, "verlet": Verlet}

__all__ = ["AdaptiveTimeStep", "INTEGRATORS", "Symplectic", "Verlet"]
