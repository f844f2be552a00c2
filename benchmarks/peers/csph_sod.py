"""csph on Sod 1D: wall time of sim.run and L1(rho), per scheme and resolution.

The same problem and particle setup as pysph_sod.py: x in [-0.5, 0.5] with
walls at both ends, interface at 0, t = 0.2, gamma = 1.4, rho 1 / 0.125,
p 1 / 0.1, equal-mass particles (nl on the dense side, nl/8 on the other).
Serial (threads=1), progress off; only the ``sim.run(t_end)`` call is timed.

Schemes (pycsph.Scheme; kernel, k_h and the rest at their defaults):
    euler      integrator="euler", reconstruction="none", correction="none"   first-order CSPH
    muscl      integrator="rk2", reconstruction="muscl" (van Leer), correction="none"
    tkc-muscl  integrator="rk2", reconstruction="muscl" (van Leer), correction="tkc"

Each runs at the largest stable Courant number found with --find-cfl (module
constant LARGEST_STABLE_CFL, see benchmarks/README.md).

Usage (benchmark environment from setup_env.sh):
    python csph_sod.py [--schemes euler,muscl,tkc-muscl] [--nl 100,200,400,800] [--csv FILE]
    python csph_sod.py --find-cfl [--nl 200,400]
"""

import argparse
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import _common as common  # noqa: E402

# Every setting that tells the schemes apart is given, so that a change of
# pycsph.Scheme's defaults does not change what is measured.
SCHEMES = {
    "euler": dict(integrator="euler", reconstruction="none", correction="none"),
    "muscl": dict(integrator="rk2", reconstruction="muscl", limiter="vanleer", correction="none"),
    "tkc-muscl": dict(integrator="rk2", reconstruction="muscl", limiter="vanleer",
                      correction="tkc"),
}

# Largest stable Courant number per scheme, found with --find-cfl.
LARGEST_STABLE_CFL = {"euler": 0.7, "muscl": 0.4, "tkc-muscl": 0.7}

# Courant numbers tried by --find-cfl, smallest first (the smallest is the reference).
SCAN_CFL = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)


def make_scheme(name, cfl):
    import pycsph as cs
    return cs.Scheme(cfl=cfl, **SCHEMES[name])


def run(name, nl, cfl):
    """One csph Sod run; dict of the measurements (steps, wall_s, L1_rho, ...)."""
    import pycsph as cs
    sod = common.SOD1D
    (rho_l, _, p_l), (rho_r, _, p_r) = sod["left"], sod["right"]
    gas = cs.IdealGas(gamma=sod["gamma"])
    mass = rho_l * (sod["x0"] - sod["x_lo"]) / nl
    scene = cs.Scene(dim=1, scheme=make_scheme(name, cfl))
    scene.add_block(gas, lo=(sod["x_lo"],), hi=(sod["x0"],), rho=rho_l, p=p_l, mass=mass)
    scene.add_block(gas, lo=(sod["x0"],), hi=(sod["x_hi"],), rho=rho_r, p=p_r, mass=mass)
    scene.set_boundary(0, "wall", "wall", bounds=(sod["x_lo"], sod["x_hi"]))
    sim = cs.Simulation(scene, threads=1, progress=False)
    n_total = sim.n
    n_left = int((sim.x[0] < sod["x0"]).sum())
    result = common.csph_run(sim, sod["t_end"], dict(scheme=name, nl=nl, cfl=cfl,
                                                     n_total=n_total, n_left=n_left))
    if "error" in result:
        return result
    x, rho, m, p = sim.x[0].copy(), sim.rho.copy(), sim.m.copy(), sim.p.copy()
    if common.finite(x, rho, p) and (rho > 0).all():
        result.update(common.sod1d_errors(x, rho, m, p))
    else:
        result.update(L1_rho=math.nan, L2_p=math.nan, tv_rho=math.nan, rho_max=math.nan)
    return result


def benchmark(schemes, nls, cfls, log=print):
    rows = []
    for name in schemes:
        for nl in nls:
            res = run(name, nl, cfls[name])
            if "error" in res:
                log(f"csph {name} nl={nl}: {res['error']}")
                continue
            r = common.csph_row(res, f"cfl={res['cfl']:g} (mean dt)")
            rows.append(r)
            log(f"csph  {name:9s} n={res['n_total']:5d} (left {res['n_left']}) "
                f"steps={res['steps']:6d} wall={res['wall_s']:8.3f} s  "
                f"{r['us_per_particle_step']:7.3f} us/particle-step  L1(rho)={res['L1_rho']:.3e}")
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--schemes", default="euler,muscl,tkc-muscl")
    parser.add_argument("--nl", default="100,200,400,800",
                        help="particles on the dense side, comma separated")
    parser.add_argument("--cfl", default="", help="override, e.g. euler=0.3,muscl=0.5")
    parser.add_argument("--csv", help="write rows to this CSV file (default stdout)")
    parser.add_argument("--append", action="store_true", help="append to --csv")
    parser.add_argument("--find-cfl", action="store_true",
                        help="scan the Courant number for the largest stable step instead")
    args = parser.parse_args()
    schemes = [s for s in args.schemes.split(",") if s]
    nls = common.int_list(args.nl)
    cfls = common.overrides(args.cfl, LARGEST_STABLE_CFL)
    log = lambda msg: print(msg, file=sys.stderr, flush=True)  # noqa: E731
    if args.find_cfl:
        # same rule as pysph_sod.py: L1(rho) and TV(rho) within 10 % of the smallest step
        rows, _ = common.scan_steps("csph", schemes, nls, SCAN_CFL, run, ("L1_rho", "tv_rho"),
                                    common.SOD1D["t_end"], log, size_key="nl", value_key="cfl")
        common.write_scan(rows, args.csv)
    else:
        common.write_csv(benchmark(schemes, nls, cfls, log), args.csv, append=args.append)


if __name__ == "__main__":
    main()
