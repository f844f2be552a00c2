"""Snapshots of a split run written with parallel HDF5 (every rank its own rows of one file,
h5py built with MPI) hold what the snapshot gathered on rank 0 holds, dataset by dataset and
attribute by attribute (docs/parallel.md, "Output"); skipped, with the reason, where h5py has no
MPI. Run under ``mpirun -n N python -m pytest tests/mpi`` (N = 1 .. 4)."""

import pathlib

import numpy as np
import pytest

MPI = pytest.importorskip("mpi4py.MPI")
h5py = pytest.importorskip("h5py")
import pycsph as cs  # noqa: E402
from pycsph import _core  # noqa: E402
from pycsph.io import parallel_hdf5  # noqa: E402
from pycsph.io.snapshots import write_snapshot  # noqa: E402
from ranks import checked_on_rank_0  # noqa: E402

COMM = MPI.COMM_WORLD

try:
    _core.Context(COMM.py2f())
except NotImplementedError:
    pytest.skip("libcsph was built without MPI", allow_module_level=True)

needs_parallel_hdf5 = pytest.mark.skipif(
    not parallel_hdf5.available(), reason="h5py is built without MPI (h5py.get_config().mpi is "
    "False): the snapshots of a split run are gathered on rank 0")


def gas(dim, geometry="cartesian", n=24):
    """A blast of gas in a box, at rest around a hot centre, free boundaries."""
    scene = cs.Scene(dim=dim, geometry=geometry)
    lo = (0.0,) * dim
    scene.add_block(cs.IdealGas(), lo=lo, hi=(1.0,) * dim, dx=1.0 / n, rho=1.0,
                    p=lambda x: 1.0 + 9.0 * (np.sum((x - 0.5) ** 2, axis=1) < 0.04))
    return scene


def contents(path):
    """Every attribute and dataset of a file by its path, without the time of writing."""
    out = {}
    with h5py.File(path, "r") as f:
        out["/"] = {k: v for k, v in f.attrs.items() if k != "created"}

        def visit(name, obj):
            out[name + "@"] = dict(obj.attrs.items())
            if isinstance(obj, h5py.Dataset):
                out[name] = obj[()]

        f.visititems(visit)
    return out


def assert_same(a, b):
    assert a.keys() == b.keys()
    for key in a:
        if isinstance(a[key], dict):
            assert a[key].keys() == b[key].keys(), key
            for attr in a[key]:
                assert np.array_equal(a[key][attr], b[key][attr]), (key, attr)
        else:
            assert a[key].dtype == b[key].dtype and np.array_equal(a[key], b[key]), key


@needs_parallel_hdf5
@pytest.mark.parametrize("dim, geometry", [(1, "cartesian"), (2, "cartesian"), (3, "cartesian"), (2, "rz")],
                         ids=["1D", "2D", "3D", "r-z"])
def test_a_parallel_snapshot_holds_the_gathered_one(tmp_path, dim, geometry):
    directory = pathlib.Path(COMM.bcast(str(tmp_path), root=0))
    sim = cs.Simulation(gas(dim, geometry, n=40 if dim == 1 else 12), threads=1, progress=False, comm=COMM)
    sim.run(10.0, max_steps=5)  # particles of every rank in another order than their ids
    parallel = write_snapshot(sim, directory / "parallel.h5", fields="all", parallel=True)
    gathered = write_snapshot(sim, directory / "gathered.h5", fields="all", parallel=False)

    def check():
        assert_same(contents(parallel), contents(gathered))
        assert not list(directory.glob(".*.tmp"))

    checked_on_rank_0(COMM, check)


@needs_parallel_hdf5
def test_the_series_writes_in_parallel_with_an_index(tmp_path):
    directory = pathlib.Path(COMM.bcast(str(tmp_path), root=0)) / "out"
    sim = cs.Simulation(gas(2), threads=1, progress=False, comm=COMM,
                        output=cs.io.Snapshots(directory, every_steps=5))
    sim.run(10.0, max_steps=5)
    n = sim.n

    def check():
        files = sorted(directory.glob("*.h5"))
        assert len(files) == 2
        with h5py.File(files[-1], "r") as f:
            assert np.array_equal(f["fields/id"][:], np.arange(n))
        assert all(f"{p.name}:/fields/x" in (directory / "snapshot.xdmf").read_text() for p in files)

    checked_on_rank_0(COMM, check)


@pytest.mark.skipif(parallel_hdf5.available(), reason="h5py has MPI")
def test_parallel_output_without_mpi_in_h5py_is_a_clear_error(tmp_path):
    directory = pathlib.Path(COMM.bcast(str(tmp_path), root=0))
    sim = cs.Simulation(gas(1, n=40), threads=1, progress=False, comm=COMM)
    with pytest.raises(RuntimeError, match="needs h5py built with MPI"):
        write_snapshot(sim, directory / "parallel.h5", parallel=True)
