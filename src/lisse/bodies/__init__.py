"""Rigid bodies the flow moves: the case model (`Body`), one body's motion (`RigidMotion`) and
their coupling with the fluid (`Bodies`)."""
from .body import Body
from .coupling import Bodies
from .rigid_motion import RigidMotion

__all__ = ["Bodies", "Body", "RigidMotion"]
