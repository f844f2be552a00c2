"""Checkpoints of split runs and restarts on another number of ranks (docs/parallel.md), under
``mpirun -n 2`` and ``-n 3`` as tests/mpi/test_split.py (and on one rank from plain pytest).

A checkpoint written on N ranks continues on N ranks and on one rank with a communicator bit for
bit as the unbroken run, particle by particle matched by global id; from plain pytest, one written
under ``mpirun -n 2`` continues under ``mpirun -n 4`` bit for bit too. Without a communicator the
continuation sums the neighbours in the cell order: a CheckpointWarning, and the fields agree to
round-off. Bad restarts are refused on every rank with the same message (nothing hangs): a
missing or corrupt file, different files on different ranks, fewer particles than ranks, another
scene. A checkpoint series of a split run keeps its last files and continues. A guard that trips
on one rank stops every rank with its message, and the snapshots written up to then (the last
good state included) stay readable; a bad value written on one rank is refused on every rank.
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
from pycsph.io import CheckpointError, CheckpointWarning, session  # noqa: E402
from ranks import checked_on_rank_0  # noqa: E402

COMM = MPI.COMM_WORLD
FIELDS = ("x", "v", "rho", "e", "p", "E", "eps", "h")
STEPS = 30  # before the checkpoint, and as many after it

try:
    _core.Context(COMM.py2f())
except NotImplementedError:
    pytest.skip("libcsph was built without MPI", allow_module_level=True)

from test_split import shear_box  # noqa: E402


def by_id(sim):
    """The compared fields of every particle in id order on rank 0 (None elsewhere); a run
    without a communicator has them all."""
    from pycsph.parallel import gather_field
    if sim.comm is None:
        order = np.argsort(sim.id)
        return {name: np.array(sim.field(name)).T[order] for name in FIELDS}
    return {name: gather_field(sim.comm, sim.field(name), sim.id) for name in FIELDS}


def shared_dir(tmp_path):
    """rank 0's tmp_path, on every rank."""
    return pathlib.Path(COMM.bcast(str(tmp_path), root=0))


def unbroken():
    """The run of 2 STEPS steps on one rank with a communicator: fields in id order, stats."""
    sim = cs.Simulation(shear_box(), threads=1, progress=False, comm=MPI.COMM_SELF)
    sim.run(10.0, max_steps=2 * STEPS)
    return by_id(sim), sim.stats()


def assert_same(got, want):
    for name in FIELDS:
        assert np.array_equal(got[name], want[name]), name


def test_a_checkpoint_continues_on_any_rank_count_bit_for_bit(tmp_path):
    path = shared_dir(tmp_path) / "split.h5"
    first = cs.Simulation(shear_box(), threads=1, progress=False, comm=COMM)
    first.run(10.0, max_steps=STEPS)
    first.checkpoint(path)
    rebuilds = first.stats()["rebuilds"]
    COMM.Barrier()
    with session.defaults(restart=path):  # the same ranks, the scene checked against the run's
        again = cs.Simulation(shear_box(), threads=1, progress=False, comm=COMM)
    assert again.n == first.n and again.step == STEPS
    again.run(10.0, max_steps=STEPS)
    got, stats = by_id(again), again.stats()
    if COMM.rank != 0:
        return
    want, ref = unbroken()
    assert ref["rebuilds"] > rebuilds > 2  # rebuilds (and with several ranks migration) on both sides
    assert_same(got, want)
    assert stats["step"] == ref["step"] and stats["t"] == ref["t"] and stats["rebuilds"] == ref["rebuilds"]
    assert stats["energy"] == pytest.approx(ref["energy"], rel=1e-12, abs=0)
    one = cs.Simulation.restart(path, threads=1, progress=False, comm=MPI.COMM_SELF)  # on one rank
    one.run(10.0, max_steps=STEPS)
    assert_same(by_id(one), want)
    with pytest.warns(CheckpointWarning, match="without a communicator: the neighbour lists are summed"):
        plain = cs.Simulation.restart(path, threads=1, progress=False)
    plain.run(10.0, max_steps=STEPS)
    cells = by_id(plain)
    worst = max(float(np.max(np.abs(cells[k] - want[k]) / np.maximum(np.abs(want[k]), 1e-300)))
                for k in FIELDS)
    print(f"\nwritten on {COMM.size} rank(s), continued without a communicator: largest relative "
          f"difference {worst:.2e} after {STEPS} steps")
    assert 0 < worst < 1e-9  # the cell order: round-off (test_split's docs: 3e-11 to 5e-11 at 30-60 steps)


