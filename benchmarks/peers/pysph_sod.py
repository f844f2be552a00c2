"""PySPH on Sod 1D: wall time of the time loop and L1(rho), per scheme and resolution.

The problem is csph's Sod 1D: x in [-0.5, 0.5], interface at 0, t = 0.2,
gamma = 1.4, rho 1 / 0.125, p 1 / 0.1, at rest. PySPH's own gas-dynamics Sod
example (pysph.examples.gas_dynamics.sod_shocktube) sets up this domain and
these states, with mirror (wall) ghosts at both ends and equal-mass particles
(nl on the dense side, nl/8 on the other), and is run here through its
command-line options with the end time set to 0.2 and a fixed time step.

The time step is dt = C dx_l / c_l (dx_l = 0.5/nl the dense-side spacing, c_l
= sqrt(1.4) its sound speed). C per scheme is the largest stable value found
with --find-dt (see the module constant LARGEST_STABLE_C and benchmarks/README.md).

Every run is a fresh process (PySPH numbers its generated code per process,
so a second run in one process recompiles); the first run of each scheme
compiles into a private code cache and is not timed, the runs after it load
the cached module. Timed: ``solver.solve()`` only, serial (OMP_NUM_THREADS=1,
no --openmp), output off.

Usage (benchmark environment from setup_env.sh):
    python pysph_sod.py [--schemes gsph,mpm] [--nl 100,200,400,800] [--csv FILE]
    python pysph_sod.py --find-dt [--schemes gsph,mpm] [--nl 200]
"""

import argparse
import json
import math
import pathlib
import shutil
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import _common as common  # noqa: E402

SCRIPT = pathlib.Path(__file__).resolve()
C_LEFT = math.sqrt(1.4 * 1.0 / 1.0)  # sound speed of the dense side

# Largest stable C = dt c_l / dx_l found with --find-dt (criteria in _common.stable).
LARGEST_STABLE_C = {"gsph": 1.0, "mpm": 0.6, "adke": 0.5, "crk": 1.0}

# C values tried by --find-dt, smallest first (the smallest is the reference).
SCAN_C = (0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0)


def time_step(nl, c):
    return c * (0.5 / nl) / C_LEFT


# ---------------------------------------------------------------- one run (child process)
def child(spec):
    """Set up and run one PySPH Sod case; print its result as a tagged JSON line."""
    from pysph.examples.gas_dynamics.sod_shocktube import SodShockTube

    out_dir = tempfile.mkdtemp(prefix="pysph-sod-")
    try:
        app = SodShockTube(fname="sod_" + spec["scheme"])
        argv = ["--scheme", spec["scheme"], "--nl", str(spec["nl"]),
                "--tf", repr(common.SOD1D["t_end"]), "--timestep", repr(spec["dt"]),
                "--no-adaptive-timestep", "--disable-output", "-q", "-d", out_dir]
        if spec.get("max_steps"):
            argv += ["--max-steps", str(spec["max_steps"])]
        t0, s0 = time.perf_counter(), common.cpu_seconds()
        app.setup(argv)
        t1 = time.perf_counter()
        c1 = time.process_time()
        setup_cpu = common.cpu_seconds() - s0
        fluid = app.particles[0]
        x_init = fluid.x[:fluid.get_number_of_particles(real=True)]
        n_total = int(x_init.size)
        n_left = int(np.sum(x_init < common.SOD1D["x0"]))
        app.solver.solve(False)
        t2 = time.perf_counter()
        c2 = time.process_time()
        real = fluid.tag[:fluid.get_number_of_particles()] == 0
        x, rho, m, p = (getattr(fluid, k)[real].copy() for k in ("x", "rho", "m", "p"))
        result = dict(scheme=spec["scheme"], nl=spec["nl"], dt=float(spec["dt"]),
                      steps=int(app.solver.count), t=float(app.solver.t),
                      n_total=n_total, n_left=n_left, n_real_end=int(x.size),
                      setup_s=t1 - t0,
                      setup_cpu_s=setup_cpu, wall_s=t2 - t1, cpu_s=c2 - c1)
        if common.finite(x, rho, p) and np.all(rho > 0):
            result.update(common.sod1d_errors(x, rho, m, p))
        else:
            result.update(L1_rho=float("nan"), L2_p=float("nan"), tv_rho=float("nan"),
                          rho_max=float("nan"))
        common.emit(result)
    finally:
        shutil.rmtree(out_dir, ignore_errors=True)


def run(spec, cache_home, timeout=1800):
    env = common.serial_env()
    env["HOME"] = cache_home  # PySPH and compyle keep generated code under ~/.pysph, ~/.compyle
    return common.run_child(SCRIPT, ["--child", json.dumps(spec)], env=env, timeout=timeout)


