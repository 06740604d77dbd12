"""Geometry: shapes filled with particles at spacing dp (box, circle/sphere, polygon, union,
difference) and tanks of wall particles."""
from .box import Box
from .shapes import Circle, Cylinder, Difference, Polygon, Shape, Union
from .stl import StlSolid, read_stl
from .lattice import bulk_distances2, lattice
from .tank import Tank

__all__ = ["Box", "Circle", "Cylinder", "Difference", "Polygon", "Shape", "StlSolid", "Tank", "Union", "bulk_distances2", "lattice",
           "read_stl"]
