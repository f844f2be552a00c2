"""Copper impact (cases/copper_impact_1d): L1(sigma_xx) against the particle count, CSPH and TKC-MUSCL.

Thesis figure 2: runs the case's run() at 400 to 6400 particles for
first-order CSPH (csph, Euler) and TKC-MUSCL (RK2) with the case's minmod
limiter and with van Leer, one thread, and writes
benchmarks/results/verification_copper_impact.csv and .png.

Usage: python benchmarks/verification/copper_impact.py [--n ...]
"""

import argparse
import sys

from pycsph import norms

from _common import RESULTS, Table, environment, finish_axes, load_case, pyplot, save

CSV = RESULTS / "verification_copper_impact.csv"
PNG = RESULTS / "verification_copper_impact.png"
FIELDS = ("scheme", "limiter", "n", "L1_sigma_xx", "order", "plateau_error", "precursor_error",
          "precursor_front_error", "plastic_front_error", "steps", "wall_s")
RUNS = (("csph", "minmod"), ("tkc-muscl", "minmod"), ("tkc-muscl", "vanleer"))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, nargs="+", default=[400, 800, 1600, 3200, 6400])
    args = parser.parse_args(argv)
    case = load_case("copper_impact_1d")
    table = Table(CSV, FIELDS)
    print(environment(), flush=True)
    for scheme, limiter in RUNS:
        previous = None
        for n in args.n:
            r = case.run(n, scheme, threads=1, limiter=limiter)  # csph has no reconstruction
            e, m = r.errors["sigma_xx"], r.metrics
            order = "" if previous is None else f"{norms.convergence_order(previous[0], previous[1], n, e):.2f}"
            previous = (n, e)
            row = dict(scheme=scheme, limiter=limiter if scheme != "csph" else "", n=n,
                       L1_sigma_xx=f"{e:.4e}", order=order,
                       plateau_error=f"{m['plateau error']:.5f}",
                       precursor_error=f"{m['precursor error']:.4f}",
                       precursor_front_error=f"{m['precursor front error']:.4f}",
                       plastic_front_error=f"{m['plastic front error']:.4f}",
                       steps=r.timing.steps, wall_s=f"{r.timing.wall:.2f}")
            table.record(row)
    fig, ax = pyplot().subplots(figsize=(6, 4.3))
    data = table.rows()
    for k, (scheme, limiter) in enumerate(RUNS):
        sel = [r for r in data if r["scheme"] == scheme and (scheme == "csph" or r["limiter"] == limiter)]
        ax.loglog([int(r["n"]) for r in sel], [float(r["L1_sigma_xx"]) for r in sel], "o-",
                  color=f"C{k}", label=scheme if scheme == "csph" else f"{scheme} ({limiter})")
    finish_axes(ax, "particles along x", "L1(sigma_xx) / |plateau|",
                "Copper impact at 400 m/s, t = 0.737 us")
    print(f"wrote {save(fig, PNG)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
