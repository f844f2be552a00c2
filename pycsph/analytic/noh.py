"""Planar Noh problem: cold gas streaming into a rigid wall (Noh 1987).

A gas of density rho0, pressure p0 and velocity -u0 (u0 > 0) fills x > 0 and
meets a rigid wall at x = 0 at t = 0. A shock leaves the wall and brings the gas
to rest. The wall is the mirror plane of the symmetric collision of the states
(rho0, u0, p0) | (rho0, -u0, p0), so the exact solution is that Riemann problem
(``pycsph.analytic.riemann``), exact for any p0 > 0. In the cold limit p0 -> 0 the
shock moves at D = (gamma - 1) u0 / 2, and behind it rho = rho0 (gamma + 1) /
(gamma - 1), u = 0, p = rho0 u0^2 (gamma + 1) / 2, e = u0^2 / 2 (for gamma = 5/3:
rho 4, p 4/3, D = 1/3, the shock at 0.2 at t = 0.6).
"""

import dataclasses

import numpy as np

from . import riemann

__all__ = ["Noh", "jump_residuals"]


@dataclasses.dataclass(frozen=True)
class Noh:
    """The planar Noh problem: gas (rho0, -u0, p0) against a wall at x = 0."""

    gamma: float = 5.0 / 3.0
    rho0: float = 1.0
    u0: float = 1.0
    p0: float = 1e-6

    def sample(self, x, t):
        """Exact solution at positions x >= 0 and time t > 0 (a ``riemann.RiemannProfile``,
        its u the velocity along +x)."""
        x = np.asarray(x, dtype=float)
        if np.any(x < 0.0):
            raise ValueError("Noh.sample: positions must be >= 0 (the gas side of the wall)")
        left = (self.rho0, self.u0, self.p0)
        right = (self.rho0, -self.u0, self.p0)
        return riemann.sample(left, right, self.gamma, x, t)

    def shock_speed(self):
        """Speed of the shock away from the wall."""
        return riemann.sample((self.rho0, self.u0, self.p0), (self.rho0, -self.u0, self.p0),
                              self.gamma, [0.0], 1.0).wave_speeds[-1]

    def plateau(self):
        """The state behind the shock, (rho, u, p, e)."""
        s = self.sample([0.0], 1.0)
        return float(s.rho[0]), 0.0, float(s.p[0]), float(s.e[0])


def jump_residuals(ahead, behind, speed, gamma):
    """How far a shock's states are from the Rankine-Hugoniot conditions of an ideal gas.

    ahead, behind : (rho, u, p) on the two sides; speed : the shock's speed (same axis).
    Returns (mass, momentum, energy): the mismatch of the mass flux rho (u - D), of the
    momentum flux rho (u - D) u + p and of the specific energy on the Hugoniot
    e1 - e0 = (p0 + p1) / 2 (1/rho0 - 1/rho1), each divided by its scale (the mass flux
    ahead, the momentum flux jump, the energy behind) so that 0.05 means 5 %.
    """
    (r0, u0, p0), (r1, u1, p1) = ahead, behind
    j0, j1 = r0 * (u0 - speed), r1 * (u1 - speed)
    mass = abs(j1 - j0) / abs(j0)
    mom0, mom1 = j0 * u0 + p0, j1 * u1 + p1
    momentum = abs(mom1 - mom0) / max(abs(p1 - p0), abs(j0 * (u1 - u0)))
    e0, e1 = p0 / ((gamma - 1.0) * r0), p1 / ((gamma - 1.0) * r1)
    energy = abs((e1 - e0) - 0.5 * (p0 + p1) * (1.0 / r0 - 1.0 / r1)) / e1
    return mass, momentum, energy
