"""Parallel HDF5 for the snapshots of a split run (docs/parallel.md, "Output").

When h5py is built with MPI (``h5py.get_config().mpi``), every rank writes its own rows of each
dataset of one file, opened together with HDF5's ``mpio`` driver: the ranks first exchange their
particles so that rank r holds the ids [n r / size, n (r + 1) / size) in id order
(:func:`rows_by_id`), the rows it then writes. Without it the fields are gathered on rank 0
(:func:`pycsph.parallel.gather_field`), which writes the file alone; both give the same file
content.
"""

import contextlib
import os
import pathlib
import uuid

import numpy as np

from ._files import _host, require_h5py

__all__ = ["available", "rows_by_id", "parallel_file"]


def available():
    """Whether the installed h5py can write one file from several ranks (parallel HDF5)."""
    try:
        h5py = require_h5py()
    except ImportError:
        return False
    return bool(h5py.get_config().mpi)


def rows_by_id(comm, views, ids, n):
    """The rows [lo, hi) of the particles of every rank in id order, this rank's contiguous
    range [n r / size, n (r + 1) / size), from the rank's own particles.

    Parameters
    ----------
    views : dict of name -> field view, (m,) or (ncomp, m), of this rank's m particles
    ids : (m,) their global ids (together the ids 0 .. n - 1, each once)

    Returns
    -------
    lo : int
        The first id of this rank's rows.
    rows : dict of name -> array (hi - lo,) or (hi - lo, ncomp)
    """
    cuts = np.array([n * r // comm.size for r in range(comm.size + 1)])
    ids = np.asarray(ids, dtype=np.int64)
    dest = np.searchsorted(cuts, ids, side="right") - 1
    order = np.argsort(dest, kind="stable")
    bounds = np.searchsorted(dest[order], np.arange(comm.size + 1))

    def exchange(array):
        array = array[order]
        parts = comm.alltoall([array[bounds[r]:bounds[r + 1]] for r in range(comm.size)])
        return np.concatenate(parts)

    got = exchange(ids)
    lo, hi = int(cuts[comm.rank]), int(cuts[comm.rank + 1])
    perm = np.argsort(got, kind="stable")
    if not np.array_equal(got[perm], np.arange(lo, hi)):
        raise RuntimeError(f"rank {comm.rank}: the particles' ids are not the ids 0 .. {n - 1} "
                           "each once, so their rows cannot be placed in id order")
    return lo, {name: exchange(np.asarray(view).T)[perm] for name, view in views.items()}


@contextlib.contextmanager
def parallel_file(comm, path):
    """An h5py.File opened by every rank of comm (driver ``mpio``) under a temporary name in
    path's directory, renamed to path by rank 0 when every rank has closed it."""
    h5py = require_h5py()
    if not available():
        raise RuntimeError("writing one HDF5 file from several ranks needs h5py built with MPI "
                           "(h5py.get_config().mpi is False; docs/parallel.md, \"Output\")")
    path = pathlib.Path(path)
    tmp = None
    if comm.rank == 0:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = str(path.with_name(f".{path.name}.{_host()}-{os.getpid()}-{uuid.uuid4().hex[:12]}.tmp"))
    tmp = comm.bcast(tmp, root=0)
    try:
        with h5py.File(tmp, "w", driver="mpio", comm=comm) as f:
            yield f
    except BaseException:
        if comm.rank == 0:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(tmp)
        raise
    if comm.rank == 0:
        os.replace(tmp, path)
    comm.Barrier()
