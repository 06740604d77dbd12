"""Mirror (image) particles: the fluid reflected in a tank's faces (Takeda et al. 1994; the
method's section II.5.3; Libersky et al. 1993 for the image principle).

A tank with `boundary = "mirror"` has no wall particles. Before each evaluation, every fluid
particle within one support radius R of a face (the open top excepted) gets an image at its
mirror position through that face, with the same mass, density and pressure, and the velocity
  free slip:  v' = v_w + (v - v_w) - 2 ((v - v_w) . n) n   (the normal component reversed),
  no slip:    v' = 2 v_w - v                               (the whole velocity reversed),
v_w the wall's velocity, n the face normal. Images of images cover the tank's corners (and, in
3D, its edges). The rates are then computed over the fluid and its images with the same compiled
loops as elsewhere, and kept for the fluid: the kernel support of a particle near a wall is
complete, and the wall pushes back through the pressure term of the images. The faces move with
the tank when it has a prescribed translation (boundaries/motion.py); rotation is refused.

Only fluid below the rim is reflected in the side faces. A fluid particle that crossed a face
during a step is put back by reflection (`bounce`; counted in the run summary as
n_mirror_bounces): its own image cannot stop it, since grad W vanishes at zero distance.
Units: m, m/s.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..neighbours import CellList
from ..particles import FLUID, IMAGE
from .base import WallTreatment, register_boundary
from .image_set import FieldView, ImageSet


@dataclass(frozen=True)
class MirrorTank:
    """One tank whose faces reflect the fluid: its index among the case's walls, the tank and
    whether the images' velocities make the walls no-slip."""

    wall: int
    tank: object
    no_slip: bool


def _faces(X, lo, hi, d: int, dim: int):
    """The faces of a tank normal to axis d, each with the signed distance of the points X (tank
    frame) in front of it (negative: behind it). Side faces end at the rim: points above it get
    -inf (neither in front nor behind); the floor (last axis) has no rim, the open top no face."""
    rim = X[:, dim - 1] <= hi[dim - 1] if d < dim - 1 else np.ones(len(X), bool)
    faces = [(lo[d], np.where(rim, X[:, d] - lo[d], -np.inf))]
    if d < dim - 1:
        faces.append((hi[d], np.where(rim, hi[d] - X[:, d], -np.inf)))
    return faces


