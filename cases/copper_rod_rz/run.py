"""Copper rod impact on a rigid frictionless wall in the axisymmetric (r, z) geometry (issue 16's rod).

A copper cylinder 25.4 mm long, 7.6 mm in diameter (radius R = 3.8 mm), at 190 m/s onto a rigid
wall at z = 0 (a rigid-wall boundary: the mirror images cut by the open interfaces, frictionless):
E = 117 GPa, nu = 0.35, rho = 8930 kg/m^3 (LinearElastic: K = E / (3 (1 - 2 nu))), von Mises yield
Y0 = 0.3 GPa with linear hardening 0.3 GPa; run to 80 us, when the rod is at rest. n particles
per radius. ``wall="anvil"``: on an anvil of prescribed particles at rest instead of the wall (a
million times denser than copper, without strength so that it is frictionless, ANVIL_LAYERS rod spacings
thick, on a lattice of ANVIL_SPACING times the rod's spacing).
Usage: python run.py [--n 10] [--scheme tkc-muscl] [--wall anvil]; python run.py --table (README.md).
"""

import dataclasses
import sys

import numpy as np

import pycsph as cs
from pycsph import cases

RADIUS, LENGTH, SPEED = 3.8e-3, 25.4e-3, 190.0
E, NU, RHO = 117e9, 0.35, 8930.0
Y0, HARDENING = 0.3e9, 0.3e9
T_END = 80e-6
SAMPLES = 8  # the length and foot radius every 10 us
ANVIL_DENSITY = 1.0e6 * RHO  # its impedance a million times the rod's: rigid up to 1e-6
ANVIL_LAYERS = 4             # the anvil's thickness in the rod's spacings, more than the kernel's reach
ANVIL_SPACING = 0.5          # the anvil's lattice spacing over the rod's (README, "On an anvil")


def copper():
    """The rod's material: linear elastic EOS with the bulk modulus of E and nu, plastic."""
    bulk, shear = E / (3.0 * (1.0 - 2.0 * NU)), E / (2.0 * (1.0 + NU))
    return cs.LinearElastic(rho0=RHO, c0=np.sqrt(bulk / RHO), shear_modulus=shear, yield_stress=Y0,
                            hardening=HARDENING, name="copper")


def anvil():
    """The anvil's material: prescribed particles at rest of a dense fluid with copper's sound speed
    (a fluid side transmits no shear, so the anvil is frictionless like the rigid wall)."""
    fluid = cs.LinearElastic(rho0=ANVIL_DENSITY, c0=copper().c0, name="anvil body")
    return cs.Prescribed(fluid, name="anvil")


def scene(n, scheme, h_mode="evolve", wall="rigid"):
    """The rod r < R, 0 < z < L on a lattice of spacing R / n, touching the wall z = 0 (``wall``
    "rigid") or the anvil's face z = 0 ("anvil"); h_mode the scheme's smoothing length rule
    ("constant": each particle keeps its initial h)."""
    if wall not in ("rigid", "anvil"):
        raise ValueError(f"wall must be 'rigid' or 'anvil', got {wall!r}")
    dx = RADIUS / n
    sc = cs.Scene(geometry="rz", scheme=cases.scheme(scheme, h_mode=h_mode))
    sc.add_block(copper(), lo=(0.0, 0.0), hi=(RADIUS, LENGTH), dx=dx, rho=RHO, e=0.0, v=(0.0, -SPEED))
    sc.set_boundary(0, hi="free", bounds=(0.0, 4.0 * RADIUS))
    if wall == "anvil":
        sc.add_block(anvil(), lo=(0.0, -ANVIL_LAYERS * dx), hi=(4.0 * RADIUS, 0.0), dx=ANVIL_SPACING * dx,
                     rho=ANVIL_DENSITY, e=0.0)
        sc.set_boundary(1, "free", "free", bounds=(-ANVIL_LAYERS * dx, 2.0 * LENGTH))
    else:
        sc.set_boundary(1, "rigid", "free", bounds=(0.0, 2.0 * LENGTH))
    return sc


def rod(sim):
    """The rod's particles (a mask): those of the copper material, the first in the scene."""
    return sim.mat == 0


def energy_balance(sim):
    """(kinetic + elastic + cold + plastic work) / initial kinetic energy - 1 of the rod: the
    plastic work of the linear hardening, m (Y0 eps_p + H eps_p^2 / 2) / rho per particle, is the heat
    the return makes; the rest of the scheme's heat is its numerical dissipation, which this counts
    as a loss. ``sim.field("m")`` is the ring mass in r-z, so the sums are the body's; an anvil's
    particles are left out (at rest, they do no work)."""
    body = rod(sim)
    m, rho, e_p = sim.field("m")[body], sim.field("rho")[body], sim.field("eps_p")[body]
    S = sim.field("S")[:, body]
    shear, x = E / (2.0 * (1.0 + NU)), rho / RHO - 1.0
    c0_2 = E / (3.0 * (1.0 - 2.0 * NU)) / RHO
    ss = S[0] ** 2 + S[1] ** 2 + S[2] ** 2 + 2.0 * (S[3] ** 2 + S[4] ** 2 + S[5] ** 2)
    stored = c0_2 * (np.log1p(x) - x / (1.0 + x)) + ss / (4.0 * shear * rho)
    plastic = (Y0 * e_p + 0.5 * HARDENING * e_p ** 2) / rho
    kinetic = 0.5 * (sim.field("v")[:, body] ** 2).sum(axis=0)
    return float((m * (kinetic + stored + plastic)).sum() / (0.5 * m.sum() * SPEED ** 2)) - 1.0


