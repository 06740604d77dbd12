"""ParticleSet: the particles of a simulation as a structure of arrays.

Every per-particle field lives in one dictionary, so that sorting by cell (which reorders all
of them) and removing escaped particles treat every field alike, including the integrator's
saved copies. Positions and vectors are stored with three components in every dimension
(unused components stay 0), so one compiled code path serves 1D, 2D and 3D.

Particle kinds are small named constants (FLUID, WALL, IMAGE) stored as int8 in the field `kind`.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

FLUID = np.int8(0)
WALL = np.int8(1)
IMAGE = np.int8(2)  # an image of a fluid particle (mirror walls); only in the sets the rates loops see


@njit(cache=True, parallel=True)
def _gather_1d(src, order, dst):
    for k in prange(order.shape[0]):
        dst[k] = src[order[k]]


@njit(cache=True, parallel=True)
def _gather_2d(src, order, dst):
    for k in prange(order.shape[0]):
        for d in range(src.shape[1]):
            dst[k, d] = src[order[k], d]


ID_TYPE = np.int32  # creation numbers: up to 2^31 particles, 4 bytes a particle (and 4 for the sort's spare)


class ParticleSet:
    """Named per-particle arrays with the same first dimension.

    Core fields: x (N, 3) [m], v (N, 3) [m/s], rho (N,) [kg/m^3], mass (N,) [kg],
    kind (N,) int8, id (N,) int64 (the particle's number at creation, stable under sorting).
    """

    def __init__(self, dim: int, x, v, rho, mass, kind, ids=None):
        n = len(rho)
        x3 = np.zeros((n, 3))
        x3[:, :dim] = np.asarray(x, dtype=float).reshape(n, -1)[:, :dim]
        v3 = np.zeros((n, 3))
        v3[:, :dim] = np.asarray(v, dtype=float).reshape(n, -1)[:, :dim]
        self.dim = dim
        self.fields: dict[str, np.ndarray] = {
            "x": x3,
            "v": v3,
            "rho": np.asarray(rho, dtype=float).copy(),
            "mass": np.asarray(mass, dtype=float).copy(),
            "kind": np.asarray(kind, dtype=np.int8).copy(),
            "id": np.arange(n, dtype=ID_TYPE) if ids is None else np.asarray(ids, dtype=ID_TYPE).copy(),
        }
        self._spare: dict[str, np.ndarray] = {}

    def __getattr__(self, name):
        try:
            return self.__dict__["fields"][name]
        except KeyError:
            raise AttributeError(name) from None

    def __setattr__(self, name, value):
        """`ps.x = a` (and `ps.x += dr`, which ends in one) replaces the field, never shadows it
        with an attribute that a later sort would leave behind."""
        fields = self.__dict__.get("fields")
        if fields is not None and name in fields:
            value = np.asarray(value)
            if value.shape != fields[name].shape:
                raise ValueError(f"field {name!r}: got shape {value.shape}, the field has {fields[name].shape}")
            fields[name] = value
        else:
            object.__setattr__(self, name, value)

    def __len__(self) -> int:
        return self.fields["rho"].shape[0]

    @property
    def n(self) -> int:
        return len(self)

    def add_field(self, name: str, array: np.ndarray) -> None:
        if array.shape[0] != len(self):
            raise ValueError(f"field {name!r} has {array.shape[0]} rows, the set has {len(self)} particles")
        self.fields[name] = array

    def is_fluid(self) -> np.ndarray:
        return self.fields["kind"] == FLUID

    def reorder(self, order: np.ndarray) -> None:
        """Permute every field by `order` (new k-th particle = old order[k]).

        One spare buffer per kind of array (shape and type), not per field: each field is
        gathered into the spare of its kind, and its old buffer becomes that spare for the next
        field of the kind. The buffers rotate among the fields; a field never gets back the
        buffer it had, so holding an array across a sort still tells that it was sorted. In 3D
        WCSPH this keeps 41 bytes a particle spare instead of a copy of every field (185).
        Two names for one array stay one array."""
        done: dict[int, np.ndarray] = {}
        for name, a in self.fields.items():
            if id(a) in done:
                self.fields[name] = done[id(a)]
                continue
            key = (a.shape, a.dtype.str)
            b = self._spare.pop(key, None)
            if b is None:
                b = np.empty_like(a)
            if a.ndim == 1:
                _gather_1d(a, order, b)
            else:
                _gather_2d(a, order, b)
            self.fields[name] = b
            self._spare[key] = a
            done[id(a)] = b

    def keep(self, mask: np.ndarray) -> None:
        """Keep only the particles where `mask` is true (used to take out escaped particles)."""
        for name in list(self.fields):
            self.fields[name] = self.fields[name][mask].copy()
        self._spare.clear()

    def by_id(self) -> np.ndarray:
        """The order that lists the particles by creation number."""
        return np.argsort(self.fields["id"], kind="stable")
