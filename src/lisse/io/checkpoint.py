"""Checkpoints: the whole state of a run in one HDF5 file, written atomically.

The file holds every particle field (in the particles' current, sorted order, which the next
step depends on), the time, the step count, the integrator's state, the escape and crossing
records, and the state of the callbacks (probe rows so far, frames so far, their schedules),
so that a resumed run continues bit for bit as if it had never stopped.
It is written to a temporary file beside the target, flushed, fsynced and renamed.
"""
from __future__ import annotations

import json

import h5py
import numpy as np

from .atomic import replacing

FORMAT = "lisse-checkpoint-1"


def write_checkpoint(path, fields: dict[str, np.ndarray], meta: dict, arrays: dict[str, np.ndarray]) -> None:
    """Write `fields` (particle arrays), `meta` (JSON-able) and extra `arrays` to `path` atomically."""
    with replacing(path) as tmp:
        with h5py.File(tmp, "w") as f:
            f.attrs["format"] = FORMAT
            f.attrs["meta"] = json.dumps(meta)
            g = f.create_group("particles")
            for name, a in fields.items():
                g.create_dataset(name, data=a)
            g2 = f.create_group("arrays")
            for name, a in arrays.items():
                g2.create_dataset(name, data=np.asarray(a))
            f.flush()


def read_checkpoint(path) -> tuple[dict[str, np.ndarray], dict, dict[str, np.ndarray]]:
    """(fields, meta, arrays) of a checkpoint written by `write_checkpoint`."""
    with h5py.File(path, "r") as f:
        if f.attrs.get("format") != FORMAT:
            raise ValueError(f"{path}: not a lisse checkpoint (format {f.attrs.get('format')!r})")
        meta = json.loads(f.attrs["meta"])
        fields = {k: f["particles"][k][()] for k in f["particles"]}
        arrays = {k: f["arrays"][k][()] for k in f["arrays"]}
    return fields, meta, arrays
