"""The start-up series of plane Poiseuille and Couette flow."""
import math

import numpy as np

from lisse.validate.channel_flow import couette, poiseuille
from lisse.validate.reference import load_reference


def test_poiseuille_series_matches_the_shipped_profiles():
    ref = load_reference("poiseuille_startup_Morris1997_analytic.csv")
    for col in (c for c in ref if c.startswith("u_t")):
        t = np.inf if col == "u_tinf" else float(col[3:])
        u = poiseuille(ref["z_m"], t, F=1e-4, nu=1e-6, L=1e-3)
        assert np.abs(u - ref[col]).max() < 1e-6 * 1.25e-5, col


def test_couette_series_starts_at_rest_and_ends_linear():
    y = np.linspace(0, 1e-3, 101)
    # early on, only a boundary layer near the moving plate: Stokes' first problem, U erfc(d / (2 sqrt(nu t)))
    early = couette(y, 0.01, U=1.0, nu=1e-6, L=1e-3)
    stokes = np.array([math.erfc((1e-3 - yy) / (2 * math.sqrt(1e-6 * 0.01))) for yy in y])
    assert np.abs(early - stokes).max() < 1e-4
    assert np.allclose(couette(y, np.inf, U=1.0, nu=1e-6, L=1e-3), y / 1e-3)
    # the slowest mode decays as exp(-pi^2 nu t / L^2): at t = L^2 / nu it is e^-pi^2 of its start
    t = 1.0
    dev = couette(y, t, U=1.0, nu=1e-6, L=1e-3) - y / 1e-3
    assert np.abs(dev).max() < 2 / np.pi * np.exp(-np.pi**2) * 1.01
