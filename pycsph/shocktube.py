"""1D Riemann problems between walls, run and compared with the exact solution.

A :class:`ShockTube` is two constant states meeting at x0, compared with the
exact solution (``pycsph.analytic.riemann``) on a window ``view``. The tube is
closed by rigid walls (METHOD sec. 9.2), by default at the window ends. A
wall next to moving gas sends a wave into it (the Riemann problem of the gas
and its mirror image); where that wave would enter the window before the end
time, or the Riemann fan would pass the window end, the wall is moved outward,
so the window sees the Riemann problem on an unbounded line as the exact
solution assumes. Walls sit a whole number of particle spacings from x0.
"""

import dataclasses
import math

import numpy as np

from . import norms
from .analytic import riemann
from .cases import CaseRun, scheme as named_scheme, timed_run
from .io.metadata import riemann_metadata
from .materials import IdealGas
from .scene import Scene
from .scheme import Scheme
from .simulation import Simulation

__all__ = ["ShockTube", "TubeRun", "run_tube"]

FIELDS = ("rho", "u", "p", "e")

# Spacings kept between a wall's wave head and the window (or the fan's head and
# a wall) at t_end: the numerical shock head runs 2-7 spacings ahead of the
# exact one (measured, Sod at 1/200..1/800, to 1e-3 of the jump).
_MARGIN_SPACINGS = 8


@dataclasses.dataclass(frozen=True)
class ShockTube:
    """A 1D Riemann problem of an ideal gas.

    Parameters
    ----------
    left, right : (rho, u, p)
        The states left and right of x0.
    x0 : float
        Initial discontinuity.
    view : (lo, hi)
        Window where the solution is compared (and, by default, the walls).
    t_end : float
        End time.
    gamma : float
    """

    left: tuple
    right: tuple
    x0: float
    view: tuple
    t_end: float
    gamma: float = 1.4

    def exact(self, x, t=None):
        """Exact solution (a ``riemann.RiemannProfile``) at positions x, time t (default t_end)."""
        return riemann.sample(self.left, self.right, self.gamma, x, self.t_end if t is None else t,
                              x0=self.x0)

    def _extent(self, side, t_end, dx):
        """Distance from x0 to the wall on `side` (-1 left, +1 right), before rounding to dx."""
        rho, u, p = state = self.left if side < 0 else self.right
        outer = 0 if side < 0 else -1  # index of the outermost wave on this side
        margin = _MARGIN_SPACINGS * dx
        window = side * (self.view[outer] - self.x0)
        fan = side * self.exact([self.x0], t_end).wave_speeds[outer] * t_end
        extent = window if fan <= window else fan + margin
        if u != 0.0:  # the wall problem (mirror image | gas) sends a wave into the gas
            mirror = (rho, -u, p)
            pair = (mirror, state) if side < 0 else (state, mirror)
            head = riemann.sample(*pair, self.gamma, [0.0], 1.0).wave_speeds[-1 - outer]
            extent = max(extent, window + max(0.0, -side * head * t_end) + margin)
        return extent

    def walls(self, dx_left, dx_right, t_end=None):
        """Wall positions: the window ends, moved out by whole spacings where needed."""
        t_end = self.t_end if t_end is None else t_end
        return tuple(self.x0 + side * math.ceil(self._extent(side, t_end, dx) / dx - 1e-9) * dx
                     for side, dx in ((-1, dx_left), (1, dx_right)))

    def scene(self, n, scheme, equal_mass=False, t_end=None):
        """Scene with n particle spacings across the window.

        Equal spacing (view length / n) on both sides; with ``equal_mass`` the
        right side gets the left side's particle mass instead.
        """
        dx_left = (self.view[1] - self.view[0]) / n
        dx_right = dx_left * self.left[0] / self.right[0] if equal_mass else dx_left
        wall_lo, wall_hi = self.walls(dx_left, dx_right, t_end)
        scene = Scene(dim=1, scheme=scheme)
        gas = IdealGas(gamma=self.gamma)
        for (rho, u, p), lo, hi, dx in ((self.left, wall_lo, self.x0, dx_left),
                                        (self.right, self.x0, wall_hi, dx_right)):
            scene.add_block(gas, lo=(lo,), hi=(hi,), rho=rho, p=p, v=(u,), dx=dx)
        scene.set_boundary(0, "symmetry", "symmetry", bounds=(wall_lo, wall_hi))
        return scene


