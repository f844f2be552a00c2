"""Runs split over MPI ranks (docs/parallel.md): the scene made on every rank for its own share
(or scattered from rank 0), a checkpoint read by every rank for its share, the gather of fields to rank 0 for output, and the abort of every rank when one fails
outside the library.

Only :class:`pycsph.Simulation` with ``comm=`` uses this module; it never imports mpi4py itself
(the communicator passed in is an mpi4py one).
"""

import pickle
import sys
import traceback

import numpy as np

__all__ = ["share", "split_particles", "scatter_particles", "scatter_checkpoint", "gather_by_id", "gather_field", "check_comm",
           "abort"]

_ABORT_INSTALLED = False


def check_comm(comm):
    """Make an uncaught exception on one rank stop every rank (with its message) instead of
    leaving the others waiting in the next collective call."""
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


def _attempt(comm, work):
    """(work(), None), or (None, its exception) in a form that can be sent to the other ranks: its
    own, or a RuntimeError naming its class when it cannot be pickled (e.g. an h5py error holding
    a handle)."""
    try:
        return work(), None
    except Exception as err:  # noqa: BLE001 - the callers raise it on every rank
        try:
            pickle.dumps(err)
            return None, err
        except Exception:  # noqa: BLE001
            return None, RuntimeError(f"rank {comm.rank}: {type(err).__name__}: {err}")


def _on_root(comm, work):
    """work() on rank 0 and its result there (None elsewhere); an exception that it raises is
    raised on every rank with its message (of its class, or a RuntimeError naming the class if
    it cannot be sent)."""
    result, failure = _attempt(comm, work) if comm.rank == 0 else (None, None)
    sent = comm.bcast(failure, root=0)
    if sent is not None:
        raise (failure if comm.rank == 0 else sent)
    return result


