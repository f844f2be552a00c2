"""pycsph.analytic.pipe: the Bessel functions and zeros it computes, and the start-up pipe
Poiseuille series against its limits and the diffusion equation it solves."""

import numpy as np
import pytest

from pycsph.analytic import pipe


def test_bessel_functions_and_zeros():
    # reference values (Abramowitz & Stegun tables 9.1, 9.5)
    assert pipe.bessel_j(0, [1.0, 10.0]) == pytest.approx([0.7651976865579666, -0.2459357644513483], abs=1e-15)
    assert pipe.bessel_j(1, 1.0) == pytest.approx(0.4400505857449335, abs=1e-15)
    assert pipe.j0_zeros(3) == pytest.approx([2.404825557695773, 5.520078110286311, 8.653727912911013], abs=1e-14)
    lam = pipe.j0_zeros(200)
    assert np.max(np.abs(pipe.bessel_j(0, lam))) < 1e-14 and np.all(np.diff(lam) > 3.1)


def test_start_up_pipe_flow():
    R, G, nu = 0.5e-3, 1.6e-4, 1e-6
    peak = G * R * R / (4 * nu)
    r = np.linspace(0.0, R, 41)
    # at rest at t = 0, up to the series' truncation: the coefficients fall as lambda_n^-2.5 and
    # the J0 terms alternate, so the rest after N terms falls about as N^-2.5 (measured 2.8e-6 and
    # 5.1e-7 of the peak at 100 and 200 terms): faster than N^-2 and below 1e-6 at 200
    rest = [np.max(np.abs(pipe.poiseuille(r, 0.0, R, G, nu, n_terms=n))) / peak for n in (100, 200)]
    assert rest[1] < 1e-6 and rest[1] < rest[0] / 4
    assert abs(pipe.poiseuille(R, 0.02, R, G, nu)) < 1e-15 * peak  # the wall
    assert pipe.poiseuille(r, 10.0, R, G, nu) == pytest.approx(pipe.poiseuille_steady(r, R, G, nu), abs=1e-14 * peak)
    # u_t = nu (u_rr + u_r / r) + G, by central differences (h^2 of the fourth derivatives)
    t, dt, dr = 0.02, 1e-6, 1e-6
    rr = np.linspace(0.05 * R, 0.95 * R, 19)
    u = lambda x, s: pipe.poiseuille(x, s, R, G, nu)
    ut = (u(rr, t + dt) - u(rr, t - dt)) / (2 * dt)
    urr = (u(rr + dr, t) - 2 * u(rr, t) + u(rr - dr, t)) / dr ** 2
    ur = (u(rr + dr, t) - u(rr - dr, t)) / (2 * dr)
    assert np.max(np.abs(ut - nu * (urr + ur / rr) - G)) < 1e-5 * G
    # early on the flow is uniform away from the wall: u = G t
    assert pipe.poiseuille(0.0, 1e-3, R, G, nu) == pytest.approx(G * 1e-3, rel=1e-9)
