"""The probe interface: a named measurement sampled from the running system."""
from __future__ import annotations


class Probe:
    """A probe has a `name` (its column in probes.csv) and `sample(system) -> float` (SI units)."""

    name: str
    unit: str

    def sample(self, system) -> float:  # pragma: no cover - interface
        raise NotImplementedError
