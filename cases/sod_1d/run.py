"""1D Sod shock tube against the exact Riemann solution (METHOD sec. 14, regression tests).

Gas at rest between walls at x = -0.5 and 0.5, gamma = 1.4: rho = 1, p = 1
for x < 0 and rho = 0.125, p = 0.1 for x > 0; compared at t = 0.2, before
any wave reaches a wall. Usage: python run.py [--n 400] [--scheme tkc-muscl]
[--equal-mass] [--cfl 0.7] [--out FILE.png]; python run.py --table prints the
convergence table of README.md, python run.py --cfl-scan the Courant number scan,
python run.py --startup the error of tkc-muscl-strong started from the exact solution at
later times (docs/theory/strong-shocks.md).
The shock scheme meets the 2 % oscillation target at k_h = 1.3 (README.md):
``run(400, "tkc-muscl-shock", k_h=SHOCK_K_H)``.
"""

import sys

import numpy as np

import pycsph as cs
from pycsph import norms
from pycsph.cases import scheme as named_scheme
from pycsph.shocktube import ShockTube, run_tube

SOD = ShockTube(left=(1.0, 0.0, 1.0), right=(0.125, 0.0, 0.1), x0=0.0, view=(-0.5, 0.5),
                t_end=0.2)
JUMP = {"rho": 1.0 - 0.125, "p": 1.0 - 0.1}
# smoothing length factor at which tkc-muscl-shock meets every Sod target (README.md); the
# library's 1D default 1.45 leaves the pressure oscillation at 2.1 %
SHOCK_K_H = 1.3


def run(n=400, scheme="tkc-muscl", equal_mass=False, t_end=None, threads=None, progress=False,
        cfl=None, k_h=None):
    """Sod tube with n particle spacings across [-0.5, 0.5]; equal spacing 1/n, or
    with ``equal_mass`` the right side at the left side's particle mass; ``cfl``
    and ``k_h`` override the scheme's Courant number and smoothing length factor.

    Returns a ``pycsph.shocktube.TubeRun``; besides the L1 errors its metrics
    hold the smallest density and pressure and the largest spurious
    oscillation of rho and p relative to their initial jumps (the exact
    density and pressure are non-increasing in x, see
    ``pycsph.norms.oscillation``).
    """
    result = run_tube(SOD, n, scheme, equal_mass, t_end, threads, progress, cfl, k_h)
    for key, jump in JUMP.items():
        result.metrics[f"oscillation {key}/jump"] = norms.oscillation(result.profile[key]) / jump
    result.title = "1D Sod shock tube" + (" (equal mass)" if equal_mass else "")
    result.tag = "sod_1d" + ("_equal_mass" if equal_mass else "")
    return result


