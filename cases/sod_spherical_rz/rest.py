"""A uniform state at rest next to the axis (METHOD 7.5): does it stay at rest to round-off?

The 16 x 16 box [0, 1]^2 of a uniform state at rest, in r-z (the axis at r = 0, a symmetry plane
at r = 1, periodic in z) and in 2D Cartesian (symmetry planes in x, periodic in y): a gas (ideal,
gamma 1.4, rho = p = 1) and an elastic solid (LinearElastic rho0 = 1, c0 = 1, G = 0.3 at
rho = 1.2: p = 0.2, S = 0). Reports, every 100 steps up to 1000, max |v| / c (c the solver's wave
speed) and the density spread max |rho - rho_0| / rho_0, and the growth per 100 steps where
max |v| grows (docs/theory/axisymmetric.md, "Round-off growth").
Usage: python rest.py [--scheme tkc-muscl] [--steps 1000] [--k-h 1.55] [--background F]
(--background F: the scheme's background_pressure at F times the state's pressure, 1 for the gas,
0.2 for the solid)
"""

import dataclasses
import sys

import numpy as np

import pycsph as cs
from pycsph import cases

N = 16
EVERY = 100


def box(geometry, material, scheme, n=N):
    """The uniform box of material at rest, in 'rz' or '2d'."""
    gas = isinstance(material, cs.IdealGas)
    scene = cs.Scene(2, scheme=scheme) if geometry == "2d" else cs.Scene(geometry="rz", scheme=scheme)
    state = {"rho": 1.0, "p": 1.0} if gas else {"rho": 1.2, "e": 0.0}
    scene.add_block(material, lo=(0, 0), hi=(1, 1), dx=1 / n, **state)
    if geometry == "2d":
        scene.set_boundary(0, "symmetry", "symmetry", bounds=(0.0, 1.0))
    else:
        scene.set_boundary(0, hi="symmetry", bounds=(0.0, 1.0))
    scene.set_boundary(1, "periodic", "periodic", bounds=(0.0, 1.0))
    return cs.Simulation(scene, threads=1, progress=False)


def history(geometry, material, scheme, steps=1000, background=0.0):
    """[(step, max |v| / c, max |rho - rho_0| / rho_0)] every EVERY steps from 0 to steps; background:
    the background pressure as a fraction of the state's pressure."""
    sim = box(geometry, material, scheme)
    if background:
        p_ref = background * float(sim.p.max())
        sim = box(geometry, material, dataclasses.replace(scheme, background_pressure=p_ref))
    c = sim.field("cs" if isinstance(material, cs.IdealGas) else "cl").max()
    rho0 = sim.rho.copy()
    rows = [(0, 0.0, 0.0)]
    while sim.step < steps:
        sim.run(1e9, max_steps=EVERY)
        rows.append((sim.step, np.abs(sim.v).max() / c, np.abs(sim.rho / rho0 - 1.0).max()))
    return rows


def growth(rows):
    """The mean factor of max |v| per EVERY steps while it grows from round-off (from the first
    row above 1e-15 to the last below 1e-4), or None if it does not grow."""
    grow = [(s, v) for s, v, _ in rows if 1e-15 < v < 1e-4]
    if len(grow) < 2 or grow[-1][1] < 10 * grow[0][1]:
        return None
    return (grow[-1][1] / grow[0][1]) ** (EVERY / (grow[-1][0] - grow[0][0]))


MATERIALS = {"gas": cs.IdealGas(), "solid": cs.LinearElastic(rho0=1.0, c0=1.0, shear_modulus=0.3)}


def main(argv):
    name = argv[argv.index("--scheme") + 1] if "--scheme" in argv else "tkc-muscl"
    steps = int(argv[argv.index("--steps") + 1]) if "--steps" in argv else 1000
    over = {}
    if "--k-h" in argv:
        over["k_h"] = float(argv[argv.index("--k-h") + 1])
    background = float(argv[argv.index("--background") + 1]) if "--background" in argv else 0.0
    scheme = cases.scheme(name, **over)
    for geometry in ("rz", "2d"):
        for label, material in MATERIALS.items():
            rows = history(geometry, material, scheme, steps, background)
            g = growth(rows)
            extra = {**over, **({"background": f"{background} p"} if background else {})}
            print(f"{geometry} {label} {name} {extra or ''}: growth per {EVERY} steps "
                  f"{'none' if g is None else f'{g:.3g}'}")
            print("  step:       " + " ".join(f"{s:8d}" for s, _, _ in rows))
            print("  max|v|/c:   " + " ".join(f"{v:8.1e}" for _, v, _ in rows))
            print("  rho spread: " + " ".join(f"{d:8.1e}" for _, _, d in rows))


if __name__ == "__main__":
    main(sys.argv[1:])
