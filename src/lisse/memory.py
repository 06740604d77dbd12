"""What a run holds in memory: the arrays reachable from a System, counted once each.

`lisse check` uses it after its timing steps, when the scheme's work arrays, the neighbour list
and the cell list exist, to estimate a run's memory: the arrays held, plus a copy of the
particle fields (the good state saved every 50 steps for a blow-up report) and the spare buffers
a sort needs (one per kind of array, particles.py) if none was made yet, plus TRANSIENT bytes a
particle for the temporaries of a step (probes, list builds) and FIXED bytes for Python, NumPy,
h5py and the loaded compiled loops.

TRANSIENT and FIXED were fitted to the peak resident memory of `lisse run dam-break-3d` (WCSPH,
2 threads, a few steps, its frames, probes and checkpoint, the pre-flight check included) at
66 k, 10^6 and 4 x 10^6 particles: 233, 883 and 2,311 MiB measured, 253, 875 and 2,365 MiB
estimated (within 9 %); single precision at 4 x 10^6: 2,134 measured, 2,120 estimated. (Fitted
before the frames were made a block at a time and the pre-flight check stopped listing pairs,
TRANSIENT was 150 and FIXED 170 MiB: 20 % over at 4 x 10^6 after those changes.)
Units: bytes.
"""
from __future__ import annotations

import numpy as np

from .backends.cpu import keeps_good_copy

TRANSIENT = 30  # bytes a particle of temporaries, at a step's largest
FIXED = 195 * 2**20  # Python, NumPy, h5py and the compiled loops (3D WCSPH loaded)


def held_arrays(root, depth: int = 6) -> dict[int, np.ndarray]:
    """{id of the memory: array} of every NumPy array reachable from `root` through attributes,
    dicts, lists and tuples (views counted by the array they view)."""
    seen_objects: set[int] = set()
    found: dict[int, np.ndarray] = {}

    def walk(obj, left):
        if id(obj) in seen_objects or left < 0:
            return
        seen_objects.add(id(obj))
        if isinstance(obj, np.ndarray):
            base = obj
            while isinstance(base.base, np.ndarray):
                base = base.base
            found[id(base)] = base
            return
        if isinstance(obj, dict):
            items = obj.values()
        elif isinstance(obj, (list, tuple)):
            items = obj
        elif hasattr(obj, "__dict__") and not isinstance(obj, type):
            items = vars(obj).values()
        else:
            return
        for v in items:
            walk(v, left - 1)

    walk(root, depth)
    return found


def run_bytes(system) -> int:
    """About how many bytes of arrays a run of `system` holds at its largest, FIXED apart (see
    the module docstring)."""
    held = sum(a.nbytes for a in held_arrays(system).values())
    ps = system.particles
    copied = getattr(system.backend, "_good", None) is None and keeps_good_copy(ps.fields)
    fields = sum(a.nbytes for a in ps.fields.values()) if copied else 0
    spare = 0
    if not ps._spare:
        kinds = {(a.shape, a.dtype.str): a.nbytes for a in ps.fields.values()}
        spare = sum(kinds.values())
    return int(held + fields + spare + TRANSIENT * ps.n)
