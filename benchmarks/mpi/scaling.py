"""Strong scaling on this machine (docs/performance.md, "Ranks and threads"): 3D gas, TKC-MUSCL,
RK2, a jittered cube of `size` particles (periodic in x, rigid walls in y and z, a random state
and a shear flow) run for a few steps as 1 rank x 1 thread, 1 rank x 2 threads (both without a
communicator) and 2 ranks x 1 thread (mpirun -n 2), one process per run, the configurations
interleaved in every repeat; the medians of the repeats.

Per run: wall time and CPU time (all processes) per step, after one untimed step (the first
neighbour build); for the split run also the share of rank 0's and rank 1's step spent in the
exchanges and reductions (csph_sim_comm_stats: packing and waiting included), the halo (other
ranks' particles imported per rank) and the bytes sent per rank and step.

    python benchmarks/mpi/scaling.py --size 1e5 --repeat 3 --steps 3
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np

CONFIGS = (("1 rank x 1 thread", 1, 1), ("1 rank x 2 threads", 1, 2), ("2 ranks x 1 thread", 2, 1))


def cube(n, seed=7):
    """About n particles of gas in [0, 1)^3 on a jittered lattice."""
    import pycsph as cs
    from pycsph.cases import scheme
    side = max(4, round(n ** (1.0 / 3.0)))
    rng = np.random.default_rng(seed)
    dx = 1.0 / side
    grid = np.stack(np.meshgrid(*[np.arange(side)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    x = (grid + 0.5 + 0.4 * (rng.random(grid.shape) - 0.5)) * dx
    v = 0.04 * (rng.random(x.shape) - 0.5)
    v[:, 0] += 0.15 * np.sin(2 * np.pi * x[:, 1])
    rho = 0.8 + 0.4 * rng.random(len(x))
    scene = cs.Scene(dim=3, scheme=scheme("tkc-muscl"))
    scene.add_particles(cs.IdealGas(gamma=1.4), x, m=rho * dx ** 3, rho=rho, p=0.5 + rng.random(len(x)), v=v)
    scene.set_boundary(0, "periodic", "periodic", bounds=(0.0, 1.0))
    for axis in (1, 2):
        scene.set_boundary(axis, "rigid", "rigid", bounds=(0.0, 1.0))
    return scene


def worker(size, steps, threads):
    """One run; rank 0 prints a JSON line."""
    import pycsph as cs
    comm = None
    if os.environ.get("OMPI_COMM_WORLD_SIZE", "1") != "1":
        from mpi4py import MPI
        comm = MPI.COMM_WORLD
    sim = cs.Simulation(cube(size), threads=threads, progress=False, comm=comm)
    sim.run(10.0, max_steps=1)  # the first builds
    if comm is not None:
        comm.Barrier()
    c0, s0 = sim.core.comm_stats(), sim.stats()
    t0, cpu0 = time.perf_counter(), time.process_time()
    sim.run(10.0, max_steps=steps)
    wall, cpu = time.perf_counter() - t0, time.process_time() - cpu0
    c1, s1 = sim.core.comm_stats(), sim.stats()
    mine = {"cpu": cpu, "comm": c1["seconds"] - c0["seconds"], "bytes": c1["bytes_sent"] - c0["bytes_sent"],
            "imports": c1["imports"], "owned": int(sim.core.n)}
    ranks = [mine] if comm is None else comm.gather(mine, root=0)
    if comm is None or comm.rank == 0:
        print(json.dumps({"n": sim.n, "wall": wall / steps, "cpu": sum(r["cpu"] for r in ranks) / steps,
                          "rebuilds": s1["rebuilds"] - s0["rebuilds"], "ranks": ranks, "steps": steps}))


def run_one(size, steps, ranks, threads):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_WAIT_POLICY="passive")
    cmd = [sys.executable, __file__, "--worker", "--size", str(size), "--steps", str(steps),
           "--threads", str(threads)]
    if ranks > 1:
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        cmd = ["mpirun", "-n", str(ranks), "--oversubscribe", "--bind-to", "none"] + cmd
    out = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=float, default=1e5)
    ap.add_argument("--steps", type=int, default=3)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        return worker(int(args.size), args.steps, args.threads)
    runs = {label: [] for label, _, _ in CONFIGS}
    for rep in range(args.repeat):
        for label, ranks, threads in CONFIGS:
            r = run_one(int(args.size), args.steps, ranks, threads)
            runs[label].append(r)
            print(f"# repeat {rep}: {label}: {json.dumps(r)}", file=sys.stderr, flush=True)
    print(f"load average {os.getloadavg()[0]:.1f}; n = {runs[CONFIGS[0][0]][0]['n']}, {args.steps} steps, "
          f"medians of {args.repeat}")
    print("| configuration | wall s/step | CPU s/step (all processes) | speed-up (wall) | comm share rank 0 / 1 "
          "| imports per rank | MB sent per rank and step |")
    print("|---|---:|---:|---:|---|---|---|")
    base = statistics.median(r["wall"] for r in runs[CONFIGS[0][0]])
    for label, ranks, _ in CONFIGS:
        rs = runs[label]
        wall = statistics.median(r["wall"] for r in rs)
        cpu = statistics.median(r["cpu"] for r in rs)
        comm = imports = sent = "-"
        if ranks > 1:
            share = [statistics.median(r["ranks"][k]["comm"] / (r["wall"] * r["steps"]) for r in rs)
                     for k in range(ranks)]
            comm = " / ".join(f"{100 * s:.0f} %" for s in share)
            imports = " / ".join(str(int(statistics.median(r["ranks"][k]["imports"] for r in rs)))
                                 for k in range(ranks))
            sent = " / ".join(f"{statistics.median(r['ranks'][k]['bytes'] / r['steps'] for r in rs) / 1e6:.1f}"
                              for k in range(ranks))
        print(f"| {label} | {wall:.3f} | {cpu:.3f} | {base / wall:.2f} | {comm} | {imports} | {sent} |")


if __name__ == "__main__":
    main()
