"""Convergence study of the 3D cylindrical Sod problem (cases/sod_cylindrical_3d).

L2(p) against the 1D radial reference and the shock radius, against the
resolution n (particles per unit length), for first-order CSPH and TKC-CSPH
(and optionally TKC-MUSCL) on a cubic lattice and on a jittered lattice
(random offsets of up to 30 % of the spacing per axis): METHOD sec. 14 #3,
thesis figures 4-5. Every run appends a row to
benchmarks/results/verification_sod_cylindrical_3d.csv (so an interrupted
study keeps what it measured); --plot redraws the PNG from the CSV.

Usage:
    python benchmarks/verification/sod_cylindrical_3d.py [--n 40 60 80]
        [--schemes csph-rk2 tkc] [--jitter 0 0.3] [--threads 1] [--append] [--plot]
        [--save DIR] [--profiles N --save DIR]
"""

import argparse
import pathlib
import sys

import numpy as np

from _common import RESULTS, Table, environment, finish_axes, load_case, pyplot
from _common import save as save_figure

CSV = RESULTS / "verification_sod_cylindrical_3d.csv"
PNG = RESULTS / "verification_sod_cylindrical_3d.png"
FIELDS = ("scheme", "layout", "jitter", "n", "particles", "layers", "steps", "L2_p", "L1_p",
          "L1_rho", "shock_radius", "shock_radius_error", "min_rho", "min_p", "wall_s",
          "threads")


def measure(n_values, schemes, jitters, threads, append, save=None):
    case = load_case("sod_cylindrical_3d")
    table = Table(CSV, FIELDS, append=append)
    print(environment(), flush=True)
    for jitter in jitters:
        for scheme in schemes:
            for n in n_values:
                r = case.run(n, scheme, jitter=jitter, threads=threads)
                if save is not None:  # particle radii, pressures, densities and volumes
                    save.mkdir(parents=True, exist_ok=True)
                    np.savez_compressed(save / f"{r.tag}_{scheme}.npz", r=r.r, p=r.p,
                                        rho=r.sim.rho, volume=r.volume)
                e, m = r.errors, r.metrics
                row = dict(scheme=scheme, layout="jittered" if jitter else "lattice",
                           jitter=jitter, n=n, particles=r.sim.n, layers=r.nz,
                           steps=r.timing.steps, L2_p=f"{e['L2(p)']:.4e}",
                           L1_p=f"{e['L1(p)']:.4e}", L1_rho=f"{e['L1(rho)']:.4e}",
                           shock_radius=f"{m['shock radius']:.5f}",
                           shock_radius_error=f"{m['shock radius error']:.5f}",
                           min_rho=f"{m['min rho']:.5f}", min_p=f"{m['min p']:.5f}",
                           wall_s=f"{r.timing.wall:.1f}", threads=threads)
                table.record(row)
    return table


def plot(rows, path=PNG):
    """L2(p) and shock-radius error against n, one line per scheme and layout (log-log)."""
    fig, axes = pyplot().subplots(1, 2, figsize=(11, 4.3))
    styles = {"lattice": "-", "jittered": "--"}
    colours = {}
    for key in sorted({(r["scheme"], r["layout"]) for r in rows}):
        sel = sorted((r for r in rows if (r["scheme"], r["layout"]) == key),
                     key=lambda r: int(r["n"]))
        n = [int(r["n"]) for r in sel]
        colour = colours.setdefault(key[0], f"C{len(colours)}")
        name = f"{key[0]}, {key[1]}"
        axes[0].loglog(n, [float(r["L2_p"]) for r in sel], styles[key[1]], marker="o",
                       color=colour, label=name)
        axes[1].plot(n, [100 * float(r["shock_radius_error"]) for r in sel], styles[key[1]],
                     marker="o", color=colour, label=name)
    finish_axes(axes[0], "n (particles per unit length)", "L2(p) vs radial reference",
                "3D cylindrical Sod, t = 0.25: pressure error")
    axes[1].axhspan(-1, 1, color="0.85", label="within 1 %")
    axes[1].axhline(0.0, color="k", lw=0.8)
    axes[1].set_xlabel("n (particles per unit length)")
    axes[1].set_ylabel("shock radius error (%)")
    axes[1].set_title("shock radius vs reference 0.81336")
    axes[1].grid(True, alpha=0.3)
    return save_figure(fig, path)


def profiles(save, n, path=RESULTS / "verification_sod_cylindrical_3d_profiles.png"):
    """p against r of the saved runs at resolution n (one panel per scheme, both layouts),
    with the reference; reads the particle data written by --save."""
    ref = load_case("sod_cylindrical_2d").reference()
    files = sorted(save.glob(f"sod_cylindrical_3d_n{n}*.npz"))
    schemes = sorted({f.stem.rsplit("_", 1)[1] for f in files})
    fig, axes = pyplot().subplots(1, len(schemes), figsize=(4.2 * len(schemes), 3.8), squeeze=False)
    for ax, scheme in zip(axes[0], schemes):
        for f in files:
            if f.stem.rsplit("_", 1)[1] != scheme:
                continue
            data = np.load(f)
            jittered = "jitter" in f.stem
            ax.plot(data["r"], data["p"], ".", ms=0.6, alpha=0.25, rasterized=True,
                    color="tab:red" if jittered else "tab:blue",
                    label="jittered 30 %" if jittered else "lattice")
        ax.plot(ref["r"], ref["p"], "k-", lw=1.0, label="radial reference")
        ax.set_xlim(0.0, 1.0)
        ax.set_title(f"{scheme}, n = {n}")
        ax.set_xlabel("r")
        ax.set_ylabel("p")
        ax.legend(fontsize="small", markerscale=12, loc="upper right")
    return save_figure(fig, path)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, nargs="+", default=[40, 60, 80])
    parser.add_argument("--schemes", nargs="+", default=["csph-rk2", "tkc"])
    parser.add_argument("--jitter", type=float, nargs="+", default=[0.0, 0.3])
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--append", action="store_true", help="add to the existing CSV")
    parser.add_argument("--plot", action="store_true", help="only redraw the PNG from the CSV")
    parser.add_argument("--save", type=pathlib.Path,
                        help="directory for the particle data (r, p, rho, volume) of every run")
    parser.add_argument("--profiles", type=int, metavar="N",
                        help="only draw p against r of the runs at resolution N saved by --save")
    args = parser.parse_args(argv)
    if args.profiles:
        print(f"wrote {profiles(args.save, args.profiles)}")
        return 0
    if not args.plot:
        measure(args.n, args.schemes, args.jitter, args.threads, args.append, args.save)
    print(f"wrote {plot(Table(CSV, FIELDS, append=True).rows())}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