def compile_scheme(scheme, nl, cache_home, log):
    """Cold run (one step) that generates and compiles the scheme's code; its result."""
    cold = run(dict(scheme=scheme, nl=nl, dt=time_step(nl, 0.1), max_steps=1), cache_home)
    if "error" in cold:
        raise RuntimeError(f"PySPH {scheme}: {cold['error']}")
    log(f"pysph {scheme}: code generation + compilation run, setup {cold['setup_s']:.1f} s "
        f"({cold['setup_cpu_s']:.1f} s CPU with the compiler)")
    return cold


def to_row(res, scheme, compile_cost, setting, code="pysph"):
    steps = res["steps"]
    return common.row(code=code, scheme=scheme, n_total=res["n_total"], n_left=res["n_left"],
                      dt=res["dt"], steps=steps, wall_s=res["wall_s"],
                      us_per_particle_step=1e6 * res["wall_s"] / (steps * res["n_total"]),
                      L1_rho=res["L1_rho"], compile_s=compile_cost[0], L2_p=res["L2_p"],
                      cpu_s=res["cpu_s"], compile_cpu_s=compile_cost[1], setting=setting)


def benchmark(schemes, nls, c_values, cache_home, log=print):
    """One row per scheme and resolution; compile time = cold setup - warm setup."""
    rows = []
    for scheme in schemes:
        c = c_values[scheme]
        cold = compile_scheme(scheme, nls[0], cache_home, log)
        cost = None
        for nl in nls:
            res = run(dict(scheme=scheme, nl=nl, dt=time_step(nl, c)), cache_home)
            if "error" in res:
                log(f"pysph {scheme} nl={nl}: {res['error']}")
                continue
            if cost is None:
                cost = common.compile_cost(cold, res)
            if res["t"] < common.SOD1D["t_end"] * (1 - 1e-9):
                log(f"pysph {scheme} nl={nl}: stopped at t={res['t']}")
            r = to_row(res, scheme, cost, f"C={c:g} (dt c_l/dx_l)")
            rows.append(r)
            log(f"pysph {scheme:5s} n={r['n_total']:5d} (left {r['n_left']}) "
                f"steps={res['steps']:6d} "
                f"wall={res['wall_s']:8.3f} s  {r['us_per_particle_step']:7.2f} us/particle-step  "
                f"L1(rho)={res['L1_rho']:.3e}")
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--child", help=argparse.SUPPRESS)
    parser.add_argument("--schemes", default="gsph,mpm",
                        help="PySPH schemes of the Sod example (gsph, mpm, adke, crk, ...)")
    parser.add_argument("--nl", default="100,200,400,800",
                        help="particles on the dense side, comma separated")
    parser.add_argument("--c", default="",
                        help="override C = dt c_l/dx_l, e.g. gsph=0.2,mpm=0.3")
    parser.add_argument("--csv", help="write rows to this CSV file (default stdout)")
    parser.add_argument("--append", action="store_true", help="append to --csv")
    parser.add_argument("--find-dt", action="store_true",
                        help="scan C for the largest stable time step instead")
    parser.add_argument("--cache-home", help="keep PySPH's generated code here (default: a "
                        "fresh temporary folder, so the compilation is measured cold)")
    args = parser.parse_args()
    if args.child:
        child(json.loads(args.child))
        return
    schemes = [s for s in args.schemes.split(",") if s]
    nls = common.int_list(args.nl)
    c_values = common.overrides(args.c, LARGEST_STABLE_C)
    log = lambda msg: print(msg, file=sys.stderr, flush=True)  # noqa: E731
    cache_home = args.cache_home or tempfile.mkdtemp(prefix="pysph-home-")
    try:
        if args.find_dt:
            def scan_run(scheme, nl, c):
                dt = time_step(nl, c)
                return {"dt": dt, **run(dict(scheme=scheme, nl=nl, dt=dt), cache_home)}

            rows, _ = common.scan_steps(
                "pysph", schemes, nls, SCAN_C, scan_run, ("L1_rho", "tv_rho"),
                common.SOD1D["t_end"], log, size_key="nl", value_key="C",
                prepare=lambda scheme: compile_scheme(scheme, nls[0], cache_home, log))
            common.write_scan(rows, args.csv)
        else:
            rows = benchmark(schemes, nls, c_values, cache_home, log)
            common.write_csv(rows, args.csv, append=args.append)
    finally:
        if not args.cache_home:
            shutil.rmtree(cache_home, ignore_errors=True)


if __name__ == "__main__":
    main()
