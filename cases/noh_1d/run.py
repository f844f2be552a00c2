"""Planar Noh problem: cold gas streaming into a rigid wall, against the exact solution.

Ideal gas, gamma = 5/3, rho = 1, p = 1e-6, u = -1 on (0, 1], a wall at x = 0,
t = 0.6: the exact plateau rho 4, p 4/3 behind a shock at x = 0.2
(``pycsph.analytic.noh``). The contact solver sees cold gas ahead of the
shock, where the acoustic impedance rho c goes to zero. Usage: python run.py
[--n 200] [--scheme tkc-muscl] [--out FILE.png]; python run.py --table prints
the table of README.md.
"""

import dataclasses
import sys

import numpy as np

from pycsph import Scene, Simulation, norms
from pycsph.errors import PhysicsError
from pycsph.analytic.noh import Noh, jump_residuals
from pycsph.cases import CaseRun, scheme as named_scheme, timed_run
from pycsph.materials import IdealGas

NOH = Noh(gamma=5.0 / 3.0, rho0=1.0, u0=1.0, p0=1e-6)
T_END = 0.6
LENGTH = 1.0  # the gas fills (0, LENGTH]; its free end moves to LENGTH - u0 t
FIELDS = ("rho", "u", "p", "e")


def window(t):
    """Where the run is compared at time t: from the wall to 3/4 of the way to the free end
    (the shock sits at D t, the free end at LENGTH - u0 t; its kernel deficit stays behind)."""
    return 0.0, 0.75 * (LENGTH - NOH.u0 * t)


@dataclasses.dataclass
class NohRun(CaseRun):
    """A finished Noh run (a :class:`pycsph.cases.CaseRun`).

    x, volume, profile : the particles of the window sorted by x, their volumes m/rho and
    rho, u, p, e; exact : the exact solution there. errors : L1 of rho, u, p, e in the window.
    metrics : the plateau (mean rho, u, p over the middle half of the shocked region), the
    shock position (the outermost half-height crossing of rho, between rho0 and the exact
    plateau) and its error against the distance travelled, the jump-condition residuals of
    the plateau and the measured shock speed (``jump_residuals``), the wall heating (rho and
    e of the particle at the wall against the plateau's), neighbour inversions (pairs of
    particles that have passed each other) and the smallest e.
    """

    x: np.ndarray
    volume: np.ndarray
    profile: dict
    exact: object

    title = "planar Noh problem"
    tag = "noh_1d"

    def setup(self):
        return f", n = {self.n}, {self.sim.n} particles, cfl = {self.sim.core.config()['cfl']:g}"

    def findings(self):
        m = self.metrics
        return [
            f"t = {self.t:.6g}: plateau rho {m['plateau rho']:.4f} ({m['plateau error']:+.2%} of "
            f"{NOH.plateau()[0]:.4g}), u {m['plateau u']:.2e}, p {m['plateau p']:.4f}; shock at "
            f"{m['shock x']:.4f} ({m['shock error']:+.2%} of its path)",
            f"jump residuals: mass {m['jump mass']:.2%}, momentum {m['jump momentum']:.2%}, "
            f"energy {m['jump energy']:.2%}; wall rho {m['wall rho']:.4f}, wall e excess "
            f"{m['wall heating']:+.2%}; inversions {m['inversions']}, min e {m['min e']:.3g}",
            "L1 error (volume-weighted): " + "  ".join(f"{k} {v:.3e}" for k, v in self.errors.items()),
        ]

    def plot(self, path):
        """Particle profiles and the exact solution in the window (PNG); returns the path."""
        from pycsph import plot
        fine = np.linspace(*window(self.t), 2001)
        return plot.profiles(path, self.x, self.profile, fine, NOH.sample(fine, self.t),
                             title=f"{self.title}, {self.scheme}, n = {self.n}, t = {self.t:.4g}",
                             label=f"CSPH ({self.scheme})")


