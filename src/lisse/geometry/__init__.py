"""Geometry: shapes filled with particles at spacing dp (box, circle/sphere, polygon, union,
difference) and tanks of wall particles."""
from .box import Box
from .shapes import Circle, Difference, Polygon, Shape, Union
from .lattice import lattice
from .tank import Tank

__all__ = ["Box", "Circle", "Difference", "Polygon", "Shape", "Tank", "Union", "lattice"]
