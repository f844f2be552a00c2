"""Where and why the 3D quarter copper rod (cases/copper_rod_3d) cut from a cubic lattice stops at the
solid energy guard at 10 per radius.

Runs the quarter rod at n per radius (``--lattice cubic``, the default here, or the case's rings) one
step at a time, keeping the whole state (x, v, rho, p, S, e,
eps_p, h, kgc) of the last ``--keep`` steps and writing a checkpoint every ``--every`` us, so that a
variant can be restarted shortly before the stop. When the guard stops the run the kept steps are
written to ``--out`` (.npz), with the particle the guard names, and the particle's history is printed:
its place (radius, azimuth, height in spacings: the free top end, a symmetry plane, the corner of the
two planes), its thermal energy e - e_cold - S:S/(4 G rho), p, the axial and azimuthal stresses,
and its nearest neighbours' distances.

Usage: python trace.py [--n 10] [--lattice cubic] [--t-end 80] [--restart FILE] [--out stop.npz]
[--checkpoints DIR] (docs/theory/bending.md, "The 3D rod at 10 per radius").
"""

import argparse
import collections
import pathlib
import time

import numpy as np

import pycsph as cs
from pycsph import cases

HERE = pathlib.Path(__file__).resolve()
ROD3 = cases.load("copper_rod_3d", HERE.parents[2] / "cases")
ROD = ROD3.ROD
FIELDS = ("x", "v", "rho", "p", "S", "e", "eps_p", "h", "kgc")


def thermal(rho, e, S):
    """e - e_cold - S:S/(4 G rho) of the rod's linear EOS (J/kg)."""
    shear = ROD.E / (2.0 * (1.0 + ROD.NU))
    c0_2 = ROD.E / (3.0 * (1.0 - 2.0 * ROD.NU)) / ROD.RHO
    x = rho / ROD.RHO - 1.0
    ss = S[0] ** 2 + S[1] ** 2 + S[2] ** 2 + 2.0 * (S[3] ** 2 + S[4] ** 2 + S[5] ** 2)
    return e - c0_2 * (np.log1p(x) - x / (1.0 + x)) - ss / (4.0 * shear * rho)


def snapshot(sim):
    """The kept state of one step, in id order."""
    order = np.argsort(sim.field("id"))
    out = {"t": sim.t, "step": sim.step}
    for name in FIELDS:
        a = np.array(sim.field(name))
        out[name] = a[..., order]
    return out


def report(kept, pid, n, last=50):
    """Print the named particle's history over the kept steps, then its neighbourhood."""
    dx = ROD.RADIUS / n
    print(f"particle {pid}: history of the last {min(last, len(kept))} steps")
    print("step | t (us) | r, phi (deg), z (dx) | thermal (J/kg) | rho | p (GPa) | S_zz (GPa) | eps_p | v (m/s) | nearest (dx)")
    for s in kept[-last:]:
        x = s["x"][:, pid]
        r, phi = np.hypot(x[0], x[1]), np.degrees(np.arctan2(x[1], x[0]))
        d = np.linalg.norm(s["x"] - x[:, None], axis=0)
        d[pid] = np.inf
        th = thermal(s["rho"][pid], s["e"][pid], s["S"][:, pid])
        v = s["v"][:, pid]
        print(f"{s['step']} | {s['t'] * 1e6:.3f} | {r / dx:.2f}, {phi:.1f}, {x[2] / dx:.2f} | {th:.4g} | "
              f"{s['rho'][pid]:.0f} | {s['p'][pid] / 1e9:.3f} | {s['S'][2, pid] / 1e9:.3f} | {s['eps_p'][pid]:.3f} | "
              f"({v[0]:.1f}, {v[1]:.1f}, {v[2]:.1f}) | {np.sort(d)[:3] / dx} ")
    s = kept[-1]
    x = s["x"][:, pid]
    d = np.linalg.norm(s["x"] - x[:, None], axis=0) / dx
    print(f"neighbours at the end (h / dx = {s['h'][pid] / dx:.2f}, kgc diag {s['kgc'][[0, 4, 8], pid]})")
    for j in np.argsort(d)[1:13]:
        xj = s["x"][:, j] / dx
        print(f"  id {j}: {d[j]:.2f} dx at ({xj[0]:.2f}, {xj[1]:.2f}, {xj[2]:.2f}), thermal "
              f"{thermal(s['rho'][j], s['e'][j], s['S'][:, j]):.4g}, p {s['p'][j] / 1e9:.3f} GPa")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=10)
    ap.add_argument("--lattice", default="cubic", choices=("cubic", "rings"))
    ap.add_argument("--t-end", type=float, default=80.0, help="us")
    ap.add_argument("--keep", type=int, default=80)
    ap.add_argument("--every", type=float, default=10.0, help="checkpoint interval (us)")
    ap.add_argument("--checkpoints", default=None, help="directory for the checkpoints (none if not given)")
    ap.add_argument("--restart", default=None)
    ap.add_argument("--out", default="stop.npz")
    args = ap.parse_args()
    if args.restart:
        sim = cs.Simulation.restart(args.restart, threads=1, progress=False,
                                    scene=ROD3.scene(args.n, "tkc-muscl", args.lattice))
    else:
        sim = cs.Simulation(ROD3.scene(args.n, "tkc-muscl", args.lattice), threads=1, progress=False)
    kept = collections.deque(maxlen=args.keep)
    t_end, next_ck = args.t_end * 1e-6, (np.floor(sim.t * 1e6 / args.every) + 1) * args.every * 1e-6
    start = time.time()
    error = None
    try:
        while sim.t < t_end * (1 - 1e-12):
            sim.run(t_end, max_steps=1)
            kept.append(snapshot(sim))
            if args.checkpoints and sim.t >= next_ck:
                sim.checkpoint(pathlib.Path(args.checkpoints) / f"n{args.n}_t{sim.t * 1e6:.0f}.h5")
                next_ck += args.every * 1e-6
                print(f"checkpoint at {sim.t * 1e6:.3f} us, step {sim.step}, wall {time.time() - start:.0f} s", flush=True)
    except cs.PhysicsError as err:
        error = err
        print("stopped:", err, flush=True)
    print(f"t = {sim.t * 1e6:.3f} us, step {sim.step}, wall {time.time() - start:.0f} s")
    pid = -1
    if error is not None:
        import re
        pid = int(re.search(r"particle (\d+)", str(error)).group(1))
        report(list(kept), pid, args.n)
    np.savez_compressed(args.out, pid=pid, n=args.n, **{f"{k}_{i}": s[k] for i, s in enumerate(kept) for k in s})


if __name__ == "__main__":
    main()
