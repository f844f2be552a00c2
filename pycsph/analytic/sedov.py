"""The Sedov-Taylor point blast in an ideal gas (Sedov 1959; Taylor 1950): the self-similar
solution of an energy E released at a point (planar, cylindrical or spherical) in a cold gas of
uniform density rho0.

With xi = r / R(t), R = (E t^2 / (alpha rho0))^(1/(nu + 2)) the shock radius and D = dR/dt its
speed, the flow behind the shock is rho = rho0 G(xi), u = D U(xi), p = rho0 D^2 P(xi). The three
ordinary differential equations for G, U and P (continuity, momentum and the entropy of each
fluid element) are integrated here inward from the strong-shock state at xi = 1,
G = (gamma + 1)/(gamma - 1), U = P = 2/(gamma + 1), by fourth-order Runge-Kutta, and alpha from
the energy integral E = alpha rho0 R^(nu + 2) / t^2. For gamma = 1.4: alpha = 0.9840 in 2D
(R = 1.0040 at E = rho0 = t = 1) and 0.8510 in 3D (R = 1.0328), as Kamm & Timmes (2007) tabulate.
The ambient pressure is neglected (the strong-shock limit).
"""

import dataclasses
import functools
import math

import numpy as np

__all__ = ["Sedov"]

# the sphere's, circle's and planar slab's measure of the shell r^(nu - 1) dr
_SHELL = {1: 2.0, 2: 2.0 * math.pi, 3: 4.0 * math.pi}


def _rates(xi, y, gamma, nu):
    """dG/dxi, dU/dxi, dP/dxi of the similarity equations at xi (y = (G, U, P)):
    (U - xi) G' + G U' + (nu - 1) G U / xi = 0, lam U + (U - xi) U' + P' / G = 0 and
    2 lam + (U - xi) (P'/P - gamma G'/G) = 0, lam = (delta - 1)/delta = -nu/2 for
    R ~ t^delta, delta = 2 / (nu + 2)."""
    g, u, p = y
    lam = -0.5 * nu
    w = u - xi
    du = (-lam * u * g * w + p * (2.0 * lam + gamma * (nu - 1) * u / xi)) / (g * w * w - gamma * p)
    dg = -g * (du + (nu - 1) * u / xi) / w
    dp = p * (gamma * dg / g - 2.0 * lam / w)
    return np.array([dg, du, dp])


@functools.lru_cache(maxsize=None)
def _profile(gamma, nu, steps=4000, xi_min=1e-4):
    """xi (increasing) and G, U, P on it, integrated from the shock to xi_min."""
    xi = np.linspace(1.0, xi_min, steps + 1)
    y = np.empty((steps + 1, 3))
    y[0] = ((gamma + 1.0) / (gamma - 1.0), 2.0 / (gamma + 1.0), 2.0 / (gamma + 1.0))
    for k in range(steps):
        x, h, q = xi[k], xi[k + 1] - xi[k], y[k]
        k1 = _rates(x, q, gamma, nu)
        k2 = _rates(x + 0.5 * h, q + 0.5 * h * k1, gamma, nu)
        k3 = _rates(x + 0.5 * h, q + 0.5 * h * k2, gamma, nu)
        k4 = _rates(x + h, q + h * k3, gamma, nu)
        y[k + 1] = q + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return xi[::-1].copy(), y[::-1].copy()


@dataclasses.dataclass(frozen=True)
class SedovProfile:
    """The exact state at the sampled radii (arrays), and the shock radius."""

    r: np.ndarray
    rho: np.ndarray
    u: np.ndarray
    p: np.ndarray
    shock_radius: float


@dataclasses.dataclass(frozen=True)
class Sedov:
    """The point blast: energy E at the origin of a gas rho0, gamma, in nu = 1, 2 or 3
    dimensions (E per unit area in 1D, per unit length in 2D)."""

    gamma: float = 1.4
    nu: int = 2
    energy: float = 1.0
    rho0: float = 1.0

    def __post_init__(self):
        if self.nu not in _SHELL:
            raise ValueError(f"Sedov: nu = {self.nu!r} must be 1, 2 or 3")
        if not self.gamma > 1.0:
            raise ValueError(f"Sedov: gamma = {self.gamma!r} must be > 1")

    def alpha(self):
        """The energy constant alpha of E = alpha rho0 R^(nu + 2) / t^2."""
        xi, y = _profile(self.gamma, self.nu)
        g, u, p = y.T
        density = (0.5 * g * u * u + p / (self.gamma - 1.0)) * xi ** (self.nu - 1)
        integral = float(np.sum(0.5 * (density[1:] + density[:-1]) * np.diff(xi)))
        delta = 2.0 / (self.nu + 2.0)
        return _SHELL[self.nu] * delta * delta * integral

    def shock_radius(self, t):
        """R(t) = (E t^2 / (alpha rho0))^(1/(nu + 2))."""
        return (self.energy * t * t / (self.alpha() * self.rho0)) ** (1.0 / (self.nu + 2.0))

    def sample(self, r, t):
        """The exact state at radii r >= 0 and time t > 0 (ambient gas at rest, p = 0, ahead)."""
        r = np.asarray(r, dtype=float)
        if np.any(r < 0.0):
            raise ValueError("Sedov.sample: radii must be >= 0")
        radius = self.shock_radius(t)
        speed = 2.0 / (self.nu + 2.0) * radius / t
        xi, y = _profile(self.gamma, self.nu)
        s = r / radius
        inside = s <= 1.0
        g, u, p = (np.where(inside, np.interp(s, xi, y[:, k]), 0.0) for k in range(3))
        return SedovProfile(r=r, rho=self.rho0 * np.where(inside, g, 1.0), u=speed * u,
                            p=self.rho0 * speed * speed * p, shock_radius=radius)
