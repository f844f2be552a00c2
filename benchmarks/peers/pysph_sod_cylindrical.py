"""PySPH on the cylindrical Sod problem in 2D: wall time of the time loop, L1(rho), L2(p).

r < 0.4: rho = 1, p = 1; outside rho = 0.125, p = 0.1; at rest; gamma = 1.4;
t = 0.25; square [-1, 1]^2 with mirror (wall) ghosts on all sides. Particles
on the same cell-centred lattice as csph_sod_cylindrical.py (nx by nx, spacing
dx = 2/nx, mass rho dx^2: PySPH's "constant_volume" 2D setup). PySPH's GSPH
and MPM schemes are configured as in PySPH's own 2D gas-dynamics example
(pysph.examples.gas_dynamics.riemann_2d): GSPH with kernel_factor 1.5, MPM with
1.2. Fixed time step dt = C dx / c_in (c_in = sqrt(1.4), the dense side's sound
speed), C per scheme the largest stable value found with --find-dt.

Errors are volume-weighted (V = m/rho) against
cases/sod_cylindrical_2d/reference.csv, interpolated by radius. Every run is a
fresh process; the first run of each scheme compiles into a private code cache
and is not timed. Timed: ``solver.solve()`` only, serial, output off.

Usage (benchmark environment from setup_env.sh):
    python pysph_sod_cylindrical.py [--schemes gsph] [--nx 50,100,200] [--csv FILE]
    python pysph_sod_cylindrical.py --find-dt [--schemes gsph] [--nx 50]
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
C_IN = math.sqrt(1.4)
KERNEL_FACTOR = {"gsph": 1.5, "mpm": 1.2}

# Largest stable C = dt c_in / dx, found with --find-dt.
LARGEST_STABLE_C_2D = {"gsph": 1.0, "mpm": 0.2}

SCAN_C = (0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0, 1.2, 1.5, 2.0)


def time_step(nx, c):
    return c * ((common.SOD2D["hi"] - common.SOD2D["lo"]) / nx) / C_IN


def make_app_class():
    """The PySPH Application of the cylindrical Sod problem (PySPH imported lazily)."""
    from pysph.base.nnps import DomainManager
    from pysph.base.utils import get_particle_array as gpa
    from pysph.solver.application import Application
    from pysph.sph.scheme import GasDScheme, GSPHScheme, SchemeChooser

    sod = common.SOD2D
    gamma = sod["gamma"]

    class CylindricalSod(Application):
        def add_user_options(self, group):
            group.add_argument("--nx", action="store", type=int, dest="nx", default=50,
                               help="particles per axis")

        def consume_user_options(self):
            self.nx = self.options.nx
            self.dx = (sod["hi"] - sod["lo"]) / self.nx

        def create_particles(self):
            dx, lo = self.dx, sod["lo"]
            c = lo + (np.arange(self.nx) + 0.5) * dx
            x, y = (a.ravel() for a in np.meshgrid(c, c, indexing="ij"))
            inside = x * x + y * y < sod["r0"] ** 2
            rho = np.where(inside, sod["inner"][0], sod["outer"][0])
            p = np.where(inside, sod["inner"][1], sod["outer"][1])
            m = rho * dx * dx
            h = np.full_like(x, KERNEL_FACTOR[self.options.scheme] * dx)
            fluid = gpa(name="fluid", x=x, y=y, m=m, rho=rho, h=h, u=np.zeros_like(x),
                        v=np.zeros_like(x), p=p, e=p / ((gamma - 1.0) * rho), h0=h.copy())
            self.scheme.setup_properties([fluid])
            return [fluid]

        def create_domain(self):
            return DomainManager(xmin=sod["lo"], xmax=sod["hi"], ymin=sod["lo"], ymax=sod["hi"],
                                 mirror_in_x=True, mirror_in_y=True)

        def create_scheme(self):
            gsph = GSPHScheme(
                fluids=["fluid"], solids=[], dim=2, gamma=gamma,
                kernel_factor=KERNEL_FACTOR["gsph"], g1=0.25, g2=0.5, rsolver=2,
                interpolation=1, monotonicity=1, interface_zero=True, hybrid=False,
                blend_alpha=2.0, niter=40, tol=1e-6, has_ghosts=True)
            mpm = GasDScheme(
                fluids=["fluid"], solids=[], dim=2, gamma=gamma,
                kernel_factor=KERNEL_FACTOR["mpm"], alpha1=1.0, alpha2=0.1, beta=2.0,
                update_alpha1=True, update_alpha2=True, has_ghosts=True)
            return SchemeChooser(default="gsph", gsph=gsph, mpm=mpm)

        def configure_scheme(self):
            self.scheme.configure_solver(dt=time_step(self.nx, 0.1), tf=sod["t_end"],
                                         adaptive_timestep=False)

    return CylindricalSod


# ---------------------------------------------------------------- one run (child process)
def child(spec):
    app_class = make_app_class()
    out_dir = tempfile.mkdtemp(prefix="pysph-sod2d-")
    try:
        app = app_class(fname="sod2d_" + spec["scheme"])
        argv = ["--scheme", spec["scheme"], "--nx", str(spec["nx"]),
                "--tf", repr(common.SOD2D["t_end"]), "--timestep", repr(spec["dt"]),
                "--no-adaptive-timestep", "--disable-output", "-q", "-d", out_dir]
        if spec.get("max_steps"):
            argv += ["--max-steps", str(spec["max_steps"])]
        t0, s0 = time.perf_counter(), common.cpu_seconds()
        app.setup(argv)
        t1 = time.perf_counter()
        c1 = time.process_time()
        setup_cpu = common.cpu_seconds() - s0
        fluid = app.particles[0]
        n_real = fluid.get_number_of_particles(real=True)
        x0, y0 = fluid.x[:n_real], fluid.y[:n_real]
        n_left = int(np.sum(x0 * x0 + y0 * y0 < common.SOD2D["r0"] ** 2))
        app.solver.solve(False)
        t2 = time.perf_counter()
        c2 = time.process_time()
        real = fluid.tag[:fluid.get_number_of_particles()] == 0
        x, y, rho, m, p = (getattr(fluid, k)[real].copy() for k in ("x", "y", "rho", "m", "p"))
        result = dict(scheme=spec["scheme"], nx=spec["nx"], dt=float(spec["dt"]),
                      steps=int(app.solver.count), t=float(app.solver.t), n_total=int(n_real),
                      n_left=n_left, n_real_end=int(x.size), setup_s=t1 - t0,
                      setup_cpu_s=setup_cpu, wall_s=t2 - t1, cpu_s=c2 - c1)
        if common.finite(x, y, rho, p) and np.all(rho > 0):
            result.update(common.sod2d_errors(x, y, rho, m, p))
        else:
            result.update(L1_rho=float("nan"), L2_p=float("nan"), rho_max=float("nan"))
        common.emit(result)
    finally:
        shutil.rmtree(out_dir, ignore_errors=True)


def run(spec, cache_home, timeout=1800):
    env = common.serial_env()
    env["HOME"] = cache_home  # PySPH and compyle keep generated code under ~/.pysph, ~/.compyle
    return common.run_child(SCRIPT, ["--child", json.dumps(spec)], env=env, timeout=timeout)


def compile_scheme(scheme, nx, cache_home, log):
    cold = run(dict(scheme=scheme, nx=nx, dt=time_step(nx, 0.1), max_steps=1), cache_home)
    if "error" in cold:
        raise RuntimeError(f"PySPH 2D {scheme}: {cold['error']}")
    log(f"pysph 2D {scheme}: code generation + compilation run, setup {cold['setup_s']:.1f} s "
        f"({cold['setup_cpu_s']:.1f} s CPU with the compiler)")
    return cold


def benchmark(schemes, nxs, c_values, cache_home, log=print, budget_s=None):
    """One row per scheme and resolution. A resolution is skipped when the previous
    one's wall time, scaled by (nx / nx_previous)^3 (particles times steps), would
    exceed budget_s."""
    rows = []
    for scheme in schemes:
        c = c_values[scheme]
        cold = compile_scheme(scheme, nxs[0], cache_home, log)
        cost, last = None, None
        for nx in nxs:
            if budget_s and last is not None and last * (nx / last_nx) ** 3 > budget_s:
                log(f"pysph 2D {scheme} nx={nx}: skipped (expected over {budget_s:.0f} s)")
                break
            res = run(dict(scheme=scheme, nx=nx, dt=time_step(nx, c)), cache_home)
            if "error" in res:
                log(f"pysph 2D {scheme} nx={nx}: {res['error']}")
                continue
            if cost is None:
                cost = common.compile_cost(cold, res)
            last, last_nx = res["wall_s"], nx
            r = common.row(code="pysph", scheme=scheme, n_total=res["n_total"],
                           n_left=res["n_left"], dt=res["dt"], steps=res["steps"],
                           wall_s=res["wall_s"],
                           us_per_particle_step=(1e6 * res["wall_s"]
                                                 / (res["steps"] * res["n_total"])),
                           L1_rho=res["L1_rho"], compile_s=cost[0], L2_p=res["L2_p"],
                           cpu_s=res["cpu_s"], compile_cpu_s=cost[1],
                           setting=f"C={c:g} (dt c_in/dx); nx={nx}")
            rows.append(r)
            log(f"pysph {scheme:5s} 2D nx={nx:4d} n={res['n_total']:6d} (r<0.4: {res['n_left']}) "
                f"steps={res['steps']:5d} wall={res['wall_s']:8.3f} s  "
                f"{r['us_per_particle_step']:7.2f} us/particle-step  L1(rho)={res['L1_rho']:.3e}  "
                f"L2(p)={res['L2_p']:.3e}")
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--child", help=argparse.SUPPRESS)
    parser.add_argument("--schemes", default="gsph", help="gsph and/or mpm")
    parser.add_argument("--nx", default="50,100,200", help="particles per axis, comma separated")
    parser.add_argument("--c", default="", help="override C = dt c_in/dx, e.g. gsph=0.5")
    parser.add_argument("--budget", type=float, default=240.0,
                        help="skip a resolution expected to take longer than this (s)")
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
    nxs = common.int_list(args.nx)
    c_values = common.overrides(args.c, LARGEST_STABLE_C_2D)
    log = lambda msg: print(msg, file=sys.stderr, flush=True)  # noqa: E731
    cache_home = args.cache_home or tempfile.mkdtemp(prefix="pysph-home-")
    try:
        if args.find_dt:
            def scan_run(scheme, nx, c):
                dt = time_step(nx, c)
                return {"dt": dt, **run(dict(scheme=scheme, nx=nx, dt=dt), cache_home)}

            rows, _ = common.scan_steps(
                "pysph", schemes, nxs, SCAN_C, scan_run, ("L1_rho", "L2_p"),
                common.SOD2D["t_end"], log, size_key="nx", value_key="C",
                prepare=lambda scheme: compile_scheme(scheme, nxs[0], cache_home, log))
            common.write_scan(rows, args.csv)
        else:
            rows = benchmark(schemes, nxs, c_values, cache_home, log, args.budget)
            common.write_csv(rows, args.csv, append=args.append)
    finally:
        if not args.cache_home:
            shutil.rmtree(cache_home, ignore_errors=True)


if __name__ == "__main__":
    main()
