"""Wall time per step of the 2D shear box of tests/mpi (TKC-MUSCL gas, periodic x, rigid walls
in y) without a communicator, with one (canonical list order) and split over the ranks of
mpirun: wall and CPU time of rank 0 (on a loaded machine the CPU time is the steadier one). The
share of the step spent in the exchanges and the halo per rank: benchmarks/mpi/scaling.py.

    python benchmarks/mpi/split_timing.py 200 40            # 1 rank: no comm vs COMM_SELF
    mpirun -n 2 python benchmarks/mpi/split_timing.py 200 40
"""

import pathlib
import sys
import time

from mpi4py import MPI

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "tests" / "mpi"))
import pycsph as cs  # noqa: E402
from test_split import shear_box  # noqa: E402


def per_step(comm, nx, steps):
    sim = cs.Simulation(shear_box(nx, nx // 2), threads=1, progress=False, comm=comm)
    sim.run(10.0, max_steps=2)  # the first builds out of the timing
    if comm is not None:
        comm.Barrier()
    t0, c0 = time.perf_counter(), time.process_time()
    sim.run(10.0, max_steps=steps)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return sim.n, wall / steps, cpu / steps, sim.stats()["rebuilds"]


def main():
    nx, steps = int(sys.argv[1]), int(sys.argv[2])
    world = MPI.COMM_WORLD
    runs = [("split", world)] if world.size > 1 else [("no comm", None), ("COMM_SELF", MPI.COMM_SELF)]
    for label, comm in runs:
        n, wall, cpu, rebuilds = per_step(comm, nx, steps)
        if world.rank == 0:  # CPU time of rank 0 (MPI waits spin, so it counts them too)
            print(f"{label:10s} ranks {world.size}  n {n}  wall {wall * 1e3:.1f} ms/step  "
                  f"cpu {cpu * 1e3:.1f} ms/step  rebuilds {rebuilds}")


if __name__ == "__main__":
    main()
