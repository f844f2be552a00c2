"""Runs split over MPI ranks (docs/parallel.md), under ``mpirun -n 2 python -m pytest tests/mpi``
and ``mpirun -n 3 --oversubscribe ...`` (on one rank the tests still run, on a communicator of
size 1). Every rank runs the same tests in the same order; skipped without mpi4py or without an
MPI build of libcsph.

A 2D gas (TKC-MUSCL) with a periodic axis and rigid walls, and a 2D and a 3D elastoplastic
impact on a rigid wall (TKC-MUSCL, periodic across, in 3D between rigid walls), split over the
ranks (one thread each, and a larger gas on two threads per rank), give the run of the whole
scene on one rank and one thread with a communicator bit for bit, particle by particle matched
by global id, and the diagnostics within 1e-12 relative, with rebuilds and particles moving between ranks on the way;
its snapshots are one HDF5 file per output gathered on rank 0, with the usual XDMF index. A scene
with fewer particles than ranks is refused on every rank; a rank that fails alone in the script
stops all of them (a separate mpirun, with a time limit: nothing hangs).
"""

import os
import pathlib
import shutil
import subprocess
import sys
import textwrap

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).parent))
MPI = pytest.importorskip("mpi4py.MPI")
import pycsph as cs  # noqa: E402
from pycsph import _core  # noqa: E402
from pycsph.cases import scheme  # noqa: E402
from ranks import checked_on_rank_0  # noqa: E402

COMM = MPI.COMM_WORLD
FIELDS = ("x", "v", "rho", "e", "p", "E", "eps", "h")
SOLID_FIELDS = FIELDS + ("S", "eps_p")

try:
    _core.Context(COMM.py2f())
except NotImplementedError:
    pytest.skip("libcsph was built without MPI", allow_module_level=True)


def shear_box(nx=32, ny=16, seed=5):
    """A jittered lattice of gas in [0, 1) x (0, 0.5), periodic in x and between rigid walls in
    y, with a random state and a shear flow along x that carries particles across the cuts."""
    rng = np.random.default_rng(seed)
    dx = 1.0 / nx
    i, j = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    x = np.stack([(i.ravel() + 0.5 + 0.4 * (rng.random(i.size) - 0.5)) * dx,
                  (j.ravel() + 0.5 + 0.4 * (rng.random(i.size) - 0.5)) * dx], axis=1)
    v = 0.1 * (rng.random(x.shape) - 0.5)
    v[:, 0] += 0.6 * np.sin(2 * np.pi * x[:, 1] / 0.5)
    rho = 0.8 + 0.4 * rng.random(i.size)
    scene = cs.Scene(dim=2)
    scene.add_particles(cs.IdealGas(gamma=1.4), x, m=rho * dx * dx, rho=rho, p=0.5 + rng.random(i.size), v=v)
    scene.set_boundary(0, "periodic", "periodic", bounds=(0.0, 1.0))
    scene.set_boundary(1, "rigid", "rigid", bounds=(0.0, 0.5))
    return scene


def impact(nx=24, ny=12, nz=None, shear=100.0):
    """A copper slab (elastoplastic, Mie-Grueneisen, 0.5 mm spacing, jittered) striking a rigid
    wall at y = 0 at 200 m/s, periodic along x, TKC-MUSCL: it yields at the wall within the run;
    a shear along x (+-shear m/s over the height) carries particles across the cuts. With nz, in
    3D: nz layers along z between rigid walls."""
    rng = np.random.default_rng(11)
    dx = 0.5e-3
    shape = (nx, ny) if nz is None else (nx, ny, nz)
    cells = [c.ravel() for c in np.meshgrid(*(np.arange(k) for k in shape), indexing="ij")]
    x = np.stack([(c + 0.5 + 0.2 * (rng.random(c.size) - 0.5)) * dx for c in cells], axis=1)
    copper = cs.MieGruneisen(rho0=8930.0, c0=3940.0, s=1.49, gamma0=2.0, shear_modulus=45.0e9,
                             yield_stress=90.0e6)
    v = np.zeros_like(x)
    v[:, 0] = shear * np.sin(2 * np.pi * x[:, 1] / (ny * dx))
    v[:, 1] = -200.0
    scene = cs.Scene(dim=len(shape), scheme=scheme("tkc-muscl"))
    scene.add_particles(copper, x, m=8930.0 * dx ** len(shape), rho=8930.0, p=0.0, v=v)
    scene.set_boundary(0, "periodic", "periodic", bounds=(0.0, nx * dx))
    scene.set_boundary(1, "rigid", "free", bounds=(0.0, 1.0))
    if nz is not None:
        scene.set_boundary(2, "rigid", "rigid", bounds=(0.0, nz * dx))
    return scene


def impact_3d():
    """The impact in 3D: 12 x 8 x 8 particles, a shear of +-400 m/s (in the 48 steps of the test,
    3.1 us, the slab moves 0.6 mm onto the wall and the shear carries particles up to 1.2 mm, 2.5
    spacings, along x: across the cuts)."""
    return impact(12, 8, 8, shear=400.0)


def wide_shear_box():
    """The shear box at 192 x 96 particles: over 4096 on each of up to 4 ranks, so that the
    loops run on the threads (below that a loop keeps to one)."""
    return shear_box(192, 96)


