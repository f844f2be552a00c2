"""Start-up axial Poiseuille flow in a pipe 0 <= r <= R of a Newtonian fluid of kinematic viscosity
nu: the fluid at rest, the wall r = R at rest, the body force G per unit mass along the axis
switched on at t = 0 (METHOD 14 problem 4 in r-z; issue 19). The exact solution of
u_t = nu (u_rr + u_r / r) + G with u(R, t) = 0 and u finite on the axis:

    u(r, t) = G (R^2 - r^2) / (4 nu) - sum_n 2 G R^2 / (nu lambda_n^3) J0(lambda_n r / R) / J1(lambda_n)
              exp(-lambda_n^2 nu t / R^2),

lambda_n the positive zeros of J0: the Fourier-Bessel series of the steady parabola on
J0(lambda_n r / R), whose coefficients are 8 / (lambda_n^3 J1(lambda_n)) times G R^2 / (4 nu)
(2 / J1(lambda)^2 times int_0^1 s (1 - s^2) J0(lambda s) ds = 2 J2(lambda) / lambda^2 =
4 J1(lambda) / lambda^3 at a zero of J0). tests/python/test_analytic_pipe.py checks it against its limits and the diffusion
equation.

The Bessel functions are computed here (no scipy): J_m(x) = (1/pi) int_0^pi cos(m s - x sin s) ds
by the trapezoidal rule, which for this periodic integrand converges faster than any power once
the number of points exceeds x (round-off with x + 64 points); the zeros by Newton's method from
McMahon's (n - 1/4) pi.
"""

import math

import numpy as np

__all__ = ["bessel_j", "j0_zeros", "poiseuille", "poiseuille_steady"]


def bessel_j(m, x):
    """The Bessel function J_m(x) of integer order m >= 0, elementwise (to round-off)."""
    x = np.asarray(x, dtype=float)
    points = int(np.max(np.abs(x), initial=0.0)) + 64
    s = (np.arange(points) + 0.5) * (math.pi / points)  # the midpoint rule: exact like the trapezoid here
    return np.cos(np.multiply.outer(x, np.ones(points)) * -np.sin(s) + m * s).mean(axis=-1)


def j0_zeros(count):
    """The first count positive zeros of J0 (to round-off)."""
    lam = (np.arange(1, count + 1) - 0.25) * math.pi
    for _ in range(8):  # J0' = -J1
        lam = lam + bessel_j(0, lam) / bessel_j(1, lam)
    return lam


def poiseuille_steady(r, R, G, nu):
    """The parabola G (R^2 - r^2) / (4 nu); its peak G R^2 / (4 nu) on the axis."""
    r = np.asarray(r, dtype=float)
    return G / (4.0 * nu) * (R * R - r * r)


def poiseuille(r, t, R, G, nu, n_terms=200):
    """Start-up pipe Poiseuille flow u(r, t) under the body force G (module docstring). The series
    converges like exp(-lambda_n^2 nu t / R^2), lambda_n ~ n pi: the default is enough to round-off
    of the peak for t >= 1e-3 R^2 / nu."""
    if not (nu > 0 and R > 0 and t >= 0):
        raise ValueError(f"pipe flow: needs nu > 0, R > 0 and t >= 0, got nu={nu!r}, R={R!r}, t={t!r}")
    r = np.asarray(r, dtype=float)
    lam = j0_zeros(n_terms)
    coef = 2.0 * G * R * R / (nu * lam ** 3) / bessel_j(1, lam) * np.exp(-lam * lam * nu * t / (R * R))
    return poiseuille_steady(r, R, G, nu) - bessel_j(0, np.multiply.outer(r / R, lam)) @ coef
