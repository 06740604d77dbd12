"""Probes: wall pressure gauges, the surge front, column height."""
from .base import Probe
from .column_height import ColumnHeight
from .pressure import WallPressure
from .surge_front import SurgeFront

__all__ = ["ColumnHeight", "Probe", "SurgeFront", "WallPressure"]
