"""Where and why the 3D quarter copper rod (cases/copper_rod_3d) stops at the solid energy guard: cut
from a cubic lattice at 10 per radius (a staircase corner at the foot's rim), on rings at 16 per radius
(the axis column, detached from the rest of the body).

Runs the quarter rod at n per radius (``--lattice cubic``, the default here, or the case's rings) one
step at a time, keeping the whole state (x, v, rho, p, S, e, eps_p, h, kgc) of the last ``--keep``
steps, printing the step and particle each time the lowest thermal energy first falls a decade lower
(from -100 J/kg), and writing a checkpoint every ``--every`` us, so that a variant can be restarted
shortly before the stop. When the guard stops the run the kept steps are written to ``--out`` (.npz),
with the particle the guard names, and the particle's history is printed: its place (radius, azimuth,
height in spacings, its distances to the symmetry planes), h, its thermal energy e - e_cold - S:S/(4 G
rho), rho, p, the deviatoric stress, eps_p, v, its support (the particles and mirror images across x =
0, y = 0 and the wall z = 0 within 2 h, and how many of them are images) and its nearest neighbours;
then its kernel correction, its own images within the support, its nearest real neighbours and the
lowest thermal energies of the rod. ``--report FILE`` prints the report of a written --out file again.

If the run ends without a stop, its shape, balance and foot by azimuth are printed. Usage: python
trace.py [--n 10] [--lattice cubic] [--t-end 80] [--restart FILE] [--dt-max S] [--out stop.npz]
[--checkpoints DIR] [--report FILE] (docs/theory/bending.md, "The 3D rod at 10 per radius", "The 3D
rod at 16 per radius").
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


def images(x):
    """Every particle and its mirror images across the planes x = 0, y = 0 and the wall z = 0 (the
    ghosts of the quarter: bit k of the image's mask flips axis k); returns the positions (3, 8 N)
    and the masks (8 N,), image m of particle j at m * N + j."""
    sign = np.array([[1 - 2 * ((m >> k) & 1) for k in range(3)] for m in range(8)], dtype=float)
    return np.concatenate([x * s[:, None] for s in sign], axis=1), np.repeat(np.arange(8), x.shape[1])


def place(x, n, dx):
    """Where a particle is: radius and azimuth in the plane, height, and its distances (dx) to the
    two symmetry planes and the wall."""
    r, phi = np.hypot(x[0], x[1]), np.degrees(np.arctan2(x[1], x[0]))
    return f"r {r / dx:.2f} dx, azimuth {phi:.1f} deg, z {x[2] / dx:.2f} dx (from x = 0: {x[0] / dx:.2f}, y = 0: {x[1] / dx:.2f})"


def neighbourhood(s, pid, dx):
    """The particle's support in step s: its neighbours within 2 h (real and images), how many of
    them are its own images, and its nearest real and image neighbours."""
    xi, h = s["x"][:, pid], s["h"][pid]
    pos, mask = images(s["x"])
    d = np.linalg.norm(pos - xi[:, None], axis=0)
    d[pid] = np.inf
    owner = np.tile(np.arange(s["x"].shape[1]), 8)
    inside = d < 2.0 * h
    return {"count": int(inside.sum()), "images": int((inside & (mask > 0)).sum()),
            "own images": sorted(round(float(v / dx), 3) for v in d[(owner == pid) & inside]),
            "nearest": d[np.argsort(d)[:4]] / dx, "nearest ids": owner[np.argsort(d)[:4]],
            "nearest masks": mask[np.argsort(d)[:4]]}


def report(kept, pid, n, last=100):
    """Print the named particle's history over the kept steps, then its neighbourhood."""
    dx = ROD.RADIUS / n
    x0 = kept[-1]["x"][:, pid]
    print(f"particle {pid} at the stop: {place(x0, n, dx)}")
    print(f"history of the last {min(last, len(kept))} steps (images: mirrors across x = 0, y = 0, z = 0; "
          f"support 2 h)")
    print("step | t (us) | r, phi (deg), z (dx) | h (dx) | thermal (J/kg) | rho | p (GPa) | S_xx, S_yy, S_zz (GPa) | "
          "eps_p | v (m/s) | support: count, of it images | nearest 4 (dx, id/mask)")
    for s in kept[-last:]:
        x = s["x"][:, pid]
        r, phi = np.hypot(x[0], x[1]), np.degrees(np.arctan2(x[1], x[0]))
        th = thermal(s["rho"][pid], s["e"][pid], s["S"][:, pid])
        v, S = s["v"][:, pid], s["S"][:, pid] / 1e9
        nb = neighbourhood(s, pid, dx)
        near = ", ".join(f"{d:.2f}:{j}/{m}" for d, j, m in zip(nb["nearest"], nb["nearest ids"], nb["nearest masks"]))
        print(f"{s['step']} | {s['t'] * 1e6:.3f} | {r / dx:.2f}, {phi:.1f}, {x[2] / dx:.2f} | {s['h'][pid] / dx:.2f} | "
              f"{th:.4g} | {s['rho'][pid]:.0f} | {s['p'][pid] / 1e9:.3f} | {S[0]:.2f}, {S[1]:.2f}, {S[2]:.2f} | "
              f"{s['eps_p'][pid]:.3f} | ({v[0]:.1f}, {v[1]:.1f}, {v[2]:.1f}) | {nb['count']}, {nb['images']} | {near}")
    s = kept[-1]
    nb = neighbourhood(s, pid, dx)
    print(f"at the end: h / dx = {s['h'][pid] / dx:.2f}, kgc diag {s['kgc'][[0, 4, 8], pid]}, its own images in "
          f"the support at {nb['own images']} dx")
    x = s["x"][:, pid]
    d = np.linalg.norm(s["x"] - x[:, None], axis=0) / dx
    for j in np.argsort(d)[1:13]:
        xj = s["x"][:, j] / dx
        print(f"  id {j}: {d[j]:.2f} dx at ({xj[0]:.2f}, {xj[1]:.2f}, {xj[2]:.2f}), thermal "
              f"{thermal(s['rho'][j], s['e'][j], s['S'][:, j]):.4g}, p {s['p'][j] / 1e9:.3f} GPa, "
              f"h {s['h'][j] / dx:.2f} dx")
    th = thermal(s["rho"], s["e"], s["S"])
    print("the ten lowest thermal energies at the end:")
    for j in np.argsort(th)[:10]:
        print(f"  id {j}: {th[j]:.4g} J/kg, {place(s['x'][:, j], n, dx)}")


def load(path):
    """The kept steps, the particle and n of a written --out file."""
    data = np.load(path)
    steps = sorted({int(k.rsplit("_", 1)[1]) for k in data.files if k not in ("pid", "n")})
    kept = [{k: data[f"{k}_{i}"][()] for k in ("t", "step", *FIELDS)} for i in steps]
    return kept, int(data["pid"]), int(data["n"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=10)
    ap.add_argument("--lattice", default="cubic", choices=("cubic", "rings"))
    ap.add_argument("--t-end", type=float, default=80.0, help="us")
    ap.add_argument("--keep", type=int, default=100)
    ap.add_argument("--every", type=float, default=10.0, help="checkpoint interval (us)")
    ap.add_argument("--checkpoints", default=None, help="directory for the checkpoints (none if not given)")
    ap.add_argument("--restart", default=None)
    ap.add_argument("--dt-max", type=float, default=None, help="cap on the step (s)")
    ap.add_argument("--out", default="stop.npz")
    ap.add_argument("--report", default=None, help="print the report of a written --out file and stop")
    args = ap.parse_args()
    if args.report:
        report(*load(args.report))
        return
    if args.restart:
        sim = cs.Simulation.restart(args.restart, threads=1, progress=False,
                                    scene=ROD3.scene(args.n, "tkc-muscl", args.lattice))
    else:
        sim = cs.Simulation(ROD3.scene(args.n, "tkc-muscl", args.lattice), threads=1, progress=False)
    kept = collections.deque(maxlen=args.keep)
    t_end, next_ck = args.t_end * 1e-6, (np.floor(sim.t * 1e6 / args.every) + 1) * args.every * 1e-6
    start = time.time()
    error = None
    watch = -100.0
    try:
        while sim.t < t_end * (1 - 1e-12):
            sim.run(t_end, max_steps=1, dt_max=args.dt_max)
            kept.append(snapshot(sim))
            s = kept[-1]
            th = thermal(s["rho"], s["e"], s["S"])
            low = int(np.argmin(th))
            if th[low] < watch:  # the first step each decade lower is reached: when and where the drain starts
                print(f"step {sim.step}, t = {sim.t * 1e6:.3f} us: lowest thermal energy {th[low]:.4g} J/kg, "
                      f"particle {low}, {place(s['x'][:, low], args.n, ROD.RADIUS / args.n)}", flush=True)
                watch = 10.0 * th[low]
            if args.checkpoints and sim.t >= next_ck:
                sim.checkpoint(pathlib.Path(args.checkpoints) / f"n{args.n}_t{sim.t * 1e6:.0f}.h5")
                next_ck += args.every * 1e-6
                print(f"checkpoint at {sim.t * 1e6:.3f} us, step {sim.step}, wall {time.time() - start:.0f} s", flush=True)
    except cs.PhysicsError as err:
        error = err
        print("stopped:", err, flush=True)
    print(f"t = {sim.t * 1e6:.3f} us, step {sim.step}, wall {time.time() - start:.0f} s")
    pid = -1
    if error is None:
        length, foot = ROD3.shape(sim, args.n)
        print(f"length {length * 1e3:.3f} mm, foot {foot * 1e3:.3f} mm, balance {ROD.energy_balance(sim):+.2%}, "
              f"loose {ROD.loose(sim.x, ROD.RADIUS / args.n)}, max eps_p {float(sim.field('eps_p').max()):.2f}; "
              f"foot by 7.5-degree sector (mm) {np.round(ROD3.foot_by_azimuth(sim, args.n) * 1e3, 3)}")
    if error is not None:
        import re
        pid = int(re.search(r"particle (\d+)", str(error)).group(1))
        report(list(kept), pid, args.n)
    np.savez_compressed(args.out, pid=pid, n=args.n, **{f"{k}_{i}": s[k] for i, s in enumerate(kept) for k in s})


if __name__ == "__main__":
    main()
