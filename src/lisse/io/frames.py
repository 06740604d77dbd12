"""The frame formats a run can write (the case's `frame_format`), behind one registry.

Each format writes one frame file (`write(out, k, t, points, data)`: the points and fields as
arrays or as xdmf.Rows, which make the rows of a slice, so that a format can make them a block
at a time; returns its index entry), rewrites its index of the
frames so far (`write_index`), reads its index and frames back (`read_index`, `read_frame`), and
names its files (`owns`: what `lisse run` may clear from an old run folder).

  xdmf   particles.xdmf + particles_NNNN.h5: compressed HDF5, fields in the precision asked for
         (io/xdmf.py); the default.
  vtu    particles.pvd + particles_NNNN.vtu: VTK XML, base64, uncompressed (io/vtk.py); as
         written before the xdmf frames, for tools that read only VTK's own formats.
"""
from __future__ import annotations

from pathlib import Path

from . import vtk, xdmf


class _Frames:
    index: str  # the index file's name
    suffix: str  # the frame files' suffix

    def file(self, k: int) -> str:
        """The name of frame k's file."""
        return f"particles_{k:04d}{self.suffix}"


class XdmfFrames(_Frames):
    name = "xdmf"
    index = "particles.xdmf"
    suffix = ".h5"
    read_index = staticmethod(xdmf.read_index)
    read_frame = staticmethod(xdmf.read_frame)

    def __init__(self, level: int = 1):
        self.level = level  # deflate level

    def write(self, out: Path, k: int, t: float, points, data) -> dict:
        file = self.file(k)
        return {"t": float(t), "file": file, **xdmf.write_frame(out / file, points, data, self.level)}

    def write_index(self, out: Path, entries: list[dict]) -> None:
        xdmf.write_index(out / self.index, entries)


class VtuFrames(_Frames):
    name = "vtu"
    index = "particles.pvd"
    suffix = ".vtu"
    read_index = staticmethod(vtk.read_pvd)
    read_frame = staticmethod(vtk.read_vtu)

    def __init__(self, level: int = 0):
        pass  # VTU frames are not compressed

    def write(self, out: Path, k: int, t: float, points, data) -> dict:
        file = self.file(k)
        whole = slice(None)  # a VTU file is built in memory: every field made at once
        made = {name: a(whole) if callable(a) else a for name, a in data.items()}
        vtk.write_vtu(out / file, points(whole) if callable(points) else points, made)
        return {"t": float(t), "file": file}

    def write_index(self, out: Path, entries: list[dict]) -> None:
        vtk.write_pvd(out / self.index, [(e["t"], e["file"]) for e in entries])


FRAME_FORMATS = {f.name: f for f in (XdmfFrames, VtuFrames)}


def owns(name: str) -> bool:
    """True for the file names the frame formats write (an index or a frame file)."""
    return any(name == f.index or (name.startswith("particles_") and name.endswith(f.suffix))
               for f in FRAME_FORMATS.values())


def find_index(folder: Path):
    """(format class, index path) of the frames in a run folder, or (None, None)."""
    for f in FRAME_FORMATS.values():
        if (folder / f.index).is_file():
            return f, folder / f.index
    return None, None