def test_a_checkpoint_of_2_ranks_continues_on_4(tmp_path):
    """Written under mpirun -n 2, continued under mpirun -n 4 (more ranks than cores here):
    the unbroken run bit for bit."""
    if COMM.size > 1 or shutil.which("mpirun") is None:
        pytest.skip("run once, from a single process, with mpirun on the path")
    script = tmp_path / "restart.py"
    script.write_text(textwrap.dedent(f"""
        import sys
        import numpy as np
        from mpi4py import MPI
        sys.path.insert(0, {str(pathlib.Path(__file__).parent)!r})
        import pycsph as cs
        from test_restart import STEPS, by_id, shear_box
        world, path = MPI.COMM_WORLD, sys.argv[2]
        if sys.argv[1] == "write":
            sim = cs.Simulation(shear_box(), threads=1, progress=False, comm=world)
            sim.run(10.0, max_steps=STEPS)
            sim.checkpoint(path)
        else:
            sim = cs.Simulation.restart(path, threads=1, progress=False, comm=world)
            sim.run(10.0, max_steps=STEPS)
            moved = world.allreduce(sim.comm.size > 1 and sim.core.comm_stats()["imports"] > 0)
            fields = by_id(sim)
            if world.rank == 0:
                np.savez(sys.argv[3], moved=moved, **fields)
    """))
    path, out = tmp_path / "two.h5", tmp_path / "four.npz"
    run_mpi(2, script, "write", path)
    run_mpi(4, script, "continue", path, out)
    got = dict(np.load(out))
    assert got.pop("moved")  # four ranks with halos
    want, _ = unbroken()
    assert_same(got, want)


