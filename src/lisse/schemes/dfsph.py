"""Divergence-free SPH (DFSPH): an incompressible liquid whose time step is set by the flow's
speed, not by a speed of sound (Bender & Koschier 2017, "Divergence-free SPH for incompressible
and viscous fluids", IEEE TVCG 23(3):1193-1206): two pressure solves a step, one making the
velocities divergence-free, one removing the density error they would cause.

Status: experimental (`scheme = "dfsph"`; its issue stays open). What holds (docs/results.md,
"Incompressible SPH" and "The density solve with momentum"), with the default mirrored walls
and the projected density solve: still water in balance (the hydrostatic tank, dp = 1/41 m:
floor gauge within 0.05 % of rho0 g H over t in [9, 10] s with 0.32 % of noise, 0.07-0.33 % at
cfl 0.19-0.21, 829 steps for 10 s against about 85,000, 18.5 density iterations a step, the
water at rest within 0.02 m/s); the dam break at dp = 0.0175 m with its front within 10.2 % RMS
of Martin & Moyce (WCSPH 11.7 %), no particle past a wall, in about 1,420 steps and 11 density
iterations a step: 0.36 x WCSPH's wall time, paired (benchmarks/bench_incompressible.py; the 3D
dam break at dp = 0.05 m in 0.27 x). What does not: the issue's 10 x (2D) and 5 x (3D); on
Lobovsky's wall the surge arrives 4.0 % late (slowed by the artificial viscosity) and the sensor
30 mm up reads 27 % low over the impact; still water deeper than about 30 h at the default cfl
(below: `lisse check` names the cfl it needs); the wall unknowns (`wall_unknowns`) blow the dam break up at impacts (dp =
0.035 m, t = 0.72 s: a few fluid particles touching many wall unknowns give more rows than their
velocities can satisfy, a near-singular matrix; docs/results.md); periodic axes, heat
conduction, phases and rigid bodies (refused by `validate`). iisph.py is this scheme without the
divergence solve.

Densities are normalised by rho0: rho^_i = rho_i / rho0 = sum_j V_j W_ij over fluid and wall
particles, with the volume V_j = m_j / (rho0 S) of every particle, S = dp^d sum W over the
starting lattice (lattice_sum: 1.0051 for the Wendland C2 kernel at h = 1.5 dp in 2D), so the
starting lattice is at rest density exactly (with S = 1, still water starts 0.5 % compressed
everywhere, which the walls do not let the density solver undo). The walls are the dynamic
treatment's layers of particles on the fluid's lattice, of known volume. (Akinci et al.'s
V_b = 1 / sum_k W_bk over wall particles, made for one irregular layer, gives the layer next to
the fluid 1.5-1.8 dp^2 in 2D: still water started at 1.10 rho0 beside the walls.)

The walls, by default mirrored (`wall_mirror`): Akinci et al.'s (2012) boundary particles
with the fluid particle's stiffness mirrored onto each wall neighbour, kappa_b = kappa_i +
g . (x_b - x_i) (the pressure continued into the wall with its hydrostatic increase, as Adami
et al. 2012 extrapolate it). The pair term of eq. (1) below becomes -V_b (2 kappa_i + g . (x_b -
x_i)) grad W_ib: its first part is linear in kappa and enters the solve as a wall neighbour of
volume V'_b = 2 V_b, and so that the solve's matrix stays the adjoint pair (symmetric: tested),
the density rate counts a wall neighbour with V'_b too (the predicted compression of moving
towards a wall is twice the summed density's; the sum itself, rho^, keeps V_b); the second part
does not depend on kappa and is a fixed force of the explicit step (explicit_forces).
Why: with Akinci's term alone (kappa_i, V_b) a uniform pressure beside a wall is not in balance
(below), the still tank read 1.006 rho0 g H with 9.1 % of noise and the dam break left 14-23
particles deeper than the first wall layer (at up to 335 kPa where the surge runs up the far
wall); mirrored without the offset, 0 crossings at four resolutions and 2.0 % noise, but the
first fluid column beside each side wall got no vertical support from the wall (the mirrored
stiffnesses above and below it cancel) and slid down the walls at 0.2-0.3 m/s, 0.6 m/s after
10 s; with the offset, 0.65 % and the water at rest. The wall gauges read the reaction to both
parts (momentum: tested).

With `wall_unknowns`, the wall particles beside the water are unknowns of the solves as the
fluid's are: each has a stiffness kappa_b and its density is held as a fluid particle's is, only it does not move (the
pressure boundaries of Band et al. 2018, "Pressure boundaries for implicit incompressible SPH",
ACM TOG 37(2):14). With grad W_ij = grad_i W(x_i - x_j) [1/m^(d+1)], the pressure acceleration
of a fluid particle is

  a^p_i = -sum_j V_j (kappa_i + kappa_j) grad W_ij   (j: fluid and wall particles)         (1)

(kappa [m^2/s^2] = p rho0 / rho^2). It is the adjoint of the density's rate
D_i(v) = sum_j V_j (v_i - v_j) . grad W_ij (walls with their own velocity), taken for every
unknown, fluid or wall: sum_{i fluid} m_i v_i . a^p_i = -m sum_i kappa_i D_i(v), so the pressure
does no work on a divergence-free flow and the solve's matrix is symmetric. The unknown walls are
the wall particles whose support is full (rho^ >= 0.995: the layer under the water, not the dry
wall above it) and whose fluid neighbours weigh at least WALL_COUPLING of a bulk particle's in
sum |V_j grad W_ij|^2 (the first layer, not the deeper ones, whose few distant fluid neighbours
made the solve's matrix ill-conditioned: kappa_b of 10^4 m^2/s^2, a blow-up in the first step).
Every other wall particle has kappa = 0. Why: Akinci et al.'s (2012) wall term, sum_b V_b
kappa_i grad W_ib, adjoint too but with no wall unknown, cannot hold a uniform pressure beside a
wall (the hydrostatic kappa pushed the first two rows into the floor at 160 and 22 m/s^2), so
the fluid beside every wall carried twice its pressure, the floor gauge read 1.014 rho0 g H with
9.3 % of noise and still water moved at 0.2 m/s. The pressure mirrored onto the wall (2 kappa_i,
not adjoint; relaxed projected Jacobi iterations as IISPH's, with or without the hydrostatic
difference between the wall particle and i) took 180-230 iterations a step and left 0.4-1.5 m/s
in still water; a wall stiffness extrapolated from the last step's fluid (Adami et al. 2012)
fed back on the solve and blew up within a second. With wall unknowns: 1.003 rho0 g H, 0.76 %
(and the blow-up at impacts above). A wall particle's target is one-sided: walls push, never pull.

Each solve finds kappa with A kappa = b, A kappa = -dt^2 D(a^p(kappa)) (symmetric, positive
definite where the free surface holds kappa = 0), whose diagonal is dt^2 / alpha_i with

  alpha_i = 1 / (|sum_j V_j grad W_ij|^2 + sum_{j fluid} |V_j grad W_ij|^2)  [m^2]

for a fluid particle (the DFSPH factor, Bender & Koschier 2017 eq. 9), 1 / sum_{j fluid}
|V_j grad W_ij|^2 for a wall particle (it does not move itself); then v += dt a^p(kappa). The
density solve's b_i = rho^_i + dt D_i(v*) - 1 (the compression the velocities v* would leave
after the step), solved on kappa >= 0 (a bound-constrained quadratic programme) by the papers'
projected relaxed Jacobi iterations (projected_jacobi.py, `density_solver = "jacobi"`, the
default) or by projected gradients with Nesterov's momentum (accelerated_projection.py,
`density_solver = "accelerated"`: 5.3 iterations a step on the dam break against 6.9, but still
water noisier: the still tank's floor noise over [9, 10] s at five cfl values from 0.19 to 0.21
0.04-3.1 %, median 0.67 %, against Jacobi's 0.07-0.33 %, median 0.18 %; docs/results.md). Why
not conjugate gradients (projected_jacobi.py says more): used
first, they left tension in their solution, a poor warm start, 2 wall crossings at the dam
break's impact and 0.65 % of noise in still water against 0.05-0.17 %, the surface held at zero
in both); the divergence solve's b_i = dt D_i(v), two-sided, by conjugate
gradients preconditioned with the diagonal (with the wall unknowns both solves by conjugate
residuals, which lower the residual at every iteration: CG raised it from a good warm start
and took 44 iterations a step where this takes 17). Both stop when the mean |b - A kappa| over
the fluid's count is below their tolerance (density_error, divergence_error: fractions of
rho0), after min_iterations (the density solve) and before max_iterations. At the free surface a
one-sided target, as the papers clamp: where a particle's support is cut by the surface
(h |sum_j V_j grad W_ij| > 0.05 or rho^ < 0.995) only compression is corrected (b = max(b, 0)),
so splashes are not pulled back, and the projected density solve keeps kappa >= 0. Elsewhere
the target is two-sided. Every fluid particle is an unknown; iisph (`surface_held`) holds the
particles of the surface itself (rho^ < 0.9 or fewer than 60 % of a bulk particle's neighbours)
at kappa = 0, as dfsph did before. Why not here: a surge-tip particle held at zero feels no
pressure from a wall it runs into; held, the dam break left 0, 2 and 3 particles past the far
wall's first layer in three runs differing in the last bits, unheld 0, 0 and 0, and Lobovsky's
first impact came 3.9 % late instead of 5.2 % (P2 6.5 % off instead of 11.9 %, P3 28 % instead
of 33 %); the still tank's floor noise rose from 0.05-0.17 % to 0.32 % (within the 0.5 %).
Under iisph, unheld, a surface particle of the still tank reached 0.68 m/s (held: 0.11-0.16).
The density solve starts from the last step's kappa (non-negative), at t = 0 from the
hydrostatic column of the blocks that start hydrostatic, scaled by s = max(x0.b / x0.A x0, 0),
the multiple of x0 with the least error in A's energy norm, free (A x0 is the first residual's
product; with the projected solve s averages 0.99-1.0, with CG's solutions it averaged 0.07 on
the dam break, where it took the iterations from 19.8 a step to 11.3; with the wall unknowns the
warm start is taken whole: scaled, the still tank's noise went from 0.76 to 1.42 %). The
divergence solve starts from 0.

One step (SPlisHSPlasH's order, one neighbour search a step): sort, densities and alpha at
x^n; the divergence solve on v^n; the explicit forces a^n (gravity, Monaghan's artificial
viscosity with the case's alpha and c0 as its dissipation scale, the laminar term of Morris et
al. 1997 with nu); dt from the flow speed; v* = v^n + dt a^n; the density solve on v*;
x^{n+1} = x^n + dt v^{n+1} (symplectic Euler). The pressure reported is
p_i = rho0 rho^_i^2 (kappa_i + kappa_v_i), both solves' stiffnesses (checkpointed as particle
fields, so a resumed run is the same run); a wall particle's is rho0 (kappa_b + kappa_v_b). Wall
particles do not move by the flow; moving walls follow their motion. The wall pressure gauges
read the load: the force of eq. (1)'s wall terms on the wall particles.

Time step: dt = min(2 cfl dp / max|v|, cfl sqrt(h / max|a|), 0.125 h^2 / nu_eff) with
nu_eff = max(nu, alpha c0 h / (2 (d + 2))) (the artificial viscosity's kinematic viscosity). The
velocity limit is Bender & Koschier's (2017, section 4: dt <= 0.4 d / max|v|, d the particle's
diameter, dp) at the default cfl = 0.2; it was cfl h / max|v| (0.3 dp / max|v| at h = 1.5 dp),
which took 1.33 x its steps. The force limit stays at cfl sqrt(h / |a|), and still water
is unstable at steps above 1.05-1.3 h / sqrt(g H), H its depth: the pressure level itself is a
stiffness of the particles' arrangement (the pair term (kappa_i + kappa_j) grad W_ij does not
vanish on a displaced lattice, and the solve, which fixes the density, does not see it), whose
waves run at about sqrt(kappa) = sqrt(p / rho0). Measured (2D tanks 1 m wide, 3 s): H = 1 m at
dp = 1/41 m quiet at 0.0122 s (the default, 1.04 h / sqrt(g H)), its fastest particle at 1.5 % of
sqrt(g H) at 1.15 and 4 % at 1.31, churning at 1.5; H = 0.25 m quiet to 1.29, churning at 1.45;
H = 3 m at dp = 0.05 m noisy at 1.09, quiet at 0.98; with either density solver, each wall
treatment, without the artificial viscosity and with the tolerances 100 x tighter, starting in
the bottom corners with a velocity that changes sign and grows 2-5 x a step. So still water
deeper than about 30 h churns at the default cfl (a 3 m tank at dp = 1/41 m: 6 m/s after 0.15
s); `lisse check` notes it with the cfl that holds it, sqrt(h / H) (preflight, DEEP_WATER). A
limit dt <= C h / sqrt(g H) in the step was tried and not kept: at C = 0.9 and 1.0 it shortened
the built-in still tank's steps by 4-14 % and its floor noise rose from 0.035 % to 0.8-1.9 %
(that tank's quiet is sensitive to its step), and taken from the solve's largest kappa instead
of g H it shortened the dam break's steps at impacts and left a particle past a wall.

Units: SI (x [m], v [m/s], V [m^d], alpha [m^2], kappa [m^2/s^2], p [Pa]).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
from numba import njit, prange

from ..errors import CaseError
from ..kernels import Kernel, get_kernel
from ..kernels.dispatch import shape_dfq, shape_f
from ..neighbours.traversal import cell_rows, end_vector
from ..row_ranges import ROWS
from .base import Scheme, register_scheme
from .accelerated_projection import AcceleratedProjection
from .projected_jacobi import ProjectedJacobi
from .solver_rows import SolverRows, dot
from .wcsph import _vec3

_FASTMATH = {"contract", "arcp", "nsz", "afn"}  # no 'reassoc': sums in a fixed order, the same bits run to run
BULK_FRACTION = 0.6  # a free-surface particle has fewer neighbours than this x a bulk particle's
SURFACE_DENSITY = 0.9  # particles below it are the free surface (kappa = 0)
FULL_DENSITY = 0.995  # with GAP: a particle whose support is complete (the solves correct it both ways)
GAP = 0.05  # h |sum_j V_j grad W_ij| above which a particle's support is cut by a free surface
# iterations of a run's step, for `lisse check` (run_cost): the built-in cases' means, the dam
# break (dp = 0.0175 m, 1.5 s) 6.6-6.9 density and 1 divergence iterations, the still tank 18.5
TYPICAL_ITERATIONS = 10
# the density solve's solvers by name (the case's density_solver): one problem, one solution (kappa >= 0)
DENSITY_SOLVERS = {c.name: c for c in (AcceleratedProjection, ProjectedJacobi)}
# still water is unstable at steps above 1.05-1.3 h / sqrt(g H) (docs/results.md, "The density
# solve with momentum"); `lisse check` notes a case whose step at rest is above this x h / sqrt(g H)
DEEP_WATER = 1.1
WALL_COUPLING = 0.1  # a wall particle is an unknown where its fluid neighbours' sum |V_j grad W|^2 reaches this x a bulk one's


@njit(inline="always")
def _factor_begin(i, data):
    (x, kind, walls, vol, vol_s, cells, ktag, fac_w, fac_g, inv_h, r2max, rho_hat, alpha, n_nb, gap, mirror, b0, room,
     sj, sw) = data
    # sums: rho^ / fac_w, V_j grad W_ij over fluid (g) and wall (w) neighbours, sum of |V_j grad W_ij|^2
    # over fluid ones, the neighbour count, where row i's scratch starts; wall particles only where
    # they are unknowns (walls)
    return (kind[i] == 0 or walls, cells[i], x[i, 0], x[i, 1], x[i, 2],
            (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, np.int64(i - b0) * room))


@njit(inline="always")
def _factor_pair(i, j, r0, r1, r2, rr, data, acc):
    (x, kind, walls, vol, vol_s, cells, ktag, fac_w, fac_g, inv_h, r2max, rho_hat, alpha, n_nb, gap, mirror, b0, room,
     sj, sw) = data
    kcode = len(ktag) - 1
    s, g0, g1, g2, w0, w1, w2, s2, nn, base = acc
    q = rr**0.5 * inv_h
    s += vol[j] * shape_f(kcode, q)
    if rr < 1e-24 * r2max:  # the particle itself (or one at its position)
        return s, g0, g1, g2, w0, w1, w2, s2, nn, base
    dfq = shape_dfq(kcode, q)
    f = vol[j] * fac_g * dfq  # V_j (dW/dr) / r
    if nn < room:  # the row's neighbour and its weight with the solve's volume (solver_rows.py)
        sj[base + nn] = j
        sw[base + nn] = vol_s[j] * fac_g * dfq
    if kind[j] == 0:
        return s, g0 + f * r0, g1 + f * r1, g2 + f * r2, w0, w1, w2, s2 + f * f * rr, nn + 1, base
    return s, g0, g1, g2, w0 + f * r0, w1 + f * r1, w2 + f * r2, s2, nn + 1, base


@njit(inline="always")
def _factor_end(i, data, acc):
    (x, kind, walls, vol, vol_s, cells, ktag, fac_w, fac_g, inv_h, r2max, rho_hat, alpha, n_nb, gap, mirror, b0, room,
     sj, sw) = data
    s, g0, g1, g2, w0, w1, w2, s2, nn, base = acc
    rho_hat[i] = s * fac_w
    # i's own stiffness moves i by -dt k_i (g + w) (eq. 1) and its fluid neighbours by
    # dt k_i V_i grad W_ij: the change of its compression is -dt^2 k_i / alpha
    cut = (g0 + w0) ** 2 + (g1 + w1) ** 2 + (g2 + w2) ** 2  # |sum_j V_j grad W_ij|^2: 0 in a full support
    # (with mirrored walls the solve's operators count each wall neighbour `mirror` times)
    own = (g0 + mirror * w0) ** 2 + (g1 + mirror * w1) ** 2 + (g2 + mirror * w2) ** 2
    # a wall particle does not move: its own stiffness moves only its fluid neighbours
    den = own + s2 if kind[i] == 0 else s2
    alpha[i] = 1.0 / den if den * r2max > 1e-9 else 0.0
    n_nb[i] = nn
    gap[i] = cut**0.5 / inv_h


_factor_rows = cell_rows(_factor_begin, _factor_pair, _factor_end, fastmath=_FASTMATH)


@njit(cache=True, parallel=True)
def density_factor(b0, b1, x, kind, walls, vol, vol_s, cells, start, nx, ny, dtag, reach, ktag, fac_w, fac_g, inv_h,
                   r2max, rho_hat, alpha, n_nb, gap, mirror, room, sj, sw):
    """For every fluid particle i in b0 .. b1 - 1 (and every wall particle where `walls`):
    rho^ = sum_j V_j W_ij (self included), the DFSPH factor alpha [m^2], its number of
    neighbours n_nb (self excluded), and its neighbour row into the scratch rows (row i at
    (i - b0) room, its first min(n_nb, room) neighbours j and weights V'_j (dW/dr) / r with the
    solve's volumes vol_s: solver_rows.py); the other wall particles keep what they held."""
    for chunk in prange((b1 - b0 + ROWS - 1) // ROWS):
        lo = b0 + np.int64(chunk) * ROWS
        _factor_rows(lo, min(lo + ROWS, b1), x, start, nx, ny, dtag, reach, r2max,
                     (x, kind, walls, vol, vol_s, cells, ktag, fac_w, fac_g, inv_h, r2max, rho_hat, alpha, n_nb, gap,
                      mirror, b0, room, sj, sw))


@njit(cache=True, parallel=True, fastmath=_FASTMATH)
def explicit_forces(x, v, kind, rho_hat, offs, nbrs, w, wall_share, dtag, h, avc, beta, nu, eta2_lap, gx, gy, gz,
                    hx, hy, hz, acc):
    """The non-pressure acceleration of every fluid particle [m/s^2] over its neighbour rows
    (solver_rows.py: w_ij = V'_j (dW/dr) / r with the solve's volumes, a wall neighbour's times
    wall_share = V_b / V'_b so that a mirrored wall counts once here): gravity (gx, gy, gz),
    Monaghan's artificial viscosity and the laminar term of Morris et al. (1997), walls with their
    own velocity, and the mirrored walls' hydrostatic offset -V_b h.(x_b - x_i) grad W_ib with
    (hx, hy, hz) = g (0 where the walls are not mirrored); 0 for walls. Returns (max |a|^2,
    max mu) over the fluid."""
    dim = len(dtag)
    eta2 = 0.01 * h * h
    a2_all = 0.0
    mu_all = 0.0
    for i in prange(x.shape[0]):
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        mumax = 0.0
        if kind[i] == 0:
            ri = rho_hat[i]
            a0, a1, a2 = gx, gy, gz
            for p in range(offs[i], offs[i + 1]):
                j = nbrs[p]
                wp = w[p] if kind[j] == 0 else w[p] * wall_share
                r0 = x[i, 0] - x[j, 0]
                r1 = x[i, 1] - x[j, 1] if dim >= 2 else 0.0
                r2 = x[i, 2] - x[j, 2] if dim >= 3 else 0.0
                u0 = v[i, 0] - v[j, 0]
                u1 = v[i, 1] - v[j, 1]
                u2 = v[i, 2] - v[j, 2]
                rr = r0 * r0 + r1 * r1 + r2 * r2
                vr = u0 * r0 + u1 * r1 + u2 * r2
                rj = rho_hat[j] if kind[j] == 0 else 1.0
                if kind[j] != 0:  # the mirrored wall's hydrostatic offset: -V_b h.(x_b - x_i) grad W_ib
                    off = -(hx * r0 + hy * r1 + hz * r2) * wp  # h.(x_b - x_i) = -h.r
                    a0 -= off * r0
                    a1 -= off * r1
                    a2 -= off * r2
                mu = h * min(vr, 0.0) / (rr + eta2)
                mumax = max(mumax, -mu)
                # Monaghan's Pi_ij = (-alpha c0 mu + beta mu^2) / rho_ij; m_j / rho_ij = 2 V_j / (rho^_i + rho^_j)
                s = -(2.0 / (ri + rj)) * (-avc * mu + beta * mu * mu) * wp
                a0 += s * r0
                a1 += s * r1
                a2 += s * r2
                if nu > 0.0:  # Morris et al. (1997): m_j nu (rho_i + rho_j) / (rho_i rho_j) F_ij v_ij
                    lv = nu * (ri + rj) / (ri * rj) * wp * rr / (rr + eta2_lap)
                    a0 += lv * u0
                    a1 += lv * u1
                    a2 += lv * u2
            if dim < 2:
                a1 = 0.0
            if dim < 3:
                a2 = 0.0
        acc[i, 0] = a0
        acc[i, 1] = a1
        acc[i, 2] = a2
        a2_all = max(a2_all, a0 * a0 + a1 * a1 + a2 * a2)
        mu_all = max(mu_all, mumax)
    return a2_all, mu_all


@njit(cache=True, parallel=True)
def _add_fluid(y, z, kind, dt):
    """y += dt z on the fluid's rows (velocities by accelerations, positions by velocities)."""
    for i in prange(y.shape[0]):
        if kind[i] == 0:
            for d in range(3):
                y[i, d] += dt * z[i, d]


@njit(cache=True, parallel=True)
def _cg_step(a, p, q, acc, m, x, a_total, r, z):
    """One conjugate-gradient update in one pass, each element as NumPy's separate operations
    would give it: x += a p, a_total += a acc, r -= a q, z = m r."""
    for i in prange(x.shape[0]):
        x[i] += a * p[i]
        for d in range(3):
            a_total[i, d] += a * acc[i, d]
        r[i] -= a * q[i]
        z[i] = m[i] * r[i]


@njit(cache=True, parallel=True)
def _cg_direction(beta, z, p):
    """p = beta p + z, as NumPy's p *= beta; p += z gives it."""
    for i in prange(p.shape[0]):
        p[i] = p[i] * beta + z[i]


@njit(cache=True)
def _fluid_speed(v, kind):
    s = 0.0
    for i in range(v.shape[0]):
        if kind[i] == 0:
            s = max(s, v[i, 0] ** 2 + v[i, 1] ** 2 + v[i, 2] ** 2)
    return s**0.5


@njit(inline="always")
def _wall_begin(s, data):
    sel, x, kind, vol, vol_h, gvec, mass, kappa, kappa_v, cells, ktag, fac_g, inv_h, out = data
    b = sel[s]
    return True, cells[b], x[b, 0], x[b, 1], x[b, 2], (0.0, 0.0, 0.0)


@njit(inline="always")
def _wall_pair(s, i, r0, r1, r2, rr, data, f_):
    """Fluid particle i near wall particle b = sel[s] (r = x_b - x_i): i gets m_i * (-(V'_b (k_i
    + k_b) + V_b g.(x_b - x_i)) grad W_ib) (V' the solve's volume, the second term the mirrored
    wall's hydrostatic offset, gvec = g or 0: DFSPH._offset_gravity), the wall the opposite."""
    sel, x, kind, vol, vol_h, gvec, mass, kappa, kappa_v, cells, ktag, fac_g, inv_h, out = data
    if kind[i] != 0:
        return f_
    b = sel[s]
    off = gvec[0] * r0 + gvec[1] * r1 + gvec[2] * r2  # g . (x_b - x_i)
    f = mass[i] * (vol[b] * (kappa[i] + kappa_v[i] + kappa[b] + kappa_v[b]) + vol_h[b] * off) * fac_g \
        * shape_dfq(len(ktag) - 1, rr**0.5 * inv_h)
    return f_[0] - f * r0, f_[1] - f * r1, f_[2] - f * r2


_wall_force_rows = cell_rows(_wall_begin, _wall_pair, end_vector, fastmath=_FASTMATH)


@njit(cache=True, parallel=True)
def _wall_forces(sel, x, kind, vol, vol_h, gvec, mass, kappa, kappa_v, cells, start, nx, ny, dtag, reach, ktag, fac_g,
                 inv_h, r2max, out):
    n = sel.shape[0]
    for chunk in prange((n + ROWS - 1) // ROWS):
        lo = np.int64(chunk) * ROWS
        _wall_force_rows(lo, min(lo + ROWS, n), x, start, nx, ny, dtag, reach, r2max,
                         (sel, x, kind, vol, vol_h, gvec, mass, kappa, kappa_v, cells, ktag, fac_g, inv_h, out))


def lattice_sum(kernel, h: float, dp: float, dim: int) -> float:
    """dp^d sum_j W(x_i - x_j) over a lattice of spacing dp, self included: the summed density of
    a particle in the bulk of the starting lattice, over rho0 (1.0052 for the Wendland C2 kernel
    at h = 1.5 dp in 2D). The volumes are divided by it, so the starting lattice is at rest
    density: taken as 1, still water is 0.5 % compressed everywhere, which walls do not let the
    density solver undo (it diverged)."""
    from ..geometry import bulk_distances2

    return float(dp**dim * np.sum(kernel.w(np.sqrt(bulk_distances2(kernel.radius(h), dp, dim)), h, dim)))


def lattice_gradient_sum(kernel, h: float, dp: float, dim: int) -> float:
    """sum_j |V grad W(x_i - x_j)|^2 [1/m^2] over a lattice of spacing dp around a bulk particle,
    V = dp^d / lattice_sum: the factor 1 / alpha of a bulk particle (eq. 9's second term)."""
    from ..geometry import bulk_distances2

    r = np.sqrt(bulk_distances2(kernel.radius(h), dp, dim))
    r = r[r > 0]
    vol = dp**dim / lattice_sum(kernel, h, dp, dim)
    return float(np.sum((vol * kernel.dwdr(r, h, dim)) ** 2))


@dataclass
class SolveStats:
    """Iterations and errors of one solver over a run: the summary's numbers."""

    steps: int = 0
    iterations: int = 0
    most: int = 0
    unconverged: int = 0  # steps that reached max_iterations above the tolerance
    last_error: float = 0.0
    worst_error: float = 0.0  # the largest mean error a solve ended with
    warm_total: float = 0.0  # the sum of the warm starts' scales (a solve that scales its warm start)

    def add(self, iterations: int, error: float, converged: bool) -> None:
        self.steps += 1
        self.iterations += iterations
        self.most = max(self.most, iterations)
        self.unconverged += not converged
        self.last_error = error
        self.worst_error = max(self.worst_error, error)

    def numbers(self, prefix: str) -> dict:
        return {f"{prefix}_iterations_mean": self.iterations / self.steps if self.steps else 0.0,
                f"{prefix}_iterations_max": self.most, f"{prefix}_unconverged_steps": self.unconverged,
                f"{prefix}_error_max": self.worst_error}


@register_scheme
@dataclass
class DFSPH(Scheme):
    """The divergence-free incompressible scheme: its solvers and its own step.

    kernel, h [m], rho0 [kg/m^3], dim, gravity (3-vector, m/s^2), dp [m], alpha, beta, c0 [m/s] (the
    artificial viscosity's scale), nu [m^2/s] (laminar viscosity, 0: none), cfl, density_error
    and divergence_error (the solvers' tolerances, fractions), min_iterations, max_iterations.
    """

    kernel: Kernel
    h: float
    rho0: float
    dim: int
    gravity: np.ndarray
    dp: float  # the particle spacing [m]: the velocity limit's particle diameter
    alpha_av: float = 0.02
    beta: float = 0.0
    c0: float = 0.0
    nu: float = 0.0
    cfl: float = 0.2
    density_error: float = 1e-4
    divergence_error: float = 1e-3
    min_iterations: int = 2
    max_iterations: int = 1000
    wall_unknowns: bool = False  # the wall particles beside the water as unknowns (module docstring); else Akinci's walls
    wall_mirror: bool = True  # Akinci's walls with the fluid's stiffness mirrored onto them (module docstring)
    density_stats: SolveStats = field(default_factory=SolveStats)
    divergence_stats: SolveStats = field(default_factory=SolveStats)
    solver: ProjectedJacobi | AcceleratedProjection = field(default_factory=ProjectedJacobi)  # the density solve's

    name = "dfsph"
    divergence_solve = True  # the velocities made divergence-free before the explicit forces (iisph: not)
    surface_held = False  # every fluid particle an unknown (iisph holds the free surface's at kappa = 0)
    options = ("alpha", "beta", "viscosity", "nu", "coef_sound", "c0", "density_error", "divergence_error",
               "min_iterations", "max_iterations", "density_solver")
    wall_treatments = ("dynamic",)
    reads = ("v", "rho", "mass", "kind")

    def __post_init__(self):
        self.gravity = np.asarray(self.gravity, dtype=float)
        self._ktag = self.kernel.tag(self.dim)
        self._dtag = (0,) * self.dim
        sig = self.kernel.sigma_d(self.dim)
        self._fac_w = sig / self.h**self.dim
        self._fac_g = sig / self.h ** (self.dim + 2)
        self._n = -1
        self._volumes_at = None  # the particle count the wall volumes were last computed for (None: not yet)
        self._dt = None  # the last step's dt [s] (the divergence solve's)
        self.rows = SolverRows()
        self.min_neighbours = 0
        self.lattice_sum = 1.0
        self.bulk_coupling = 0.0

    # -- the case ---------------------------------------------------------------------------
    @classmethod
    def from_case(cls, case, treatments) -> "DFSPH":
        return cls(kernel=get_kernel(case.kernel), h=case.h, rho0=case.rho0, dim=case.dim, dp=case.dp,
                   gravity=_vec3(case.gravity, case.dim), alpha_av=case.alpha, beta=case.beta, c0=case.sound_speed,
                   nu=case.nu if case.viscosity == "laminar" else 0.0, cfl=case.cfl, density_error=case.density_error,
                   divergence_error=case.divergence_error, min_iterations=case.min_iterations,
                   max_iterations=case.max_iterations, solver=DENSITY_SOLVERS[case.density_solver]())

    @classmethod
    def validate(cls, case) -> None:
        def bad(name, value, allowed):
            raise CaseError(f"{name}: got {value!r}; allowed: {allowed}")

        for name, lo, hi in (("density_error", 0.0, 0.1), ("divergence_error", 0.0, 1.0)):
            v = getattr(case, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not lo < v < hi:
                bad(name, v, f"a number in ({lo:g}, {hi:g}) (a fraction of rho0)")
        if not isinstance(case.density_solver, str) or case.density_solver not in DENSITY_SOLVERS:
            bad("density_solver", case.density_solver, ", ".join(map(repr, DENSITY_SOLVERS)))
        lo_it, hi_it = case.min_iterations, case.max_iterations
        if isinstance(lo_it, bool) or not isinstance(lo_it, int) or lo_it < 0:
            bad("min_iterations", lo_it, "an integer >= 0")
        if isinstance(hi_it, bool) or not isinstance(hi_it, int) or hi_it < max(1, lo_it):
            bad("max_iterations", hi_it, f"an integer >= max(1, min_iterations = {lo_it})")
        if case.integrator != "leapfrog":
            bad("integrator", case.integrator, f"leapfrog (the default) with scheme = {cls.name!r}: the scheme takes "
                "its own step (symplectic Euler around its pressure solves); leave integrator unset")
        if case.periodic:
            bad("periodic", list(case.periodic), f"no periodic axes with scheme = {cls.name!r} (not built yet)")
        if case.diffusivity > 0:
            bad("diffusivity", case.diffusivity, f"0 with scheme = {cls.name!r} (heat conduction is not built into it yet)")
        if case.c0 is None and case.g_norm == 0 and case.alpha > 0:
            bad("c0", None, "a speed with alpha > 0 and no gravity (the artificial viscosity's scale), or alpha = 0")
        if case.bodies:
            bad("bodies", f"{len(case.bodies)} [[body]] tables", f"none with scheme = {cls.name!r} (the bodies are not "
                "coupled to its solves yet: use scheme = 'wcsph')")
        if case.phases:
            bad("phases", [q.name for q in case.phases], f"no [[phase]] tables with scheme = {cls.name!r} (one fluid; "
                "several phases need scheme = 'multiphase')")
        for k, b in enumerate(case.fluids):
            if b.density is not None and b.density != case.rho0:
                bad(f"fluids[{k}].density", b.density, f"rho0 ({case.rho0}) with scheme = {cls.name!r} (one phase)")
            if b.pressure is not None:
                bad(f"fluids[{k}].pressure", b.pressure, f"unset with scheme = {cls.name!r} (pressure is the solver's)")

    @staticmethod
    def sound_speed(case):
        return None

    @staticmethod
    def initial_density(p, rho_block: float) -> np.ndarray:
        """Incompressible: every block starts at its rest density, whatever its pressure."""
        return np.full(np.shape(p), float(rho_block))

    def init_fields(self, ps, pressure) -> None:
        for name in ("kappa", "kappa_v"):  # the solves' stiffness sums: their warm starts (checkpointed)
            if name not in ps.fields:
                ps.add_field(name, np.zeros(ps.n))

    def hydrostatic_start(self, system) -> None:
        """The density solve's warm start at t = 0: kappa = |g| (top - z) in the blocks that start
        hydrostatic (kappa = p / rho0 at rest density), so still water starts in balance instead
        of building its pressure over its first second (its floor pressure then swung by 13 %)."""
        ps, case = system.particles, system.case
        fluid = ps.kind == 0
        up = self.dim - 1
        for b in case.fluids:
            if b.hydrostatic:
                inside = fluid & b.shape.contains(ps.x[:, : self.dim])
                ps.kappa[inside] = case.g_norm * np.maximum(b.shape.hi[up] - ps.x[inside, up], 0.0)

    @staticmethod
    def density_bounds(rho0: float) -> tuple[float, float]:
        """Summed densities: a lone splash particle has about 0.25 rho0 (its own kernel's
        weight); an incompressible fluid is never compressed by more than a few %."""
        return 0.05 * rho0, 1.5 * rho0

    @property
    def _mirror(self) -> float:
        """How many times a wall neighbour counts in the solve's operators: 2 with mirrored
        walls (k_b = k_i in the pair term), 1 with Akinci's term or the wall unknowns."""
        return 2.0 if self.wall_mirror and not self.wall_unknowns else 1.0

    @property
    def _offset_gravity(self) -> np.ndarray:
        """The gravity of the mirrored walls' hydrostatic offset [m/s^2]: g, or 0 unmirrored."""
        return self.gravity if self._mirror != 1.0 else np.zeros(3)

    def _volumes(self, ps, vol, vol_solve) -> None:
        """The particles' volumes V = m / (rho0 S) and the solve's V' (a wall's times
        `_mirror`) [m^d], into the two arrays."""
        np.multiply(ps.mass, 1.0 / (self.rho0 * self.lattice_sum), out=vol)
        np.copyto(vol_solve, vol)
        vol_solve[ps.kind != 0] *= self._mirror

    @property
    def radius(self) -> float:
        return self.kernel.radius(self.h)

    @property
    def evaluations_per_step(self) -> int:
        return 1

    def setup(self, system, integrator) -> None:
        self.integrator = None  # the scheme takes its own step
        self.set_up = True
        self.min_neighbours = int(BULK_FRACTION * system.bulk_neighbours)
        self.lattice_sum = lattice_sum(self.kernel, self.h, system.dp, self.dim)
        self.bulk_coupling = lattice_gradient_sum(self.kernel, self.h, system.dp, self.dim)
        self.init_fields(system.particles, None)
        if system.particles.n and not np.any(system.particles.kappa):
            self.hydrostatic_start(system)

    # -- buffers ----------------------------------------------------------------------------
    def _buffers(self, n: int) -> None:
        if n != self._n:
            self.vol = np.zeros(n)
            self.rho_hat = np.ones(n)
            self.alpha = np.zeros(n)
            self.n_nb = np.zeros(n, dtype=np.int32)
            self.gap = np.zeros(n)
            self.vol_solve = np.zeros(n)
            self.d = np.zeros(n)
            self.q = np.zeros(n)
            self.acc_p = np.zeros((n, 3))
            self.acc = np.zeros((n, 3))
            self.p = np.zeros(n)
            self._n = n

    def _prepare(self, system) -> None:
        """Sort, and the volumes, densities and factors at the current positions."""
        system.sort()
        ps = system.particles
        self._buffers(ps.n)
        cells, start, nx, ny, dim, reach = system.cell_list.args
        h = self.h
        r2 = self.radius**2
        self._volumes(ps, self.vol, self.vol_solve)
        self._volumes_at = ps.n
        fluid = ps.kind == 0
        listed = fluid | self.wall_unknowns  # the rows the pass sums and lists

        def fill(b0, b1, room, sj, sw):  # the densities, factors and neighbour rows in one search
            density_factor(b0, b1, ps.x, ps.kind, self.wall_unknowns, self.vol, self.vol_solve, cells, start, nx, ny,
                           self._dtag, reach, self._ktag, self._fac_w, self._fac_g, 1.0 / h, r2, self.rho_hat,
                           self.alpha, self.n_nb, self.gap, self._mirror, room, sj, sw)

        # every iteration of this step's solves reads the neighbours listed here, weighted by the solve's volumes
        self.rows.build(fill, listed, self.n_nb)
        ps.rho[fluid] = self.rho0 * self.rho_hat[fluid]
        self._n_fluid = max(int(fluid.sum()), 1)
        # the unknowns: fluid particles, and wall particles with fluid in reach (alpha > 0); where
        # the scheme holds the free surface at zero pressure, not the particles whose support is
        # short of its rest density or of neighbours
        coupled = self.wall_unknowns & ((self.alpha > 0) & (self.alpha * (WALL_COUPLING * self.bulk_coupling) <= 1.0)
                   & (self.rho_hat >= FULL_DENSITY))
        self.free = fluid | coupled
        if self.surface_held:  # the free surface's particles held at zero pressure (module docstring)
            self.free &= (self.rho_hat >= SURFACE_DENSITY) & (self.n_nb >= self.min_neighbours)
        self.full = (self.gap <= GAP) & (self.rho_hat >= FULL_DENSITY)  # a complete support: no free surface in it

    def _product(self, ps, k, out, scale: float) -> np.ndarray:
        """One iteration's work: a^p(k) into acc_p, then scale D(a^p(k)) over the rows in `free`
        into out (0 elsewhere); with scale = -dt^2, A k."""
        self.rows.pressure_acceleration(ps.x, ps.kind, k, self._dtag, self.acc_p)
        return self.rows.density_rate(ps.x, self.acc_p, self.free, self._dtag, out, scale)

    def _solve(self, system, dt: float, divergence: bool) -> tuple[int, float, bool]:
        """One solve for the stiffnesses kappa of eq. (1) (fluid, and the unknown walls) that
        remove the predicted compression b of the current velocities: A kappa = b with A kappa =
        -dt^2 D(a^p(kappa)) (symmetric: the pressure force is the adjoint of the density's rate),
        b = rho^ + dt D(v) - 1 (density solver; one-sided where the support is cut) or dt D(v)
        (divergence solver), the rows outside `free` held at kappa = 0. The density solve by
        projected relaxed Jacobi (projected_jacobi.py), started from the last step's kappa,
        scaled (warm start); the divergence solve by conjugate gradients from 0; both by
        conjugate residuals with the wall unknowns; preconditioned by the diagonal dt^2 / alpha.
        One product with A an iteration. Then v += dt a^p(kappa). Returns (iterations, mean
        |residual| reached, converged): the residual is the compression left, a fraction of rho0."""
        ps = system.particles
        kappa = ps.kappa_v if divergence else ps.kappa
        tol = self.divergence_error if divergence else self.density_error
        least = 1 if divergence else self.min_iterations
        rows, dtag = self.rows, self._dtag
        free = self.free
        d = rows.density_rate(ps.x, ps.v, free, dtag, self.d)
        if divergence:  # the rate of compression, both ways: the velocities become divergence-free
            b = dt * d
        else:  # the compression: both ways where the support is complete, else only compression
            b = self.rho_hat + dt * d - 1.0
            np.maximum(b, 0.0, out=b, where=~self.full | (ps.kind != 0))  # walls push, never pull
        b[~free] = 0.0
        acc = self.acc_p

        def apply(k, out):  # A k, and a^p(k) into acc
            return self._product(ps, k, out, -dt * dt)

        x = kappa
        if divergence:  # the divergence solve starts from 0 (warm-started it did no better)
            x[:] = 0.0
        else:  # the density solve from the last step's kappa, without tension: see the module's docstring
            np.maximum(x, 0.0, out=x)
        x[~free] = 0.0
        if divergence:  # A 0 = 0: no product needed
            ax = self.q
            ax[:] = 0.0
            acc[:] = 0.0
        else:
            ax = apply(x, self.q)
        if not divergence and not self.wall_unknowns:  # the best multiple of the warm start (module docstring)
            den = dot(x, ax)
            s = max(dot(x, b) / den, 0.0) if den > 0.0 else 0.0
            x *= s
            ax *= s
            acc *= s
            self.density_stats.warm_total += s
        r = b - ax
        a_total = acc.copy()  # a^p(x), kept up to date with x
        m = self.alpha * (1.0 / (dt * dt))
        n = self._n_fluid
        if self.wall_unknowns:  # conjugate residuals (projected Jacobi read the floor 0.6 % low)
            it, err = self._residuals(apply, x, r, m, a_total, acc, tol, least, n)
        elif not divergence:  # projected gradients with momentum, or relaxed Jacobi (DENSITY_SOLVERS)
            it, err = self.solver.iterate(apply, x, b, r, m, a_total, acc, tol, least, self.max_iterations, n)
        else:  # conjugate gradients (with Akinci's walls: the residuals let a particle through a wall)
            it, err = self._gradients(apply, x, r, m, a_total, acc, tol, least, n)
        _add_fluid(ps.v, a_total, ps.kind, dt)
        return it, err, err <= tol

    def _residuals(self, apply, x, r, m, a_total, acc, tol, least, n):
        """Preconditioned conjugate residuals on x (in place), r = b - A x, m the preconditioner's
        diagonal; a_total += a^p of each update. Returns (iterations, mean |r| / n)."""
        err = float(np.abs(r).sum()) / n
        it = 0
        z = m * r
        az = apply(z, np.empty_like(r))
        acc_p = acc.copy()  # a^p(p)
        p = z.copy()
        ap = az.copy()
        zaz = dot(z, az)
        while (err > tol or it < least) and it < self.max_iterations and zaz > 0.0:
            map_ = m * ap
            den = dot(ap, map_)
            if not den > 0.0:
                break
            a = zaz / den
            x += a * p
            a_total += a * acc_p
            r -= a * ap
            z -= a * map_
            err = float(np.abs(r).sum()) / n
            it += 1
            if (err <= tol and it >= least) or it >= self.max_iterations:
                break
            az = apply(z, az)
            zaz_new = dot(z, az)
            beta = zaz_new / zaz
            zaz = zaz_new
            p *= beta
            p += z
            ap *= beta
            ap += az
            acc_p *= beta
            acc_p += acc
        return it, err

    def _gradients(self, apply, x, r, m, a_total, acc, tol, least, n):
        """Preconditioned conjugate gradients, the same contract as _residuals."""
        err = float(np.abs(r).sum()) / n
        it = 0
        z = m * r
        p = z.copy()
        rz = dot(r, z)
        q = np.empty_like(r)
        while (err > tol or it < least) and it < self.max_iterations and rz > 0.0:
            q = apply(p, q)
            pq = dot(p, q)
            if not pq > 0.0:
                break
            a = rz / pq
            _cg_step(a, p, q, acc, m, x, a_total, r, z)
            err = float(np.abs(r).sum()) / n
            rz_new = dot(r, z)
            _cg_direction(rz_new / rz, z, p)
            rz = rz_new
            it += 1
        return it, err

    # -- the step ---------------------------------------------------------------------------
    def step(self, system, t: float, dt_max: float) -> float:
        ps = system.particles
        self._prepare(system)
        h = self.h
        if self.divergence_solve:
            if self._dt is None:  # the first step: the divergence solve takes the step the speeds and gravity allow
                self._dt = self._limit(_fluid_speed(ps.v, ps.kind), float(np.linalg.norm(self.gravity)) ** 2, 0.0,
                                       dt_max)
            self.divergence_stats.add(*self._solve(system, self._dt, True))
        r = self.rows
        a2, mu = explicit_forces(ps.x, ps.v, ps.kind, self.rho_hat, r.offs, r.nbrs, r.w, 1.0 / self._mirror,
                                 self._dtag, h, self.alpha_av * self.c0, self.beta, self.nu, 1e-6 * h * h,
                                 *self.gravity, *self._offset_gravity, self.acc)
        dt = self._limit(_fluid_speed(ps.v, ps.kind), a2, mu, dt_max)
        _add_fluid(ps.v, self.acc, ps.kind, dt)
        self.density_stats.add(*self._solve(system, dt, False))
        _add_fluid(ps.x, ps.v, ps.kind, dt)
        system.constrain(t + dt)
        self._dt = dt
        return dt

    def _limit(self, v_max: float, a2: float, mu: float, dt_max: float) -> float:
        """dt = min(2 cfl dp / v_max, cfl sqrt(h / |a|_max), 0.125 h^2 / nu_eff, dt_max)."""
        h, cfl = self.h, self.cfl
        dt = dt_max
        if v_max > 0:  # Bender & Koschier's 0.4 d / v_max at cfl = 0.2 (module docstring)
            dt = min(dt, 2.0 * cfl * self.dp / v_max)
        if a2 > 0:
            dt = min(dt, cfl * math.sqrt(h / math.sqrt(a2)))
        nu = max(self.nu, self.alpha_av * self.c0 * h / (2 * (self.dim + 2)))
        if nu > 0:
            dt = min(dt, 0.125 * h * h / nu)
        return dt

    def state(self) -> dict:
        return {"dt": self._dt, "density": vars(self.density_stats).copy(),
                "divergence": vars(self.divergence_stats).copy(), "density_solver": self.solver.state()}

    def set_state(self, state: dict) -> None:
        self._dt = state.get("dt")
        self.density_stats = SolveStats(**state.get("density", {}))
        self.divergence_stats = SolveStats(**state.get("divergence", {}))
        self.solver.set_state(state.get("density_solver", state.get("jacobi", {})))  # (the key's earlier name)

    # -- output, probes, checks ---------------------------------------------------------------
    def update_pressure(self, ps) -> None:
        """p_i = rho0 rho^_i^2 (kappa_i + kappa_v_i) [Pa] for fluid particles, from the last step's
        solves (the stiffness sums of eq. 1); wall particles: 0."""
        self._buffers(ps.n)
        fluid = ps.kind == 0
        rh = np.where(fluid, ps.rho / self.rho0, 1.0)
        self.p[:] = self.rho0 * rh * rh * (ps.kappa + ps.kappa_v)

    def wall_forces(self, view, cl, selection, p, out) -> None:
        """The pressure force (n, 3) [N] of the fluid on the selected wall particles: the
        opposite of the wall term of eq. (1) on each fluid neighbour, with the last solves'
        stiffnesses and the solve's volumes, taken from the particles as they are now (a probe
        samples after a sort: arrays of the last step's order would not match)."""
        cells, start, nx, ny, dim, reach = cl.args
        ps = view
        if self._volumes_at != ps.n:  # no solve yet (t = 0, or just resumed): no pressure to read
            out[:] = np.nan
            return
        vol_h, vol = np.empty(ps.n), np.empty(ps.n)
        self._volumes(ps, vol_h, vol)
        _wall_forces(np.asarray(selection, dtype=np.int64), ps.x, ps.kind, vol, vol_h, self._offset_gravity, ps.mass,
                     ps.kappa,
                     ps.kappa_v, cells, start, nx, ny, self._dtag, reach, self._ktag, self._fac_g, 1.0 / self.h,
                     self.radius**2, out)

    def summary_numbers(self) -> dict:
        d = self.density_stats
        return {**d.numbers("density"), **(self.divergence_stats.numbers("divergence") if self.divergence_solve else {}),
                "density_warm_scale_mean": d.warm_total / d.steps if d.steps else 0.0,
                "density_error": self.density_error,
                **({"divergence_error": self.divergence_error} if self.divergence_solve else {}),
                **self.solver.numbers()}

    def progress_note(self) -> str:
        d, v = self.density_stats, self.divergence_stats
        note = f"iters {d.iterations / max(d.steps, 1):.1f}"
        return note + f"+{v.iterations / max(v.steps, 1):.1f}" if self.divergence_solve else note

    @property
    def _tolerances(self) -> str:
        s = f"density error <= {100 * self.density_error:g} %"
        return s + f", divergence error <= {100 * self.divergence_error:g} %" if self.divergence_solve else s

    def summary_line(self, case) -> str:
        return f"dfsph (experimental): incompressible, {self.solver.describe()}, {self._tolerances}"

    def work_done(self) -> int:
        return self.density_stats.iterations + self.divergence_stats.iterations

    def run_cost(self, system, us: float, work: int, steps: int) -> tuple[float, str]:
        """A step costs its fixed part (the search and rows, the forces, the kicks) and one
        product with A (two passes over the rows) an iteration. The first steps from rest solve
        far more than a run's later ones (the dam break: 587 iterations at the first step, a mean
        of 37 over the first 50, 6.6-6.9 over the 1.5 s): timed as they are they made `lisse check`
        estimate 3 x the run. Here the product is timed alone, the fixed part is what the timed
        steps left beside their iterations, and a run's step is taken to solve as many iterations
        as the timed ones, TYPICAL_ITERATIONS at most (coarse runs converge in fewer: the dam
        break at dp = 0.05 m in 5-7 from rest)."""
        rows, ps = self.rows, system.particles
        n = max(ps.n, 1)
        if rows.offs.shape[0] != ps.n + 1 or steps < 1:
            return us, ""
        k = max(3, min(50, int(2e7 / max(rows.pairs, 1))))
        t0 = time.perf_counter()
        for _ in range(k):
            self._product(ps, ps.kappa, self.q, 1.0)
        per_iteration = (time.perf_counter() - t0) / k / n * 1e6
        its = work / steps
        fixed = max(us - its * per_iteration, 0.0)
        typical = fixed + min(its, TYPICAL_ITERATIONS) * per_iteration
        return typical, (f"{self.name}: a step {fixed:.3g} us a particle and {per_iteration:.3g} an iteration; the "
                         f"timed steps from rest took {its:.1f} iterations each, a run's taken as at most "
                         f"{TYPICAL_ITERATIONS} (the built-in cases' means: 8 to 19)")

    def restored(self, ps) -> None:
        self._n = -1
        self._volumes_at = None

    def preflight(self, system, report) -> float:
        """The step the flow's expected speed allows: 2 cfl dp / sqrt(2 g H) (the dam-break front's
        speed), or the initial speed, within the force and viscous limits."""
        case = system.case
        ps = system.particles
        fluid = ps.kind == 0
        v_init = float(np.sqrt((ps.v[fluid] ** 2).sum(axis=1)).max(initial=0.0))
        v_col = math.sqrt(2 * case.g_norm * case.depth)
        v_exp = max(v_col, v_init, system.wall_speed)
        report.numbers.update(v_expected=v_exp)
        report.lines.append(f"{self.name}: time step from the flow speed, expected largest speed {v_exp:.3g} m/s "
                            f"(sqrt(2 g H) = {v_col:.3g}, initial {v_init:.3g}, walls {system.wall_speed:.3g}); "
                            f"tolerances: {self._tolerances}, {self.min_iterations}-{self.max_iterations} iterations")
        rest = self.cfl * math.sqrt(self.h / case.g_norm) if case.g_norm > 0 else 0.0  # the force limit in still water
        stable = DEEP_WATER * self.h / math.sqrt(case.g_norm * case.depth) if case.g_norm > 0 else math.inf
        if rest > stable:
            report.lines.append(f"note: water standing {case.depth:.3g} m deep ({case.depth / self.h:.0f} h) is unstable "
                                f"under {self.name} at this cfl while it stands still (its step at rest, {rest:.3g} s, "
                                f"is above {DEEP_WATER:g} h / sqrt(g H) = {stable:.3g} s: the pressure level's own "
                                f"stiffness, docs/results.md); for still or slow water use cfl <= "
                                f"{math.sqrt(self.h / case.depth):.3g} (1 h / sqrt(g H)); a flow as fast as a dam "
                                "break's takes steps set by its speed instead")
        return self._limit(v_exp, case.g_norm**2, 0.0, math.inf)
