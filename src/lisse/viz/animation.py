"""An animation of a field through a run: a GIF (Pillow, which matplotlib brings) or an MP4 (needs
ffmpeg on the PATH), one image per frame of the run, with the colour scale fixed over the run."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .snapshot import draw_frame, field_values, figure_module


def animate_run(run, out, field: str = "speed", fps: int = 10, dpi: int = 80) -> Path:
    plt = figure_module()
    from matplotlib.animation import FFMpegWriter, PillowWriter

    out = Path(out)
    frames = [run.frame(k) for k in range(len(run.times))]
    vals = np.concatenate([field_values(f, field)[f["kind"] == 0] for f in frames])
    limits = (float(vals.min()), float(vals.max()))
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
            for k, f in enumerate(frames):
                ax.clear()
                if k == 0:
                    draw_frame(ax, f, field, dim, limits=limits, colorbar=True)
                else:
                    draw_frame(ax, f, field, dim, limits=limits, colorbar=False)
                if dim == 1:
                    ax.set_ylim(*limits)
                writer.grab_frame()
        os.replace(tmp, out)
    finally:
        plt.close(fig)
        if tmp.exists():
            tmp.unlink()
    return out
