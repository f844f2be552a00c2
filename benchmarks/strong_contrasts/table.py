"""Issue 15's strong-contrast rows, one table: the 100:1 and 1000:1 tubes, LeBlanc's tube, Toro 1-5
and the 1e10 pressure ratio, each with equal spacing and with equal mass (LeBlanc: equal spacing
only), for the schemes given (default: the library default tkc-muscl and tkc-muscl-strong).

Per run: the shock and contact position errors against the distance each travelled
(cases/strong_tubes_1d's wave_errors), the smallest e, the particle crossings, the steps and
whether the time step collapsed (the case's dt_min guard), and at the contact: the spacing jump
(volume m/rho of the last left particle over the first right one, and the exact star ratio),
the h ratio of that pair, its q = r / h_ab and its kernel weight F(q) against the kernel's peak
F(2/3) (below 1 for q < 2/3: the weight vanishing as r -> 0), and the entropy spike (the largest
p / rho^gamma of the three particles each side of the contact against the exact star entropy
of its side). Two more contact positions: "by volume", the particles' own boundary (the gap
between the last left and the first right particle shared by their volumes), and "of exact
particles", the half-height crossing read on the run's particles placed and valued by the exact
solution: the floor of the crossing measure at that spacing.

    python benchmarks/strong_contrasts/table.py [--schemes tkc-muscl,tkc-muscl-strong] [--n 400]
        [--leblanc-n 200] [--rows 100:1,toro3]

(docs/theory/strong-shocks.md, "The strong-contrast table").
"""

import argparse
import math
import pathlib
import time

import numpy as np

from pycsph import cases
from pycsph.errors import PhysicsError

CASES = pathlib.Path(__file__).resolve().parents[2] / "cases"
STRONG = cases.load("strong_tubes_1d", CASES)
TORO = cases.load("toro_1d", CASES)

# row name: (ShockTube, equal mass differs from equal spacing)
ROWS = {
    "100:1": (STRONG.TUBES[1][1], True),
    "1000:1": (STRONG.TUBES[4][1], False),
    "leblanc": (STRONG.TUBES[2][1], None),  # None: equal spacing only (issue 15)
    **{f"toro{k}": (TORO.TESTS[k], TORO.TESTS[k].left[0] != TORO.TESTS[k].right[0]) for k in TORO.TESTS},
    "1e10": (STRONG.TUBES[3][1], False),
}


def cubic_f(q):
    """|dW/dq| of the 1D cubic spline (support 2, normalisation 2/3), the pair weight's shape."""
    q = np.asarray(q, dtype=float)
    inner = (2.0 / 3.0) * (3.0 * q - 2.25 * q * q)
    outer = (2.0 / 3.0) * 0.75 * (2.0 - q) ** 2
    return np.where(q < 1.0, inner, np.where(q < 2.0, outer, 0.0))


def left_count(r, tube):
    """Particles left of x0 at the start (ids 0 .. k-1: the blocks are added left first)."""
    return int(round((tube.x0 - r.walls[0]) / (float(r.sim.m[np.argmin(r.sim.id)]) / tube.left[0])))


def window_counts(r, tube):
    """Particles of the left and the right state inside the window at the end."""
    x, ids = np.asarray(r.sim.x[0]), np.asarray(r.sim.id)
    inside = (x >= tube.view[0]) & (x <= tube.view[1])
    k = left_count(r, tube)
    return int(np.count_nonzero(inside & (ids < k))), int(np.count_nonzero(inside & (ids >= k)))


def exact_particles(r, tube):
    """The run's particles (by id, their masses) where the exact solution puts them at r.t: each
    at the position whose exact mass from the contact (a material point at x0 + u* t) is the mass
    up to its centre. Returns positions and the exact rho there, sorted; their wave_errors are
    what the half-height crossings read on exact particles (the measure's floor)."""
    m = np.asarray(r.sim.m)[np.argsort(r.sim.id)]
    k = left_count(r, tube)
    ex = tube.exact([tube.x0], r.t)
    xc = tube.x0 + ex.u_star * r.t
    walls = r.walls
    out = []
    for side, masses, end in ((-1, m[:k][::-1], walls[0]), (1, m[k:], walls[1])):
        grid = np.linspace(xc, end, 400001)
        rho = tube.exact(grid, r.t).rho
        mass = np.concatenate([[0.0], np.cumsum(0.5 * (rho[1:] + rho[:-1]) * np.abs(np.diff(grid)))])
        centre = np.cumsum(masses) - 0.5 * masses
        x = np.interp(centre, mass, grid)
        out.append(x[::-1] if side < 0 else x)
    x = np.concatenate(out)
    return x, tube.exact(x, r.t).rho


def volume_contact(x, vol, k, tube, t):
    """The contact as the particles' own boundary: the gap between particles k - 1 and k (by id,
    x sorted by id) shared in proportion to their volumes, against the distance travelled."""
    ex = tube.exact([tube.x0], t)
    xb = x[k - 1] + (x[k] - x[k - 1]) * vol[k - 1] / (vol[k - 1] + vol[k])
    return (xb - tube.x0) / (ex.u_star * t) - 1.0


