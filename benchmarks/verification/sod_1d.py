"""Sod 1D convergence and cost study (cases/sod_1d): L1(rho), order, oscillation, run time.

Runs cases/sod_1d run() at n = 200, 400, 800 with equal spacing and equal
mass for first-order CSPH (csph: symplectic Euler, CFL 0.3), MUSCL (van Leer,
RK2), TKC-MUSCL (van Leer and minmod, RK2) and the shock scheme (tkc-muscl-shock
at the case's k_h 1.3), one thread, and writes
benchmarks/results/verification_sod_1d.csv and .png (L1(rho) against n).

Usage: python benchmarks/verification/sod_1d.py [--schemes ...] [--n ...] [--plot]
"""

import argparse
import sys

from pycsph import norms

from _common import RESULTS, Table, environment, finish_axes, load_case, pyplot, save

CSV = RESULTS / "verification_sod_1d.csv"
PNG = RESULTS / "verification_sod_1d.png"
FIELDS = ("scheme", "k_h", "setup", "n", "particles", "steps", "L1_rho", "L1_p", "L1_u", "order_rho",
          "oscillation_rho", "oscillation_p", "min_rho", "min_p", "wall_s", "threads")
SCHEMES = ("csph", "csph-rk2", "tkc", "muscl", "tkc-muscl", "tkc-muscl-minmod", "tkc-muscl-shock")


def measure(schemes, n_values, threads, repeat):
    case = load_case("sod_1d")
    table = Table(CSV, FIELDS)
    print(environment(), flush=True)
    for name in schemes:
        k_h = case.SHOCK_K_H if name == "tkc-muscl-shock" else None  # else the library's 1.45
        for equal_mass in (False, True):
            previous = None
            for n in n_values:
                # best of `repeat` wall times: the runs are deterministic, only the time varies
                runs = [case.run(n, name, equal_mass, threads=threads, k_h=k_h) for _ in range(repeat)]
                r = min(runs, key=lambda run: run.timing.wall)
                e, m = r.errors, r.metrics
                order = "" if previous is None else \
                    f"{norms.convergence_order(previous[0], previous[1], n, e['rho']):.3f}"
                previous = (n, e["rho"])
                row = dict(scheme=name, k_h=r.sim.core.config()["k_h"], setup="equal mass" if equal_mass else "equal spacing",
                           n=n, particles=r.sim.n, steps=r.timing.steps,
                           L1_rho=f"{e['rho']:.4e}", L1_p=f"{e['p']:.4e}", L1_u=f"{e['u']:.4e}",
                           order_rho=order, oscillation_rho=f"{m['oscillation rho/jump']:.4f}",
                           oscillation_p=f"{m['oscillation p/jump']:.4f}",
                           min_rho=f"{m['min rho']:.5f}", min_p=f"{m['min p']:.5f}",
                           wall_s=f"{r.timing.wall:.3f}", threads=threads)
                table.record(row)
    return table


def plot(rows, path=PNG):
    fig, axes = pyplot().subplots(1, 2, figsize=(11, 4.3))
    for ax, setup in zip(axes, ("equal spacing", "equal mass")):
        for k, name in enumerate(dict.fromkeys(r["scheme"] for r in rows)):
            sel = [r for r in rows if r["scheme"] == name and r["setup"] == setup]
            ax.loglog([int(r["n"]) for r in sel], [float(r["L1_rho"]) for r in sel], "o-",
                      color=f"C{k}", label=name)
        if setup == "equal spacing":
            ax.plot([400], [4e-3], "kv", ms=8, label="target tkc-muscl at n = 400")
        finish_axes(ax, "n (spacings across the tube; left side)", "L1(rho) at t = 0.2",
                    f"Sod 1D, {setup}")
    return save(fig, path)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--schemes", nargs="+", default=list(SCHEMES))
    parser.add_argument("--n", type=int, nargs="+", default=[200, 400, 800])
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--repeat", type=int, default=3, help="runs per point; best wall time kept")
    parser.add_argument("--plot", action="store_true", help="only redraw the PNG from the CSV")
    args = parser.parse_args(argv)
    if not args.plot:
        measure(args.schemes, args.n, args.threads, args.repeat)
    print(f"wrote {plot(Table(CSV, FIELDS, append=True).rows())}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
