"""A piston driven at constant speed into gas at rest: prescribed particles against the exact shock (docs/boundaries.md).

Ideal gas (gamma = 1.4, rho = 1, p = 1) at rest in 0 < x < 1, closed by a
symmetry plane at x = 1; a piston of prescribed particles (a gas a million
times denser, so that its impedance is a thousand times the gas's) fills
x < 0 and moves at U = 0.5 into the gas. Exact: a shock runs ahead of the
piston at the speed of the piston problem's Rankine-Hugoniot solution, with
the gas behind it at rest relative to the piston (the right half of the
Riemann problem (rho, 2U, p) | (rho, 0, p)). The piston's work on the gas
closes the energy balance. ``dim=2``: the same in a channel periodic in y.
Usage: python run.py [--n 400] [--dim 1] [--scheme tkc-muscl] [--out FILE.png];
python run.py --table prints the README table.
"""

import dataclasses
import sys

import numpy as np

import pycsph as cs
from pycsph import cases
from pycsph.analytic import riemann

GAMMA, RHO, P0 = 1.4, 1.0, 1.0
SPEED = 0.5                  # the piston speed: a shock of pressure ratio 1.76, Mach 1.29
PISTON_DENSITY = 1.0e6       # the piston's impedance rho c is sqrt(1e6) = 1000 times the gas's
LAYERS = 4                   # piston particles through its thickness: more than the kernel's reach
T_END = 0.3                  # the shock is at x = 0.53, well inside the gas
GAS = cs.IdealGas(gamma=GAMMA, name="gas")
PISTON = cs.Prescribed(cs.IdealGas(gamma=GAMMA), name="piston")
WIDTH_2D = 0.1               # the channel's width in y in 2D (periodic)


def exact(speed=SPEED):
    """(shock speed, rho, u, p) behind the shock: the right half of (rho, 2U, p) | (rho, 0, p)."""
    prof = riemann.sample((RHO, 2.0 * speed, P0), (RHO, 0.0, P0), GAMMA, [0.0], 1.0)
    return prof.wave_speeds[4], prof.rho_star_r, prof.u_star, prof.p_star


def scene(n, dim=1, scheme="tkc-muscl", speed=SPEED):
    """n gas particles across 0 < x < 1 (spacing 1/n), the piston's LAYERS in -LAYERS/n < x < 0."""
    sc = cs.Scene(dim=dim, scheme=cases.scheme(scheme))
    dx = 1.0 / n
    if dim == 1:
        lo, hi = (0.0,), (1.0,)
        plo = (-LAYERS * dx,)
    else:
        lo, hi = (0.0, 0.0), (1.0, WIDTH_2D)
        plo = (-LAYERS * dx, 0.0)
        sc.set_boundary(1, "periodic", "periodic", bounds=(0.0, WIDTH_2D))
    sc.add_block(GAS, lo, hi, rho=RHO, p=P0, dx=dx)
    piston_hi = (0.0,) + hi[1:]
    # the piston's pressure is the gas's: at rest nothing moves; its own state never changes
    sc.add_block(PISTON, plo, piston_hi, rho=PISTON_DENSITY * RHO, p=P0, dx=dx,
                 v=(speed,) + (0.0,) * (dim - 1))
    sc.set_boundary(0, "free", "symmetry", bounds=(-1.0, 1.0))
    return sc


def measure(sim, n, speed):
    """Shock position (where p crosses the mean of p0 and the exact p*), and the mean rho, u, p
    of the gas between the piston and the shock, 3 spacings from the piston and 6 behind the shock."""
    gas = sim.mat == 0
    x, p = sim.x[0][gas], sim.p[gas]
    order = np.argsort(x)
    x, p = x[order], p[order]
    rho, u = sim.rho[gas][order], sim.v[0][gas][order]
    _, _, _, p_star = exact(speed)
    half = 0.5 * (P0 + p_star)
    above = np.nonzero(p > half)[0]
    k = above.max()  # the last particle above the half level; interpolate to the next
    x_shock = x[k] + (x[k + 1] - x[k]) * (p[k] - half) / (p[k] - p[k + 1])
    x_piston = speed * sim.t
    dx = 1.0 / n
    plateau = (x > x_piston + 3 * dx) & (x < x_shock - 6 * dx)
    return x_shock, rho[plateau].mean(), u[plateau].mean(), p[plateau].mean()