def contact_state(r, tube):
    """The contact pair (last left particle, first right one by id) of a run: volume ratio against
    the exact star one, h ratio, q = r / h_ab, F(q) / F(2/3) (the share of the kernel's peak weight), the
    entropy spike on either side (largest p / rho^gamma over the exact star entropy, minus 1)."""
    sim = r.sim
    by_id = np.argsort(sim.id)
    x, rho, p, h, m = (np.asarray(a)[by_id] for a in (sim.x[0], sim.rho, sim.p, sim.h, sim.m))
    k = left_count(r, tube)
    ex = tube.exact([tube.x0], r.t)
    g = tube.gamma
    vol = m / rho
    a, b = k - 1, k
    exact_ratio = (m[a] / ex.rho_star_l) / (m[b] / ex.rho_star_r)
    dist = abs(x[b] - x[a])
    hab = 0.5 * (h[a] + h[b])
    weight = cubic_f(dist / hab) / cubic_f(2.0 / 3.0)
    s = p / rho**g
    s_l, s_r = ex.p_star / ex.rho_star_l**g, ex.p_star / ex.rho_star_r**g
    xe, rho_e = exact_particles(r, tube)
    floor = STRONG.wave_errors(tube, xe, rho_e, r.t).get("contact", float("nan"))
    return {
        "by volume": volume_contact(x, vol, k, tube, r.t), "floor": floor,
        "V ratio": vol[a] / vol[b], "exact V ratio": exact_ratio, "h ratio": h[a] / h[b],
        "q": dist / hab, "F ratio": float(weight),
        "s spike L": float(np.max(s[max(a - 2, 0):a + 1]) / s_l - 1.0),
        "s spike R": float(np.max(s[b:b + 3]) / s_r - 1.0),
        "rho L": rho[a] / ex.rho_star_l - 1.0, "rho R": rho[b] / ex.rho_star_r - 1.0,
    }


def fmt(value, spec="+.2%"):
    return "" if value is None or (isinstance(value, float) and math.isnan(value)) else format(value, spec)


def row(name, scheme, n, equal_mass, threads=1):
    """One line of the table (a run the guards stop is a result: 'stopped')."""
    tube, _ = ROWS[name]
    spacing = "equal mass" if equal_mass else "equal spacing"
    start = time.perf_counter()
    try:
        r = STRONG.run_guarded(tube, n, scheme, equal_mass, threads=threads)
    except PhysicsError as err:
        return f"| {name} | {scheme} | {spacing} | {n} | | stopped: {str(err).split(' (')[0]} |||||||||||||||"
    m, w = r.metrics, r.waves
    c = contact_state(r, tube) if "contact" in w else {}
    e0 = min(p / ((tube.gamma - 1.0) * rho) for rho, _, p in (tube.left, tube.right))
    diag = (f"{c['by volume']:+.2%} | {c['floor']:+.2%} | {c['V ratio']:.3g} ({c['exact V ratio']:.3g}) | {c['h ratio']:.3g} | {c['q']:.3g}, "
            f"{c['F ratio']:.3g} | {c['s spike L']:+.1%} / {c['s spike R']:+.1%} | "
            f"{c['rho L']:+.1%} / {c['rho R']:+.1%}") if c else " | | | | | |"
    nl, nr = window_counts(r, tube)
    return (f"| {name} | {scheme} | {spacing} | {n} | {nl} / {nr} | {fmt(w.get('left shock'))} | "
            f"{fmt(w.get('right shock'))} | {fmt(w.get('contact'))} | {m['min e'] / e0:.3g} | "
            f"{m['inversions']} | {m['steps']} | {r.errors['rho']:.3e} | {diag} | "
            f"{time.perf_counter() - start:.1f} |")


def table(schemes=("tkc-muscl", "tkc-muscl-strong"), n=400, leblanc_n=200, rows=None, threads=1):
    """Print the table: every row of ROWS (or those named), every scheme, equal spacing and,
    where it differs, equal mass."""
    print("| row | scheme | spacing | n | particles L / R | left shock | right shock | contact | min e / e0 | "
          "crossings | steps | L1(rho) | contact by volume | contact of exact particles | V ratio at the contact (exact) | h ratio | q, F(q) / F(2/3) | "
          "entropy spike L / R | rho L / R | run time (s) |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name in rows or ROWS:
        _, mass_differs = ROWS[name]
        size = leblanc_n if name == "leblanc" else n
        for scheme in schemes:
            print(row(name, scheme, size, False, threads), flush=True)
            if mass_differs:
                print(row(name, scheme, size, True, threads), flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--schemes", default="tkc-muscl,tkc-muscl-strong")
    parser.add_argument("--n", type=int, default=400)
    parser.add_argument("--leblanc-n", type=int, default=200)
    parser.add_argument("--rows", default=None, help=f"comma-separated, of {', '.join(ROWS)}")
    args = parser.parse_args()
    table(args.schemes.split(","), args.n, args.leblanc_n, args.rows.split(",") if args.rows else None)


if __name__ == "__main__":
    main()
