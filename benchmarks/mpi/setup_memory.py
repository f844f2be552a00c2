"""Peak memory of each rank while a split run is set up (docs/parallel.md, "The scene"): a 2D
block of n x n gas particles (density and pressure given as functions of the position), made
per rank (the default) or by rank 0 and scattered (``scatter``). Prints, per rank, the peak of
the Python allocations during the setup (tracemalloc: the numpy arrays of the particles and
the pickles of the scatter) and the process's peak resident size (ru_maxrss) before and after
it (after: also the library's storage of the rank's particles).

    mpirun -n 2 python benchmarks/mpi/setup_memory.py 1000           # per rank
    mpirun -n 2 python benchmarks/mpi/setup_memory.py 1000 scatter
"""

import resource
import sys
import tracemalloc

import numpy as np
from mpi4py import MPI

import pycsph as cs


def scene(n):
    s = cs.Scene(dim=2)
    s.add_block(cs.IdealGas(), lo=(0.0, 0.0), hi=(1.0, 1.0), dx=1.0 / n,
                rho=lambda x: 1.0 + 0.1 * np.sin(2 * np.pi * x[:, 0]),
                p=lambda x: 1.0 + 0.1 * np.cos(2 * np.pi * x[:, 1]))
    return s


def main(n, scatter):
    comm = MPI.COMM_WORLD
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # MiB (KiB on Linux)
    tracemalloc.start()
    sim = cs.Simulation(scene(n), threads=1, progress=False, comm=comm, scatter=scatter)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    rows = comm.gather((comm.rank, sim.core.n, peak / 2**20, before, rss), root=0)
    if comm.rank == 0:
        print(f"{sim.n} particles on {comm.size} ranks, {'scattered from rank 0' if scatter else 'made per rank'}")
        print("rank  particles  python peak MiB  max RSS MiB before / after")
        for rank, count, py, before, rss in rows:
            print(f"{rank:4d}  {count:9d}  {py:15.1f}  {before:11.1f} / {rss:.1f}")


if __name__ == "__main__":
    main(int(sys.argv[1]), len(sys.argv) > 2 and sys.argv[2] == "scatter")
