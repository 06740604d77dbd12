"""Time and size of one output frame, xdmf (compressed HDF5) against vtu, at 10^5 to 4 x 10^6 particles.

The particles are a 3D lattice of spacing dp with a small random displacement, the velocity a
smooth field plus noise, density and pressure hydrostatic plus noise: what a 3D tank's frame
holds. Every format writes the same arrays, so the ratio is the formats' own.

    python benchmarks/frame_io.py [--sizes 1e5 1e6 4e6] [--out /tmp/frames]
"""
from __future__ import annotations

import argparse
import os
import shutil
import time
from pathlib import Path

import numpy as np

from lisse.io.frames import FRAME_FORMATS


def sample(n: int, real=np.float32, seed: int = 1):
    rng = np.random.default_rng(seed)
    side = round(n ** (1 / 3))
    dp = 1.0 / side
    g = np.stack(np.meshgrid(*[np.arange(side) * dp] * 3, indexing="ij"), -1).reshape(-1, 3)[:n]
    x = g + 0.05 * dp * rng.standard_normal(g.shape)
    v = np.stack([np.sin(3 * x[:, 0]), np.cos(2 * x[:, 1]), 0.1 * x[:, 2]], 1) + 1e-3 * rng.standard_normal(g.shape)
    depth = 1.0 - x[:, 2]
    rho = 1000.0 + 0.5 * depth + 0.01 * rng.standard_normal(len(x))
    p = 9810.0 * depth + 5.0 * rng.standard_normal(len(x))
    data = {"velocity": v.astype(real), "density": rho.astype(real), "pressure": p.astype(real),
            "kind": (x[:, 2] < 2 * dp).astype(np.uint8), "id": np.arange(len(x), dtype=np.int32)}
    return x, data


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", nargs="+", type=float, default=[1e5, 1e6, 4e6])
    ap.add_argument("--out", default="/tmp/lisse-frame-io")
    a = ap.parse_args()
    out = Path(a.out)
    print(f"host: {os.cpu_count()} cores; each figure the median of 3 writes")
    print(f"{'particles':>10} {'format':>14} {'write s':>8} {'MB':>8} {'B/particle':>10} {'read s':>7}")
    for n in (int(s) for s in a.sizes):
        x, data64 = sample(n, np.float64)
        _, data32 = sample(n, np.float32)
        for label, fmt, level, data in (("vtu (float64)", "vtu", 0, data64), ("xdmf level 0", "xdmf", 0, data32),
                                        ("xdmf level 1", "xdmf", 1, data32)):
            shutil.rmtree(out, ignore_errors=True)
            out.mkdir(parents=True)
            f = FRAME_FORMATS[fmt](level)
            ts = []
            for k in range(3):
                t0 = time.perf_counter()
                e = f.write(out, k, 0.0, x, data)
                f.write_index(out, [e])
                ts.append(time.perf_counter() - t0)
            size = (out / e["file"]).stat().st_size
            t0 = time.perf_counter()
            f.read_frame(out / e["file"])
            tr = time.perf_counter() - t0
            print(f"{n:>10} {label:>14} {np.median(ts):>8.2f} {size / 1e6:>8.1f} {size / n:>10.1f} {tr:>7.2f}",
                  flush=True)
    shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    main()
