"""Copper rod impact on a rigid frictionless wall in 3D, a quarter with two symmetry planes (issue 16).

The rod of cases/copper_rod_rz (25.4 mm long, 7.6 mm in diameter, 190 m/s, E 117 GPa, nu 0.35,
rho 8930 kg/m^3, von Mises Y0 0.3 GPa with linear hardening 0.3 GPa) as the quarter x, y > 0 of the
cylinder, the planes x = 0 and y = 0 symmetry planes, the wall z = 0 rigid; run to 80 us. n particles
per radius on rings (the default: a surface without lattice corners) or cut from a cubic lattice; the
body's mass is rho times the quarter cylinder's volume. Usage: python run.py [--n 6] [--scheme
tkc-muscl]; python run.py --table, --table-cubic (README.md).
"""

import dataclasses
import pathlib
import sys

import numpy as np

import pycsph as cs
from pycsph import cases

ROD = cases.load("copper_rod_rz", pathlib.Path(__file__).resolve().parents[1])
RADIUS, LENGTH, SPEED, RHO, T_END, SAMPLES = ROD.RADIUS, ROD.LENGTH, ROD.SPEED, ROD.RHO, ROD.T_END, ROD.SAMPLES


def rings(n):
    """The quarter rod as rings: in each of the layers of thickness dz = L / round(L n / R), ring k of
    the n rings [k, k + 1) R / n holds round(pi (k + 1/2) / 2) (at least one) particles at equal
    azimuths, each of mass rho times its share of the ring's quarter-annulus sector. Returns the
    positions (N, 3) and masses (N,); their sum is rho pi R^2 L / 4 to round-off."""
    dr = RADIUS / n
    layers = max(1, round(LENGTH / dr))
    dz = LENGTH / layers
    x, m = [], []
    for k in range(n):
        count = max(1, round(0.5 * np.pi * (k + 0.5)))
        phi = (np.arange(count) + 0.5) * (0.5 * np.pi / count)
        r = (k + 0.5) * dr
        ring = np.column_stack([r * np.cos(phi), r * np.sin(phi)])
        x.append(ring)
        m.append(np.full(count, RHO * 0.25 * np.pi * (2 * k + 1) * dr ** 2 * dz / count))
    x, m = np.concatenate(x), np.concatenate(m)
    z = (np.arange(layers) + 0.5) * dz
    pos = np.column_stack([np.tile(x, (layers, 1)), np.repeat(z, len(m))])
    return pos, np.tile(m, layers)


def scene(n, scheme, lattice="rings"):
    """The quarter rod x, y > 0, x^2 + y^2 < R^2, 0 < z < L, touching the wall z = 0: on rings
    (:func:`rings`, the default) or cut from a cubic lattice of spacing R / n ("cubic", its masses
    scaled to rho times the quarter cylinder's volume)."""
    dx = RADIUS / n
    sc = cs.Scene(dim=3, scheme=cases.scheme(scheme))
    if lattice == "rings":
        x, m = rings(n)
        sc.add_particles(ROD.copper(), x, m, rho=RHO, e=0.0, v=(0.0, 0.0, -SPEED))
    elif lattice == "cubic":
        sc.add_block(ROD.copper(), lo=(0.0, 0.0, 0.0), hi=(RADIUS, RADIUS, LENGTH), dx=dx, rho=RHO, e=0.0,
                     v=(0.0, 0.0, -SPEED), shape=lambda x: x[:, 0] ** 2 + x[:, 1] ** 2 < RADIUS ** 2,
                     exact_mass=True)
    else:
        raise ValueError(f"lattice {lattice!r}: choose 'rings' or 'cubic'")
    sc.set_boundary(0, "symmetry", "free", bounds=(0.0, 4.0 * RADIUS))
    sc.set_boundary(1, "symmetry", "free", bounds=(0.0, 4.0 * RADIUS))
    sc.set_boundary(2, "rigid", "free", bounds=(0.0, 2.0 * LENGTH))
    return sc


def shape(sim, n):
    """The rod's length (its highest particle plus half a spacing) and its foot radius (the
    outermost particle within 1.5 spacings of the wall, its distance from the axis, plus half a
    spacing), in m."""
    dx = RADIUS / n
    x, y, z = sim.x
    return z.max() + 0.5 * dx, np.hypot(x, y)[z < 1.5 * dx].max() + 0.5 * dx


