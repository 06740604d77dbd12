"""Wall treatments, each a plug-in registered in BOUNDARIES (boundaries/base.py says what one
provides): dynamic boundary particles, ghost walls, repulsive particles and mirror images."""
from .base import BOUNDARIES, WallTreatment, register_boundary
from .dynamic import DynamicBoundary
from .ghost import GhostWall
from .repulsive import RepulsiveWalls
from .mirror import MirrorWalls  # noqa: I001 (the import order is the registry's)

__all__ = ["BOUNDARIES", "DynamicBoundary", "GhostWall", "MirrorWalls", "RepulsiveWalls", "WallTreatment",
           "register_boundary"]
