"""The start-up channel flows of pycsph.analytic.channel against their own limits: the wall
values, the initial state (fluid at rest), the steady state, and the diffusion equation they
solve (checked by finite differences)."""

import numpy as np
import pytest

from pycsph.analytic import channel

L, NU, U0, F = 1e-3, 1e-6, 1.25e-5, 1e-4
Y = np.linspace(0.0, L, 201)


@pytest.mark.parametrize("flow", ["couette", "poiseuille"])
def test_walls_and_limits(flow):
    if flow == "couette":
        u = lambda y, t: channel.couette(y, t, L, U0, NU)
        steady, peak, top, early = channel.couette_steady(Y, L, U0), U0, U0, 0.0
    else:
        u = lambda y, t: channel.poiseuille(y, t, L, F, NU)
        steady, peak, top = channel.poiseuille_steady(Y, L, F, NU), F * L * L / (8 * NU), 0.0
        early = F * 1e-5  # the fluid accelerates freely away from the walls
    assert abs(u(0.0, 0.05)) < 1e-15 * peak
    assert u(L, 0.05) == pytest.approx(top, abs=1e-12 * peak)
    # just after the start (diffusion length sqrt(nu t) = 0.003 L), away from the walls
    assert np.max(np.abs(u(Y[10:-10], 1e-5) - early)) < 1e-6 * peak
    # steady after many diffusion times L^2 / (pi^2 nu) ~ 0.1 s
    assert np.max(np.abs(u(Y, 10.0) - steady)) < 1e-12 * peak
    assert np.max(steady) == pytest.approx(peak, rel=1e-12)


@pytest.mark.parametrize("flow", ["couette", "poiseuille"])
def test_solves_the_diffusion_equation(flow):
    t, dt, y = 0.03, 1e-6, np.linspace(0.1 * L, 0.9 * L, 9)
    dy = 1e-6 * L
    if flow == "couette":
        u, force = (lambda y, t: channel.couette(y, t, L, U0, NU)), 0.0
    else:
        u, force = (lambda y, t: channel.poiseuille(y, t, L, F, NU)), F
    u_t = (u(y, t + dt) - u(y, t - dt)) / (2 * dt)
    u_yy = (u(y + dy, t) - 2 * u(y, t) + u(y - dy, t)) / dy ** 2
    scale = NU * np.max(np.abs(u_yy)) + force
    assert np.max(np.abs(u_t - NU * u_yy - force)) < 1e-4 * scale


def test_bad_arguments():
    with pytest.raises(ValueError, match="nu > 0"):
        channel.couette(Y, 0.1, L, U0, 0.0)
    with pytest.raises(ValueError, match="t >= 0"):
        channel.poiseuille(Y, -1.0, L, F, NU)
