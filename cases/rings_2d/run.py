"""Two colliding elastic rings in plane strain, after Gray, Monaghan & Swift (2001): bounce, integrity and energy (METHOD sec. 1.3, 3.3, 14).

Two rings of inner radius 3 and outer radius 4 (cm, g, s: any consistent
units), rho0 = 1, E = 1e7, nu = 0.4, a linear elastic solid without yield
(cs.LinearElastic), each moving toward the other at 0.059 c0 (c0 the bulk
sound speed). The rings should collide, bounce off and separate without
tensile fracture. Usage: python run.py [--n 5] [--scheme tkc] [--out FILE.png];
python run.py --table prints the README table; the variant that bounces (README,
REMEDY) is python run.py --scheme tkc-muscl --limiter vanleer --artificial-stress 1.
"""

import dataclasses
import math
import pathlib
import sys

import numpy as np

import pycsph as cs
from pycsph import cases

RHO0, YOUNG, POISSON = 1.0, 1.0e7, 0.4
G = YOUNG / (2.0 * (1.0 + POISSON))
K = YOUNG / (3.0 * (1.0 - 2.0 * POISSON))  # plane strain keeps the 3D bulk modulus
C0 = math.sqrt(K / RHO0)                    # bulk sound speed, 4082
C_L = math.sqrt((K + 4.0 * G / 3.0) / RHO0)  # longitudinal speed, 4629
R_IN, R_OUT = 3.0, 4.0
GAP = 1.0                 # initial distance between the rings' outer edges
SPEED = 0.059 * C0        # speed of each ring, 241
T_END = 0.06              # contact at GAP / (2 SPEED) = 2.1e-3; see README for the bounce time
SAMPLES = 30
REBOUND = 0.1             # a bounce: both rings move apart at more than this fraction of SPEED
RUBBER = cs.LinearElastic(rho0=RHO0, c0=C0, shear_modulus=G, name="rubber")
# one material object per ring: two bodies, so the interface between them may open
RINGS = (dataclasses.replace(RUBBER, name="left ring"), dataclasses.replace(RUBBER, name="right ring"))


def ring_particles(layers, centre):
    """Particles of one ring on `layers` concentric circles, spacing ~ (R_OUT - R_IN)/layers
    along and across; returns positions (n, 2) and areas (n,)."""
    dr = (R_OUT - R_IN) / layers
    xs, areas = [], []
    for k in range(layers):
        r = R_IN + (k + 0.5) * dr
        count = int(round(2.0 * math.pi * r / dr))
        phi = (np.arange(count) + 0.5 * (k % 2)) * 2.0 * math.pi / count
        xs.append(np.c_[centre[0] + r * np.cos(phi), centre[1] + r * np.sin(phi)])
        areas.append(np.full(count, 2.0 * math.pi * r * dr / count))
    return np.vstack(xs), np.concatenate(areas)


def scene(layers, scheme="tkc", limiter=None, artificial_stress=0.0):
    """Left ring (ids 0 .. n/2-1) moving +x, right ring moving -x; the MUSCL limiter is the
    solid's default (minmod) unless given."""
    sc = cs.Scene(dim=2, scheme=cases.scheme(scheme, limiter=limiter, artificial_stress=artificial_stress))
    offset = R_OUT + GAP / 2.0
    for side, mat in zip((-1.0, 1.0), RINGS):
        x, area = ring_particles(layers, (side * offset, 0.0))
        sc.add_particles(mat, x=x, m=RHO0 * area, rho=RHO0, e=0.0, v=(-side * SPEED, 0.0))
    return sc


def elastic_energy(sim):
    """Stored elastic energy sum V (p^2/(2K) + S:S/(4G)) (per unit depth)."""
    s = sim.field("S")
    ss = s[0] ** 2 + s[1] ** 2 + s[2] ** 2 + 2.0 * (s[3] ** 2 + s[4] ** 2 + s[5] ** 2)
    return float(np.sum(sim.m / sim.rho * (sim.p ** 2 / (2.0 * K) + ss / (4.0 * G))))


def integrity(x, h):
    """Largest nearest-neighbour distance in units of the local h, and the number of
    connected pieces of the graph joining particles closer than 2h (kernel support)."""
    d = np.sqrt(((x[:, None, :] - x[None, :, :]) ** 2).sum(-1))
    np.fill_diagonal(d, np.inf)
    nearest = float(np.max(d.min(axis=1) / h))
    linked = d < 2.0 * 0.5 * (h[:, None] + h[None, :])
    seen = np.zeros(len(x), dtype=bool)
    pieces = 0
    for start in range(len(x)):
        if seen[start]:
            continue
        pieces += 1
        front = [start]
        seen[start] = True
        while front:
            nxt = np.flatnonzero(linked[front].any(axis=0) & ~seen)
            seen[nxt] = True
            front = list(nxt)
    return nearest, pieces


