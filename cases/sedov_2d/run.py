"""Sedov-Taylor point blast in 2D (and 3D) against the exact similarity solution.

Ideal gas, gamma = 1.4, rho = 1, p = 1e-5 at rest on a square lattice of spacing 1/n over
[-1.3, 1.3]^2 closed by walls; E = 1 deposited at t = 0 as internal energy with a cubic-spline
weight of radius 2 dx about the origin; compared at t = 1 with ``pycsph.analytic.sedov``
(shock radius 1.0040, peak density 6). With ``dim=3`` the octant [0, 1.3]^3 of the cubic
lattice of the 3D blast, symmetry planes at 0 and walls at 1.3 (shock radius 1.0328).
Usage: python run.py [--n 40] [--scheme tkc-muscl] [--dim 3];
python run.py --table prints the table of README.md (``--dim 3 --n 30`` the 3D row).
"""

import dataclasses
import sys
import time

import numpy as np

import pycsph as cs
from pycsph import cases
from pycsph.analytic.sedov import Sedov

GAMMA, RHO0, P0, ENERGY = 1.4, 1.0, 1e-5, 1.0
HALF_WIDTH = 1.3  # walls at +-1.3
T_END = 1.0
SEDOV = {dim: Sedov(gamma=GAMMA, nu=dim, energy=ENERGY, rho0=RHO0) for dim in (2, 3)}
AHEAD = 3  # spacings: the gas beyond R + AHEAD dx is ahead of the shock, the core within R - AHEAD dx


def cubic_spline(q):
    """The cubic spline's shape (unnormalised), support q < 2."""
    q = np.asarray(q, dtype=float)
    return np.where(q < 1.0, 1.0 - 1.5 * q * q + 0.75 * q ** 3, np.where(q < 2.0, 0.25 * (2.0 - q) ** 3, 0.0))


def scene(n, scheme, energy=ENERGY, dim=2):
    """The lattice of spacing 1/n, e = p0 / ((gamma - 1) rho0) plus E W(r / dx) / sum(m W),
    so that the particles' internal energy exceeds the ambient one by exactly E. In 3D the
    octant x, y, z > 0 of that lattice (no particle on the planes), with symmetry planes at 0:
    its mirror images make the sum over the whole lattice 8 times the octant's, and the octant
    holds E / 8."""
    dx = 1.0 / n
    e0 = P0 / ((GAMMA - 1.0) * RHO0)
    images = 1 if dim == 2 else 8

    def e(x):
        w = cubic_spline(np.linalg.norm(x, axis=1) / dx)
        return e0 + energy * w / (RHO0 * dx ** dim * images * w.sum())

    lo = -HALF_WIDTH if dim == 2 else 0.0
    sc = cs.Scene(dim=dim, scheme=scheme)
    sc.add_block(cs.IdealGas(gamma=GAMMA), lo=(lo,) * dim, hi=(HALF_WIDTH,) * dim, dx=dx, rho=RHO0, e=e)
    for axis in range(dim):
        sc.set_boundary(axis, "symmetry", "symmetry", bounds=(lo, HALF_WIDTH))
    return sc


def ring_means(r, q, volume, width):
    """Volume-weighted means of q in rings of the given width (empty rings dropped): (r, mean)."""
    ring = np.floor(r / width).astype(int)
    weight = np.bincount(ring, volume)
    keep = weight > 0
    return (np.nonzero(keep)[0] + 0.5) * width, np.bincount(ring, volume * q)[keep] / weight[keep]


def radii(sim):
    """The particles' distances from the origin."""
    return np.sqrt(np.sum(np.asarray(sim.x) ** 2, axis=0))


def measure(sim, r0, n):
    """The run against the exact solution (README.md, "Measures"); r0 the particles'
    initial radii by global id."""
    dx = 1.0 / n
    radius = SEDOV[sim.scene.dim].shock_radius(sim.t)
    r = radii(sim)
    rho = sim.rho
    rings, rho_ring = ring_means(r, rho, sim.m / rho, dx)
    peak = int(np.argmax(rho_ring))
    half = 0.5 * (RHO0 + rho_ring[peak])
    outer = peak + int(np.argmax(rho_ring[peak:] < half))  # first ring below half height outside the peak
    f = (rho_ring[outer - 1] - half) / (rho_ring[outer - 1] - rho_ring[outer])
    r_half = float(rings[outer - 1] + f * (rings[outer] - rings[outer - 1]))
    ahead = r > radius + AHEAD * dx
    beyond = ahead & (r0[sim.id] < radius - AHEAD * dx)
    return {
        "exact radius": radius,
        "peak radius": float(rings[peak]), "peak radius error": float(rings[peak]) / radius - 1.0,
        "half-height radius": r_half, "half-height radius error": r_half / radius - 1.0,
        "peak density": float(rho_ring[peak]), "peak particle density": float(rho.max()),
        "beyond the shock": int(np.count_nonzero(beyond)),
        "ahead deviation": float(np.max(np.abs(rho[ahead] / RHO0 - 1.0))),
        "min e": float(sim.e.min()),
    }


