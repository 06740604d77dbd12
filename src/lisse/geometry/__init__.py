"""Geometry: shapes filled with particles at spacing dp."""
from .box import Box
from .lattice import lattice
from .tank import Tank

__all__ = ["Box", "Tank", "lattice"]