@dataclasses.dataclass
class RingsRun(cases.CaseRun):
    """A finished ring collision with n particle layers across a ring; history rows are
    (t, u_left/SPEED, u_right/SPEED, kinetic/E0, elastic/E0), snapshots (t, x, p) at three
    times."""

    history: np.ndarray
    snapshots: list

    title = "colliding elastic rings"
    tag = "rings_2d"

    def setup(self):
        return f", {self.n} particle layers across a ring, {self.sim.n} particles, t = {self.t:.4g}"

    def findings(self):
        m = self.metrics
        return [
            f"ring velocities at the end {m['u left']:+.3f} and {m['u right']:+.3f} of the initial "
            f"(+1/-1); bounced (both apart faster than {REBOUND:g}): {m['reversed']}",
            f"energy at the end: kinetic {m['kinetic']:.2%}, stored elastic {m['elastic']:.2%}, "
            f"dissipated {m['dissipated']:.2%} of the initial kinetic energy",
            f"integrity: largest nearest-neighbour distance {m['nearest/h']:.2f} h, pieces per ring "
            f"{m['pieces left']} and {m['pieces right']}; closest approach of the rings "
            f"{m['gap min']:.3f}, gap at the end {m['gap end']:.3f}",
            self.drift_line(),
        ]

    def plot(self, path):
        """Particles (coloured by pressure) at three times, and the history (PNG)."""
        from pycsph.plot import figure as _figure, save as _save
        fig, axes = _figure(1, 4, 16.0, 4.2)
        lim = max(abs(p).max() for _, _, p in self.snapshots) or 1.0
        for ax, (t, x, p) in zip(axes[0, :3], self.snapshots):
            ax.scatter(x[0], x[1], s=1.5, c=p, cmap="coolwarm", vmin=-lim, vmax=lim)
            ax.set_aspect("equal")
            ax.set_title(f"t = {t:.3g}")
        ax = axes[0, 3]
        h = self.history
        ax.plot(h[:, 0], h[:, 1], label="u left / u0")
        ax.plot(h[:, 0], -h[:, 2], label="-u right / u0")
        ax.plot(h[:, 0], h[:, 3], label="kinetic / E0")
        ax.plot(h[:, 0], h[:, 4], label="elastic / E0")
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_xlabel("t")
        ax.legend(fontsize="small")
        fig.suptitle(f"{self.title}, {self.scheme}, {self.n} layers (pressure colour)")
        return _save(fig, path)


def run(n=5, scheme="tkc", t_end=None, threads=None, progress=False, limiter=None,
        artificial_stress=0.0):
    """Run the collision with n particle layers across each ring (MUSCL limiter, default the
    solid's minmod, and artificial stress factor as given); returns a :class:`RingsRun`."""
    t_end = T_END if t_end is None else float(t_end)
    sim = cs.Simulation(scene(n, scheme, limiter, artificial_stress), threads=threads, progress=progress)
    half = sim.n // 2
    e0 = sim.stats()["kinetic"]

    def row():
        ul, ur, gap = cases.two_bodies(sim, sim.id < half)
        history.append([sim.t, ul / SPEED, ur / SPEED, sim.stats()["kinetic"] / e0,
                        elastic_energy(sim) / e0, gap])
        if len(history) - 1 in (0, SAMPLES // 3, SAMPLES):
            snapshots.append((sim.t, sim.x.copy(), sim.p.copy()))

    history, snapshots = [], []
    row()
    timing = cases.sampled_run(sim, t_end, SAMPLES, row)
    history = np.array(history)
    left = sim.id < half
    x, h = sim.x.T, sim.h
    near_l, pieces_l = integrity(x[left], h[left])
    near_r, pieces_r = integrity(x[~left], h[~left])
    end = history[-1]
    drift = sim.drift()
    metrics = {"u left": end[1], "u right": end[2],
               "reversed": bool(end[1] < -REBOUND and end[2] > REBOUND),
               "kinetic": end[3], "elastic": end[4], "dissipated": 1.0 - end[3] - end[4],
               "nearest/h": max(near_l, near_r), "pieces left": pieces_l,
               "pieces right": pieces_r, "gap min": float(history[:, 5].min()),
               "gap end": end[5]}
    errors = {"energy drift": drift["energy"], "momentum drift": drift["momentum"]}
    variant = ([limiter] if limiter else []) + \
        ([f"artificial stress {artificial_stress:g}"] if artificial_stress else [])
    label = scheme + (f" ({', '.join(variant)})" if variant else "")
    return RingsRun(n, label, sim, timing, errors, metrics, history[:, :5], snapshots)


# rows of the README table besides the plain schemes: (scheme, limiter, artificial stress);
# pycsph run rings_2d --scheme tkc-muscl --limiter vanleer --artificial-stress 1
REMEDY = ("tkc-muscl", "vanleer", 1.0)


def table(schemes=("csph", "tkc", "tkc-muscl"), resolutions=(5, 8), threads=1):
    """Print the README table; the last row of each resolution is :data:`REMEDY`."""
    print("| scheme | layers | particles | u_left end | u_right end | kinetic | elastic | "
          "dissipated | nearest/h | pieces | energy drift | run time (s) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for layers in resolutions:
        for name, limiter, eps in [(s, None, 0.0) for s in schemes] + [REMEDY]:
            r = run(layers, name, threads=threads, limiter=limiter, artificial_stress=eps)
            m = r.metrics
            print(f"| {r.scheme} | {layers} | {r.sim.n} | {m['u left']:+.3f} | {m['u right']:+.3f} | "
                  f"{m['kinetic']:.2%} | {m['elastic']:.2%} | {m['dissipated']:.2%} | "
                  f"{m['nearest/h']:.2f} | {m['pieces left']}+{m['pieces right']} | "
                  f"{r.errors['energy drift']:.0e} | {r.timing.wall:.1f} |", flush=True)
            if layers == resolutions[-1] and name == "tkc":
                print(f"wrote {r.plot(pathlib.Path(__file__).resolve().parent / 'rings.png')}")


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table}))
