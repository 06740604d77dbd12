"""Case description and validation."""
from .model import OVERRIDABLE, Case, CaseError, FluidBlock, parse_override
from .toml_file import case_from_dict, case_to_toml, load_case

__all__ = ["Case", "CaseError", "FluidBlock", "OVERRIDABLE", "case_from_dict", "case_to_toml", "load_case", "parse_override"]
