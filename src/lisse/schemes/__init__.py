"""Schemes, each a class registered in SCHEMES (schemes/base.py says what one provides): the
weakly-compressible liquid (wcsph), the ideal gas (gas), the transport-velocity formulation
(tvf), several immiscible fluids (multiphase) and, experimental, the incompressible liquid
(dfsph, and iisph on its building blocks: their docstrings say what they hold and what not yet)."""
from .base import SCHEMES, Scheme, register_scheme
from .wcsph import WCSPH
from .gas import GasScheme  # noqa: I001 (the import order is the registry's)
from .tvf import TransportVelocity
from .multiphase import MultiphaseWCSPH
from .dfsph import DFSPH
from .iisph import IISPH

__all__ = ["DFSPH", "IISPH", "SCHEMES", "GasScheme", "MultiphaseWCSPH", "Scheme", "TransportVelocity", "WCSPH",
           "register_scheme"]
