"""Spherical Sod problem in the axisymmetric (r, z) geometry against a 1D spherical reference.

Gas at rest, gamma = 1.4: rho = 1, p = 1 inside the sphere R = sqrt(r^2 + z^2) < 0.5 and
rho = 0.125, p = 0.1 outside, on a square (r, z) lattice over [0, 1.2] x [-1.2, 1.2] with ring
masses, the axis r = 0 (mirror ghosts) and symmetry planes at r = 1.2 and z = -1.2, 1.2 (no wave
reaches them by t = 0.25). Compared at t = 0.25 with pycsph.analytic.radial.solve_radial
(spherical, 4000 cells on [0, 1.5]; README.md). Usage: python run.py [--n 50] [--scheme
tkc-muscl]; python run.py --table prints the table of README.md; python run.py --cartesian
[--n 25] the comparison with a 3D Cartesian run at the same spacing.
"""

import dataclasses
import sys

import numpy as np

import pycsph as cs
from pycsph import cases, norms
from pycsph.analytic.radial import shock_radius, solve_radial

GAMMA = 1.4
R0 = 0.5
INSIDE, OUTSIDE = (1.0, 1.0), (0.125, 0.1)  # (rho, p)
T_END = 0.25
SIZE = 1.2
REFERENCE_CELLS = 4000


def reference(cells=REFERENCE_CELLS):
    """The spherical reference at t = 0.25 (RadialSolution: r, rho, u, p, e)."""
    return solve_radial(1.5, cells, T_END, ((INSIDE[0], 0.0, INSIDE[1]), (OUTSIDE[0], 0.0, OUTSIDE[1]), R0),
                        GAMMA, geometry="spherical")


def scene(n, scheme):
    """The (r, z) lattice with spacing 1/n, ring masses (Scene(geometry="rz"))."""
    sc = cs.Scene(geometry="rz", scheme=cases.scheme(scheme))
    inside = lambda x: np.hypot(x[:, 0], x[:, 1]) < R0
    sc.add_block(cs.IdealGas(gamma=GAMMA), lo=(0.0, -SIZE), hi=(SIZE, SIZE), dx=1.0 / n,
                 rho=lambda x: np.where(inside(x), INSIDE[0], OUTSIDE[0]),
                 p=lambda x: np.where(inside(x), INSIDE[1], OUTSIDE[1]))
    sc.set_boundary(0, hi="symmetry", bounds=(0.0, SIZE))
    sc.set_boundary(1, "symmetry", "symmetry", bounds=(-SIZE, SIZE))
    return sc


def shell_profile(radius, q, volume, width):
    """Volume-weighted averages of q in spherical shells of the given width (the average over
    directions; empty shells dropped)."""
    shell = np.floor(radius / width).astype(int)
    weight = np.bincount(shell, volume)
    keep = weight > 0
    return (np.nonzero(keep)[0] + 0.5) * width, np.bincount(shell, volume * q)[keep] / weight[keep]


def measure(sim, n, ref):
    """Errors L1(rho), L1(p) weighted by the ring volumes m/rho against the reference at each
    particle's spherical radius; the shock radius (half-height of the density jump of the shell
    averages, shells 1/n wide, pycsph.analytic.radial.shock_radius) against the reference's.
    Returns (radius, errors, metrics)."""
    radius = np.hypot(sim.x[0], sim.x[1])
    volume = sim.m / sim.rho
    r_shell, rho_shell = shell_profile(radius, sim.rho, volume, 1.0 / n)
    shock = shock_radius(r_shell, rho_shell, OUTSIDE[0])
    shock_ref = shock_radius(ref.r, ref.rho, OUTSIDE[0])
    errors = {"L1(rho)": norms.l1(sim.rho - np.interp(radius, ref.r, ref.rho), volume),
              "L1(p)": norms.l1(sim.p - np.interp(radius, ref.r, ref.p), volume)}
    metrics = {"shock radius": shock, "reference": shock_ref, "error": shock / shock_ref - 1.0}
    return radius, errors, metrics


@dataclasses.dataclass
class SphericalRun(cases.CaseRun):
    """A finished run: ``errors`` and ``metrics`` of :func:`measure`, ``radius`` the particles'
    spherical radii, ``ref`` the reference."""

    radius: np.ndarray
    ref: object

    title = "spherical Sod in r-z"

    @property
    def tag(self):
        return f"sod_spherical_rz_n{self.n}"

    def setup(self):
        return f", n = {self.n}, {self.sim.n} rings over [0, {SIZE}] x [-{SIZE}, {SIZE}], t = {self.t:.6g}"

    def findings(self):
        m = self.metrics
        return ["errors vs the spherical reference (ring-volume weighted): "
                + "  ".join(f"{k} {v:.3e}" for k, v in self.errors.items()),
                f"shock radius {m['shock radius']:.5f} (reference {m['reference']:.5f}, "
                f"relative difference {m['error']:+.2%})"]

    def plot(self, path):
        """Scatter of rho against the spherical radius with the reference line (PNG)."""
        from pycsph import plot
        return plot.radial(path, self.radius, self.sim.rho, self.ref.r, self.ref.rho,
                           title=f"{self.title}, {self.scheme}, n = {self.n}, t = {self.t:.4g}",
                           label=f"CSPH ({self.scheme})")


