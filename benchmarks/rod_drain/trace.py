"""Step-by-step heat of one particle of the r-z copper rod (cases/copper_rod_rz) at the stagnation
corner, where the solid energy guard stopped the rod at 16 per radius while the plastic strain counted
only the corrector's return (docs/theory/bending.md, "The rod at 16 per radius"; since b1fbae1 the rod
runs through).

Per step: the particle's thermal energy e - e_cold - S:S/(4 G rho), its density, pressure, plastic
strain and kernel correction C, the rate of its internal energy from the pair sums (dE - v.dv) and
the stress power its strain rate asks, (sigma : (G + D_tt e_t e_t)) / rho with G the contact velocity
gradient of the pair loop; their difference is the heat the pairs give it. At the end, its nearest
neighbours in units of the spacing. The rates are those of the step's last stage.

Usage: python trace.py [--n 16] [--id 3] [--first 1360] [--last 1400]
"""

import argparse
import pathlib

import numpy as np

import pycsph as cs
from pycsph import cases

ROD = cases.load("copper_rod_rz", pathlib.Path(__file__).resolve().parents[2] / "cases")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=16)
    ap.add_argument("--id", type=int, default=3)
    ap.add_argument("--first", type=int, default=1360)
    ap.add_argument("--last", type=int, default=1400)
    args = ap.parse_args()
    sim = cs.Simulation(ROD.scene(args.n, "tkc-muscl"), threads=1, progress=False)
    shear = ROD.E / (2.0 * (1.0 + ROD.NU))
    c0_2 = ROD.E / (3.0 * (1.0 - 2.0 * ROD.NU)) / ROD.RHO
    dx = ROD.RADIUS / args.n
    sim.run(1.0, max_steps=args.first)
    print("step | t (us) | thermal (J/kg) | rho | p (GPa) | eps_p | C_rr, C_zz | e rate | stress power | pair heat (W/kg)")
    try:
        while sim.step < args.last:
            sim.run(1.0, max_steps=1)
            i = int(np.nonzero(sim.field("id") == args.id)[0][0])
            rho, p, S = sim.field("rho")[i], sim.field("p")[i], sim.field("S")[:, i]
            x = rho / ROD.RHO - 1.0
            ss = S[0] ** 2 + S[1] ** 2 + S[2] ** 2 + 2.0 * (S[3] ** 2 + S[4] ** 2 + S[5] ** 2)
            thermal = sim.field("e")[i] - c0_2 * (np.log1p(x) - x / (1.0 + x)) - ss / (4.0 * shear * rho)
            v, dv = sim.field("v")[:, i], sim.field("dv")[:, i]
            e_rate = sim.field("dE")[i] - float(v @ dv)
            g = sim.field("grad_u")[:, i].reshape(2, 2)
            d = 0.5 * (g + g.T)
            sigma = np.array([[S[0] - p, S[3]], [S[3], S[1] - p]])
            power = (float((sigma * d).sum()) + (S[2] - p) * sim.field("hoop_rate")[i]) / rho
            C = sim.field("kgc")[:, i]
            print(f"{sim.step} | {sim.t * 1e6:.3f} | {thermal:.4g} | {rho:.0f} | {p / 1e9:.2f} | {sim.field('eps_p')[i]:.3f} | "
                  f"{C[0]:.2f}, {C[3]:.2f} | {e_rate:.3e} | {power:.3e} | {e_rate - power:.3e}", flush=True)
    except cs.PhysicsError as err:
        print("stopped:", err)
    i = int(np.nonzero(sim.field("id") == args.id)[0][0])
    dist = np.hypot(*(sim.x - sim.x[:, i:i + 1])) / dx
    print(f"nearest neighbours of particle {args.id} (r, z in spacings; h / dx = {sim.field('h')[i] / dx:.2f}):")
    for j in np.argsort(dist)[1:9]:
        print(f"  id {sim.field('id')[j]}: distance {dist[j]:.2f}, at ({sim.x[0][j] / dx:.2f}, {sim.x[1][j] / dx:.2f}), "
              f"p {sim.field('p')[j] / 1e9:.2f} GPa")


if __name__ == "__main__":
    main()
