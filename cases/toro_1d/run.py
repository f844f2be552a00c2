"""Toro's five Riemann problems (Toro 2009, sec. 4.3.3, table 4.1) against the exact solution.

Ideal gas, gamma = 1.4, compared on [0, 1] with the discontinuity at x0 = 0.5
at Toro's output times. Walls close the tube; where the gas moves at a wall
(tests 2 and 5) the wall is moved out so that its wave does not enter [0, 1]
by the end time (pycsph.shocktube). Usage: python run.py --test 2 [--n 400]
[--scheme tkc-muscl] [--out FILE.png]; python run.py --table prints the
table of README.md.
"""

import sys

import numpy as np

from pycsph.shocktube import ShockTube, run_tube

# (left (rho, u, p), right, end time, description); Toro's table 4.1
_DATA = {
    1: ((1.0, 0.0, 1.0), (0.125, 0.0, 0.1), 0.25, "Sod: left rarefaction, contact, right shock"),
    2: ((1.0, -2.0, 0.4), (1.0, 2.0, 0.4), 0.15, "123 problem: two rarefactions, near vacuum"),
    3: ((1.0, 0.0, 1000.0), (1.0, 0.0, 0.01), 0.012, "left half of the blast wave: strong shock"),
    4: ((1.0, 0.0, 0.01), (1.0, 0.0, 100.0), 0.035, "right half of the blast wave"),
    5: ((5.99924, 19.5975, 460.894), (5.99242, -6.19633, 46.0950), 0.035,
        "collision of the two blast-wave shocks"),
}
TESTS = {k: ShockTube(left, right, x0=0.5, view=(0.0, 1.0), t_end=t)
         for k, (left, right, t, _) in _DATA.items()}


def run(test=1, n=400, scheme="tkc-muscl", t_end=None, threads=None, progress=False):
    """Toro test 1..5 with n particle spacings across [0, 1].

    Returns a ``pycsph.shocktube.TubeRun``; its metrics hold the smallest
    density and pressure in [0, 1] and those of the exact solution.
    """
    if test not in TESTS:
        raise ValueError(f"toro_1d: test = {test!r} must be one of {sorted(TESTS)}")
    tube = TESTS[test]
    result = run_tube(tube, n, scheme, False, t_end, threads, progress)
    exact = tube.exact(np.linspace(*tube.view, 20001), result.t)
    result.metrics["exact min rho"] = float(exact.rho.min())
    result.metrics["exact min p"] = float(exact.p.min())
    result.title = f"Toro test {test} ({_DATA[test][3]})"
    result.tag = f"toro_1d_test{test}"
    return result


def table(schemes=("csph", "tkc-muscl"), resolutions=(200, 400, 800), threads=1):
    """Print L1 errors and minima of every test (README.md)."""
    print("| test | scheme | n | particles | L1(rho) | L1(u) | L1(p) | min rho (exact) | "
          "min p (exact) | run time (s) |")
    print("|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for test in TESTS:
        for name in schemes:
            for n in resolutions:
                r = run(test, n, name, threads=threads)
                m, e = r.metrics, r.errors
                print(f"| {test} | {name} | {n} | {r.sim.n} | {e['rho']:.3e} | {e['u']:.3e} | "
                      f"{e['p']:.3e} | {m['min rho']:.4g} ({m['exact min rho']:.4g}) | "
                      f"{m['min p']:.4g} ({m['exact min p']:.4g}) | {r.timing.wall:.2f} |",
                      flush=True)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table}))
