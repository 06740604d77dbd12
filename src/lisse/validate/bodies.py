"""The validation cases of rigid bodies (bodies/): a floating box's draft against Archimedes (in
2D and in 3D, six degrees of freedom), a sinking disc's and a sinking ball's accelerations against the added masses of a circle and a
sphere, and a neutrally buoyant body at rest. Each runs a built-in case (quick: coarser and shorter, for CI).
"""
from __future__ import annotations

import numpy as np

from ..bodies import Body
from ..case import FluidBlock, Wall
from ..cases import builtin_case
from ..geometry import Box, Circle, Tank
from ..viz.snapshot import figure_module
from .cases import Context, Metric, Outcome, _n, _save

G = 9.81


def rest_draft(t, bottom, level, t_from: float):
    """(draft [m], periods, heave amplitude [m]) at rest: the mean of level - bottom over the
    whole heave periods after t_from (between the first and last upward crossings of the
    bottom's mean), so a heave not yet damped does not bias it."""
    w = t >= t_from
    bw, lw = bottom[w], level[w]
    m = bw.mean()
    ups = np.flatnonzero((bw[:-1] < m) & (bw[1:] >= m)) + 1
    sl = slice(ups[0], ups[-1]) if len(ups) >= 2 else slice(None)
    return float((lw[sl] - bw[sl]).mean()), max(len(ups) - 1, 0), float(np.ptp(bw[sl]) / 2)


def _heave(ctx: Context, name: str, res, t, bottom, level, expected: float, area: str, title: str):
    """A floating box's draft at rest over the last 2 s and its heave (rest_draft), and the
    figure of its draft against the expected one: (draft, periods, late and first-second heave
    amplitudes [m], figure path)."""
    draft, periods, amp_late = rest_draft(t, bottom, level, res.summary["t_end"] - 2.0)
    first = (t > 0.05) & (t < 1.05)
    amp_first = float(np.ptp(bottom[first]) / 2)
    plt = figure_module()
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t, level - bottom, lw=1, label=f"lisse: waterline - bottom, dp = {res.summary['dp']:g} m")
    ax.axhline(expected, color="k", ls="--", label=f"m / (rho0 {area}) = {expected:.4g} m")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("draft [m]")
    ax.legend(fontsize=8)
    ax.set_title(title)
    return draft, periods, amp_late, amp_first, _save(fig, ctx.figure(name))


def floating_box(ctx: Context) -> Outcome:
    """The floating box's draft at rest against m / (rho0 B), and its heave decaying."""
    kw = dict(dp=0.02, t_end=3.0) if ctx.quick else {}
    res, run, wall = ctx.simulate("floating-box", **kw)
    case = res.system.case
    body = res.system.bodies.motions[0]
    width = float(np.subtract(case.bodies[0].shape.hi, case.bodies[0].shape.lo)[0])
    expected = body.mass / (case.rho0 * width)
    pr = run.probes
    t, bottom = pr["t"], pr["bottom"]
    level = 0.4 + 0.5 * (pr["eta_left"] + pr["eta_right"])
    t_end = res.summary["t_end"]
    draft, periods, amp_late, amp_first, figure = _heave(ctx, "floating-box", res, t, bottom, level, expected, "B",
                                                         "floating box (density 500 kg/m^3): draft")
    err = abs(draft / expected - 1) * 100
    threshold = 2.5 if ctx.quick else 1.0
    b = run.body(0)
    return Outcome("floating-box", [
        Metric(f"draft at rest vs m / (rho0 B), over {periods} heave periods", err, threshold, unit="%"),
        Metric("heave amplitude in the last periods / in the first second", amp_late / amp_first, 1.0),
        Metric("largest roll angle", float(np.abs(b["angle"]).max()), 1.0, unit="deg"),
        Metric("escaped particles", res.summary["n_escaped"], 0),
    ], [figure], _n(res), wall,
        f"dp = {res.summary['dp']:g} m, t_end = {t_end:g} s",
        f"Draft {draft:.5g} m against {expected:.4g} m; heave amplitude {amp_first * 1e3:.2f} mm in the first second, "
        f"{amp_late * 1e3:.2f} mm at the end. The quick run (dp = 0.02 m) is judged at 2.5 %: at that resolution the "
        "ghost walls leave the fluid 1.6 % further off the box than the lattice (docs/results.md); the built-in "
        "resolution is judged at the 1 % target.")


