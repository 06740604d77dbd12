"""Time integrators (symplectic, leapfrog, Verlet) and the adaptive time step."""
from .leapfrog import Leapfrog
from .symplectic import Symplectic
from .timestep import AdaptiveTimeStep
from .verlet import Verlet

INTEGRATORS = {"symplectic": Symplectic, "leapfrog": Leapfrog, "verlet": Verlet}

__all__ = ["AdaptiveTimeStep", "INTEGRATORS", "Leapfrog", "Symplectic", "Verlet"]