@dataclasses.dataclass
class TubeRun(CaseRun):
    """A finished shock-tube run, compared with the exact solution in the window
    (a :class:`pycsph.cases.CaseRun`).

    Attributes
    ----------
    tube, equal_mass : the setup
    h_over_dx : initial smoothing length over particle spacing, h / (m/rho)
    x, volume : positions and volumes m/rho of the particles in the window, sorted by x
    profile : dict of the particle values of rho, u, p, e (same order)
    exact : riemann.RiemannProfile at x
    errors : dict of the volume-weighted L1 errors of rho, u, p, e
    metrics : dict of further measured numbers (name: value) shown by :meth:`lines`;
        starts with the smallest density and pressure in the window
    title, tag : description and file-name stem, set by the case
    """

    tube: ShockTube
    equal_mass: bool
    h_over_dx: float
    x: np.ndarray
    volume: np.ndarray
    profile: dict
    exact: object

    title = "shock tube"
    tag = "shock_tube"

    @property
    def walls(self):
        """Positions of the two walls."""
        return self.sim.scene.boundary(0)[2]

    def setup(self):
        return f", h/dx = {self.h_over_dx:.3g}, cfl = {self.sim.core.config()['cfl']:g}"

    def findings(self):
        """Resolution and walls, L1 errors, metrics."""
        lo, hi = self.tube.view
        spacing = "equal mass" if self.equal_mass else "equal spacing"
        return [
            f"n = {self.n} ({spacing} {(hi - lo) / self.n:.4g} on the left) across "
            f"[{lo:g}, {hi:g}], {self.sim.n} particles, walls at {self.walls[0]:.6g} and "
            f"{self.walls[1]:.6g}, t = {self.t:.6g}",
            "L1 error (volume-weighted): " + "  ".join(f"{k} {v:.3e}" for k, v in self.errors.items()),
            "  ".join(f"{k} {v:.4g}" for k, v in self.metrics.items()),
        ]

    def plot(self, path):
        """Particle profiles and the exact solution in the window (PNG); returns the path."""
        from . import plot
        fine = np.linspace(*self.tube.view, 2001)
        return plot.profiles(path, self.x, self.profile, fine, self.tube.exact(fine, self.t),
                             title=f"{self.title}, {self.scheme}, n = {self.n}, t = {self.t:.4g}",
                             label=f"CSPH ({self.scheme})")


def run_tube(tube, n, scheme="tkc-muscl", equal_mass=False, t_end=None, threads=None,
             progress=False, cfl=None, k_h=None):
    """Run a ShockTube with n spacings across its window and a scheme, a name of
    ``pycsph.cases.SCHEMES`` or a :class:`~pycsph.Scheme`, at its Courant number
    and smoothing length factor or at ``cfl`` and ``k_h``; returns a :class:`TubeRun`.
    The simulation's metadata marks the tube (``pycsph.io.riemann_metadata``), so that
    ``pycsph plot`` draws the exact solution on its snapshots."""
    t_end = tube.t_end if t_end is None else float(t_end)
    overrides = {key: value for key, value in (("cfl", cfl), ("k_h", k_h)) if value is not None}
    if isinstance(scheme, Scheme):
        settings, scheme = dataclasses.replace(scheme, **overrides), "custom scheme"
    else:
        settings = named_scheme(scheme, **overrides)
    sim = Simulation(tube.scene(n, settings, equal_mass, t_end), threads=threads,
                     progress=progress, metadata=riemann_metadata(
                         tube.left, tube.right, tube.gamma, tube.x0, tube.view))
    h_over_dx = float(np.median(sim.h * sim.rho / sim.m))
    timing = timed_run(sim, t_end)
    x = sim.x[0]
    order = np.argsort(x)
    inside = order[(x[order] >= tube.view[0]) & (x[order] <= tube.view[1])]
    volume = (sim.m / sim.rho)[inside]
    profile = dict(rho=sim.rho[inside], u=sim.v[0][inside], p=sim.p[inside], e=sim.e[inside])
    x = x[inside]
    exact = tube.exact(x, t_end)
    errors = {k: norms.l1(profile[k] - getattr(exact, k), volume) for k in FIELDS}
    metrics = {"min rho": float(profile["rho"].min()), "min p": float(profile["p"].min())}
    return TubeRun(n, scheme, sim, timing, errors, metrics, tube, equal_mass, h_over_dx, x,
                   volume, profile, exact)
