"""The axis region of the spherical Sod run in r-z: what the rings nearest r = 0 do.

Runs the case (run.py) to t = 0.25 and reports, for the rings that start in the lattice columns
1, 2, 3 and 6 (r = dx/2, 3 dx/2, ...): where they are at the end (r / dx: least, mean, largest),
how many sit below the area floor r_min = 0.25 h (impl.h, METHOD 7.5 item 2), how far they left
their ray from the origin (a spherical flow keeps r / R of a particle: the ratio end over start
is 1), and the ring-volume weighted L1(rho) of the rings within dx, dx-2dx, 2dx-4dx of the axis
and beyond.
Writes axis_region.png: (left) rho against the spherical radius R by band, with the reference;
(right) the end positions of the two columns' rings, (z, r / dx), and the floor.
Usage: python axis.py [--n 50] [--scheme tkc-muscl] [--plot axis_region.png]
"""

import pathlib
import sys

import numpy as np

import pycsph as cs

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import run as case  # noqa: E402

BANDS = ((0, 1), (1, 2), (2, 4), (4, None))  # in units of dx from the axis
R_MIN = 0.25  # the area floor r_min / h (impl.h CSPH_RZ_R_MIN)


def axis_region(n=50, scheme="tkc-muscl", ref=None):
    """Run to t = 0.25; returns a dict: the end state (r, z, R, rho, volume, h), the start column
    (0, 1, or -1 beyond) of each ring, L1(rho) per band of BANDS and the reference."""
    dx = 1.0 / n
    sim = cs.Simulation(case.scene(n, scheme), threads=1, progress=False)
    start = np.floor(sim.x[0] / dx).astype(int)
    start_of = dict(zip(sim.field("id"), start))
    sine_of = dict(zip(sim.field("id"), sim.x[0] / np.hypot(sim.x[0], sim.x[1])))
    sim.run(case.T_END)
    ref = case.reference() if ref is None else ref
    r, z = sim.x[0], sim.x[1]
    radius = np.hypot(r, z)
    volume = sim.m / sim.rho
    error = np.abs(sim.rho - np.interp(radius, ref.r, ref.rho))
    l1 = {}
    for lo, hi in BANDS:
        band = (r >= lo * dx) & (r < (np.inf if hi is None else hi) * dx)
        l1[(lo, hi)] = np.sum(volume[band] * error[band]) / np.sum(volume[band])
    column = np.array([start_of[i] for i in sim.field("id")])
    # a spherical flow keeps each particle on its ray: r / R at the end over r / R at the start is 1
    ray = r / radius / np.array([sine_of[i] for i in sim.field("id")])
    return dict(n=n, scheme=scheme, r=r, z=z, R=radius, rho=sim.rho, h=sim.field("h"), column=column,
                ray=ray, l1=l1, ref=ref)


def report(a):
    """Lines: the two columns' end positions and the band errors."""
    dx = 1.0 / a["n"]
    lines = [f"spherical Sod in r-z, {a['scheme']}, n = {a['n']}, t = {case.T_END}"]
    moved = (a["R"] > 0.25) & (a["R"] < 0.85)  # passed by the rarefaction or the contact, not the shock
    for k in (0, 1, 2, 5):
        s = a["column"] == k
        q = a["r"][s] / dx
        floor = np.sum(a["r"][s] < R_MIN * a["h"][s])
        ray = a["ray"][s & moved]
        lines.append(f"column {k + 1} (start r = {k + 0.5} dx): {s.sum()} rings, end r/dx least {q.min():.3f} "
                     f"mean {q.mean():.3f} largest {q.max():.3f}; below the floor 0.25 h: {floor}; "
                     f"ray (r/R end over start) for 0.25 < R < 0.85: mean {ray.mean():.3f}, "
                     f"range {ray.min():.3f}-{ray.max():.3f}")
    lines.append("L1(rho) by distance from the axis: " + ", ".join(
        f"{lo}-{hi} dx {v:.2e}" if hi else f"> {lo} dx {v:.2e}" for (lo, hi), v in a["l1"].items()))
    return lines


def plot(a, path):
    """The two panels of axis_region.png."""
    from pycsph import plot as csplot
    dx = 1.0 / a["n"]
    fig, axes = csplot.figure(1, 2, 11.0, 4.2)
    left, right = axes[0]
    rest = a["r"] >= 4 * dx
    left.plot(a["R"][rest], a["rho"][rest], ".", ms=1.0, color="0.7", label="r > 4 dx", rasterized=True)
    for (lo, hi), color in zip(BANDS[:3], ("tab:red", "tab:orange", "tab:blue")):
        band = (a["r"] >= lo * dx) & (a["r"] < hi * dx)
        left.plot(a["R"][band], a["rho"][band], ".", ms=3.0, color=color, label=f"{lo} dx < r < {hi} dx")
    left.plot(a["ref"].r, a["ref"].rho, "k-", lw=1.0, label="1D spherical reference")
    left.set_xlim(0.0, 1.1)
    left.set_xlabel("R = (r^2 + z^2)^(1/2)")
    left.set_ylabel("density")
    left.legend(loc="best", fontsize="small", markerscale=2)
    for k, color in ((0, "tab:red"), (1, "tab:orange")):  # the start columns 0 and 1
        s = a["column"] == k
        right.plot(a["z"][s], a["r"][s] / dx, ".", ms=3.0, color=color, label=f"rings from column {k + 1}")
    first = np.nonzero(a["column"] == 0)[0]
    first = first[np.argsort(a["z"][first])]
    right.plot(a["z"][first], R_MIN * a["h"][first] / dx, "k-", lw=0.8, label="area floor 0.25 h of column 1")
    right.axhline(0.5, color="tab:red", lw=0.5, ls="--")
    right.axhline(1.5, color="tab:orange", lw=0.5, ls="--")
    right.set_xlabel("z")
    right.set_ylabel("r / dx at t = 0.25 (dashed: start)")
    right.legend(loc="best", fontsize="small", markerscale=2)
    fig.suptitle(f"spherical Sod in r-z, the axis region: {a['scheme']}, n = {a['n']}, t = {case.T_END}")
    return csplot.save(fig, path)


def main(argv):
    args = dict(zip(argv[::2], argv[1::2]))
    a = axis_region(int(args.get("--n", 50)), args.get("--scheme", "tkc-muscl"))
    print("\n".join(report(a)))
    if "--plot" in args:
        print(f"wrote {plot(a, args['--plot'])}")


if __name__ == "__main__":
    main(sys.argv[1:])
