"""The probe series of a run (probes.csv): one panel per probe against time."""
from __future__ import annotations

from pathlib import Path

from .snapshot import figure_module, save_png


def plot_probes(run, out, dpi: int = 120) -> Path:
    plt = figure_module()
    names = [k for k in run.probes if k != "t"]
    if not names:
        raise ValueError(f"{run.path}: the run has no probes (probes.csv has only t)")
    fig, axes = plt.subplots(len(names), 1, figsize=(8, 2.4 * len(names)), sharex=True, squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        ax.plot(run.probes["t"], run.probes[name], lw=1.2)
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    axes[0, 0].set_title(f"{run.summary.get('case', '')}: probes")
    return save_png(fig, out, dpi)
