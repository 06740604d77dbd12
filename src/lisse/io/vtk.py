"""A small writer and reader for VTK XML unstructured grids (.vtu) and collections (.pvd).

Particles are written as VTK_VERTEX cells with point data, binary-encoded (base64, UInt64
headers, little-endian, no compression), which ParaView, VisIt and meshio read.
"""
from __future__ import annotations

import base64
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from .atomic import write_text

_VTK_TYPES = {np.dtype("float64"): "Float64", np.dtype("float32"): "Float32", np.dtype("int64"): "Int64",
              np.dtype("int32"): "Int32", np.dtype("uint8"): "UInt8", np.dtype("int8"): "Int8"}
_NP_TYPES = {v: k for k, v in _VTK_TYPES.items()}


def _encode(a: np.ndarray) -> str:
    raw = np.ascontiguousarray(a).astype(a.dtype.newbyteorder("<"), copy=False).tobytes()
    return base64.b64encode(np.uint64(len(raw)).astype("<u8").tobytes() + raw).decode("ascii")


def _array(name: str, a: np.ndarray) -> str:
    ncomp = 1 if a.ndim == 1 else a.shape[1]
    return (f'<DataArray type="{_VTK_TYPES[a.dtype]}" Name="{name}" NumberOfComponents="{ncomp}" '
            f'format="binary">{_encode(a)}</DataArray>')


def vtu_text(points: np.ndarray, point_data: dict[str, np.ndarray]) -> str:
    n = points.shape[0]
    pts = np.zeros((n, 3))
    pts[:, : points.shape[1]] = points
    data = "".join(_array(k, v) for k, v in point_data.items())
    conn = np.arange(n, dtype=np.int64)
    return (
        '<?xml version="1.0"?>\n'
        '<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">\n'
        f'<UnstructuredGrid><Piece NumberOfPoints="{n}" NumberOfCells="{n}">\n'
        f'<PointData>{data}</PointData>\n'
        f'<Points>{_array("Points", pts)}</Points>\n'
        f'<Cells>{_array("connectivity", conn)}{_array("offsets", conn + 1)}'
        f'{_array("types", np.ones(n, dtype=np.uint8))}</Cells>\n'
        "</Piece></UnstructuredGrid>\n</VTKFile>\n"
    )


def write_vtu(path, points: np.ndarray, point_data: dict[str, np.ndarray]) -> None:
    write_text(path, vtu_text(points, point_data))


def write_pvd(path, entries: list[tuple[float, str]]) -> None:
    rows = "".join(f'<DataSet timestep="{t:.9g}" group="" part="0" file="{f}"/>\n' for t, f in entries)
    write_text(path, '<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">\n'
                     f"<Collection>\n{rows}</Collection>\n</VTKFile>\n")


def read_pvd(path) -> list[tuple[float, Path]]:
    path = Path(path)
    root = ET.parse(path).getroot()
    return [(float(d.get("timestep")), path.parent / d.get("file")) for d in root.iter("DataSet")]


def _decode(el) -> np.ndarray:
    raw = base64.b64decode(el.text.strip())
    nbytes = int(np.frombuffer(raw[:8], dtype="<u8")[0])
    dtype = _NP_TYPES[el.get("type")].newbyteorder("<")
    a = np.frombuffer(raw[8: 8 + nbytes], dtype=dtype).astype(dtype.newbyteorder("="))
    ncomp = int(el.get("NumberOfComponents", "1"))
    return a.reshape(-1, ncomp) if ncomp > 1 else a


def read_vtu(path) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """(points (n, 3), point data) of a .vtu written by `write_vtu`."""
    root = ET.parse(path).getroot()
    piece = root.find("UnstructuredGrid/Piece")
    points = _decode(piece.find("Points/DataArray"))
    data = {el.get("Name"): _decode(el) for el in piece.find("PointData")}
    return points, data

