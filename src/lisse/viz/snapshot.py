"""A snapshot of one frame of a run: the particles coloured by a field, with a colour bar, axes
in metres and the time. 2D: a scatter plot; 1D: the field against x; 3D: a side view (x, z)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..io.atomic import replacing

# field name -> (label with unit, how to get it from a frame)
FIELDS = {
    "pressure": ("pressure [Pa]", lambda f: f["p"]),
    "speed": ("speed [m/s]", lambda f: np.sqrt((f["v"] ** 2).sum(axis=1))),
    "density": ("density [kg/m^3]", lambda f: f["rho"]),
    "temperature": ("temperature", lambda f: f["T"]),
    "energy": ("specific internal energy", lambda f: f["e"]),
}


def figure_module():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def field_values(frame: dict, field: str) -> np.ndarray:
    if field not in FIELDS:
        raise ValueError(f"field: got {field!r}; allowed: {', '.join(FIELDS)}")
    try:
        return FIELDS[field][1](frame)
    except KeyError:
        have = [k for k, (_, get) in FIELDS.items() if _has(frame, get)]
        raise ValueError(f"field: got {field!r}, which this run's frames do not hold; allowed: {', '.join(have)}") from None


def _has(frame, get) -> bool:
    try:
        get(frame)
        return True
    except KeyError:
        return False


def draw_frame(ax, frame: dict, field: str, dim: int, limits=None, colorbar=True, title=""):
    """Draw a frame on the axes `ax`; returns the artist (for animations)."""
    plt = figure_module()
    values = field_values(frame, field)
    x = frame["x"]
    fluid = frame["kind"] == 0
    label = FIELDS[field][0]
    vmin, vmax = limits if limits is not None else (float(np.min(values[fluid])), float(np.max(values[fluid])))
    if dim == 1:
        art = ax.plot(x[fluid, 0], values[fluid], ".", ms=3)[0]
        ax.set_xlabel("x [m]")
        ax.set_ylabel(label)
    else:
        cx, cy = (0, 1) if dim == 2 else (0, 2)
        s = float(np.clip(2e4 / max(len(x), 1), 0.5, 20.0))  # marker area [pt^2] by particle count
        if (~fluid).any():
            ax.scatter(x[~fluid, cx], x[~fluid, cy], s=s, c="0.6", marker="s", linewidths=0)
        art = ax.scatter(x[fluid, cx], x[fluid, cy], s=s, c=values[fluid], cmap="viridis", vmin=vmin, vmax=vmax,
                         linewidths=0)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]" if dim == 2 else "z [m]")
        if colorbar:
            plt.colorbar(art, ax=ax, label=label, shrink=0.8)
    ax.set_title(title or f"t = {frame['t']:.4g} s")
    return art


def plot_frame(run, out, field: str = "pressure", time: float | None = None, dpi: int = 120) -> Path:
    """Write a PNG of the frame nearest to `time` (default: the last) coloured by `field`."""
    plt = figure_module()
    k = -1 if time is None else int(np.argmin(np.abs(np.asarray(run.times) - time)))
    frame = run.frame(k)
    dim = int(run.summary.get("dim", 2))
    fig, ax = plt.subplots(figsize=(8, 5))
    draw_frame(ax, frame, field, dim, title=f"{run.summary.get('case', '')}: t = {frame['t']:.4g} s")
    return save_png(fig, out, dpi)


def save_png(fig, out, dpi: int = 120) -> Path:
    """Lay out, write atomically as PNG, and close a figure."""
    plt = figure_module()
    fig.tight_layout()
    out = Path(out)
    with replacing(out) as tmp:
        fig.savefig(tmp, dpi=dpi, format="png")
    plt.close(fig)
    return out
