"""Wall treatments. The core offers dynamic boundary particles."""
from .dynamic import DynamicBoundary

BOUNDARIES = {"dynamic": DynamicBoundary}

__all__ = ["BOUNDARIES", "DynamicBoundary"]
