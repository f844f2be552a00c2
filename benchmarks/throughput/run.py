"""Throughput of the full csph step: microseconds per particle-step and pair interactions per
second for 2D/3D gas and elastic scenes, 1 and 2 threads, 10^4 .. 10^6 particles; thread
scaling; and the cost of each optional term (strength, TKC, MUSCL) relative to the gas loop.

    python benchmarks/throughput/run.py [--quick] [--out benchmarks/results]
    python benchmarks/throughput/run.py --scaling --steps 10 --repeat 5   # thread scaling only

Scenes: a periodic jittered lattice (10% of the spacing) at rest with a small random velocity
(1e-3 of the sound speed), so that the neighbour lists are rebuilt as in a slow flow; explicit
Euler. Timing: the best of --repeat runs of --steps steps (CPU time of the process for one
thread, wall time for two), after two warm-up steps; pairs are the neighbour-list entries within
the kernel support. Parallel efficiency is wall(1 thread) / (2 wall(2 threads)), both wall
times of the same run, printed after each two-thread line and stored in the table.

The scaling run also measures how much the machine slows one core down when the other works:
two separate one-thread processes step the same scene at the same time, and "pair_slowdown" is
their wall time over that of one process alone (each has its own copy of the data, twice the
working set of a two-thread run).
"""
import argparse
import csv
import os
import platform
import subprocess
import sys
import time

import numpy as np

import pycsph as cs


def lattice_scene(dim, n_side, scheme, solid):
    dx = 1.0 / n_side
    rng = np.random.default_rng(12345)
    axes = [(np.arange(n_side) + 0.5) * dx] * dim
    x = np.stack([g.ravel() for g in np.meshgrid(*axes, indexing="ij")], axis=1)
    x += 0.1 * dx * (rng.random(x.shape) - 0.5)
    n = len(x)
    if solid:
        mat = cs.LinearElastic(rho0=1.0, c0=1.0, shear_modulus=0.3, name="solid")
    else:
        mat = cs.IdealGas(gamma=1.4)
    scene = cs.Scene(dim=dim, scheme=scheme)
    v = 1e-3 * (rng.random((n, dim)) - 0.5)
    scene.add_particles(mat, x=x, m=np.full(n, dx ** dim), rho=np.ones(n), p=np.full(n, 1.0), v=v)
    for k in range(dim):
        scene.set_boundary(axis=k, lo="periodic", hi="periodic", bounds=(0.0, 1.0))
    return scene


def pairs_in_support(sim):
    """Number of ordered pairs with r < 2 h_ab, from the library's pair count and a sample."""
    return sim.stats()["pairs"]


def measure(dim, n_side, scheme, solid, threads, steps, repeat):
    sim = cs.Simulation(lattice_scene(dim, n_side, scheme, solid), threads=threads, progress=False)
    sim.run(1e30, max_steps=2)
    best = float("inf")
    best_wall = float("inf")
    for _ in range(repeat):
        t0, w0 = time.process_time(), time.perf_counter()
        sim.run(1e30, max_steps=steps)
        best = min(best, (time.process_time() - t0) if threads == 1 else (time.perf_counter() - w0))
        best_wall = min(best_wall, time.perf_counter() - w0)
    st = sim.stats()
    n = sim.n
    return dict(dim=dim, solid=int(solid), n=n, threads=threads, steps=steps, seconds=best,
                wall_seconds=best_wall,
                us_per_particle_step=best / steps / n * 1e6, pairs_per_particle=st["pairs"] / n,
                mpairs_per_s=st["pairs"] * steps / best / 1e6, rebuilds=st["rebuilds"])


# every option spelled out: the throughput rows run the plain CSPH loop, whatever Scheme's defaults
SCHEMES = {
    "gas": dict(correction="none", reconstruction="none"),
    "tkc": dict(correction="tkc", reconstruction="none"),
    "muscl": dict(correction="none", reconstruction="muscl"),
    "tkc-muscl": dict(correction="tkc", reconstruction="muscl"),
    # fluids only: the two options of the shock scheme (pycsph.cases.SCHEMES["tkc-muscl-shock"])
    "tkc-muscl-shock": dict(correction="tkc", reconstruction="muscl", limiter="vanleer-shock",
                            conduction=0.5),
}


def scaling(dim, n_side, solid, steps, rounds):
    """Parallel efficiency wall(1) / (2 wall(2)) of the same scene: the two thread counts run
    alternately, `rounds` times `steps` steps each, and the best wall time of each is kept, so a
    burst of load on the shared machine hits both alike."""
    sims = {t: cs.Simulation(lattice_scene(dim, n_side, cs.Scheme(integrator="euler", **SCHEMES["gas"]),
                                           solid), threads=t, progress=False) for t in (1, 2)}
    best = {1: float("inf"), 2: float("inf")}
    for sim in sims.values():
        sim.run(1e30, max_steps=2)
    for _ in range(rounds):
        for t, sim in sims.items():
            w0 = time.perf_counter()
            sim.run(1e30, max_steps=steps)
            best[t] = min(best[t], time.perf_counter() - w0)
    n = sims[1].n
    return dict(dim=dim, solid=int(solid), n=n, steps=steps, rounds=rounds,
                wall_1=best[1], wall_2=best[2], us_1=best[1] / steps / n * 1e6,
                us_2=best[2] / steps / n * 1e6, efficiency=round(best[1] / (2 * best[2]), 3))