def scene(n, settings):
    """Gas on (0, LENGTH] at spacing 1/n moving at -u0, a rigid wall at 0, free at the other end."""
    s = Scene(dim=1, scheme=settings)
    gas = IdealGas(gamma=NOH.gamma)
    s.add_block(gas, lo=(0.0,), hi=(LENGTH,), rho=NOH.rho0, p=NOH.p0, v=(-NOH.u0,), dx=1.0 / n)
    s.set_boundary(0, "rigid", "free", bounds=(0.0, 2.0 * LENGTH))
    return s


def shock_position(x, rho, half):
    """The outermost crossing of rho = half (x sorted), interpolated linearly."""
    above = np.nonzero(rho >= half)[0]
    if above.size == 0:
        return 0.0
    k = above[-1]
    if k + 1 >= x.size:
        return float(x[k])
    f = (rho[k] - half) / (rho[k] - rho[k + 1])
    return float(x[k] + f * (x[k + 1] - x[k]))


def measure(sim, t):
    """Profiles, errors and metrics of a finished run at time t (see NohRun)."""
    x_all = sim.x[0]
    by_id = np.argsort(sim.id)
    inversions = int(np.count_nonzero(np.diff(x_all[by_id]) <= 0.0))
    order = np.argsort(x_all)
    lo, hi = window(t)
    inside = order[(x_all[order] >= lo) & (x_all[order] <= hi)]
    x = x_all[inside]
    volume = (sim.m / sim.rho)[inside]
    profile = dict(rho=sim.rho[inside], u=sim.v[0][inside], p=sim.p[inside], e=sim.e[inside])
    exact = NOH.sample(x, t)
    errors = {k: norms.l1(profile[k] - getattr(exact, k), volume) for k in FIELDS}
    rho2, _, p2, e2 = NOH.plateau()
    path = NOH.shock_speed() * t
    xs = shock_position(x, profile["rho"], 0.5 * (NOH.rho0 + rho2))
    middle = (x > 0.25 * path) & (x < 0.75 * path)
    plateau = {k: float(np.mean(profile[k][middle])) for k in ("rho", "u", "p")}
    residuals = jump_residuals((NOH.rho0, -NOH.u0, NOH.p0),
                               (plateau["rho"], plateau["u"], plateau["p"]), xs / t, NOH.gamma)
    metrics = {
        "plateau rho": plateau["rho"], "plateau u": plateau["u"], "plateau p": plateau["p"],
        "plateau error": plateau["rho"] / rho2 - 1.0,
        "shock x": xs, "shock error": xs / path - 1.0,
        "jump mass": residuals[0], "jump momentum": residuals[1], "jump energy": residuals[2],
        "wall rho": float(profile["rho"][0]), "wall heating": float(profile["e"][0]) / e2 - 1.0,
        "inversions": inversions, "min e": float(sim.e.min()),
    }
    return x, volume, profile, exact, errors, metrics


def run(n=200, scheme="tkc-muscl", t_end=T_END, threads=None, progress=False):
    """Noh with n particle spacings per unit length; scheme a name of
    ``pycsph.cases.SCHEMES`` or a :class:`pycsph.Scheme`. Returns a :class:`NohRun`."""
    settings = named_scheme(scheme) if isinstance(scheme, str) else scheme
    name = scheme if isinstance(scheme, str) else "custom scheme"
    sim = Simulation(scene(n, settings), threads=threads, progress=progress,
                     metadata={"case": "noh_1d"})
    timing = timed_run(sim, t_end)
    x, volume, profile, exact, errors, metrics = measure(sim, sim.t)
    return NohRun(n, name, sim, timing, errors, metrics, x, volume, profile, exact)


