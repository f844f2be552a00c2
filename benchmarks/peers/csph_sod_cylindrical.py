"""csph on the cylindrical Sod problem in 2D: wall time of sim.run, L1(rho) and L2(p).

r < 0.4: rho = 1, p = 1; outside rho = 0.125, p = 0.1; at rest; gamma = 1.4;
t = 0.25; square [-1, 1]^2 with walls (the shock, at r = 0.81, never reaches
them). The same particle setup as pysph_sod_cylindrical.py: a cell-centred
lattice of nx by nx particles (spacing dx = 2/nx), mass rho dx^2. Errors are
volume-weighted (V = m/rho) against cases/sod_cylindrical_2d/reference.csv,
interpolated by radius. Serial (threads=1); only ``sim.run(t_end)`` is timed.

Schemes as in csph_sod.py (euler, muscl, tkc-muscl), each at its largest stable
Courant number on this problem (LARGEST_STABLE_CFL_2D, found with --find-cfl).

Usage (benchmark environment from setup_env.sh):
    python csph_sod_cylindrical.py [--schemes euler,muscl,tkc-muscl] [--nx 50,100,200] [--csv FILE]
    python csph_sod_cylindrical.py --find-cfl [--nx 50,100]
"""

import argparse
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import _common as common  # noqa: E402
from csph_sod import make_scheme  # noqa: E402

# Largest stable Courant number per scheme on this problem, found with --find-cfl.
LARGEST_STABLE_CFL_2D = {"euler": 1.0, "muscl": 1.0, "tkc-muscl": 1.0}

SCAN_CFL = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)


def run(name, nx, cfl):
    """One csph cylindrical Sod run; dict of the measurements."""
    import pycsph as cs
    sod = common.SOD2D
    lo, hi, r0 = sod["lo"], sod["hi"], sod["r0"]
    (rho_in, p_in), (rho_out, p_out) = sod["inner"], sod["outer"]
    dx = (hi - lo) / nx
    gas = cs.IdealGas(gamma=sod["gamma"])
    scene = cs.Scene(dim=2, scheme=make_scheme(name, cfl))
    inside = lambda x: (x[:, 0] ** 2 + x[:, 1] ** 2) < r0 ** 2  # noqa: E731
    scene.add_block(gas, lo=(lo, lo), hi=(hi, hi), rho=rho_in, p=p_in, dx=dx, shape=inside)
    scene.add_block(gas, lo=(lo, lo), hi=(hi, hi), rho=rho_out, p=p_out, dx=dx,
                    shape=lambda x: ~inside(x))
    for axis in (0, 1):
        scene.set_boundary(axis, "wall", "wall", bounds=(lo, hi))
    sim = cs.Simulation(scene, threads=1, progress=False)
    xy = sim.x
    n_left = int(((xy[0] ** 2 + xy[1] ** 2) < r0 ** 2).sum())
    result = common.csph_run(sim, sod["t_end"], dict(scheme=name, nx=nx, cfl=cfl,
                                                     n_total=sim.n, n_left=n_left))
    if "error" in result:
        return result
    x, y = sim.x[0].copy(), sim.x[1].copy()
    rho, m, p = sim.rho.copy(), sim.m.copy(), sim.p.copy()
    if common.finite(x, y, rho, p) and (rho > 0).all():
        result.update(common.sod2d_errors(x, y, rho, m, p))
    else:
        result.update(L1_rho=math.nan, L2_p=math.nan, rho_max=math.nan)
    return result


def benchmark(schemes, nxs, cfls, log=print):
    rows = []
    for name in schemes:
        for nx in nxs:
            res = run(name, nx, cfls[name])
            if "error" in res:
                log(f"csph 2D {name} nx={nx}: {res['error']}")
                continue
            r = common.csph_row(res, f"cfl={res['cfl']:g} (mean dt); nx={res['nx']}")
            rows.append(r)
            log(f"csph  {name:9s} 2D nx={nx:4d} n={res['n_total']:6d} (r<0.4: {res['n_left']}) "
                f"steps={res['steps']:5d} wall={res['wall_s']:8.3f} s  "
                f"{r['us_per_particle_step']:7.3f} us/particle-step  L1(rho)={res['L1_rho']:.3e}  "
                f"L2(p)={res['L2_p']:.3e}")
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--schemes", default="euler,muscl,tkc-muscl")
    parser.add_argument("--nx", default="50,100,200", help="particles per axis, comma separated")
    parser.add_argument("--cfl", default="", help="override, e.g. euler=0.3,muscl=0.5")
    parser.add_argument("--csv", help="write rows to this CSV file (default stdout)")
    parser.add_argument("--append", action="store_true", help="append to --csv")
    parser.add_argument("--find-cfl", action="store_true",
                        help="scan the Courant number for the largest stable step instead")
    args = parser.parse_args()
    schemes = [s for s in args.schemes.split(",") if s]
    nxs = common.int_list(args.nx)
    cfls = common.overrides(args.cfl, LARGEST_STABLE_CFL_2D)
    log = lambda msg: print(msg, file=sys.stderr, flush=True)  # noqa: E731
    if args.find_cfl:
        # same rule as pysph_sod_cylindrical.py: L1(rho) and L2(p) within 10 % of the smallest step
        rows, _ = common.scan_steps("csph", schemes, nxs, SCAN_CFL, run, ("L1_rho", "L2_p"),
                                    common.SOD2D["t_end"], log, size_key="nx", value_key="cfl")
        common.write_scan(rows, args.csv)
    else:
        common.write_csv(benchmark(schemes, nxs, cfls, log), args.csv, append=args.append)


if __name__ == "__main__":
    main()
