"""Where the r-z copper rod's missing energy goes (cases/copper_rod_rz): its heat by place and time.

Total energy is conserved to round-off, so what the rod's energy balance misses (kinetic + elastic +
cold + plastic work against the impact's kinetic energy) is thermal energy beyond the plastic work,
made by the pair terms outside the radial return. Each particle keeps its own (there is no heat
conduction), so its excess heat m (e - e_cold - S:S/(4 G rho) - (Y0 eps_p + H eps_p^2 / 2) / rho)
says where the scheme made it. Printed at a few times, in units of the impact's kinetic energy:
the total, the plastic work, the excess heat of the first four lattice rows (row 0 touches the
rigid wall), of the rows above, of the axis column and of the outer column (the free surface),
the rows and columns being those of the particle's initial lattice site.
(docs/theory/bending.md, "The rod's heat by source".)

Usage: python budget.py [--n 6] [--scheme tkc-muscl] [--limiter vanleer]
"""

import argparse
import pathlib

import numpy as np

import pycsph as cs
from pycsph import cases

ROD = cases.load("copper_rod_rz", pathlib.Path(__file__).resolve().parents[2] / "cases")
TIMES_US = (0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 40.0, 80.0)


def excess_heat(sim):
    """Per particle, in id order: its heat beyond the plastic work, and its plastic work (J)."""
    m, rho, e_p, S = sim.field("m"), sim.field("rho"), sim.field("eps_p"), sim.field("S")
    shear = ROD.E / (2.0 * (1.0 + ROD.NU))
    c0_2 = ROD.E / (3.0 * (1.0 - 2.0 * ROD.NU)) / ROD.RHO
    x = rho / ROD.RHO - 1.0
    ss = S[0] ** 2 + S[1] ** 2 + S[2] ** 2 + 2.0 * (S[3] ** 2 + S[4] ** 2 + S[5] ** 2)
    plastic = m * (ROD.Y0 * e_p + 0.5 * ROD.HARDENING * e_p ** 2) / rho
    heat = m * (sim.field("e") - c0_2 * (np.log1p(x) - x / (1.0 + x)) - ss / (4.0 * shear * rho)) - plastic
    order = np.argsort(sim.field("id"))
    return heat[order], plastic[order]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=6)
    ap.add_argument("--scheme", default="tkc-muscl")
    ap.add_argument("--limiter", default=None, help="the scheme's limiter (default: the solids' minmod)")
    args = ap.parse_args()
    overrides = {"limiter": args.limiter} if args.limiter else {}
    scene = ROD.scene(args.n, args.scheme)
    scene.scheme = cases.scheme(args.scheme, **overrides)
    sim = cs.Simulation(scene, threads=1, progress=False)
    dx = ROD.RADIUS / args.n
    order = np.argsort(sim.field("id"))
    row = np.floor(sim.x[1][order] / dx).astype(int)
    col = np.floor(sim.x[0][order] / dx).astype(int)
    ke0 = 0.5 * sim.field("m").sum() * ROD.SPEED ** 2
    print(f"n = {args.n} per radius, {args.scheme} {overrides or ''}; excess heat / initial kinetic energy")
    print("| t (us) | steps | excess heat | plastic work | row 0 | row 1 | row 2 | row 3 | rows >= 4 | axis column | outer column |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for t in TIMES_US:
        sim.run(t * 1e-6)
        heat, plastic = excess_heat(sim)
        parts = [heat[row == k].sum() for k in range(4)] + [heat[row >= 4].sum(), heat[col == 0].sum(),
                                                            heat[col == args.n - 1].sum()]
        print(f"| {t:g} | {sim.step} | {heat.sum() / ke0:+.2%} | {plastic.sum() / ke0:.2%} | "
              + " | ".join(f"{v / ke0:+.2%}" for v in parts) + " |", flush=True)


if __name__ == "__main__":
    main()
