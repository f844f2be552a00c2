"""2D cylindrical Sod problem against a 1D radial reference (METHOD sec. 14 #3, in 2D).

Gas at rest in the square [-1, 1]^2 closed by walls, gamma = 1.4: rho = 1,
p = 1 for r < 0.4 and rho = 0.125, p = 0.1 outside, on a square lattice;
compared at t = 0.25 (no wave reaches the walls) with reference.csv, the
radially symmetric solution on 8000 cells (REFERENCE.md). Usage: python
run.py [--n 50] [--scheme tkc-muscl] [--out FILE.png]; python run.py
--table prints the table of README.md.
"""

import dataclasses
import pathlib
import sys

import numpy as np

import pycsph as cs
from pycsph import cases, norms
from pycsph.analytic.radial import shock_radius

GAMMA = 1.4
R0 = 0.4
INSIDE, OUTSIDE = (1.0, 1.0), (0.125, 0.1)  # (rho, p)
T_END = 0.25
REFERENCE = pathlib.Path(__file__).with_name("reference.csv")


def reference():
    """The radial reference at t = 0.25: dict of arrays r, rho, u, p, e."""
    data = np.loadtxt(REFERENCE, delimiter=",")
    return dict(zip(("r", "rho", "u", "p", "e"), data.T))


def radial_profile(r, q, volume, width):
    """Volume-weighted averages of q in rings of the given width (empty rings dropped)."""
    ring = np.floor(r / width).astype(int)
    weight = np.bincount(ring, volume)
    keep = weight > 0
    mean = np.bincount(ring, volume * q)[keep] / weight[keep]
    return (np.nonzero(keep)[0] + 0.5) * width, mean


def scene(n, scheme):
    """Square lattice with spacing 1/n over [-1, 1]^2, walls on all sides."""
    sc = cs.Scene(dim=2, scheme=scheme)
    inside = lambda x: np.hypot(x[:, 0], x[:, 1]) < R0
    sc.add_block(cs.IdealGas(gamma=GAMMA), lo=(-1.0, -1.0), hi=(1.0, 1.0), dx=1.0 / n,
                 rho=lambda x: np.where(inside(x), INSIDE[0], OUTSIDE[0]),
                 p=lambda x: np.where(inside(x), INSIDE[1], OUTSIDE[1]))
    for axis in (0, 1):
        sc.set_boundary(axis, "wall", "wall", bounds=(-1.0, 1.0))
    return sc


def compare(sim, ring_width):
    """The run against the reference at each particle's cylindrical radius r = |(x, y)|
    (README.md, "Measures"): volume-weighted L2 and L1 errors of p and rho over all
    particles, and the shock radius of the ring averages of p in rings of ``ring_width``
    (``pycsph.analytic.radial.shock_radius``) against the reference's. Returns
    (r, p, volume, ref, errors, metrics)."""
    r = np.hypot(sim.x[0], sim.x[1])
    p, rho = sim.p.copy(), sim.rho.copy()
    volume = sim.m / rho
    ref = reference()
    errors = {
        "L2(p)": norms.l2(p - np.interp(r, ref["r"], ref["p"]), volume),
        "L1(p)": norms.l1(p - np.interp(r, ref["r"], ref["p"]), volume),
        "L1(rho)": norms.l1(rho - np.interp(r, ref["r"], ref["rho"]), volume),
    }
    r_ring, p_ring = radial_profile(r, p, volume, ring_width)
    radius = shock_radius(r_ring, p_ring, OUTSIDE[1])
    radius_ref = shock_radius(ref["r"], ref["p"], OUTSIDE[1])
    metrics = {"shock radius": radius, "reference shock radius": radius_ref,
               "shock radius error": radius / radius_ref - 1.0,
               "min rho": float(rho.min()), "min p": float(p.min())}
    return r, p, volume, ref, errors, metrics


@dataclasses.dataclass
class CylindricalRun(cases.CaseRun):
    """A finished run: the simulation, the reference and the measured errors.

    ``errors`` and ``metrics`` are those of :func:`compare` (rings of width 1/n);
    ``r``, ``p`` and ``volume`` the particles' radii, pressures and volumes m/rho;
    ``h_over_dx`` the initial smoothing length over the spacing.
    """

    h_over_dx: float
    r: np.ndarray
    p: np.ndarray
    volume: np.ndarray
    ref: dict

    title = "2D cylindrical Sod"

    @property
    def tag(self):
        return f"sod_cylindrical_2d_n{self.n}"

    @property
    def variant(self):
        """What sets the run apart, after the scheme name: ", ..." or empty (here)."""
        return ""

    @property
    def domain(self):
        return "[-1, 1]^2"

    def setup(self):
        return f"{self.variant}, h/dx = {self.h_over_dx:.3g}"

    def findings(self):
        m = self.metrics
        return [
            f"n = {self.n} (spacing {1 / self.n:.4g}) over {self.domain}, {self.sim.n} particles, "
            f"t = {self.t:.6g}",
            "errors vs the radial reference (volume-weighted): "
            + "  ".join(f"{k} {v:.3e}" for k, v in self.errors.items()),
            f"shock radius {m['shock radius']:.5f} (reference {m['reference shock radius']:.5f}, "
            f"relative difference {m['shock radius error']:+.2%})",
            f"min rho {m['min rho']:.4g}  min p {m['min p']:.4g}",
        ]

    def plot(self, path):
        """Scatter of p against r with the reference line (PNG); returns the path."""
        from pycsph import plot
        return plot.radial(path, self.r, self.p, self.ref["r"], self.ref["p"],
                           title=f"{self.title}, {self.scheme}{self.variant}, n = {self.n}, "
                           f"t = {self.t:.4g}", label=f"CSPH ({self.scheme})")


def run(n=50, scheme="tkc-muscl", t_end=None, threads=None, progress=False):
    """Cylindrical Sod with n particles per unit length ((2n)^2 in all); returns a
    :class:`CylindricalRun`. The reference exists for t = 0.25 only."""
    t_end = T_END if t_end is None else float(t_end)
    if t_end != T_END:
        raise ValueError(f"sod_cylindrical_2d: the reference is for t = {T_END} only")
    sim = cs.Simulation(scene(n, cases.scheme(scheme)), threads=threads, progress=progress)
    h_over_dx = float(np.median(sim.h / np.sqrt(sim.m / sim.rho)))
    timing = cases.timed_run(sim, t_end)
    r, p, volume, ref, errors, metrics = compare(sim, 1.0 / n)
    return CylindricalRun(n, scheme, sim, timing, errors, metrics, h_over_dx, r, p, volume, ref)


def table(schemes=("csph", "tkc", "tkc-muscl"), resolutions=(25, 50, 100), threads=None):
    """Print errors, shock radii and run times (README.md)."""
    print("| scheme | n | particles | L2(p) | L1(p) | L1(rho) | shock radius (error) | "
          "run time (s) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for name in schemes:
        for n in resolutions:
            r = run(n, name, threads=threads)
            e, m = r.errors, r.metrics
            print(f"| {name} | {n} | {r.sim.n} | {e['L2(p)']:.3e} | {e['L1(p)']:.3e} | "
                  f"{e['L1(rho)']:.3e} | {m['shock radius']:.4f} ({m['shock radius error']:+.2%}) | "
                  f"{r.timing.wall:.1f} |", flush=True)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table}))
