"""Shock tubes of strong contrasts (100:1, LeBlanc, a 1e10 pressure ratio) against the exact solution.

1. ratio-100: rho, p = 1, 1 | 0.01, 0.01, gamma 1.4, interface at 0.5 on [0, 1], t = 0.1;
2. leblanc: gamma 5/3, rho 1 | 1e-3, p (gamma - 1) 1e-1 | (gamma - 1) 1e-10, interface at 3 on
  [0, 9], t = 6;
3. pressure-1e10: rho 1 | 1, p 1e10 | 1, gamma 1.4, interface at 0.5 on [0, 1], t = 5e-6.

Walls close the tubes (pycsph.shocktube moves one out where the fan would reach it). Measured:
the L1 errors, the smallest e and p, neighbour inversions (particles that passed each other),
the steps taken, and the positions of the shock and the contact (half-height crossings of rho)
against the distance each has travelled. Usage: python run.py --test 2 [--n 100]
[--scheme tkc-muscl] [--equal-mass]; python run.py --table prints the table of README.md.
"""

import dataclasses
import math
import sys

import numpy as np

from pycsph.cases import scheme as named_scheme
from pycsph.errors import PhysicsError
from pycsph.shocktube import ShockTube, run_tube

# test number: (name, tube)
TUBES = {
    1: ("ratio-100", ShockTube(left=(1.0, 0.0, 1.0), right=(0.01, 0.0, 0.01), x0=0.5,
                               view=(0.0, 1.0), t_end=0.1)),
    2: ("leblanc", ShockTube(left=(1.0, 0.0, 2.0 / 3.0 * 1e-1),
                             right=(1e-3, 0.0, 2.0 / 3.0 * 1e-10), x0=3.0, view=(0.0, 9.0),
                             t_end=6.0, gamma=5.0 / 3.0)),
    3: ("pressure-1e10", ShockTube(left=(1.0, 0.0, 1e10), right=(1.0, 0.0, 1.0), x0=0.5,
                                   view=(0.0, 1.0), t_end=5e-6)),
}


def crossing(x, q, level, falling=True):
    """Where q (x sorted) last crosses level, falling through it or rising, interpolated
    linearly (nan if it does not)."""
    if not falling:
        q, level = -q, -level
    above = np.nonzero(q >= level)[0]
    k = above[-1] if above.size else -1
    if k < 0 or k + 1 >= x.size:
        return float("nan")
    f = (q[k] - level) / (q[k] - q[k + 1])
    return float(x[k] + f * (x[k + 1] - x[k]))


# a run whose step falls below this fraction of dx / c (c of the left state) has collapsed
# (docs/robustness.md); the guard stops it with a PhysicsError instead of running on
DT_COLLAPSE = 1e-3


def run(test=1, n=100, scheme="tkc-muscl", equal_mass=False, t_end=None, threads=None,
        progress=False):
    """Tube number test with n particle spacings per unit length on the dense side (the
    window's length times n spacings); scheme a name of ``pycsph.cases.SCHEMES`` or a
    :class:`pycsph.Scheme`. The run stops with a PhysicsError when its time step collapses
    (below DT_COLLAPSE dx / c). Returns a ``pycsph.shocktube.TubeRun`` whose metrics add the
    smallest e, the inversions, the steps and the shock and contact position errors."""
    if test not in TUBES:
        raise ValueError(f"strong_tubes_1d: test = {test!r} must be one of {sorted(TUBES)}")
    tube, t = TUBES[test]
    length = t.view[1] - t.view[0]
    rho, _, p = t.left
    dt_min = DT_COLLAPSE / n / math.sqrt(t.gamma * p / rho)
    settings = named_scheme(scheme) if isinstance(scheme, str) else scheme
    settings = dataclasses.replace(settings, dt_min=dt_min)
    r = run_tube(t, int(round(n * length)), settings, equal_mass, t_end, threads, progress)
    r.scheme = scheme if isinstance(scheme, str) else "custom scheme"
    r.n = n
    sim = r.sim
    by_id = np.argsort(sim.id)
    ex = t.exact([t.x0], r.t)
    _, _, contact, _, shock = ex.wave_speeds
    rho_r = t.right[0]
    x, rho = r.x, r.profile["rho"]
    xs = crossing(x, rho, 0.5 * (ex.rho_star_r + rho_r))
    # the contact: the crossing between the two star densities, between the fan's tail and the shock
    shell = (x > t.x0 + ex.wave_speeds[1] * r.t) & (x < xs)
    xc = crossing(x[shell], rho[shell], 0.5 * (ex.rho_star_l + ex.rho_star_r),
                  falling=ex.rho_star_l > ex.rho_star_r)
    r.metrics.update({
        "min e": float(sim.e.min()),
        "inversions": int(np.count_nonzero(np.diff(sim.x[0][by_id]) <= 0.0)),
        "steps": r.timing.steps,
        "shock error": (xs - t.x0) / (shock * r.t) - 1.0,
        "contact error": (xc - t.x0) / (contact * r.t) - 1.0,
    })
    r.title = f"strong tube {tube}" + (" (equal mass)" if equal_mass else "")
    r.tag = f"strong_tubes_1d_{tube}"
    return r


def table(schemes=("csph", "tkc-muscl", "tkc-muscl-shock", "tkc-muscl-strong"), n=200, threads=1):
    """Print errors, minima, inversions, steps and wave positions of every tube, equal
    spacing (README.md)."""
    print("| tube | scheme | particles | L1(rho) | min e | min p | inversions | steps | "
          "shock | contact | run time (s) |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for test, (tube, _) in TUBES.items():
        for name in schemes:
            try:
                r = run(test, n, name, threads=threads)
            except PhysicsError as err:  # a run the guards stop is a result of the table
                print(f"| {tube} | {name} | | stopped: {str(err).split(' (')[0]} |||||||", flush=True)
                continue
            m = r.metrics
            print(f"| {tube} | {name} | {r.sim.n} | {r.errors['rho']:.3e} | {m['min e']:.3g} | "
                  f"{m['min p']:.3g} | {m['inversions']} | {m['steps']} | {m['shock error']:+.2%} | "
                  f"{m['contact error']:+.2%} | {r.timing.wall:.2f} |", flush=True)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table}))
