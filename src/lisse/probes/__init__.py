"""Probes: wall pressure gauges, the surge front, column height, the highest fluid point, flow speed and energy,
a rigid body's quantities."""
from .base import Probe
from .body import BodyQuantity
from .column_height import ColumnHeight
from .elevation import SurfaceElevation
from .max_height import MaxHeight
from .pressure import WallPressure
from .speed import KineticEnergy, MaxSpeed
from .surge_front import SurgeFront

__all__ = ["BodyQuantity", "ColumnHeight", "KineticEnergy", "MaxHeight", "MaxSpeed", "Probe", "SurfaceElevation", "SurgeFront", "WallPressure"]
