"""Start-up flows in a plane channel 0 <= y <= L of a Newtonian fluid of kinematic viscosity nu
(Morris, Fox & Zhu 1997, J. Comput. Phys. 136, 214, eqs. (21)-(22); METHOD 14 problem 4): the
exact series solutions of the diffusion equation u_t = nu u_yy + F with u(0, t) = 0.

couette:    the fluid at rest, the plate y = L set moving at U0 at t = 0.
poiseuille: both plates at rest, the body force F per unit mass switched on at t = 0.

The series converge like exp(-nu n^2 pi^2 t / L^2); at t = 0 they converge slowly (Gibbs at the
moving plate), so n_terms is chosen for the times of interest (the default is enough to 1e-12 of
the peak for t >= 1e-4 L^2 / nu).
"""

import numpy as np

__all__ = ["couette", "couette_steady", "poiseuille", "poiseuille_steady"]


def _terms(nu, t, L, n_terms):
    if not (nu > 0 and L > 0 and t >= 0):
        raise ValueError(f"channel flow: needs nu > 0, L > 0 and t >= 0, got nu={nu!r}, L={L!r}, t={t!r}")
    return np.arange(n_terms, dtype=float)


def couette_steady(y, L, U0):
    """The linear profile U0 y / L."""
    return U0 * np.asarray(y, dtype=float) / L


def couette(y, t, L, U0, nu, n_terms=2000):
    """Start-up Couette flow: u(y, t) = U0 y / L + sum_n 2 U0 (-1)^n / (n pi) sin(n pi y / L)
    exp(-nu n^2 pi^2 t / L^2), n >= 1."""
    y = np.asarray(y, dtype=float)
    n = _terms(nu, t, L, n_terms) + 1.0
    k = n * np.pi / L
    coef = 2.0 * U0 * (-1.0) ** n / (n * np.pi) * np.exp(-nu * k * k * t)
    return couette_steady(y, L, U0) + np.sin(np.multiply.outer(y, k)) @ coef


def poiseuille_steady(y, L, F, nu):
    """The parabola F y (L - y) / (2 nu); its peak F L^2 / (8 nu) at y = L / 2."""
    y = np.asarray(y, dtype=float)
    return F / (2.0 * nu) * y * (L - y)


def poiseuille(y, t, L, F, nu, n_terms=2000):
    """Start-up plane Poiseuille flow under the body force F: u = F y (L - y) / (2 nu) -
    sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L) exp(-(2n+1)^2 pi^2 nu t / L^2), n >= 0."""
    y = np.asarray(y, dtype=float)
    m = 2.0 * _terms(nu, t, L, n_terms) + 1.0
    k = m * np.pi / L
    coef = 4.0 * F * L * L / (nu * np.pi ** 3 * m ** 3) * np.exp(-nu * k * k * t)
    return poiseuille_steady(y, L, F, nu) - np.sin(np.multiply.outer(y, k)) @ coef