def foot_by_azimuth(sim, n, sectors=12):
    """The foot radius (as :func:`shape`) of each of ``sectors`` equal azimuthal sectors from 0 to 90
    degrees, in m: whether the foot is wider at the symmetry planes or between them."""
    dx = RADIUS / n
    x, y, z = sim.x
    low = z < 1.5 * dx
    r, phi = np.hypot(x, y)[low], np.arctan2(y, x)[low]
    sector = np.minimum((phi / (0.5 * np.pi) * sectors).astype(int), sectors - 1)
    return np.array([r[sector == k].max() + 0.5 * dx if np.any(sector == k) else np.nan for k in range(sectors)])


@dataclasses.dataclass
class Rod3dRun(ROD.RodRun):
    """A finished run: ``history`` the (t, length, foot radius) samples."""

    title = "copper rod on a rigid wall in 3D (quarter)"

    @property
    def tag(self):
        return f"copper_rod_3d_n{self.n}"

    def setup(self):
        return f", {self.n} particles per radius, {self.sim.n} particles, t = {self.t * 1e6:.4g} us"

    def findings(self):
        m = self.metrics
        return [*super().findings(), f"body mass {m['mass error']:+.1e} off rho times the quarter cylinder's "
                f"volume, changed by {m['mass change']:.1e} in the run"]

    def plot(self, path):
        """The rod's section y < dx, coloured by the plastic strain (PNG)."""
        from pycsph import plot
        dx = RADIUS / self.n
        keep = self.sim.x[1] < dx
        fig, axes = plot.figure(1, 1, 4.0, 7.0)
        ax = axes[0, 0]
        art = ax.scatter(self.sim.x[0][keep] * 1e3, self.sim.x[2][keep] * 1e3, c=self.sim.field("eps_p")[keep],
                         s=4, cmap="viridis", vmax=2.0)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("z (mm)")
        fig.colorbar(art, ax=ax, label="plastic strain")
        ax.set_title(f"{self.scheme}, n = {self.n}, t = {self.t * 1e6:.3g} us", fontsize="small")
        return plot.save(fig, path)


def run(n=6, scheme="tkc-muscl", t_end=None, threads=None, progress=False, lattice="rings"):
    """The impact with n particles per radius on the given lattice (:func:`scene`); returns a
    :class:`Rod3dRun`."""
    t_end = T_END if t_end is None else float(t_end)
    sim = cs.Simulation(scene(n, scheme, lattice), threads=threads, progress=progress)
    mass0 = float(sim.field("m").sum())
    history = []
    timing = cases.sampled_run(sim, t_end, SAMPLES, lambda: history.append((sim.t, *shape(sim, n))))
    length, foot = shape(sim, n)
    metrics = {"length": length, "foot radius": foot, "max eps_p": float(sim.field("eps_p").max()),
               "energy balance": ROD.energy_balance(sim), "loose": ROD.loose(sim.x, RADIUS / n),
               "mass error": float(sim.field("m").sum()) / (RHO * np.pi * RADIUS ** 2 * LENGTH / 4.0) - 1.0,
               "mass change": float(sim.field("m").sum()) / mass0 - 1.0}
    return Rod3dRun(n, scheme, sim, timing, {}, metrics, history)


def table(resolutions=(6, 10, 16), scheme="tkc-muscl", lattice="rings"):
    """Print the table of README.md (16 per radius: about 2e4 particles, run it in the background; a run
    the solid energy guard stops gives its row at that time)."""
    print("| n per radius | particles | steps | final length (mm) | foot radius (mm) | max eps_p | energy balance | "
          "loose | mass - rho V | run time (s) |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for n in resolutions:
        try:
            r = run(n, scheme, threads=1, lattice=lattice)
        except cs.PhysicsError as err:
            print(f"| {n} | stopped: {err} |", flush=True)
            continue
        m = r.metrics
        print(f"| {n} | {r.sim.n} | {r.sim.step} | {m['length'] * 1e3:.3f} | {m['foot radius'] * 1e3:.3f} | "
              f"{m['max eps_p']:.2f} | {m['energy balance']:+.2%} | {m['loose']} | {m['mass error']:.1e} | "
              f"{r.timing.wall:.1f} |", flush=True)


def table_cubic(scheme="tkc-muscl"):
    """Print README.md's table of the rod cut from a cubic lattice (at 10 per radius it stops at the
    solid energy guard)."""
    table((4, 6, 10), scheme, lattice="cubic")


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table, "table_cubic": table_cubic}))