class MirrorImages(ImageSet):
    """Builds the fluid + image particle set before each evaluation (the interface of
    boundaries/periodic.PeriodicImages: extend, sync, restrict, cell_list)."""

    def __init__(self, tanks, radius: float, dim: int, grid, cell_list=CellList):
        """cell_list(grid): makes the image set's cell list (the System passes its backend's)."""
        self.tanks = tuple(tanks)
        self.radius = radius
        self.dim = dim
        self.cell_list = cell_list(grid)
        super().__init__()

    def images(self, ps, system):
        """(source index, position, velocity) of every image of the fluid of `ps` now."""
        dim, r = self.dim, self.radius
        fluid = np.nonzero(ps.kind == FLUID)[0]
        out_idx, out_x, out_v = [], [], []
        for mt in self.tanks:
            lo, hi = np.asarray(mt.tank.lo, float), np.asarray(mt.tank.hi, float)
            X = system.to_wall_frame(mt.wall, ps.x[fluid])
            vw = system.wall_velocity(mt.wall, X)
            # not crossed any face (the open top excepted)
            inside = np.all(X[:, :dim - 1] <= hi[:dim - 1], axis=1) & np.all(X[:, :dim] >= lo, axis=1)
            idx = fluid[inside]
            Xs, Vs = X[inside], (ps.v[fluid] - vw)[inside]  # positions in the tank's frame, velocities relative to it
            image = np.zeros(len(idx), bool)
            for d in range(dim):
                new_idx, new_x, new_v = [idx], [Xs], [Vs]
                for face, depth in _faces(Xs, lo, hi, d, dim):
                    near = (depth >= 0.0) & (depth < r)
                    xm = Xs[near].copy()
                    xm[:, d] = 2.0 * face - xm[:, d]
                    vm = -Vs[near] if mt.no_slip else Vs[near].copy()
                    if not mt.no_slip:
                        vm[:, d] = -vm[:, d]
                    new_idx.append(idx[near]); new_x.append(xm); new_v.append(vm)
                image = np.concatenate([image] + [np.ones(len(i), bool) for i in new_idx[1:]])
                idx, Xs, Vs = np.concatenate(new_idx), np.concatenate(new_x), np.concatenate(new_v)
            Xi = Xs[image]
            out_idx.append(idx[image])
            out_x.append(system.from_wall_frame(mt.wall, Xi))
            out_v.append(Vs[image] + system.wall_velocity(mt.wall, Xi))
        if not out_idx:
            return np.zeros(0, np.int64), np.zeros((0, 3)), np.zeros((0, 3))
        return np.concatenate(out_idx), np.concatenate(out_x), np.concatenate(out_v)

    def bounce(self, ps, system) -> int:
        """Reflect back any fluid particle that has crossed a face within the last step (its
        position mirrored through the face, the normal component of its velocity relative to the
        wall reversed, in every velocity field of the integrator); returns how many. Images alone
        let a particle through where the kernel gradient vanishes: its own image pushes it back
        with grad W(2 y), which goes to 0 as its distance y to the face does."""
        dim, r = self.dim, self.radius
        count = 0
        vel_fields = [f for f, a in ps.fields.items() if f.startswith("v") and a.ndim == 2 and f != "v_shift"]
        for mt in self.tanks:
            lo, hi = np.asarray(mt.tank.lo, float), np.asarray(mt.tank.hi, float)
            fluid = np.nonzero(ps.kind == FLUID)[0]
            X = system.to_wall_frame(mt.wall, ps.x[fluid])
            crossed = np.zeros(len(fluid), bool)
            for d in range(dim):
                for face, depth in _faces(X, lo, hi, d, dim):
                    out = (depth < 0.0) & (depth > -r)
                    if not out.any():
                        continue
                    X[out, d] = 2.0 * face - X[out, d]
                    vw = system.wall_velocity(mt.wall, X[out])[:, d]
                    for f in vel_fields:
                        a = ps.fields[f]
                        a[fluid[out], d] = 2.0 * vw - a[fluid[out], d]
                    crossed |= out
            if crossed.any():
                ps.x[fluid[crossed]] = system.from_wall_frame(mt.wall, X[crossed])
                count += int(crossed.sum())
        return count

    def extend(self, ps, names, system) -> FieldView:
        """The particles of `ps` and the fluid's images, sorted by cell: fields `names`, x and v.
        Images have kind IMAGE and their source's other fields (images are of fluid particles, so
        wall-only fields such as no-slip offsets and wall flags are 0)."""
        src, xi, vi = self.images(ps, system)
        n = ps.n
        idx = np.concatenate([np.arange(n), src])
        xe = np.concatenate([ps.x, xi])
        real = np.arange(len(idx)) < n
        order = self.cell_list.build(xe)
        if order is None:
            order = np.arange(len(idx))
        idx, xe, real = idx[order], xe[order], real[order]
        fields = {}
        for name in names:
            if name == "x":
                continue
            a = ps.fields[name][idx]
            if name == "v":
                a[~real] = vi[order[~real] - n]
            elif name == "kind":
                a[~real] = IMAGE
            fields[name] = a  # (wall-only fields, 0 on fluid particles, are 0 on their images too)
        fields["x"] = xe
        self._index(idx, real)
        return FieldView(fields)


@register_boundary
class MirrorWalls(WallTreatment):
    """No wall particles: the fluid near a tank's faces is reflected into images before each
    evaluation (MirrorImages), and a particle that crossed a face is put back."""

    name = "mirror"
    makes_images = True

    @classmethod
    def validate(cls, case, k: int, wall) -> None:
        from ..errors import CaseError
        from ..geometry import Tank

        if not isinstance(wall.body, Tank):
            raise CaseError(f"walls[{k}].boundary: got {cls.name!r}; allowed: dynamic, ghost or repulsive for a wall "
                            "that is not a tank (images are reflected in a tank's faces)")
        if type(wall.motion).__name__ == "Rotation":
            raise CaseError(f"walls[{k}].motion: got 'rotation'; allowed: no rotation for a mirror wall (its faces "
                            "stay axis-aligned)")
        if case.periodic:
            raise CaseError(f"boundary: got {cls.name!r}; allowed: another treatment in a case with periodic axes")

    def wall_points(self, body, dp: float, layers: int):
        return np.zeros((0, self.case.dim))

    def images_for(self, system, grid) -> MirrorImages:
        """The image set the loops see, on the System's cell grid."""
        tanks = [MirrorTank(k, w.body, w.slip_model(self.case.viscosity) == "no-slip") for k, w in self.walls]
        self.images = MirrorImages(tanks, system.scheme.radius, self.case.dim, grid, system.backend.cell_list)
        return self.images

    def constrain(self, system, t: float) -> int:
        return self.images.bounce(system.particles, system)

    def describe(self, system) -> str:
        return "mirror: images, no particles"