def loose(x, dx, reach=2.0):
    """How many particles (columns of x, shape (dim, n)) have no other within reach spacings: those
    that have left the body."""
    pts = np.asarray(x).T
    count = 0
    for lo in range(0, len(pts), 512):
        d2 = ((pts[lo:lo + 512, None, :] - pts[None, :, :]) ** 2).sum(axis=2)
        d2[np.arange(len(d2)), lo + np.arange(len(d2))] = np.inf
        count += int((d2.min(axis=1) > (reach * dx) ** 2).sum())
    return count


def shape(sim, n):
    """The rod's length (its highest particle plus half a spacing) and its foot radius (the
    outermost particle within 1.5 spacings of the wall plus half a spacing), in m."""
    dx = RADIUS / n
    r, z = sim.x[:, rod(sim)]
    return z.max() + 0.5 * dx, r[z < 1.5 * dx].max() + 0.5 * dx


@dataclasses.dataclass
class RodRun(cases.CaseRun):
    """A finished run: ``history`` the (t, length, foot radius) samples."""

    history: list

    title = "copper rod on a rigid wall in r-z"

    @property
    def tag(self):
        return f"copper_rod_rz_n{self.n}"

    def setup(self):
        return f", {self.n} particles per radius, {self.sim.n} rings, t = {self.t * 1e6:.4g} us"

    def findings(self):
        m = self.metrics
        return [f"final length {m['length'] * 1e3:.3f} mm ({m['length'] / LENGTH:.4f} L0), foot radius "
                f"{m['foot radius'] * 1e3:.3f} mm ({m['foot radius'] / RADIUS:.4f} R0), max plastic strain "
                f"{m['max eps_p']:.2f}, energy balance (kinetic + elastic + plastic work) {m['energy balance']:+.2%}, {m['loose']} particles off the body",
                f"total energy drift {self.sim.drift()['energy']:.1e} (the wall takes the axial momentum)"]

    def plot(self, path):
        """The rod's final section, coloured by the plastic strain (PNG)."""
        from pycsph import plot
        fig, axes = plot.figure(1, 1, 4.0, 7.0)
        ax = axes[0, 0]
        body = rod(self.sim)
        art = ax.scatter(self.sim.x[0, body] * 1e3, self.sim.x[1, body] * 1e3, c=self.sim.field("eps_p")[body],
                         s=4, cmap="viridis", vmax=2.0)
        ax.set_aspect("equal")
        ax.set_xlabel("r (mm)")
        ax.set_ylabel("z (mm)")
        fig.colorbar(art, ax=ax, label="plastic strain")
        ax.set_title(f"{self.scheme}, n = {self.n}, t = {self.t * 1e6:.3g} us", fontsize="small")
        return plot.save(fig, path)


def run(n=10, scheme="tkc-muscl", t_end=None, threads=None, progress=False, h_mode="evolve",
        wall="rigid"):
    """The impact with n particles per radius on the rigid wall or the anvil (``wall``); returns a
    :class:`RodRun`."""
    t_end = T_END if t_end is None else float(t_end)
    sim = cs.Simulation(scene(n, scheme, h_mode, wall), threads=threads, progress=progress)
    history = []
    timing = cases.sampled_run(sim, t_end, SAMPLES, lambda: history.append((sim.t, *shape(sim, n))))
    length, foot = shape(sim, n)
    metrics = {"length": length, "foot radius": foot, "max eps_p": float(sim.field("eps_p").max()),
               "energy balance": energy_balance(sim), "loose": loose(sim.x[:, rod(sim)], RADIUS / n)}
    return RodRun(n, scheme, sim, timing, {}, metrics, history)


def table(resolutions=(6, 10, 16), scheme="tkc-muscl", h_mode="evolve"):
    """Print the table of README.md (a run the solid energy guard stops gives its row at that time)."""
    print("| n per radius | rings | steps | final length (mm) | foot radius (mm) | max eps_p | energy balance | "
          "loose | energy drift | run time (s) |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for n in resolutions:
        try:
            r = run(n, scheme, threads=1, h_mode=h_mode)
        except cs.PhysicsError as err:
            print(f"| {n} | stopped: {err} |", flush=True)
            continue
        m = r.metrics
        print(f"| {n} | {r.sim.n} | {r.sim.step} | {m['length'] * 1e3:.3f} | {m['foot radius'] * 1e3:.3f} | "
              f"{m['max eps_p']:.2f} | {m['energy balance']:+.2%} | {m['loose']} | {r.sim.drift()['energy']:.1e} | {r.timing.wall:.1f} |", flush=True)


def table_anvil(resolutions=(6, 10, 16), scheme="tkc-muscl"):
    """Print the README's table of the rod on the rigid wall and on the anvil of prescribed particles."""
    print("| n per radius | against | final length (mm) | foot radius (mm) | energy balance | "
          "anvil / wall - 1: length | foot |")
    print("|---:|---|---:|---:|---:|---:|---:|")
    for n in resolutions:
        wall, anv = (run(n, scheme, threads=1, wall=w).metrics for w in ("rigid", "anvil"))
        for name, m in (("rigid wall", wall), ("anvil", anv)):
            ratio = (f"{m['length'] / wall['length'] - 1.0:+.2%} | {m['foot radius'] / wall['foot radius'] - 1.0:+.2%}"
                     if m is anv else " | ")
            print(f"| {n} | {name} | {m['length'] * 1e3:.3f} | {m['foot radius'] * 1e3:.3f} | "
                  f"{m['energy balance']:+.2%} | {ratio} |", flush=True)


def table_constant_h(scheme="tkc-muscl"):
    """Print the table of README.md with h_mode "constant" (docs/theory/bending.md, "The rod at 16 per radius")."""
    table(scheme=scheme, h_mode="constant")


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table, "table_anvil": table_anvil,
                                                               "table_constant_h": table_constant_h}))