def floating_box_3d(ctx: Context) -> Outcome:
    """The 3D box (six degrees of freedom): its draft at rest against m / (rho0 A), A its
    waterline area, its heave decaying, no tilt and no drift. Judged at the case's dp = 0.02 m
    (the draft 5 dp); the quick run (dp = 0.04 m, the draft 2.5 dp, 2.5 s) is reported."""
    kw = dict(dp=0.04, t_end=2.5) if ctx.quick else {}
    res, run, wall = ctx.simulate("floating-box-3d", **kw)
    case = res.system.case
    body = res.system.bodies.motions[0]
    lo, hi = (np.asarray(c, dtype=float) for c in (case.bodies[0].shape.lo, case.bodies[0].shape.hi))
    area = float((hi[0] - lo[0]) * (hi[1] - lo[1]))
    expected = body.mass / (case.rho0 * area)
    pr = run.probes
    t, bottom = pr["t"], pr["bottom"]
    level = 0.4 + pr["eta"]
    t_end = res.summary["t_end"]
    draft, periods, amp_late, amp_first, figure = _heave(ctx, "floating-box-3d", res, t, bottom, level, expected, "A",
                                                         "floating box in 3D (density 500 kg/m^3): draft")
    err = abs(draft / expected - 1) * 100
    b = run.body(0)
    tilt = np.degrees(np.arccos(np.clip(1.0 - 2.0 * (b["qx"] ** 2 + b["qy"] ** 2), -1.0, 1.0)))  # body z from global z
    drift = np.hypot(b["x"] - b["x"][0], b["y"] - b["y"][0])
    judged = None if ctx.quick else 1.0
    return Outcome("floating-box-3d", [
        Metric(f"draft at rest vs m / (rho0 A), over {periods} heave periods", err, judged, unit="%"),
        Metric("heave amplitude in the last periods / in the first second", amp_late / amp_first, 1.0),
        Metric("largest tilt (roll and pitch)", float(tilt.max()), 1.0, unit="deg"),
        Metric("largest horizontal drift", float(drift.max() / case.dp), None, unit="dp"),
        Metric("escaped particles", res.summary["n_escaped"], 0),
    ], [figure], _n(res), wall,
        f"dp = {res.summary['dp']:g} m, t_end = {t_end:g} s",
        f"Draft {draft:.5g} m against {expected:.4g} m; heave amplitude {amp_first * 1e3:.2f} mm in the first second, "
        f"{amp_late * 1e3:.2f} mm at the end; tilt at most {tilt.max():.3g} deg, drift at most "
        f"{drift.max() * 1e3:.3g} mm. Judged (1 %) at the case's dp = 0.02 m (the draft 5 dp); the quick run "
        "(dp = 0.04 m, the draft 2.5 dp) is reported.")


def sinking_cylinder(ctx: Context) -> Outcome:
    """The sinking disc's acceleration once released, against g (rho_b - rho_f) / (rho_b + rho_f)."""
    kw = dict(dp=0.02, t_end=0.1) if ctx.quick else {}
    return _sinking(ctx, "sinking-cylinder", "", kw, 1.0, "sinking cylinder", 5.0)


def sinking_sphere(ctx: Context) -> Outcome:
    """The 3D counterpart: a ball of density 2000 kg/m^3 and radius 0.1 m released under water
    in a 0.6 m x 0.6 m tank, against g (rho_b - rho_f) / (rho_b + rho_f / 2) (the added mass of a
    sphere is half its displaced mass). Judged at dp = 0.02 m (5 particles a radius); the quick
    run (dp = 0.04 m, 2.5 a radius) is reported."""
    dp = 0.04 if ctx.quick else 0.02
    kw = dict(dim=3, dp=dp, t_end=0.05, gravity=(0.0, 0.0, -G),
              fluids=(FluidBlock(Box((0.0, 0.0, 0.0), (0.6, 0.6, 0.9))),),
              walls=(Wall(Tank((0.0, 0.0, 0.0), (0.6, 0.6, 1.0))),),
              bodies=(Body(Circle((0.3, 0.3, 0.55), 0.1), density=2000.0),), frames=5)
    return _sinking(ctx, "sinking-cylinder", "sphere", kw, 0.5, "sinking sphere", None if ctx.quick else 5.0)


