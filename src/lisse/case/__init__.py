"""Case description and validation."""
from .model import OVERRIDABLE, Case, CaseError, FluidBlock, parse_override

__all__ = ["Case", "CaseError", "FluidBlock", "OVERRIDABLE", "parse_override"]
