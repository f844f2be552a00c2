"""The 2D Cartesian slab shrink fit of docs/theory/bending.md ("The odd-even mode of the stress").

A linear elastic slab 0 < x < 1 (the material and spacing of cases/lame_rz), a symmetry plane at
x = 0, free at x = 1, periodic in y; the plug x < 0.5 starts with sigma_xx = -Q, sigma_yy = +Q.
Velocities are damped to rest (as cases/lame_rz does) up to t = 20. The exact final state has
sigma_xx = 0 everywhere; an odd-even mode of the stress shows as sigma_xx alternating from column
to column. Prints the column means of sigma_xx and sigma_yy over Q.

    python benchmarks/odd_even_stress/slab.py [n] [scheme]      # n = 20, tkc-muscl by default
"""

import pathlib
import sys

import numpy as np

import pycsph as cs
from pycsph import cases

LAME = cases.load("lame_rz", pathlib.Path(__file__).resolve().parents[2] / "cases")


def main(n=20, scheme="tkc-muscl"):
    dx = (LAME.B_OUT - LAME.A_IN) / n
    solid = cs.LinearElastic(rho0=1.0, c0=np.sqrt(LAME.K), shear_modulus=LAME.G)
    scene = cs.Scene(dim=2, scheme=cases.scheme(scheme))
    scene.add_block(solid, lo=(0.0, 0.0), hi=(LAME.B_OUT, 8 * dx), dx=dx, e=0.0, rho=1.0)
    scene.set_boundary(0, "symmetry", "free", bounds=(0.0, 2.0 * LAME.B_OUT))
    scene.set_boundary(1, "periodic", "periodic", bounds=(0.0, 8 * dx))
    sim = cs.Simulation(scene, threads=1, progress=False)
    plug = sim.x[0] < LAME.A_IN
    S = sim.field("S")
    S[:, plug] = 0.0
    S[0, plug] = -LAME.Q
    S[1, plug] = LAME.Q
    t = 0.0
    while t < 20.0:
        t += 0.05
        sim.run(t)
        sim.v[...] *= np.exp(-0.05 / 2)
    x, S = sim.x[0], sim.field("S")
    sxx, syy = S[0] - sim.p, S[1] - sim.p
    for c in np.unique(np.round(x, 6)):
        k = np.abs(x - c) < 1e-6
        print(f"x = {c:.4f}  sigma_xx / Q = {sxx[k].mean() / LAME.Q:+.4f}  sigma_yy / Q = {syy[k].mean() / LAME.Q:+.4f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20, sys.argv[2] if len(sys.argv) > 2 else "tkc-muscl")
