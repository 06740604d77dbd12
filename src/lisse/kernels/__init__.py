"""Smoothing kernels: cubic spline, Gaussian, quadratic, Lucy, quintic spline, Wendland C2 and C4.

Each kernel is a `Kernel` object (see `base.py`); `get_kernel(name)` looks one up by the name
used in case files.
"""
from .base import Kernel
from .cubic import CUBIC
from .gaussian import GAUSSIAN
from .lucy import LUCY
from .quadratic import QUADRATIC
from .quintic import QUINTIC
from .wendland import WENDLAND_C2, WENDLAND_C4

KERNELS: dict[str, Kernel] = {k.name: k for k in (CUBIC, GAUSSIAN, QUADRATIC, LUCY, QUINTIC, WENDLAND_C2, WENDLAND_C4)}


def get_kernel(name: str) -> Kernel:
    """The kernel called `name`; a ValueError naming the allowed names otherwise."""
    try:
        return KERNELS[name]
    except KeyError:
        raise ValueError(f"kernel: unknown kernel {name!r}; allowed: {', '.join(sorted(KERNELS))}") from None


__all__ = ["Kernel", "KERNELS", "get_kernel"]