def _sinking(ctx: Context, name: str, tag: str, kw: dict, added: float, title: str, threshold) -> Outcome:
    """A body released at rest under water: its acceleration over the first 0.02 s against
    g (rho_b - rho_f) / (rho_b + added rho_f), `added` its added-mass coefficient."""
    res, run, wall = ctx.simulate(name, tag=tag, **kw)
    case = res.system.case
    ps = res.system.particles
    body = res.system.bodies.motions[0]
    n = int(np.sum(ps.motion == res.system.bodies.first))
    rho_b = body.mass / (n * case.dp**case.dim)
    rho_f = case.rho0
    expected = G * (rho_b - rho_f) / (rho_b + added * rho_f)
    b = run.body(0)
    t, v = b["t"], b["vz" if case.dim == 3 else "vy"]
    early = t <= 0.02
    a0 = -float(np.polyfit(t[early], v[early], 1)[0])
    later = (t >= 0.05) & (t <= 0.15)
    a1 = -float(np.polyfit(t[later], v[later], 1)[0]) if later.sum() > 2 else float("nan")
    plt = figure_module()
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t, -v, lw=1, label=f"lisse: sinking speed, dp = {res.summary['dp']:g} m")
    ax.plot(t, expected * t, "k--", label=f"g (rho_b - rho_f) / (rho_b + {added:g} rho_f) t, {expected:.3g} m/s^2")
    ax.plot(t, G * (rho_b - rho_f) / rho_b * t, "k:", lw=1, label="without added mass, g (1 - rho_f / rho_b) t")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("speed [m/s]")
    ax.set_ylim(0, 1.2 * max(float(-v.min()), expected * t[-1]))
    ax.legend(fontsize=8)
    ax.set_title(f"{title} (density {rho_b:.4g} kg/m^3)")
    metrics = [Metric("acceleration over the first 0.02 s vs the added-mass value", abs(a0 / expected - 1) * 100,
                      threshold, unit="%")]
    if np.isfinite(a1):
        metrics.append(Metric("acceleration over 0.05-0.15 s / the added-mass value (drag grows)", a1 / expected, None))
    metrics.append(Metric("escaped particles", res.summary["n_escaped"], 0))
    slug = title.replace(" ", "-")
    return Outcome(slug, metrics, [_save(fig, ctx.figure(slug))], _n(res), wall,
                   f"dp = {res.summary['dp']:g} m, t_end = {res.summary['t_end']:g} s",
                   f"{a0:.4g} m/s^2 against {expected:.4g} (the 0.02 s are several acoustic times D / c0, after which "
                   "the pressure has answered the release). Later the drag of the artificial viscosity (alpha h c0 / 8, a "
                   "Reynolds number of about 10) slows the body." + ("" if threshold is not None else
                                                                      " Reported, not judged, at this resolution."))


def neutral_body(ctx: Context) -> Outcome:
    """A body of the fluid's density, released at rest under water, stays where it is."""
    dp = 0.02 if ctx.quick else 0.01
    case0 = builtin_case("floating-box", dp=dp)
    # faces on the fluid's lattice at both resolutions (multiples of 0.02 m): the box first used,
    # 0.15 to 0.25 m, cut lattice rows at dp = 0.02 m, and the gaps so left lifted it 6.5 dp in 2 s
    lo, hi = (0.5, 0.14), (0.7, 0.24)
    depth = 0.4 - 0.5 * (lo[1] + hi[1])  # the body's centre below the still surface
    c0 = case0.sound_speed
    b = c0 * c0 * case0.rho0 / 7.0  # Tait's B (physics/eos.py, gamma = 7)
    rho_local = case0.rho0 * (1.0 + case0.rho0 * G * depth / b) ** (1.0 / 7.0)
    body = Body(Box(lo, hi), density=rho_local)
    kw = dict(t_end=2.0) if ctx.quick else {}
    res, run, wall = ctx.simulate("floating-box", tag="neutral", dp=dp, bodies=(body,), probes=(), **kw)
    r = run.body(0)
    moved = np.hypot(r["x"] - r["x"][0], r["y"] - r["y"][0])
    plt = figure_module()
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(r["t"], moved / dp, lw=1, label=f"lisse, dp = {dp:g} m")
    ax.axhline(0.1, color="k", ls="--", label="0.1 dp")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("displacement / dp")
    ax.legend(fontsize=8)
    ax.set_title("a body of the fluid's density, released at rest under water")
    return Outcome("neutral-body", [
        Metric(f"largest displacement over {res.summary['t_end']:g} s", float(moved.max() / dp),
               None if ctx.quick else 0.1, unit="dp"),
        Metric("escaped particles", res.summary["n_escaped"], 0),
    ], [_save(fig, ctx.figure("neutral-body"))], _n(res), wall, f"dp = {dp:g} m, t_end = {res.summary['t_end']:g} s",
        f"The body's density is the fluid's at its depth, {rho_local:.5g} kg/m^3: a weakly compressible fluid is "
        "denser below the surface (Tait), so a body of rho0 would rise there. Judged (0.1 dp over 5 s, the target) "
        "at dp = 0.01 m only; the quick run (dp = 0.02 m, 2 s) is reported.")


CASES = {"floating-box": floating_box, "floating-box-3d": floating_box_3d, "sinking-cylinder": sinking_cylinder, "sinking-sphere": sinking_sphere,
         "neutral-body": neutral_body}
