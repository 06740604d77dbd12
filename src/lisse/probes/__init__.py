"""Probes: wall pressure gauges, the surge front, column height, the highest fluid point."""
from .base import Probe
from .column_height import ColumnHeight
from .max_height import MaxHeight
from .pressure import WallPressure
from .surge_front import SurgeFront

__all__ = ["ColumnHeight", "MaxHeight", "Probe", "SurgeFront", "WallPressure"]
