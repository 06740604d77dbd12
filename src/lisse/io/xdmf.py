"""Frames as compressed HDF5 files indexed by one XDMF file: what ParaView (its XDMF readers),
VisIt and meshio open natively, written without building a file in memory.

  particles.xdmf        the index: a temporal collection, one uniform grid a frame (its time,
                        its HDF5 file, the number of particles and each field's type)
  particles_NNNN.h5     one frame: datasets `points` (n x 3, float64), `connectivity` (n x 1,
                        int32: one vertex cell a particle) and one dataset a field

Each frame file is written to a temporary file and renamed (io/atomic.py), then the index is
rewritten the same way, so a run stopped at any moment leaves every frame it listed whole. The
datasets are chunked (CHUNK rows) and compressed with HDF5's shuffle and deflate filters, which
every HDF5 reader decodes (not h5py's LZF, which ParaView does not read); h5py writes each array
from the caller's memory chunk by chunk, so a frame costs no copy of itself as text or bytes.

Measured (docs/results.md, "Frames that scale"; benchmarks/frame_io.py): a frame of the 2D dam
break in flow (8,055 particles, fields in single precision, deflate level 1) takes 27 bytes a
particle, against 88 as VTU with the same precision and 124 as the VTU frames were written
before (every field in 64 bits); a 3D frame of 10^6 particles 31 bytes a particle, written in
1.5 s (0.13 s uncompressed, 53 bytes a particle) against 1.1 s and 115 bytes for VTU.
Units: those of the fields (SI).
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np

from .atomic import replacing, write_text

CHUNK = 1 << 16  # rows of a dataset chunk: 64 k particles (1.5 MB of float64 points)

# numpy dtype -> XDMF (NumberType, Precision)
_XDMF_TYPES = {np.dtype("float64"): ("Float", "8"), np.dtype("float32"): ("Float", "4"),
               np.dtype("int64"): ("Int", "8"), np.dtype("int32"): ("Int", "4"), np.dtype("int8"): ("Char", "1"),
               np.dtype("uint8"): ("UChar", "1")}


BLOCK = 4 * CHUNK  # rows of a field made and written at a time (256 k particles)


class Rows:
    """A frame field made on demand: `rows(sl)` makes the rows of the slice sl; `n` rows in all."""

    def __init__(self, n: int, make):
        self.n, self.make = int(n), make

    def __call__(self, sl: slice) -> np.ndarray:
        return self.make(sl)


def _rows(a) -> Rows:
    """A field as Rows: an array, or Rows as given."""
    if isinstance(a, Rows):
        return a
    a = np.asarray(a)
    return Rows(a.shape[0], lambda sl: a[sl])


def write_frame(path, points, point_data: dict, level: int = 1) -> dict:
    """Write one frame (points (n x dim), point data) to the HDF5 file `path` atomically; level
    is the deflate level (0: no compression). The points and each field are arrays or Rows: a
    field is made and written BLOCK rows at a time, so a frame of a large run holds one block's
    copy at a time. Returns what the index needs: {"n": n, "fields": {name: [dtype, components]}}."""
    pts = _rows(points)
    n = pts.n
    opts = {"shuffle": True, "compression": "gzip", "compression_opts": int(level)} if level > 0 and n else {}

    def padded(sl):
        block = pts(sl)
        out = np.zeros((block.shape[0], 3))
        out[:, : block.shape[1]] = block
        return out

    fields = {}
    with replacing(path) as tmp, h5py.File(tmp, "w") as f:
        f.attrs["format"] = "lisse-frame-1"
        _dataset(f, "points", padded, n, opts)
        _dataset(f, "connectivity", lambda sl: np.arange(n, dtype=np.int32)[sl].reshape(-1, 1), n, opts)
        for name, a in point_data.items():
            rows = _rows(a)
            if rows.n != n:
                raise ValueError(f"frame field {name!r}: {rows.n} rows for {n} points")
            dtype, cols = _dataset(f, name, rows, n, opts)
            fields[name] = [str(dtype), cols]
    return {"n": n, "fields": fields}


def _dataset(f, name: str, rows, n: int, opts: dict):
    """Write the field `rows` (a callable of a slice) as dataset `name` of n rows, BLOCK rows at
    a time; returns (dtype, components)."""
    first = np.ascontiguousarray(rows(slice(0, min(n, BLOCK))))
    if first.dtype not in _XDMF_TYPES:
        raise TypeError(f"frame field {name!r}: dtype {first.dtype} cannot be written "
                        f"(allowed: {', '.join(str(t) for t in _XDMF_TYPES)})")
    shape = (n,) + first.shape[1:]
    kw = {**opts, "chunks": (min(CHUNK, n),) + first.shape[1:]} if opts else {}
    d = f.create_dataset(name, shape=shape, dtype=first.dtype, **kw)
    d[: first.shape[0]] = first
    for lo in range(first.shape[0], n, BLOCK):
        block = np.ascontiguousarray(rows(slice(lo, min(n, lo + BLOCK))))
        if block.shape[1:] != first.shape[1:] or block.dtype != first.dtype:
            raise ValueError(f"frame field {name!r}: rows {lo}.. differ in shape or type from the first")
        d[lo: lo + block.shape[0]] = block
    return first.dtype, 1 if first.ndim == 1 else int(first.shape[1])


def _item(file: str, name: str, dims: str, dtype: str) -> str:
    num, prec = _XDMF_TYPES[np.dtype(dtype)]
    return (f'<DataItem Dimensions="{dims}" NumberType="{num}" Precision="{prec}" Format="HDF">'
            f"{file}:/{name}</DataItem>")


def write_index(path, entries: list[dict]) -> None:
    """Write the XDMF index of `entries` (each {"t", "file", "n", "fields"}) atomically."""
    grids = []
    for k, e in enumerate(entries):
        n, file = int(e["n"]), e["file"]
        attrs = "".join(
            f'<Attribute Name="{name}" AttributeType="{"Vector" if ncomp == 3 else "Scalar"}" Center="Node">'
            f"{_item(file, name, f'{n} {ncomp}' if ncomp > 1 else str(n), dtype)}</Attribute>\n"
            for name, (dtype, ncomp) in e["fields"].items())
        grids.append(
            f'<Grid Name="frame_{k:04d}" GridType="Uniform">\n<Time Value="{float(e["t"]):.17g}"/>\n'
            f'<Topology TopologyType="Polyvertex" NumberOfElements="{n}" NodesPerElement="1">'
            f'{_item(file, "connectivity", f"{n} 1", "int32")}</Topology>\n'
            f'<Geometry GeometryType="XYZ">{_item(file, "points", f"{n} 3", "float64")}</Geometry>\n{attrs}</Grid>\n')
    write_text(path, '<?xml version="1.0"?>\n<Xdmf Version="3.0">\n<Domain>\n'
                     '<Grid Name="particles" GridType="Collection" CollectionType="Temporal">\n'
                     + "".join(grids) + "</Grid>\n</Domain>\n</Xdmf>\n")


def read_index(path) -> list[tuple[float, Path]]:
    """(time, frame file) of each frame listed in the XDMF index `path`."""
    path = Path(path)
    root = ET.parse(path).getroot()
    out = []
    for g in root.iter("Grid"):
        if g.get("GridType") != "Uniform":
            continue
        t = float(g.find("Time").get("Value"))
        ref = g.find("Geometry/DataItem").text.strip()
        out.append((t, path.parent / ref.rsplit(":", 1)[0]))
    return out


def read_frame(path) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """(points (n x 3), point data) of a frame file written by `write_frame`."""
    with h5py.File(path, "r") as f:
        points = f["points"][()]
        data = {k: f[k][()] for k in f if k not in ("points", "connectivity")}
    return points, data