def solo(dim, n_side, solid, steps, rounds, start_at):
    """Best wall time of `rounds` x `steps` steps on one thread, stepping from wall-clock time
    start_at on (so that two processes started together step together)."""
    sim = cs.Simulation(lattice_scene(dim, n_side, cs.Scheme(integrator="euler", **SCHEMES["gas"]), solid),
                        threads=1, progress=False)
    sim.run(1e30, max_steps=2)
    while time.time() < start_at:
        time.sleep(0.01)
    best = float("inf")
    for _ in range(rounds):
        w0 = time.perf_counter()
        sim.run(1e30, max_steps=steps)
        best = min(best, time.perf_counter() - w0)
    return best


def pair_slowdown(dim, n_side, solid, steps, rounds, wall_alone):
    """Wall time of two concurrent one-thread processes (each the scene of scaling()) over
    wall_alone, the one-thread time of that scene alone."""
    start_at = time.time() + 20.0 + 2e-5 * n_side ** dim  # after both have built their scene
    cmd = [sys.executable, os.path.abspath(__file__), "--solo", f"{dim},{n_side},{int(solid)},{steps},{rounds},{start_at}"]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    procs = [subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True, env=env) for _ in range(2)]
    walls = [float(p.communicate()[0].split()[-1]) for p in procs]
    return max(walls) / wall_alone


def write_csv(rows, path):
    """The rows (dicts with the same keys) as a CSV table; returns the path."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    return path


def main_scaling(args):
    sides = {2: [316, 1000], 3: [46, 100]}
    rows = []
    for dim, ns in sides.items():
        for n_side in ns:
            for solid in (False, True):
                r = scaling(dim, n_side, solid, args.steps, args.repeat)
                r["scheme"] = "elastic" if solid else "gas"
                slow = pair_slowdown(dim, n_side, solid, args.steps, args.repeat, r["wall_1"])
                r["pair_slowdown"] = round(slow, 3)
                rows.append(r)
                print(f"{dim}D {r['scheme']:8s} N={r['n']:8d}: 1 thread {r['us_1']:.3f}, 2 threads "
                      f"{r['us_2']:.3f} us/particle-step (wall), efficiency {r['efficiency']:.2f}; "
                      f"two 1-thread processes at once: {slow:.2f}x slower each", flush=True)
    print("wrote", write_csv(rows, os.path.join(args.out, "thread_scaling.csv")))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="small sizes only (a smoke run)")
    ap.add_argument("--out", default=os.path.join("benchmarks", "results"))
    ap.add_argument("--steps", type=int, default=5)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--scaling", action="store_true",
                    help="only the thread scaling at 10^5 and 10^6 particles (try --steps 10 --repeat 5)")
    ap.add_argument("--solo", help=argparse.SUPPRESS)  # dim,n_side,solid,steps,rounds,start (pair_slowdown)
    args = ap.parse_args()
    if args.solo:
        d, n_side, solid, steps, rounds, start_at = args.solo.split(",")
        print(solo(int(d), int(n_side), bool(int(solid)), int(steps), int(rounds), float(start_at)))
        return None
    os.makedirs(args.out, exist_ok=True)
    if args.scaling:
        return main_scaling(args)
    sides = {2: [100, 316, 1000], 3: [22, 46, 100]}
    if args.quick:
        sides = {2: [100], 3: [22]}
    rows = []
    for dim, ns in sides.items():
        for n_side in ns:
            for solid in (False, True):
                for threads in (1, 2):
                    r = measure(dim, n_side, cs.Scheme(integrator="euler", **SCHEMES["gas"]), solid, threads,
                                args.steps, args.repeat)
                    r["scheme"] = "gas" if not solid else "elastic"
                    r["efficiency"] = ""
                    if threads == 2:
                        r["efficiency"] = round(rows[-1]["wall_seconds"] / (2 * r["wall_seconds"]), 3)
                    rows.append(r)
                    print(f"{dim}D {r['scheme']:8s} N={r['n']:8d} threads={threads}: "
                          f"{r['us_per_particle_step']:.3f} us/particle-step, "
                          f"{r['mpairs_per_s']:.1f} M pairs/s ({r['pairs_per_particle']:.0f} per particle)"
                          + (f", efficiency {r['efficiency']:.2f}" if threads == 2 else ""), flush=True)
    # cost of each optional term relative to the plain loop, one thread, middle size
    for dim in (2, 3):
        n_side = sides[dim][min(1, len(sides[dim]) - 1)]
        for solid in (False, True):
            for name, opts in SCHEMES.items():
                if solid and name == "tkc-muscl-shock":
                    continue
                r = measure(dim, n_side, cs.Scheme(integrator="euler", **opts), solid, 1, args.steps, args.repeat)
                r["scheme"] = ("elastic-" if solid else "gas-") + name
                r["efficiency"] = ""
                rows.append(r)
                print(f"{dim}D {r['scheme']:18s} N={r['n']:8d}: {r['us_per_particle_step']:.3f} us/particle-step",
                      flush=True)
    path = write_csv(rows, os.path.join(args.out, "throughput.csv"))
    print("wrote", path, "on", platform.processor() or platform.machine(), cs.build_info()["flags"])
    plot(rows, os.path.join(args.out, "throughput.png"))


def plot(rows, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no plot")
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    for dim in (2, 3):
        for scheme in ("gas", "elastic"):
            for threads in (1, 2):
                sel = [r for r in rows if r["dim"] == dim and r["scheme"] == scheme and r["threads"] == threads]
                if sel:
                    ax.loglog([r["n"] for r in sel], [r["us_per_particle_step"] for r in sel], "o-" if threads == 1 else "s--",
                              label=f"{dim}D {scheme}, {threads} thread{'s' if threads > 1 else ''}")
    ax.set_xlabel("particles")
    ax.set_ylabel("wall or CPU us per particle-step")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print("wrote", path)


if __name__ == "__main__":
    main()
