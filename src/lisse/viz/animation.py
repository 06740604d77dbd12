"""An animation of a field through a run: a GIF (Pillow, which matplotlib brings) or an MP4 (needs
ffmpeg on the PATH), one image per frame of the run, with the colour scale fixed over the run."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .snapshot import draw_frame, field_values, figure_module


def animate_run(run, out, field: str = "speed", fps: int = 10, dpi: int = 80, view=None) -> Path:
    """Write the animation; a 3D run as `view` shows it (snapshot.View). Frames are read one at
    a time, twice (the colour scale first), so a run of millions of particles fits in memory."""
    plt = figure_module()
    from matplotlib.animation import FFMpegWriter, PillowWriter

    out = Path(out)
    lo, hi = np.inf, -np.inf
    for k in range(len(run.times)):
        f = run.frame(k)
        v = field_values(f, field)[f["kind"] == 0]
        if v.size:
            lo, hi = min(lo, float(v.min())), max(hi, float(v.max()))
    limits = (lo, hi) if lo <= hi else (0.0, 1.0)
    dim = int(run.summary.get("dim", 2))
    fig, ax = plt.subplots(figsize=(8, 5))
    if out.suffix.lower() == ".mp4":
        writer = FFMpegWriter(fps=fps)
    elif out.suffix.lower() == ".gif":
        writer = PillowWriter(fps=fps)
    else:
        raise ValueError(f"out: got {str(out)!r}; allowed: a .gif or .mp4 file")
    tmp = out.with_name(f".{out.stem}.part{out.suffix}")  # the writers pick the format by the suffix
    try:
        with writer.saving(fig, str(tmp), dpi):
            for k in range(len(run.times)):
                f = run.frame(k)
                ax.clear()
                draw_frame(ax, f, field, dim, limits=limits, colorbar=k == 0, view=view, dp=run.summary.get("dp"))
                if dim == 1:
                    ax.set_ylim(*limits)
                writer.grab_frame()
        os.replace(tmp, out)
    finally:
        plt.close(fig)
        if tmp.exists():
            tmp.unlink()
    return out
