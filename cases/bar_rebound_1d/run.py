"""Two elastic bars collide and part again: open interfaces between bodies (METHOD sec. 3.3; docs/theory/contact.md).

Two equal bars of a linear elastic solid (copper's rho0, c0, G = 45 GPa, no
yield), length L = 0.1 m each, meet at a closing speed of 2 V, V = 20 m/s.
Exact (linear elasticity, uniaxial strain): a compression wave runs to each
free end and back; at t = 2L/C_l the interface is unloaded and both bars
leave with their velocities reversed, -V and +V, and stay apart. Each bar is
its own material (a copy of the same solid), so the interface between them
is open (Scheme(interfaces="open"), the default); with "bonded" the bars
stick. ``wall="rigid"``: the left bar alone against a rigid wall at x = 0,
the mirror image of the two-bar problem (docs/boundaries.md), which must give
the same numbers; ``wall="symmetry"``: against a symmetry plane, to which the
bar sticks; ``wall="anvil"``: against an anvil of prescribed particles at rest
(a million times denser), which acts as a rigid wall. Usage: python run.py
[--n 200] [--scheme tkc-muscl] [--wall rigid]
[--out FILE.png]; python run.py --table prints the README table.
"""

import dataclasses
import sys

import numpy as np

import pycsph as cs
from pycsph import cases
from pycsph.analytic import elastic

RHO0, C0, G = 8930.0, 3940.0, 45.0e9
C_L = float(elastic.longitudinal_speed(RHO0 * C0 ** 2, G, RHO0))
LENGTH = 0.1          # each bar (m)
SPEED = 20.0          # each bar's speed toward the other (m/s): strain V / C_l = 4e-3
T_REBOUND = 2.0 * LENGTH / C_L
T_END = 2.0 * T_REBOUND
SAMPLES = 40
ANVIL_DENSITY = 1.0e6 * RHO0  # its impedance is a million times the bar's: a rigid anvil
ANVIL_LAYERS = 4              # anvil particles through its thickness, more than the kernel's reach


def bars():
    """The two bars' materials: one solid, two material objects (two bodies)."""
    solid = cs.LinearElastic(rho0=RHO0, c0=C0, shear_modulus=G, name="left bar")
    return solid, dataclasses.replace(solid, name="right bar")


def scene(n, scheme="tkc-muscl", interfaces="open", wall=None):
    """n particles per bar, spacing L/n; the bars' ends touch at x = 0 at t = 0. With a wall
    kind, only the left bar, against that wall at x = 0."""
    sc = cs.Scene(dim=1, scheme=cases.scheme(scheme, interfaces=interfaces))
    dx = LENGTH / n
    if wall == "anvil":
        solid = bars()[0]
        anvil = cs.Prescribed(dataclasses.replace(solid, rho0=ANVIL_DENSITY, name=""), name="anvil")
        x = (np.arange(ANVIL_LAYERS) + 0.5) * dx
        sc.add_particles(anvil, x=x.reshape(-1, 1), m=np.full(ANVIL_LAYERS, ANVIL_DENSITY * dx),
                         rho=ANVIL_DENSITY, e=0.0)
    elif wall is not None:
        sc.set_boundary(0, "free", wall, bounds=(-2.0 * LENGTH, 0.0))
    for side, mat in zip((-1.0, 1.0) if wall is None else (-1.0,), bars()):
        x = side * (np.arange(n) + 0.5) * dx
        sc.add_particles(mat, x=x.reshape(-1, 1), m=np.full(n, RHO0 * dx), rho=RHO0, e=0.0,
                         v=(-side * SPEED,))
    return sc


