"""Shock tubes of strong contrasts (100:1, LeBlanc, a 1e10 pressure ratio) against the exact solution.

1. ratio-100: rho, p = 1, 1 | 0.01, 0.01, gamma 1.4, interface at 0.5 on [0, 1], t = 0.1;
2. leblanc: gamma 5/3, rho 1 | 1e-3, p (gamma - 1) 1e-1 | (gamma - 1) 1e-10, interface at 3 on
  [0, 9], t = 6;
3. pressure-1e10: rho 1 | 1, p 1e10 | 1, gamma 1.4, interface at 0.5 on [0, 1], t = 5e-6;
4. ratio-1000: rho 1 | 1, p 1000 | 1, gamma 1.4, interface at 0.5 on [0, 1], t = 0.012 (the stress
  suite's 1000:1 tube, tests/stress/test_shocks.py, between walls).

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
    4: ("ratio-1000", ShockTube(left=(1.0, 0.0, 1000.0), right=(1.0, 0.0, 1.0), x0=0.5,
                                view=(0.0, 1.0), t_end=0.012)),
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


def wave_errors(tube, x, rho, t):
    """The position errors of a tube's shocks and contact in a profile rho (x sorted) at time t:
    each wave's half-height crossing of rho (between the two states it separates) against the
    distance the exact wave has travelled from x0. Returns a dict with "left shock", "right
    shock" and "contact" where the exact solution has them (no contact where its two star
    densities agree within 1 %). A shock's crossing is the outermost one, a contact's the last one
    between the points half-way from the exact contact to its neighbours (the left wave's tail or
    its shock's crossing, the right shock's crossing or the right fan's tail), so that the
    shocks' own profiles are not searched; where it has none there (a contact smeared that far),
    the last one between the neighbours themselves."""
    ex = tube.exact([tube.x0], t)
    head_l, tail_l, contact, tail_r, head_r = ex.wave_speeds
    out = {}
    lo, hi = tube.x0 + tail_l * t, tube.x0 + tail_r * t
    if ex.right_wave == "shock":
        rho_r = tube.right[0]
        hi = crossing(x, rho, 0.5 * (ex.rho_star_r + rho_r), falling=ex.rho_star_r > rho_r)
        out["right shock"] = (hi - tube.x0) / (head_r * t) - 1.0
    if ex.left_wave == "shock":  # the mirror image: the outermost crossing from the left
        rho_l = tube.left[0]
        lo = -crossing(-x[::-1], rho[::-1], 0.5 * (ex.rho_star_l + rho_l), falling=ex.rho_star_l > rho_l)
        out["left shock"] = (lo - tube.x0) / (head_l * t) - 1.0
    if abs(ex.rho_star_l - ex.rho_star_r) > 0.01 * max(ex.rho_star_l, ex.rho_star_r):
        exact = tube.x0 + contact * t  # half-way to either neighbour: not a shock's own profile
        level, falling = 0.5 * (ex.rho_star_l + ex.rho_star_r), ex.rho_star_l > ex.rho_star_r
        shell = (x > 0.5 * (lo + exact)) & (x < 0.5 * (exact + hi))
        xc = crossing(x[shell], rho[shell], level, falling)
        if math.isnan(xc):  # a contact smeared beyond that: the whole shell between the waves
            shell = (x > lo) & (x < hi)
            xc = crossing(x[shell], rho[shell], level, falling)
        out["contact"] = (xc - tube.x0) / (contact * t) - 1.0
    return out


# a run whose step falls below this fraction of dx / c (c the larger of the two states') has
# collapsed (docs/robustness.md); the guard stops it with a PhysicsError instead of running on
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
    r = run_guarded(t, n, scheme, equal_mass, t_end, threads, progress)
    r.title = f"strong tube {tube}" + (" (equal mass)" if equal_mass else "")
    r.tag = f"strong_tubes_1d_{tube}"
    return r


def run_guarded(t, n, scheme, equal_mass=False, t_end=None, threads=None, progress=False):
    """Any ShockTube t as :func:`run` runs its tubes: the time-step guard, and the metrics min e,
    inversions, steps, "shock error" (the right shock's), "contact error" and "waves" (the dict
    of :func:`wave_errors`)."""
    length = t.view[1] - t.view[0]
    c = max(math.sqrt(t.gamma * p / rho) for rho, _, p in (t.left, t.right))
    settings = named_scheme(scheme) if isinstance(scheme, str) else scheme
    settings = dataclasses.replace(settings, dt_min=DT_COLLAPSE / n / c)
    r = run_tube(t, int(round(n * length)), settings, equal_mass, t_end, threads, progress)
    r.scheme = scheme if isinstance(scheme, str) else "custom scheme"
    r.n = n
    sim = r.sim
    by_id = np.argsort(sim.id)
    waves = wave_errors(t, r.x, r.profile["rho"], r.t)
    r.metrics.update({
        "min e": float(sim.e.min()),
        "inversions": int(np.count_nonzero(np.diff(sim.x[0][by_id]) <= 0.0)),
        "steps": r.timing.steps,
        "shock error": waves.get("right shock", float("nan")),
        "contact error": waves.get("contact", float("nan")),
    })
    r.waves = waves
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