def run_mpi(ranks, script, *args):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    if os.geteuid() == 0:  # Open MPI refuses root without these
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    proc = subprocess.run(["mpirun", "-n", str(ranks), "--oversubscribe", sys.executable, str(script),
                           *map(str, args)], env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc


def test_bad_restarts_are_refused_on_every_rank(tmp_path):
    directory = shared_dir(tmp_path)
    good, bad = directory / "good.h5", directory / "bad.h5"
    sim = cs.Simulation(shear_box(16, 8), threads=1, progress=False, comm=COMM)
    sim.run(10.0, max_steps=3)
    sim.checkpoint(good)
    if COMM.rank == 0:
        data = good.read_bytes()
        bad.write_bytes(data[:len(data) // 2])  # a truncated copy
    COMM.Barrier()
    with pytest.raises(CheckpointError, match="no such file"):
        cs.Simulation.restart(directory / "none.h5", progress=False, comm=COMM)
    with pytest.raises(CheckpointError, match=r"bad\.h5: truncated: \d+ bytes of the \d+ written"):
        cs.Simulation.restart(bad, progress=False, comm=COMM)
    with pytest.raises(ValueError, match="is not a state of this scene: 512 particles in the scene, 128"):
        cs.Simulation.restart(good, progress=False, comm=COMM, scene=shear_box())
    if COMM.size == 1:
        return
    with pytest.raises(ValueError, match="the ranks were given different checkpoints"):
        cs.Simulation.restart(good if COMM.rank else bad, progress=False, comm=COMM)
    tiny = cs.Scene(dim=1)
    tiny.add_particles(cs.IdealGas(), np.array([[0.5]]), m=1.0, rho=1.0, p=1.0)
    lone = directory / "lone.h5"
    if COMM.rank == 0:
        cs.Simulation(tiny, threads=1, progress=False, comm=MPI.COMM_SELF).checkpoint(lone)
    COMM.Barrier()
    with pytest.raises(ValueError, match=f"lone.h5 has 1 particles, fewer than the {COMM.size} ranks"):
        cs.Simulation.restart(lone, progress=False, comm=COMM)


def noh_towards_the_top(n=100):
    """Noh's cold gas (1D, TKC-MUSCL) moving at +1 into a rigid wall at x = 1: the gas guard
    trips near the wall (tests/python/test_noh_1d.py, mirrored), on the last rank."""
    scene = cs.Scene(dim=1, scheme=scheme("tkc-muscl"))
    scene.add_block(cs.IdealGas(gamma=5.0 / 3.0), lo=(0.0,), hi=(1.0,), rho=1.0, p=1e-6, v=(1.0,),
                    dx=1.0 / n)
    scene.set_boundary(0, "free", "rigid", bounds=(-1.0, 1.0))
    return scene


def test_a_guard_on_one_rank_stops_every_rank_with_its_message(tmp_path):
    directory = shared_dir(tmp_path) / "noh"
    sim = cs.Simulation(noh_towards_the_top(), threads=1, progress=False, comm=COMM,
                        output=cs.io.Snapshots(directory, every_steps=1))
    failing = [r for r, ids in enumerate(COMM.allgather(sim.id.tolist())) if 96 in ids]
    with pytest.raises(cs.PhysicsError, match=r"has internal energy e = -\S+ below the lowest") as err:
        sim.run(1.0)
    message = str(err.value)
    assert COMM.allgather(message) == [message] * COMM.size  # every rank the same error
    assert COMM.size == 1 or message.startswith(f"rank {COMM.size - 1}: step ")  # met on the last rank
    assert failing == [COMM.size - 1]
    step = sim.step
    COMM.Barrier()

    def check():  # the snapshots up to the last good step, readable
        import h5py
        files = sorted(directory.glob("*.h5"))
        assert len(files) == step + 1
        with h5py.File(files[-1], "r") as f:
            assert f.attrs["step"] == step and np.all(np.isfinite(f["fields/e"][:]))
    checked_on_rank_0(COMM, check)


def test_a_field_written_badly_on_one_rank_is_refused_on_every_rank():
    sim = cs.Simulation(shear_box(16, 8), threads=1, progress=False, comm=COMM)
    if COMM.rank == COMM.size - 1:
        sim.e[0] = float("nan")
    with pytest.raises(cs.InputError, match=r"field 'e' = nan") as err:
        sim.run(1.0, max_steps=2)
    assert COMM.allgather(str(err.value)) == [str(err.value)] * COMM.size
    assert sim.step == 0
    if COMM.rank == COMM.size - 1:  # a good value: the run goes on
        sim.e[0] = sim.e[1]
    sim.run(1.0, max_steps=2)
    assert sim.step == 2


def test_a_checkpoint_series_of_a_split_run(tmp_path):
    """Checkpoints every 4 steps, the last 2 kept (rank 0 writes and prunes), and the run continued
    from the latest with the series the checkpoint stored (io.checkpoint.stored_outputs)."""
    directory = shared_dir(tmp_path) / "ck"
    series = cs.io.Checkpoints(directory, every_steps=4, keep=2)
    sim = cs.Simulation(shear_box(16, 8), threads=1, progress=False, comm=COMM, output=series)
    sim.run(10.0, max_steps=10)
    COMM.Barrier()
    steps = COMM.bcast([step for step, _ in series.files()], root=0)
    assert steps == [8, 10]  # step 10: at the end of the run
    latest = COMM.bcast(series.latest(), root=0)
    again = cs.Simulation.restart(latest, threads=1, progress=False, comm=COMM,
                                  output=cs.io.checkpoint.stored_outputs(latest))
    assert again.step == 10 and again.n == 128
    again.run(10.0, max_steps=2)
    assert again.step == 12