def table(schemes=("csph", "tkc", "muscl", "tkc-muscl", "tkc-muscl-shock", "tkc-muscl-strong"),
          resolutions=(100, 200, 400, 800), threads=1):
    """Print plateau, shock position, jump residuals, wall heating and L1(rho) (README.md)."""
    print("| scheme | n | plateau rho | error | shock x | error | jump mass | jump mom. | "
          "jump energy | wall rho | wall e excess | inversions | min e | L1(rho) | order | "
          "run time (s) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name in schemes:
        previous = None
        for n in resolutions:
            try:
                r = run(n, name, threads=threads)
            except PhysicsError as err:  # a run the guards stop is a result of the table
                reason = str(err).split(" [")[0].split(" below the lowest")[0]
                print(f"| {name} | {n} | stopped: {reason} ||||||||||||||", flush=True)
                previous = None
                continue
            m = r.metrics
            order = "" if previous is None else \
                f"{norms.convergence_order(previous[0], previous[1], n, r.errors['rho']):.2f}"
            previous = (n, r.errors["rho"])
            print(f"| {name} | {n} | {m['plateau rho']:.4f} | {m['plateau error']:+.2%} | "
                  f"{m['shock x']:.4f} | {m['shock error']:+.2%} | {m['jump mass']:.2%} | "
                  f"{m['jump momentum']:.2%} | {m['jump energy']:.2%} | {m['wall rho']:.3f} | "
                  f"{m['wall heating']:+.1%} | {m['inversions']} | {m['min e']:.3g} | "
                  f"{r.errors['rho']:.3e} | {order} | {r.timing.wall:.2f} |", flush=True)


def spacing_density(x, m):
    """The density the particles' positions give, m_i over half the distance between the two
    neighbours in x (one-sided at the ends), in the particles' order."""
    order = np.argsort(x)
    xs = x[order]
    width = np.empty_like(xs)
    width[1:-1] = 0.5 * (xs[2:] - xs[:-2])
    width[0], width[-1] = xs[1] - xs[0], xs[-1] - xs[-2]
    out = np.empty_like(xs)
    out[order] = m[order] / width
    return out


def deficit(n=200, scheme="tkc-muscl-strong", k_h=None, times=(0.1, 0.2, 0.4, T_END), threads=1):
    """Print where the plateau deficit lies (docs/theory/strong-shocks.md, "The plateau deficit"):
    at each time the plateau's evolved rho, the spacing's rho (``spacing_density``), e, p and
    p / rho^gamma against exact; at the end the same by the time the shock reached each particle
    (t_s = x_0 / (u0 + D)). scheme a name of ``pycsph.cases.SCHEMES`` or a
    :class:`pycsph.Scheme`; ``k_h`` overrides its smoothing length factor."""
    settings = named_scheme(scheme) if isinstance(scheme, str) else scheme
    settings = settings if k_h is None else dataclasses.replace(settings, k_h=k_h)
    sim = Simulation(scene(n, settings), threads=threads, progress=False, log=None)
    x0 = np.empty(sim.n)
    x0[sim.id] = sim.x[0]
    rho2, _, p2, e2 = NOH.plateau()
    speed = NOH.shock_speed()
    s2 = p2 / rho2 ** NOH.gamma
    print("| t | evolved rho | spacing's rho | e | p | p / rho^gamma |")
    print("|---:|---:|---:|---:|---:|---:|")
    for t in times:
        sim.run(t)
        x, rho = sim.x[0], sim.rho
        spacing = spacing_density(x, sim.m)
        middle = (x > 0.25 * speed * t) & (x < 0.75 * speed * t)
        print(f"| {t:g} | {rho[middle].mean() / rho2 - 1:+.3%} | {spacing[middle].mean() / rho2 - 1:+.3%} | "
              f"{sim.e[middle].mean() / e2 - 1:+.3%} | {sim.p[middle].mean() / p2 - 1:+.3%} | "
              f"{np.mean(sim.p[middle] / rho[middle] ** NOH.gamma) / s2 - 1:+.3%} |", flush=True)
    shocked = x0[sim.id] / (NOH.u0 + speed)
    behind = sim.x[0] < 0.95 * speed * sim.t
    print("| shocked at t in | particles | evolved rho | spacing's rho | e |")
    print("|---|---:|---:|---:|---:|")
    edges = (0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.95 * sim.t)
    for lo, hi in zip(edges[:-1], edges[1:]):
        k = behind & (shocked >= lo) & (shocked < hi)
        if k.any():
            print(f"| {lo:g}-{hi:.3g} | {k.sum()} | {sim.rho[k].mean() / rho2 - 1:+.3%} | "
                  f"{spacing[k].mean() / rho2 - 1:+.3%} | {sim.e[k].mean() / e2 - 1:+.3%} |", flush=True)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table, "deficit": deficit}))