def table(schemes=(("csph", None, None), ("csph", 0.7, None), ("muscl", None, None),
                   ("tkc-muscl", None, None), ("tkc-muscl-shock", None, SHOCK_K_H)),
          resolutions=(200, 400, 800), threads=1):
    """Print L1(rho), its observed order, oscillations, minima and run times (README.md);
    schemes are (name, cfl, k_h) triples, None for the scheme's default."""
    print("| scheme | cfl | k_h | setup | n | particles | L1(rho) | order | L1(p) | oscillation rho | "
          "oscillation p | min rho | min p | run time (s) |")
    print("|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name, cfl, k_h in schemes:
        for equal_mass in (False, True):
            previous = None
            for n in resolutions:
                r = run(n, name, equal_mass, threads=threads, cfl=cfl, k_h=k_h)
                order = "" if previous is None else \
                    f"{norms.convergence_order(previous[0], previous[1], n, r.errors['rho']):.2f}"
                previous = (n, r.errors["rho"])
                m = r.metrics
                config = r.sim.core.config()
                print(f"| {name} | {config['cfl']:g} | {config['k_h']:g} | "
                      f"{'equal mass' if equal_mass else 'equal spacing'} | {n} | "
                      f"{r.sim.n} | {r.errors['rho']:.3e} | {order} | {r.errors['p']:.3e} | "
                      f"{m['oscillation rho/jump']:.2%} | {m['oscillation p/jump']:.2%} | "
                      f"{m['min rho']:.5f} | {m['min p']:.5f} | {r.timing.wall:.2f} |", flush=True)


def cfl_scan(cfls=(0.1, 0.2, 0.3, 0.5, 0.7, 0.85, 1.0), resolutions=(200, 400, 800), threads=1):
    """Print L1(rho) of first-order CSPH (csph, equal spacing) against the Courant number."""
    print("| cfl | " + " | ".join(f"L1(rho) n = {n}" for n in resolutions) + " |")
    print("|---:|" + "---:|" * len(resolutions))
    for cfl in cfls:
        errors = [run(n, "csph", threads=threads, cfl=cfl).errors["rho"] for n in resolutions]
        print(f"| {cfl:g} | " + " | ".join(f"{e:.3e}" for e in errors) + " |", flush=True)


# where L1(rho) at t = 0.2 lies: ahead of the fan, the fan, the star plateau, the contact
# (exact 0.1855), the shock (exact 0.3504)
REGIONS = (("ahead", -0.5, -0.26), ("fan", -0.26, 0.0), ("plateau", 0.0, 0.1), ("contact", 0.1, 0.27),
           ("shock", 0.27, 0.5))


def started(n, scheme, t0, k_h=None, threads=1, **overrides):
    """L1(rho) at t = 0.2 by region (REGIONS, and the total) of the tube with equal spacing 1/n
    started from the exact solution at t0 (masses rho dx; t0 = 0 is the step of ``run``), so that
    the error the first steps at the discontinuity leave is what t0 > 0 takes away; ``overrides``
    are Scheme settings over the named scheme's (docs/theory/strong-shocks.md, "one change at a
    time")."""
    settings = named_scheme(scheme, **({} if k_h is None else {"k_h": k_h}), **overrides)
    dx = (SOD.view[1] - SOD.view[0]) / n
    if t0 == 0.0:
        sim = cs.Simulation(SOD.scene(n, settings, False, SOD.t_end), threads=threads, progress=False, log=None)
    else:
        lo, hi = SOD.walls(dx, dx, SOD.t_end)
        x = np.arange(lo + 0.5 * dx, hi, dx)
        exact = SOD.exact(x, t0)
        scene = cs.Scene(dim=1, scheme=settings)
        scene.add_particles(cs.IdealGas(gamma=SOD.gamma), x=x[:, None], m=exact.rho * dx, rho=exact.rho, p=exact.p)
        scene.set_boundary(0, "symmetry", "symmetry", bounds=(lo, hi))
        sim = cs.Simulation(scene, threads=threads, progress=False, log=None)
        sim.v[0][:] = exact.u[sim.id]
    sim.run(SOD.t_end - t0)
    x = sim.x[0]
    inside = (x >= SOD.view[0]) & (x <= SOD.view[1])
    err = np.abs(sim.rho - SOD.exact(x, SOD.t_end).rho) * sim.m / sim.rho * inside
    parts = {name: float(err[(x >= a) & (x < b)].sum()) for name, a, b in REGIONS}
    return {"L1(rho)": float(err.sum()), **parts}


def startup(n=400, scheme="tkc-muscl-strong", starts=(0.0, 0.002, 0.005, 0.01, 0.02, 0.05), k_h=SHOCK_K_H,
            threads=1):
    """Print L1(rho) at t = 0.2 by region for starts from the exact solution at each t0."""
    print("| t0 | L1(rho) | " + " | ".join(name for name, _, _ in REGIONS) + " |")
    print("|---:|---:|" + "---:|" * len(REGIONS))
    for t0 in starts:
        r = started(n, scheme, t0, k_h, threads)
        print(f"| {t0:g} | {r['L1(rho)']:.3e} | " + " | ".join(f"{r[name]:.2e}" for name, _, _ in REGIONS) + " |",
              flush=True)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table, "cfl_scan": cfl_scan,
                                                                  "startup": startup}))
