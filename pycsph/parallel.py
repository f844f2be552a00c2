"""Runs split over MPI ranks (docs/parallel.md): the scatter of a scene from rank 0, the gather of
fields to rank 0 for output, and the abort of every rank when one fails.

Only :class:`pycsph.Simulation` with ``comm=`` uses this module; it never imports mpi4py itself
(the communicator passed in is an mpi4py one).
"""

import sys
import traceback

import numpy as np

__all__ = ["scatter_particles", "gather_field", "check_comm", "abort"]

_ABORT_INSTALLED = False


def check_comm(comm, outputs):
    """Refuse what a split run cannot do yet, and make an uncaught exception on one rank stop
    every rank (with its message) instead of leaving the others waiting."""
    from .io.checkpoint import Checkpoints
    for series in outputs:
        if isinstance(series, Checkpoints):
            raise NotImplementedError("checkpoints of a run on several ranks are not available yet "
                                      "(docs/parallel.md)")
    if comm.size > 1:
        _install_abort(comm)


def abort(comm, message):
    """Stop every rank of comm (MPI_Abort) after printing message as this rank's failure: for
    an error that this rank met alone while the others wait for it in a collective call."""
    sys.stderr.write(f"pycsph: rank {comm.rank} of {comm.size} failed; stopping every rank\n{message}\n")
    sys.stderr.flush()
    comm.Abort(1)


def _install_abort(comm):
    global _ABORT_INSTALLED
    if _ABORT_INSTALLED:
        return

    def hook(kind, value, tb):
        abort(comm, "".join(traceback.format_exception(kind, value, tb)).rstrip())

    sys.excepthook = hook
    _ABORT_INSTALLED = True


def scatter_particles(comm, scene):
    """This rank's part of the scene's particles: rank 0 builds them and sends rank r the
    contiguous range [n r / size, n (r + 1) / size) in input order (the library then splits them
    by region at its first build). ValueError on every rank when there are fewer particles than
    ranks."""
    parts, failure = None, None
    if comm.rank == 0:
        data = scene.particles()
        n = data["x"].shape[0]
        if n < comm.size:
            failure = (f"the scene has {n} particles, fewer than the {comm.size} ranks: "
                       "every rank needs at least one (use fewer ranks)")
        else:
            cuts = [n * r // comm.size for r in range(comm.size + 1)]
            parts = [{key: (value[cuts[r]:cuts[r + 1]] if isinstance(value, np.ndarray) else value)
                      for key, value in data.items()} for r in range(comm.size)]
    failure = comm.bcast(failure, root=0)
    if failure is not None:
        raise ValueError(failure)
    return comm.scatter(parts, root=0)


def gather_field(comm, view, ids):
    """A field of a split run in id order on rank 0, (n,) or (n, ncomp); None on the others."""
    parts = comm.gather((np.array(ids), np.array(view)), root=0)
    if comm.rank != 0:
        return None
    all_ids = np.concatenate([p[0] for p in parts])
    values = np.concatenate([p[1] for p in parts], axis=-1)
    out = np.empty(values.shape[::-1], dtype=values.dtype)
    out[all_ids] = values.T
    return out
