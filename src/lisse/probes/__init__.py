"""Probes: wall pressure gauges, the surge front, column height, the highest fluid point, flow speed and energy."""
from .base import Probe
from .column_height import ColumnHeight
from .elevation import SurfaceElevation
from .max_height import MaxHeight
from .pressure import WallPressure
from .speed import KineticEnergy, MaxSpeed
from .surge_front import SurgeFront

__all__ = ["ColumnHeight", "KineticEnergy", "MaxHeight", "MaxSpeed", "Probe", "SurfaceElevation", "SurgeFront", "WallPressure"]