@dataclasses.dataclass
class ReboundRun(cases.CaseRun):
    """A finished collision; history rows are (t, u_left/V, u_right/V, kinetic/E0, gap/dx)."""

    interfaces: str
    wall: object
    history: np.ndarray

    title = "elastic bar rebound"
    tag = "bar_rebound_1d"

    def setup(self):
        against = f", against a {self.wall} wall" if self.wall else f", interfaces {self.interfaces}"
        return f"{against}, {self.n} particles per bar, t = {self.t:.4g} (rebound at {T_REBOUND:.4g})"

    def findings(self):
        m = self.metrics
        return [f"rebound velocity {m['rebound']:.4f} of the impact speed (exact 1), kinetic energy "
                f"kept {m['kinetic']:.2%}; gap at the end {m['gap end/dx']:.1f} spacings "
                f"(exact {m['gap exact/dx']:.1f})", self.drift_line()]

    def plot(self, path):
        """Bar velocities and kinetic energy against time (PNG)."""
        from pycsph.plot import figure as _figure, save as _save
        fig, axes = _figure(1, 2, 10.0, 4.0)
        h = self.history
        ax = axes[0, 0]
        ax.plot(h[:, 0] / T_REBOUND, h[:, 1], label="u left / V")
        ax.plot(h[:, 0] / T_REBOUND, -h[:, 2], label="-u right / V")
        # exact: the loading wave stops the bar behind it, the unloading wave sends it back at -V
        ax.plot(h[:, 0] / T_REBOUND, np.maximum(1.0 - 2.0 * h[:, 0] / T_REBOUND, -1.0), "k:",
                label="exact")
        ax.set_xlabel("t / (2 L / C_l)")
        ax.legend(fontsize="small")
        ax = axes[0, 1]
        ax.plot(h[:, 0] / T_REBOUND, h[:, 3], label="kinetic / E0")
        ax.plot(h[:, 0] / T_REBOUND, h[:, 4] / max(h[:, 4].max(), 1.0), label="gap / largest gap")
        ax.set_xlabel("t / (2 L / C_l)")
        ax.legend(fontsize="small")
        fig.suptitle(f"{self.title}, {self.scheme}, {self.n} particles per bar, {self.interfaces}")
        return _save(fig, path)


def run(n=200, scheme="tkc-muscl", t_end=None, threads=None, progress=False, interfaces="open",
        wall=None):
    """Run the collision with n particles per bar (wall: None for two bars, or the kind of the
    wall at x = 0 the left bar hits, whose image is the right bar); returns a :class:`ReboundRun`."""
    t_end = T_END if t_end is None else float(t_end)
    sim = cs.Simulation(scene(n, scheme, interfaces, wall), threads=threads, progress=progress)
    e0 = sim.stats()["kinetic"]
    dx = LENGTH / n

    def row():
        if wall is None:
            ul, ur, gap = cases.two_bodies(sim, sim.id < n)
            kinetic = sim.stats()["kinetic"]
        else:  # the right bar is the left one's mirror image (in the wall or the anvil's face)
            bar = sim.mat == sim.scene.material_id("left bar")
            ul = np.sum((sim.m * sim.v[0])[bar]) / np.sum(sim.m[bar])
            ur, gap, kinetic = -ul, -2.0 * sim.x[0][bar].max(), sim.stats()["kinetic"]
        history.append([sim.t, ul / SPEED, ur / SPEED, kinetic / e0, gap / dx])

    history = []
    row()
    timing = cases.sampled_run(sim, t_end, SAMPLES, row)
    history = np.array(history)
    end = history[-1]
    # exact: the bars part at T_REBOUND, end particles one spacing apart, and fly apart at 2V
    gap_exact = 1.0 + 2.0 * SPEED * max(sim.t - T_REBOUND, 0.0) / dx
    metrics = {"rebound": float(-end[1]), "rebound right": float(end[2]), "kinetic": float(end[3]),
               "gap end/dx": float(end[4]), "gap exact/dx": gap_exact}
    drift = sim.drift()
    errors = {"rebound": 1.0 - metrics["rebound"], "energy drift": drift["energy"],
              "momentum drift": drift["momentum"]}
    return ReboundRun(n, scheme, sim, timing, errors, metrics, interfaces, wall, history)


def table(schemes=("csph", "tkc-muscl"), resolutions=(50, 100, 200, 400), threads=1):
    """Print the README table: rebound velocity and kept kinetic energy against resolution."""
    print("| scheme | interfaces | particles per bar | rebound / V | 1 - rebound | kinetic kept | "
          "gap end / exact | energy drift | run time (s) |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for name in schemes:
        for interfaces in ("open", "bonded"):
            for n in resolutions if interfaces == "open" else resolutions[-1:]:
                r = run(n, name, threads=threads, interfaces=interfaces)
                m = r.metrics
                print(f"| {name} | {interfaces} | {n} | {m['rebound']:.4f} | {r.errors['rebound']:.2e} | "
                      f"{m['kinetic']:.2%} | {m['gap end/dx'] / m['gap exact/dx']:.3f} | "
                      f"{r.errors['energy drift']:.0e} | {r.timing.wall:.2f} |", flush=True)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table}))