def _cuts(n, size, what):
    """The contiguous ranges [cuts[r], cuts[r + 1]) of n particles for the ranks; ValueError
    when there are fewer particles than ranks."""
    if n < size:
        raise ValueError(f"{what} has {n} particles, fewer than the {size} ranks: "
                         "every rank needs at least one (use fewer ranks)")
    return [n * r // size for r in range(size + 1)]


def _agreed(comm, work):
    """work() on every rank; when it raises on some rank, the exception of the lowest failing
    rank is raised on every rank (with its class, or a RuntimeError naming it)."""
    result, failure = _attempt(comm, work)
    failures = comm.allgather(failure)
    failed = [r for r, f in enumerate(failures) if f is not None]
    if failed:
        raise (failure if failed[0] == comm.rank else failures[failed[0]])
    return result


def share(comm, scene):
    """The global ids [a, b) of this rank's share of the scene: the contiguous range
    [n r / size, n (r + 1) / size) in input order. ValueError on every rank when the ranks'
    scenes have different particle counts or fewer particles than ranks."""
    counts = comm.allgather(scene.n)
    if len(set(counts)) > 1:
        raise ValueError(f"the ranks' scenes have different particle counts ({', '.join(map(str, counts))}): "
                         "every rank must build the same scene (or pass scatter=True to use "
                         "rank 0's)")
    cuts = _cuts(counts[0], comm.size, "the scene")
    return cuts[comm.rank], cuts[comm.rank + 1]


def split_particles(comm, scene):
    """This rank's share (:func:`share`) of the scene's particles, made on this rank alone
    (:meth:`pycsph.Scene.particles`), and the digests of the whole scene's initial state
    (:func:`pycsph.io.restart.initial_state_digests`, the same as on one rank: rank 0 hashes
    the ranks' shares in rank order, one field of one rank at a time). An error of one rank is
    raised on every rank."""
    a, b = share(comm, scene)
    data = _agreed(comm, lambda: scene.particles(a, b))
    return data, _split_digests(comm, data)


def _split_digests(comm, data):
    import hashlib
    from .io.restart import _INITIAL_FIELDS
    digests = {}
    for tag, name in enumerate(_INITIAL_FIELDS):
        if data.get(name) is None:
            continue
        own = np.ascontiguousarray(data[name])
        if comm.rank != 0:
            comm.send(own.shape, dest=0, tag=tag)
            comm.Send(own.reshape(-1), dest=0, tag=tag)
            continue
        h = hashlib.sha256(own)
        for r in range(1, comm.size):
            part = np.empty(comm.recv(source=r, tag=tag), dtype=own.dtype)
            comm.Recv(part.reshape(-1), source=r, tag=tag)
            h.update(part)
        digests[name] = h.hexdigest()
    return comm.bcast(digests, root=0)


def scatter_particles(comm, scene):
    """This rank's part of the scene's particles, and the digests of the whole scene's initial
    state (:func:`pycsph.io.restart.initial_state_digests`): rank 0 builds the particles and sends
    rank r the contiguous range [n r / size, n (r + 1) / size) in input order (the library then
    splits them by region at its first build). ValueError on every rank when there are fewer
    particles than ranks."""
    from .io.restart import initial_state_digests

    def split():
        data = scene.particles()
        cuts = _cuts(data["x"].shape[0], comm.size, "the scene")
        digests = initial_state_digests(data)
        return [({key: (value[cuts[r]:cuts[r + 1]] if isinstance(value, np.ndarray) else value)
                  for key, value in data.items()}, digests) for r in range(comm.size)]

    return comm.scatter(_on_root(comm, split), root=0)


def scatter_checkpoint(comm, path, scene=None):
    """The state of a checkpoint (:func:`pycsph.io.checkpoint.read_checkpoint`) for this rank:
    rank 0 validates the file, read in pieces (and checks scene against it,
    :func:`pycsph.io.restart.check_scene`), then every rank reads its contiguous range of the
    particles in the stored order, whatever the number of ranks that wrote it: no rank holds
    more than its own particles.

    Raises on every rank: ValueError if the ranks name different files or the checkpoint holds
    fewer particles than there are ranks; CheckpointError for a file that cannot be used;
    ValueError if scene is not the one the run started from.
    """
    from .io import checkpoint, restart
    paths = sorted(set(comm.allgather(str(path))))
    if len(paths) > 1:
        raise ValueError(f"restart: the ranks were given different checkpoints ({', '.join(paths)}); "
                         "every rank must continue the same run from the same file")

    def validate():
        state = checkpoint.read_checkpoint(path, rows=(0, 0))
        meta = state["meta"]
        if scene is not None:
            restart.check_scene(scene, meta, path)
        _cuts(int(meta["n"]), comm.size, f"checkpoint {path}")
        return {"meta": meta, "units": state["units"], "names": list(state["fields"])}

    state = comm.bcast(_on_root(comm, validate), root=0)
    cuts = _cuts(int(state["meta"]["n"]), comm.size, f"checkpoint {path}")
    rows, names = (cuts[comm.rank], cuts[comm.rank + 1]), state.pop("names")
    fields = _agreed(comm, lambda: checkpoint.read_rows(path, names, rows))
    return {**state, "count": rows[1] - rows[0], "fields": fields}


def gather_by_id(comm, view, ids):
    """A field of a split run on rank 0 in the layout of its view, (n,) or (ncomp, n), with the
    particles of every rank in id order; None on the other ranks."""
    parts = comm.gather((np.array(ids), np.array(view)), root=0)
    if comm.rank != 0:
        return None
    all_ids = np.concatenate([p[0] for p in parts])
    values = np.concatenate([p[1] for p in parts], axis=-1)
    out = np.empty_like(values)
    out[..., all_ids] = values
    return out


def gather_field(comm, view, ids):
    """A field of a split run in id order on rank 0, (n,) or (n, ncomp); None on the others."""
    out = gather_by_id(comm, view, ids)
    return None if out is None else np.ascontiguousarray(out.T)
