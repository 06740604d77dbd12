"""Schemes, each a class registered in SCHEMES (schemes/base.py says what one provides): the
weakly-compressible liquid (wcsph), the ideal gas (gas) and the transport-velocity formulation
(tvf) and several immiscible fluids (multiphase). (schemes/dfsph.py, the incompressible scheme, is not registered yet: its docstring says why.)"""
from .base import SCHEMES, Scheme, register_scheme
from .wcsph import WCSPH
from .gas import GasScheme  # noqa: I001 (the import order is the registry's)
from .tvf import TransportVelocity
from .multiphase import MultiphaseWCSPH

__all__ = ["SCHEMES", "GasScheme", "MultiphaseWCSPH", "Scheme", "TransportVelocity", "WCSPH", "register_scheme"]