def by_id(sim, fields=FIELDS):
    """The compared fields of every particle in id order, gathered to rank 0 (None elsewhere)."""
    from pycsph.parallel import gather_field
    return {name: gather_field(sim.comm, sim.field(name), sim.id) for name in fields}


@pytest.mark.parametrize("make, fields, steps, threads", [(shear_box, FIELDS, 80, 1), (impact, SOLID_FIELDS, 60, 1),
                                                          (impact_3d, SOLID_FIELDS, 48, 1), (wide_shear_box, FIELDS, 8, 2)],
                         ids=["2D gas", "2D elastoplastic impact", "3D elastoplastic impact",
                              "2D gas, 2 threads per rank"])
def test_a_split_run_is_the_one_rank_run_bit_for_bit(make, fields, steps, threads):
    split = cs.Simulation(make(), threads=threads, progress=False, comm=COMM)
    owned0 = set(COMM.allgather(set(split.id.tolist()))[COMM.rank])
    split.run(10.0, max_steps=steps)
    moved = COMM.allreduce(sum(1 for k in split.id.tolist() if k not in owned0))
    got, stats = by_id(split, fields), split.stats()
    if COMM.rank != 0:
        return
    whole = cs.Simulation(make(), threads=1, progress=False, comm=MPI.COMM_SELF)
    whole.run(10.0, max_steps=steps)
    want, ref = by_id(whole, fields), whole.stats()
    for name in fields:
        assert np.array_equal(got[name], want[name]), name  # bit for bit (no NaN in a good run)
    if "eps_p" in fields:
        assert np.count_nonzero(want["eps_p"]) > 0  # it yielded
    assert stats["step"] == ref["step"] == steps and stats["t"] == ref["t"] and stats["dt"] == ref["dt"]
    assert stats["rebuilds"] == ref["rebuilds"] > 3
    assert COMM.size == 1 or moved > 0
    for key in ("mass", "energy", "kinetic"):
        assert stats[key] == pytest.approx(ref[key], rel=1e-12, abs=0), key
    scale = sum(abs(p) for p in ref["momentum"]) + ref["mass"]
    assert max(abs(a - b) for a, b in zip(stats["momentum"], ref["momentum"])) <= 1e-12 * scale


def test_snapshots_are_gathered_on_rank_0(tmp_path):
    directory = pathlib.Path(COMM.bcast(str(tmp_path), root=0)) / "out"
    sim = cs.Simulation(shear_box(16, 8), threads=1, progress=False, comm=COMM,
                        output=cs.io.Snapshots(directory, every_steps=5))
    sim.run(10.0, max_steps=10)
    n = sim.n
    ids = COMM.allgather(sim.id.tolist())
    COMM.Barrier()

    def check():
        import h5py
        files = sorted(directory.glob("*.h5"))
        assert len(files) == 3  # steps 0, 5, 10
        with h5py.File(files[-1], "r") as f:
            assert f.attrs["n"] == n == 128
            assert np.array_equal(f["fields/id"][:], np.arange(n))
            assert f["fields/x"].shape == (n, 2)
        assert sorted(k for part in ids for k in part) == list(range(n))
        index = (directory / "snapshot.xdmf").read_text()
        assert all(f"{p.name}:/fields/x" in index for p in files)
    checked_on_rank_0(COMM, check)


def test_fewer_particles_than_ranks_is_refused_on_every_rank():
    if COMM.size == 1:
        pytest.skip("needs several ranks")
    scene = cs.Scene(dim=1)
    scene.add_particles(cs.IdealGas(), np.array([[0.5]]), m=1.0, rho=1.0, p=1.0)
    with pytest.raises(ValueError, match="fewer than the"):
        cs.Simulation(scene, threads=1, progress=False, comm=COMM)


def test_a_failing_rank_stops_every_rank(tmp_path):
    """Rank 1 fails alone outside the library (an exception of the script, uncaught): the
    others, already waiting in the run's first exchange, are stopped with its message within
    the time limit. (An error of the library is met by every rank: tests/mpi/test_restart.py.)"""
    if COMM.size > 1 or shutil.which("mpirun") is None:
        pytest.skip("run once, from a single process, with mpirun on the path")
    script = tmp_path / "fail.py"
    script.write_text(textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(pathlib.Path(__file__).parent)!r})
        from mpi4py import MPI
        import pycsph as cs
        from test_split import shear_box
        sim = cs.Simulation(shear_box(16, 8), threads=1, progress=False, comm=MPI.COMM_WORLD)
        if MPI.COMM_WORLD.rank == 1:
            raise RuntimeError("rank 1 gives up")
        sim.run(1.0, max_steps=5)
        print("not reached", flush=True)
    """))
    env = dict(os.environ, OMP_NUM_THREADS="1")
    if os.geteuid() == 0:  # Open MPI refuses root without these
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    proc = subprocess.run(["mpirun", "-n", "2", "--oversubscribe", sys.executable, str(script)], env=env,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode != 0
    assert "rank 1 of 2 failed" in proc.stderr and "rank 1 gives up" in proc.stderr, proc.stderr[-2000:]
    assert "not reached" not in proc.stdout
