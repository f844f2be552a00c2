"""The split of the particles over the ranks by count against by work (docs/parallel.md), on a
scene of unequal work per particle: a dense gas block (4x the density, the same particle mass)
beside a sparse one at one constant smoothing length, so that a dense particle has about 4x the
neighbours of a sparse one (2D, TKC-MUSCL, periodic along x, rigid walls in y, a shear flow
along x that makes the lists rebuild). For each split, every rank's particles, pairs (its list
entries), compute time (the step minus its time in the exchanges and reductions, which include
waiting for the slowest rank) and the wall time of the step, the least of three blocks of steps:

    mpirun -n 2 python benchmarks/mpi/balance.py 120 20      # side 120: 12 600 particles

Both splits run in one process, one after the other (CSPH_SPLIT=count for the first). The run
starts with the split by count (there are no lists yet); the warm-up steps go on to the first
sorted rebuilds, where the split by work takes over.

The weight of a particle, its list entries plus CSPH_COMM_PARTICLE_WORK (libcsph/src/comm.h),
from the CPU time per particle and step of a uniform box at four constant h on one process:

    python benchmarks/mpi/balance.py entries
"""

import os
import sys
import time

import numpy as np
from mpi4py import MPI

import pycsph as cs
from pycsph.cases import scheme


def gas(x, rho, h, dx, v):
    """Ideal gas at p = 1 in [0, 1) x [0, 0.5) (periodic in x, rigid walls in y), constant h."""
    scene = cs.Scene(dim=2, scheme=scheme("tkc-muscl", h_mode="constant"))
    scene.add_particles(cs.IdealGas(gamma=1.4), x, m=dx * dx, rho=rho, p=1.0, v=v, h=h)
    scene.set_boundary(0, "periodic", "periodic", bounds=(0.0, 1.0))
    scene.set_boundary(1, "rigid", "rigid", bounds=(0.0, 0.5))
    return scene


def lattice(rng, lo, hi, spacing):
    """A jittered lattice of the given spacing in [lo, hi) x [0, 0.5)."""
    i, j = np.meshgrid(np.arange(round((hi - lo) / spacing)), np.arange(round(0.5 / spacing)), indexing="ij")
    return np.stack([lo + (i.ravel() + 0.5 + 0.4 * (rng.random(i.size) - 0.5)) * spacing,
                     (j.ravel() + 0.5 + 0.4 * (rng.random(i.size) - 0.5)) * spacing], axis=1)


def shear(x):
    v = np.zeros_like(x)
    v[:, 0] = 0.1 * np.sin(2 * np.pi * x[:, 1] / 0.5)
    return v


def dense_beside_sparse(side, seed=3):
    """[0, 1) x [0, 0.5): spacing 1 / (2 side) for x < 0.25 (density 4), 1 / side elsewhere
    (density 1), equal masses, h = 1.5 / side everywhere and constant, p = 1, jittered, with a
    shear flow v_x = 0.1 sin(2 pi y / 0.5)."""
    rng = np.random.default_rng(seed)
    dx = 1.0 / side
    dense, sparse = lattice(rng, 0.0, 0.25, 0.5 * dx), lattice(rng, 0.25, 1.0, dx)
    x = np.concatenate([dense, sparse])
    rho = np.concatenate([np.full(len(dense), 4.0), np.full(len(sparse), 1.0)])
    return gas(x, rho, 1.5 * dx, dx, shear(x))


def entries(side=120, steps=10):
    """CPU time per particle and step against list entries: a uniform box at h = 1.2 to 3 dx,
    the least of three blocks of steps (one process, one thread, a communicator of one rank)."""
    for factor in (1.2, 1.8, 2.4, 3.0):
        dx = 1.0 / side
        x = lattice(np.random.default_rng(1), 0.0, 1.0, dx)
        sim = cs.Simulation(gas(x, 1.0, factor * dx, dx, shear(x)), threads=1, progress=False, comm=MPI.COMM_SELF)
        sim.run(10.0, max_steps=5)
        best = np.inf
        for _ in range(3):
            c0 = time.process_time()
            sim.run(10.0, max_steps=steps)
            best = min(best, (time.process_time() - c0) / steps)
        print(f"h {factor} dx: {sim.stats()['pairs'] / sim.n:6.1f} entries per list, "
              f"{best / sim.n * 1e6:6.2f} us per particle and step ({sim.n} particles)", flush=True)


def measure(comm, side, steps, split, blocks=3):
    """Each rank's particles, pairs and least compute time per step over `blocks` blocks of
    `steps` steps (the least: this machine is shared, and other jobs only ever add time), the
    least wall time per step of the slowest rank, the rebuilds and the global pairs."""
    os.environ["CSPH_SPLIT"] = split  # read by the library at every sorted rebuild
    sim = cs.Simulation(dense_beside_sparse(side), threads=1, progress=False, comm=comm)
    sim.run(10.0, max_steps=steps // 2)  # to the first sorted rebuilds, out of the timing
    r0, wall, compute = sim.stats()["rebuilds"], [], []
    for _ in range(blocks):
        comm.Barrier()
        c0, t0 = sim.core.comm_stats()["seconds"], time.perf_counter()
        sim.run(10.0, max_steps=steps)
        elapsed = time.perf_counter() - t0
        wall.append(comm.allreduce(elapsed, op=MPI.MAX) / steps)
        compute.append((elapsed - (sim.core.comm_stats()["seconds"] - c0)) / steps)
    stats = sim.stats()
    rows = comm.gather((len(sim.id), sim.core.comm_stats()["pairs"], min(compute)), root=0)
    return rows, min(wall), stats["rebuilds"] - r0, stats["pairs"], blocks * steps


def main():
    if sys.argv[1] == "entries":
        entries()
        return
    side, steps = int(sys.argv[1]), int(sys.argv[2])
    comm = MPI.COMM_WORLD
    for split in ("count", "work"):
        rows, wall, rebuilds, pairs, timed = measure(comm, side, steps, split)
        if comm.rank:
            continue
        mean = pairs / comm.size
        print(f"split by {split}: {sum(r[0] for r in rows)} particles, {pairs} pairs, step {wall * 1e3:.1f} ms "
              f"(wall, slowest rank), {rebuilds} rebuilds in {timed} steps")
        for rank, (n, p, compute) in enumerate(rows):
            print(f"  rank {rank}: {n:7d} particles {p:9d} pairs ({p / mean:.3f} of the mean)  "
                  f"compute {compute * 1e3:.1f} ms/step")


if __name__ == "__main__":
    main()
