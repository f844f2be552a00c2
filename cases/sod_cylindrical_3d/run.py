"""3D cylindrical Sod problem in a periodic slab against the 1D radial reference (METHOD sec. 14 #3).

Gas at rest in [-1, 1]^2 x [0, Lz], walls at x, y = -1 and 1, periodic in z,
gamma = 1.4: rho = 1, p = 1 for r = sqrt(x^2 + y^2) < 0.4 and rho = 0.125,
p = 0.1 outside. The slab holds nz = ceil(8 k_h) particle layers, so
Lz = nz dx >= 8 h. Particles on a cubic lattice of spacing 1/n, or with
``jitter`` > 0 displaced from it by uniform random offsets of up to
jitter * dx per axis (a disordered distribution). Compared at t = 0.25 with
the radial reference of cases/sod_cylindrical_2d (the same problem, no z
dependence). Usage: python run.py [--n 40] [--scheme tkc] [--jitter 0.3]
[--out FILE.png].
"""

import dataclasses
import math
import pathlib
import sys

import numpy as np

import pycsph as cs
from pycsph import _core, cases
from pycsph.lattice import cell_centres

# the same problem in the plane: its constants, reference, comparison and report
PLANE = cases.load("sod_cylindrical_2d", pathlib.Path(__file__).resolve().parents[1])
GAMMA, R0, INSIDE, OUTSIDE, T_END = PLANE.GAMMA, PLANE.R0, PLANE.INSIDE, PLANE.OUTSIDE, PLANE.T_END
SLAB_H = 8.0  # slab thickness in smoothing lengths (METHOD sec. 14 #3: >= 8 h)
# Width of the rings whose mean pressure locates the shock. shock_radius takes the post-shock
# level as the maximum over [0.95 r_f, r_f] (r_f the shock's foot, about 0.85), a window of
# 0.04: the rings must be several times narrower, at every resolution. Rings of width 1/n
# leave one ring in the window at n = 20 and 1.6 at n = 40, and the half-height level then
# falls into the foot (tkc-muscl on the lattice, n = 20: +4.7 % with rings of 1/n, +1.3 % with
# rings of 0.0125, measured).
RING_WIDTH = 0.01


def positions(n, nz, jitter, seed, full=False):
    """Cubic lattice of spacing 1/n over [0, 1]^2 x [0, nz/n] ([-1, 1]^2 x [0, nz/n] with
    ``full``), each particle moved by a uniform random offset in [-jitter, jitter] dx per
    axis (none for jitter = 0)."""
    dx = 1.0 / n
    lo = -1.0 if full else 0.0
    x, _ = cell_centres((lo, lo, 0.0), (1.0, 1.0, nz * dx), dx)
    if jitter > 0.0:
        rng = np.random.default_rng(seed)
        x = x + jitter * dx * (2.0 * rng.random(x.shape) - 1.0)
        x[:, 2] = np.mod(x[:, 2], nz * dx)  # periodic axis: back into [0, Lz)
    return x


def scene(n, scheme, jitter=0.0, seed=1, full=False):
    """Scene with spacing 1/n, periodic in z: the quarter [0, 1]^2 with walls at x, y = 0
    (symmetry planes) and 1, or with ``full`` the square [-1, 1]^2 with walls at x, y = +-1;
    returns (scene, nz)."""
    if not 0.0 <= jitter < 0.5:
        raise ValueError(f"sod_cylindrical_3d: jitter = {jitter!r} must be in [0, 0.5) "
                         "(particles must stay inside the walls)")
    sim_k_h = scheme.k_h if scheme.k_h is not None else _library_k_h(scheme)
    nz = int(math.ceil(SLAB_H * sim_k_h - 1e-9))
    x = positions(n, nz, jitter, seed, full)
    inside = np.hypot(x[:, 0], x[:, 1]) < R0
    rho = np.where(inside, INSIDE[0], OUTSIDE[0])
    sc = cs.Scene(dim=3, scheme=scheme)
    sc.add_particles(cs.IdealGas(gamma=GAMMA), x=x, m=rho / n**3, rho=rho,
                     p=np.where(inside, INSIDE[1], OUTSIDE[1]))
    lo = -1.0 if full else 0.0
    sc.set_boundary(0, "wall", "wall", bounds=(lo, 1.0))
    sc.set_boundary(1, "wall", "wall", bounds=(lo, 1.0))
    sc.set_boundary(2, "periodic", "periodic", bounds=(0.0, nz / n))
    return sc, nz


def _library_k_h(scheme):
    """The library's 3D default k_h for a scheme: the settings it resolves (no Simulation
    is made, so the options of a pycsph.io.session block stay for the case's own)."""
    settings = cs.Scene(dim=3, scheme=scheme).settings()
    return float(_core.Simulation(_core.Context(), 3, settings).config()["k_h"])


@dataclasses.dataclass
class Slab3DRun(PLANE.CylindricalRun):
    """A finished run: the simulation, the reference and the measured errors.

    ``errors`` and ``metrics``: those of ``PLANE.compare`` at each particle's cylindrical
    radius (rings of width :data:`RING_WIDTH`); ``jitter``, ``full`` and ``nz`` the layout.
    """

    jitter: float
    full: bool
    nz: int

    title = "3D cylindrical Sod (periodic slab)"

    @property
    def tag(self):
        return (f"sod_cylindrical_3d_n{self.n}" + (f"_jitter{self.jitter:g}" if self.jitter else "")
                + ("_full" if self.full else ""))

    @property
    def layout(self):
        return f"jittered lattice ({self.jitter:.0%} of dx)" if self.jitter else "cubic lattice"

    @property
    def variant(self):
        return f", {self.layout}"

    @property
    def domain(self):
        return f"{'[-1, 1]^2' if self.full else '[0, 1]^2'} x {self.nz} layers"


def run(n=40, scheme="tkc", t_end=None, threads=None, progress=False, jitter=0.0, seed=1,
        full=False):
    """Cylindrical Sod in a periodic slab with n particles per unit length (n^2 nz in
    the quarter, (2n)^2 nz with ``full``); returns a :class:`Slab3DRun`. The
    reference exists for t = 0.25 only."""
    t_end = T_END if t_end is None else float(t_end)
    if t_end != T_END:
        raise ValueError(f"sod_cylindrical_3d: the reference is for t = {T_END} only")
    sc, nz = scene(n, cases.scheme(scheme), jitter, seed, full)
    sim = cs.Simulation(sc, threads=threads, progress=progress)
    h_over_dx = float(np.median(sim.h / np.cbrt(sim.m / sim.rho)))
    timing = cases.timed_run(sim, t_end)
    r, p, volume, ref, errors, metrics = PLANE.compare(sim, RING_WIDTH)
    return Slab3DRun(n, scheme, sim, timing, errors, metrics, h_over_dx, r, p, volume, ref,
                     float(jitter), bool(full), nz)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__]))
