"""Pictures of runs: PNG snapshots of a field, animations, probe series (matplotlib, no display needed)."""
from .animation import animate_run
from .series import plot_probes
from .snapshot import FIELDS, plot_frame

__all__ = ["FIELDS", "animate_run", "plot_frame", "plot_probes"]
