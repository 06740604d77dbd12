"""Compute backends: what runs per step on the particles outside the schemes' physics
(backends/cpu.py)."""
from .cpu import CpuBackend

__all__ = ["CpuBackend"]
