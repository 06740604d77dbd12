"""Case description and validation."""
from .model import Case, CaseError, FluidBlock, Wall
from .toml_file import apply_overrides, case_from_dict, case_to_toml, load_case

__all__ = ["Case", "CaseError", "FluidBlock", "Wall", "apply_overrides", "case_from_dict", "case_to_toml", "load_case"]
