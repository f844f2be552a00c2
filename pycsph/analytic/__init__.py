"""Exact and reference solutions for verification (pure Python + numpy), independent of the
C library so that a reference cannot share a bug with the code it checks.

riemann:       exact Riemann solver for the 1D Euler equations (ideal/stiffened gas).
noh:           the planar Noh problem (gas streaming into a wall) and the Rankine-Hugoniot residuals.
radial:        high-resolution finite-volume reference for radially symmetric flow.
elastoplastic: exact wave structure of a symmetric elastoplastic impact (Mie-Grueneisen, von Mises).
elastic:       small-amplitude elastic waves.
beam:          first bending mode of a free-free beam in plane strain (FE, Timoshenko, Euler-Bernoulli).
channel:       start-up Couette and plane Poiseuille flow of a viscous fluid (Morris, Fox & Zhu 1997).
pipe:          start-up axial Poiseuille flow in a pipe (the Bessel series; r-z).
sedov:         the Sedov-Taylor point blast (planar, cylindrical, spherical), strong-shock limit.
lattice:       lattice sums: the linear stability of a 2D gas lattice at rest, the r-z hoop factor.
"""

from . import beam, channel, elastic, elastoplastic, lattice, noh, pipe, radial, riemann, sedov

__all__ = ["beam", "channel", "elastic", "elastoplastic", "lattice", "noh", "pipe", "radial", "riemann", "sedov"]