def run(n=50, scheme="tkc-muscl", t_end=None, threads=None, progress=False, ref=None):
    """Spherical Sod with n particles per unit length; returns a :class:`SphericalRun`. The
    reference is computed for t = 0.25 (or given as ``ref``, a :func:`reference`)."""
    if t_end is not None and float(t_end) != T_END:
        raise ValueError(f"sod_spherical_rz: the comparison is at t = {T_END} only")
    sim = cs.Simulation(scene(n, scheme), threads=threads, progress=progress)
    timing = cases.timed_run(sim, T_END)
    ref = reference() if ref is None else ref
    radius, errors, metrics = measure(sim, n, ref)
    return SphericalRun(n, scheme, sim, timing, errors, metrics, radius, ref)


def cartesian(n, ref=None):
    """The same problem in 3D Cartesian coordinates at the same spacing, for the comparison of
    README.md: the octant [0, 1.2]^3 with symmetry planes on all six faces, TKC-MUSCL, one
    thread. Returns (simulation, shock radius error, L1(rho) within R < 1.1, seconds)."""
    ref = reference() if ref is None else ref
    sc = cs.Scene(dim=3, scheme=cases.scheme("tkc-muscl"))
    inside = lambda x: np.linalg.norm(x, axis=1) < R0
    sc.add_block(cs.IdealGas(gamma=GAMMA), lo=(0.0,) * 3, hi=(SIZE,) * 3, dx=1.0 / n,
                 rho=lambda x: np.where(inside(x), INSIDE[0], OUTSIDE[0]),
                 p=lambda x: np.where(inside(x), INSIDE[1], OUTSIDE[1]))
    for axis in range(3):
        sc.set_boundary(axis, "symmetry", "symmetry", bounds=(0.0, SIZE))
    sim = cs.Simulation(sc, threads=1, progress=False)
    timing = cases.timed_run(sim, T_END)
    radius = np.linalg.norm(sim.x, axis=0)
    return sim, shell_error(sim, radius, n, ref), sphere_l1(sim, radius, ref), timing.wall


def shell_error(sim, radius, n, ref):
    """Relative error of the shock radius of the shell averages (as :func:`measure`)."""
    r_shell, rho_shell = shell_profile(radius, sim.rho, sim.m / sim.rho, 1.0 / n)
    return shock_radius(r_shell, rho_shell, OUTSIDE[0]) / shock_radius(ref.r, ref.rho, OUTSIDE[0]) - 1.0


def sphere_l1(sim, radius, ref, within=1.1):
    """L1(rho) over the particles with R < within (the same region in r-z and 3D)."""
    keep = radius < within
    return norms.l1((sim.rho - np.interp(radius, ref.r, ref.rho))[keep], (sim.m / sim.rho)[keep])


def table(schemes=("csph", "tkc-muscl"), resolutions=(50, 100)):
    """Print the table of README.md."""
    ref = reference()
    print("| scheme | n | particles | steps | shock radius (error) | L1(rho) | L1(p) | run time (s) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for scheme in schemes:
        for n in resolutions:
            r = run(n, scheme, threads=1, ref=ref)
            m, e = r.metrics, r.errors
            print(f"| {scheme} | {n} | {r.sim.n} | {r.sim.step} | {m['shock radius']:.4f} ({m['error']:+.2%}) | "
                  f"{e['L1(rho)']:.3e} | {e['L1(p)']:.3e} | {r.timing.wall:.1f} |", flush=True)


def compare_cartesian(n=25):
    """Print the r-z run beside the 3D octant at the same spacing (README.md)."""
    ref = reference()
    sim, error, l1, seconds = cartesian(n, ref)
    print(f"3D octant, n = {n}: {sim.n} particles, {sim.step} steps, {seconds:.1f} s, shock radius {error:+.2%}, "
          f"L1(rho) in R < 1.1 {l1:.3e}")
    r = run(n, "tkc-muscl", threads=1, ref=ref)
    print(f"r-z, n = {n}: {r.sim.n} particles, {r.sim.step} steps, {r.timing.wall:.1f} s, shock radius "
          f"{r.metrics['error']:+.2%}, L1(rho) in R < 1.1 {sphere_l1(r.sim, r.radius, ref):.3e}")


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table, "cartesian": compare_cartesian}))
