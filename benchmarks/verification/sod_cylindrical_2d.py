"""Cylindrical Sod in 2D (cases/sod_cylindrical_2d): L2(p), shock radius and run time per scheme.

Runs the case's run() at n = 25, 50, 100 particles per unit length for
first-order CSPH (csph, Euler), TKC-CSPH (tkc), MUSCL and TKC-MUSCL (van
Leer and minmod), one thread, and writes
benchmarks/results/verification_sod_cylindrical_2d.csv (rows appended as
they are measured) and .png (L2(p) against n).

Usage: python benchmarks/verification/sod_cylindrical_2d.py [--schemes ...] [--n ...]
    [--append] [--plot]
"""

import argparse
import sys

from _common import RESULTS, Table, environment, finish_axes, load_case, pyplot, save

CSV = RESULTS / "verification_sod_cylindrical_2d.csv"
PNG = RESULTS / "verification_sod_cylindrical_2d.png"
FIELDS = ("scheme", "n", "particles", "steps", "L2_p", "L1_p", "L1_rho", "shock_radius",
          "shock_radius_error", "min_rho", "min_p", "wall_s", "threads")
SCHEMES = ("csph", "tkc", "muscl", "tkc-muscl", "tkc-muscl-minmod")


def measure(schemes, n_values, threads, append):
    case = load_case("sod_cylindrical_2d")
    table = Table(CSV, FIELDS, append=append)
    print(environment(), flush=True)
    for name in schemes:
        for n in n_values:
            r = case.run(n, name, threads=threads)
            e, m = r.errors, r.metrics
            row = dict(scheme=name, n=n, particles=r.sim.n, steps=r.timing.steps,
                       L2_p=f"{e['L2(p)']:.4e}", L1_p=f"{e['L1(p)']:.4e}",
                       L1_rho=f"{e['L1(rho)']:.4e}", shock_radius=f"{m['shock radius']:.5f}",
                       shock_radius_error=f"{m['shock radius error']:.5f}",
                       min_rho=f"{m['min rho']:.5f}", min_p=f"{m['min p']:.5f}",
                       wall_s=f"{r.timing.wall:.2f}", threads=threads)
            table.record(row)


def plot(rows, path=PNG):
    fig, ax = pyplot().subplots(figsize=(6, 4.3))
    for k, name in enumerate(dict.fromkeys(r["scheme"] for r in rows)):
        sel = sorted((r for r in rows if r["scheme"] == name), key=lambda r: int(r["n"]))
        ax.loglog([int(r["n"]) for r in sel], [float(r["L2_p"]) for r in sel], "o-",
                  color=f"C{k}", label=name)
    finish_axes(ax, "n (particles per unit length)", "L2(p) vs radial reference",
                "2D cylindrical Sod, t = 0.25")
    return save(fig, path)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--schemes", nargs="+", default=list(SCHEMES))
    parser.add_argument("--n", type=int, nargs="+", default=[25, 50, 100])
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--append", action="store_true", help="add to the existing CSV")
    parser.add_argument("--plot", action="store_true", help="only redraw the PNG from the CSV")
    args = parser.parse_args(argv)
    if not args.plot:
        measure(args.schemes, args.n, args.threads, args.append)
    print(f"wrote {plot(Table(CSV, FIELDS, append=True).rows())}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