@dataclasses.dataclass
class PistonRun(cases.CaseRun):
    """A finished piston run; history rows are (t, shock position)."""

    dim: int
    speed: float
    history: np.ndarray

    title = "piston into gas at rest"
    tag = "piston_1d"

    def setup(self):
        return (f", {self.dim}D, piston speed {self.speed:g}, {self.n} gas particles across the tube, "
                f"t = {self.t:.4g}")

    def findings(self):
        e, m = self.errors, self.metrics
        return [f"shock speed {m['shock speed']:.5f} (exact {m['exact shock speed']:.5f}, "
                f"error {e['shock speed']:.2e}); behind it rho {m['rho']:.5f}, u {m['u']:.5f}, "
                f"p {m['p']:.5f} (errors {e['rho']:.2e}, {e['u']:.2e}, {e['p']:.2e})",
                f"piston work {m['work']:.6g}, energy balance closes to {e['energy drift']:.1e}"]

    def plot(self, path):
        """Density, velocity and pressure against x with the exact profile (PNG)."""
        from pycsph.plot import figure as _figure, save as _save
        fig, axes = _figure(1, 3, 13.0, 4.0)
        sim = self.sim
        gas = sim.mat == 0
        x = sim.x[0][gas]
        s, rho, u, p = exact(self.speed)
        xs = np.linspace(0.0, 1.0, 801)
        behind = (xs > self.speed * sim.t) & (xs < s * sim.t)
        for ax, (name, field, star, ahead) in zip(axes[0], (("rho", sim.rho, rho, RHO),
                                                            ("u", sim.v[0], u, 0.0),
                                                            ("p", sim.p, p, P0))):
            ax.plot(x, field[gas], ".", ms=2, label="csph")
            ax.plot(xs[xs > self.speed * sim.t], np.where(behind, star, ahead)[xs > self.speed * sim.t], "k-",
                    lw=0.8, label="exact")
            ax.set_xlabel("x")
            ax.set_title(name)
        axes[0, 0].legend(fontsize="small")
        fig.suptitle(f"{self.title}, {self.scheme}, {self.dim}D, n = {self.n}, t = {sim.t:.3g}")
        return _save(fig, path)


def run(n=400, scheme="tkc-muscl", t_end=None, threads=None, progress=False, dim=1, speed=SPEED):
    """The piston run with n gas particles across the tube; returns a :class:`PistonRun`.
    The shock speed is the slope of the shock position between t_end / 2 and t_end."""
    t_end = T_END if t_end is None else float(t_end)
    sim = cs.Simulation(scene(n, dim, scheme, speed), threads=threads, progress=progress)
    history = []
    timing = cases.sampled_run(sim, t_end, 2, lambda: history.append((sim.t, measure(sim, n, speed)[0])))
    (t1, x1), (t2, x2) = history
    _, rho, u, p = measure(sim, n, speed)
    s_exact, rho_x, u_x, p_x = exact(speed)
    shock_speed = (x2 - x1) / (t2 - t1)
    drift = sim.drift()
    metrics = {"shock speed": shock_speed, "exact shock speed": s_exact, "rho": rho, "u": u, "p": p,
               "work": sim.stats()["work"]}
    errors = {"shock speed": shock_speed / s_exact - 1.0, "rho": rho / rho_x - 1.0, "u": u / u_x - 1.0,
              "p": p / p_x - 1.0, "energy drift": drift["energy"]}
    return PistonRun(n, scheme, sim, timing, errors, metrics, dim, speed, np.array(history))


def table(schemes=("csph", "tkc-muscl"), resolutions=(200, 400, 800), threads=1):
    """Print the README table: shock speed and post-shock state errors, energy balance."""
    print("| scheme | dim | n | shock speed error | rho error | u error | p error | energy balance | "
          "run time (s) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for dim, ns in ((1, resolutions), (2, resolutions[:2])):
        for name in schemes:
            for n in ns:
                r = run(n, name, threads=threads, dim=dim)
                e = r.errors
                print(f"| {name} | {dim} | {n} | {e['shock speed']:.2e} | {e['rho']:.2e} | {e['u']:.2e} | "
                      f"{e['p']:.2e} | {e['energy drift']:.1e} | {r.timing.wall:.2f} |", flush=True)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table}))