def uniform_cost(n, scheme, steps=20, threads=None, dim=2):
    """Wall seconds per particle-step of the same lattice and walls with uniform gas (rho0,
    p = 1), over ``steps`` steps after 5: the cost the blast is compared with."""
    sc = scene(n, cases.scheme(scheme), energy=0.0, dim=dim)
    sim = cs.Simulation(sc, threads=threads, progress=False)
    sim.e[:] = 1.0 / ((GAMMA - 1.0) * RHO0)
    sim.run(1e9, max_steps=5)
    start = time.perf_counter()
    sim.run(1e9, max_steps=steps)
    return (time.perf_counter() - start) / (steps * sim.n)


@dataclasses.dataclass
class SedovRun(cases.CaseRun):
    """A finished blast (a :class:`pycsph.cases.CaseRun`); ``metrics`` those of :func:`measure`
    and, with ``cost=True``, the cost per particle-step against the uniform scene's."""

    @property
    def dim(self):
        return self.sim.scene.dim

    @property
    def title(self):
        return f"{self.dim}D Sedov blast" + (" (octant)" if self.dim == 3 else "")

    @property
    def tag(self):
        return f"sedov_{self.dim}d_n{self.n}"

    def setup(self):
        return f", n = {self.n}, {self.sim.n} particles"

    def findings(self):
        m = self.metrics
        lines = [
            f"radius by the density peak {m['peak radius']:.4f} ({m['peak radius error']:+.2%}), "
            f"by the outer half height {m['half-height radius']:.4f} ({m['half-height radius error']:+.2%}); "
            f"exact {m['exact radius']:.4f}",
            f"peak {'ring' if self.dim == 2 else 'shell'} density {m['peak density']:.3f} (exact 6), largest particle density "
            f"{m['peak particle density']:.3f}",
            f"particles beyond the shock {m['beyond the shock']}, gas ahead within "
            f"{m['ahead deviation']:.2%} of rho0, min e {m['min e']:.3g}",
        ]
        if "cost ratio" in m:
            lines.append(f"cost per particle-step {m['cost']:.3g} s, {m['cost ratio']:.2f}x the uniform scene's")
        return lines

    def plot(self, path):
        """Scatter of rho against r with the exact line (PNG); returns the path."""
        from pycsph import plot
        r = radii(self.sim)
        grid = np.linspace(0.0, HALF_WIDTH, 400)
        return plot.radial(path, r, self.sim.rho, grid, SEDOV[self.dim].sample(grid, self.t).rho,
                           title=f"{self.title}, {self.scheme}, n = {self.n}, t = {self.t:.4g}",
                           ylabel="density", label=f"CSPH ({self.scheme})")


def run(n=40, scheme="tkc-muscl-strong", t_end=None, threads=None, progress=False, cost=False, dim=2):
    """The blast with n spacings per unit length ((2.6 n)^2 particles; in 3D the octant's
    (1.3 n)^3); returns a :class:`SedovRun`. With ``cost`` the run is also timed against the
    uniform scene."""
    t_end = T_END if t_end is None else float(t_end)
    sim = cs.Simulation(scene(n, cases.scheme(scheme), dim=dim), threads=threads, progress=progress)
    r0 = np.empty(sim.n)
    r0[sim.id] = radii(sim)
    timing = cases.timed_run(sim, t_end)
    metrics = measure(sim, r0, n)
    if cost:
        metrics["cost"] = timing.wall / (timing.steps * sim.n)
        metrics["cost ratio"] = metrics["cost"] / uniform_cost(n, scheme, threads=threads, dim=dim)
    return SedovRun(n, scheme, sim, timing, {}, metrics)


def table(schemes=("tkc-muscl", "tkc-muscl-shock", "tkc-muscl-strong"), n=40, threads=1, dim=2):
    """Print radii, peak density, particles beyond the shock, the gas ahead and the cost
    against the uniform scene (README.md)."""
    print("| scheme | n | particles | steps | radius, peak | radius, half height | peak rho | "
          "beyond | ahead | cost / uniform |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name in schemes:
        try:
            r = run(n, name, threads=threads, cost=True, dim=dim)
        except cs.PhysicsError as err:  # a run the guards stop is a result of the table
            print(f"| {name} | {n} | | stopped: {str(err).split(' (')[0]} |||||||", flush=True)
            continue
        m = r.metrics
        print(f"| {name} | {n} | {r.sim.n} | {r.timing.steps} | {m['peak radius']:.4f} "
              f"({m['peak radius error']:+.2%}) | {m['half-height radius']:.4f} "
              f"({m['half-height radius error']:+.2%}) | {m['peak density']:.3f} | "
              f"{m['beyond the shock']} | {m['ahead deviation']:.2%} | {m['cost ratio']:.2f} |", flush=True)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table}))
