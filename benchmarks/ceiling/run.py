"""csph's full step as a fraction of this machine's pair-loop ceiling, measured in the same run.

The ceiling program (a plain C99 CSPH pair loop, spatially sorted, -march=native, FMA: the
directory given by --limit, by default $CSPH_LIMIT or ../shared/limit from the repository
root) is copied into a temporary directory, built with its Makefile, and run beside csph's throughput scenes
(benchmarks/throughput/run.py: a periodic jittered lattice, 0.1 of the spacing, at rest with a
small random velocity), interleaved: scene by scene (one scene's simulations alive at a time),
each repeat runs the ceiling and then every csph row of the scene once, so a burst of load from
other jobs on the machine hits both alike. Times are
CPU time of one thread, the median of --repeat repeats:

  ceiling   t_rhs_cpu_med / N + upd_us_per_part_core: one pair loop and the update, us per
            particle-step (its README); its lattice is the csph one (-p 0.1, h/dx = k_h).
  csph      process CPU time of --steps full steps / (steps N): explicit Euler runs one pair loop
            per step, as the ceiling; RK2 runs two, so its row is per right-hand side (half a step).

"per neighbour" divides by the neighbours inside the support (the ceiling's nbr; for csph a
brute-force count, benchmarks/neighbours/support.py, not its list entries): the fraction at
equal neighbours. The fraction is ceiling / csph (1 would
be csph as fast as the ceiling).

    python benchmarks/ceiling/run.py [--limit ../shared/limit] [--size 1e5] [--repeat 3] [--steps 4] [--isa v4]
"""
import argparse
import os
import pathlib
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import pycsph as cs
from pycsph import _core

HERE = pathlib.Path(__file__).resolve().parent


sys.path.insert(0, str(HERE.parent))
from common import lattice_scene, support_pairs  # noqa: E402

#: csph's default k_h per dimension (h = k_h dx), given to the ceiling as its h/dx
K_H = {2: 1.55, 3: 1.3}
#: (row name, Scheme options, right-hand sides per step)
SCHEMES = [
    ("csph euler", dict(integrator="euler", correction="none", reconstruction="none"), 1),
    ("csph rk2", dict(integrator="rk2", correction="none", reconstruction="none"), 2),
    ("tkc-muscl rk2", dict(integrator="rk2", correction="tkc", reconstruction="muscl"), 2),
]


def build_ceiling(limit):
    """Copy the ceiling program's directory (it may be read-only) and make it; returns the binary."""
    work = pathlib.Path(tempfile.mkdtemp(prefix="csph-ceiling-"))
    for item in pathlib.Path(limit).iterdir():
        if item.is_file():
            shutil.copy(item, work / item.name)
    subprocess.run(["make", "-C", str(work)], check=True, capture_output=True, text=True)
    return work / "bin" / "csph_best"


def ceiling(binary, dim, side, solid):
    """(us per particle-step, neighbours per particle, share of a core it got) of one run of the
    ceiling program."""
    cmd = [str(binary), "-d", str(dim), "-n", str(side), "-v", "b" if solid else "a", "-T", "0.5", "-b", "1",
           "-s", "10", "-p", "0.1", "-hf", str(K_H[dim]), "-V", "0"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    line = next(l for l in out.stdout.splitlines() if l.startswith("RESULT"))
    kv = dict(item.split("=", 1) for item in line.split()[1:])
    n = int(kv["N"])
    return (float(kv["t_rhs_cpu_med"]) / n * 1e6 + float(kv["upd_us_per_part_core"]), float(kv["nbr"]),
            float(kv["avail_med"]))


def csph_sim(dim, side, solid, options, isa):
    sim = cs.Simulation(lattice_scene(dim, side, cs.Scheme(**options), solid), threads=1, progress=False, log=None)
    if isa:
        sim.core.context.isa = isa
    sim.run(1e30, max_steps=2)  # warm-up: first lists, caches
    return sim


def csph_time(sim, steps, rhs):
    """us of CPU per particle and right-hand side over `steps` steps."""
    t0 = time.process_time()
    sim.run(1e30, max_steps=steps)
    return (time.process_time() - t0) / (steps * rhs * sim.n) * 1e6


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--limit", default=os.environ.get("CSPH_LIMIT", "../shared/limit"),
                    help="directory of the ceiling program (default: $CSPH_LIMIT, else ../shared/limit)")
    ap.add_argument("--size", type=float, default=1e5, help="particles per scene (rounded to a lattice)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--steps", type=int, default=4)
    ap.add_argument("--dims", default="3,2")
    ap.add_argument("--isa", default=None, help="force a csph clone (Context.isa); default: the widest")
    args = ap.parse_args()
    binary = build_ceiling(args.limit)
    scenes = [(dim, solid, round(args.size ** (1.0 / dim))) for dim in map(int, args.dims.split(","))
              for solid in (False, True)]
    print("| scene | N | csph row | nbr csph / ceiling | us/particle-rhs csph | ceiling | fraction | "
          "ns/neighbour csph | ceiling | fraction | ceiling's share of a core |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for dim, solid, side in scenes:  # one scene's simulations at a time (memory at 1e6)
        sims = {name: csph_sim(dim, side, solid, options, args.isa) for name, options, _ in SCHEMES}
        times, limit_times, avail = {name: [] for name in sims}, [], []
        for _ in range(args.repeat):
            t, lnbr, got = ceiling(binary, dim, side, solid)
            limit_times.append(t)
            avail.append(got)
            for name, _, rhs in SCHEMES:
                times[name].append(csph_time(sims[name], args.steps, rhs))
        lim = statistics.median(limit_times)
        for name, sim in sims.items():
            nbr = support_pairs(np.asarray(sim.x).T, sim.h) / sim.n
            t = statistics.median(times[name])
            per_nb, lim_nb = t / nbr * 1e3, lim / lnbr * 1e3
            print(f"| {dim}D {'elastic' if solid else 'gas'} | {sim.n} | {name} | {nbr:.1f} / {lnbr:.1f} | "
                  f"{t:.3f} | {lim:.3f} | {lim / t:.0%} | {per_nb:.2f} | {lim_nb:.2f} | {lim_nb / per_nb:.0%} | "
                  f"{statistics.median(avail):.2f} |", flush=True)
        clone = next(iter(sims.values())).core.context.isa
        del sims
    print(f"\n{_core.build_info()}; csph clone {clone}; {args.repeat} interleaved repeats per scene, median CPU "
          f"time, one thread; csph {args.steps} steps per repeat (a share of a core below ~0.9: other jobs ran)")
    shutil.rmtree(binary.parents[1], ignore_errors=True)


if __name__ == "__main__":
    main()
