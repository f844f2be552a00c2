"""Snapshots: the particle fields at chosen times, one HDF5 file each, indexed by XDMF.

Layout of a snapshot file ``<prefix>_<step>.h5``
    root attributes
        ``format = "csph-snapshot"``, ``format_version``, ``t``, ``step``,
        ``dim``, ``n``, ``csph_version``, ``build_info``, ``created``, and as
        JSON strings ``clock``, ``settings``, ``scheme``, ``materials``,
        ``boundaries``, ``gravity``, ``metadata`` (see
        :func:`pycsph.io.metadata.run_metadata`).
    ``/fields/<name>``
        one dataset per field in global-id order (row k is the particle with
        ``id = k``): shape ``(n,)`` for scalars, ``(n, ncomp)`` otherwise;
        attributes ``units``, ``doc``, ``shape`` (scalar, vector, matrix,
        tensor, tensor_gradient) and ``components`` (e.g. ``"x y"``,
        ``"xx yy zz xy xz yz"``, ``"xx,x xx,y ..."`` for d S_xx/dx, d S_xx/dy).
    ``/topology``
        ``0 .. n-1``, the Polyvertex connectivity of the XDMF index.
    ``/geometry``
        1D only: positions padded to ``(n, 2)`` with y = 0 for the viewers.
    ``/rz``
        r-z only (root attribute ``geometry = "rz"``, ``coordinates = "r z"``):
        the coordinates ``r``, ``z`` and velocity components ``u_r``, ``u_z``
        as ``(n,)`` datasets, so that the XDMF index names them; the
        components of the fields are named r, z and t (the hoop direction):
        ``"r z"``, ``"rr zz tt rz rt zt"``.

The library reorders particles in memory; snapshots are always written in
global-id order, so that the same row of two snapshots is the same particle.
"""

import numpy as np

from .._core import GEOMETRY_RZ
from . import parallel_hdf5
from ._files import hdf5_file, put_json, require_h5py
from .metadata import run_metadata
from .series import OutputSeries
from .xdmf import grid_entry, write_index

__all__ = ["Snapshots", "write_snapshot", "snapshot_fields", "FORMAT", "FORMAT_VERSION",
           "DEFAULT_EVERY_STEPS"]

FORMAT = "csph-snapshot"
FORMAT_VERSION = 1
#: Cadence of :class:`Snapshots` when neither ``every`` nor ``every_steps`` is given.
DEFAULT_EVERY_STEPS = 100
#: Fields of the run state that are not physical output (neighbour-list bookkeeping).
_BOOKKEEPING = ("x_ref", "h_ref")
_AXES = "xyz"
_AXES_RZ = "rzt"  # r-z: the radius, the axis, the hoop direction (the out-of-plane one)
_JSON_KEYS = ("clock", "settings", "scheme", "materials", "boundaries", "gravity", "metadata")


def snapshot_fields(sim, fields=None):
    """Names of the fields a snapshot of sim holds.

    Parameters
    ----------
    sim : Simulation
    fields : None, "all" or sequence of str
        None: every input and state field the scheme uses (positions,
        velocity, mass, density, energies, pressure, smoothing length,
        material, id, reference density, strain, and the strength fields
        S, eps_p when a material has strength), without the neighbour-list
        bookkeeping x_ref, h_ref, plus the sound speed cs. "all": also every
        derived field (rates, gradients, corrections). A sequence: those
        names; ``x`` and ``id`` are always included.
    """
    names = sim.core.field_names()
    access = {name: sim.core.field_info(name)["access"] for name in names}
    if fields is None:
        chosen = [n for n in names if access[n] in ("input", "state") and n not in _BOOKKEEPING]
        chosen += [n for n in ("cs",) if n in names]
    elif isinstance(fields, str) and fields == "all":
        chosen = [n for n in names if access[n] != "internal" and n not in _BOOKKEEPING]
    elif isinstance(fields, str):
        raise ValueError(f"fields = {fields!r}: give None, 'all' or a list of field names")
    else:
        chosen = list(dict.fromkeys(["x", "id", *fields]))
        for name in chosen:
            sim.core.field_info(name)  # UnknownNameError listing the valid names
            if name not in names:
                raise ValueError(f"field {name!r} is not used by this simulation's scheme; "
                                 f"its fields: {', '.join(names)}")
    return chosen


def _components(info, dim, axes=_AXES):
    """The component names of a field (the ``components`` attribute), with axes "xyz" or, in
    r-z, "rzt"."""
    shape, ncomp = info["shape"], info["ncomp"]
    a, b, c = axes
    tensor = f"{a}{a} {b}{b} {c}{c} {a}{b} {a}{c} {b}{c}"
    if shape == "scalar":
        return ""
    if shape == "vector":
        return " ".join(axes[:ncomp])
    if shape == "matrix":
        return " ".join(i + k for i in axes[:dim] for k in axes[:dim])
    if shape == "tensor":
        return tensor
    # a tensor gradient: the derivative of tensor component c along axis k at c * dim + k
    return " ".join(f"{t},{k}" for t in tensor.split() for k in axes[:dim])


def _global_order(view, ids):
    """A field view (n,) or (ncomp, n) in memory order as an array in id order,
    (n,) or (n, ncomp)."""
    if view.ndim == 1:
        out = np.empty(view.shape, dtype=view.dtype)
        out[ids] = view
    else:
        out = np.empty(view.shape[::-1], dtype=view.dtype)
        out[ids] = view.T
    return out


def write_attributes(attrs, meta, kind, version):
    """Root attributes of a snapshot or checkpoint from :func:`run_metadata`."""
    attrs["format"] = kind
    attrs["format_version"] = version
    for key in ("t", "step", "dim", "n", "csph_version", "build_info", "created"):
        attrs[key] = meta[key]
    for key in _JSON_KEYS:
        put_json(attrs, key, meta[key])


def _writes(sim):
    """Whether this process writes the files of sim: rank 0 of a split run, else always."""
    comm = getattr(sim, "comm", None)
    return comm is None or comm.rank == 0


def write_snapshot(sim, path, fields=None, compression=None, parallel=None):
    """Write one snapshot of a simulation's current state (atomically).

    Parameters
    ----------
    sim : Simulation
    path : str or Path
        File to write; replaced if it exists.
    fields : None, "all" or sequence of str
        See :func:`snapshot_fields`.
    compression : None or "gzip"
        HDF5 compression of the field datasets (default none: fastest).
    parallel : None or bool
        A split run: True writes the file from every rank with parallel HDF5
        (:mod:`pycsph.io.parallel_hdf5`), False gathers the fields on rank 0,
        which writes it; None (default) writes in parallel when h5py has MPI
        and there is no compression. The file's content is the same.

    Returns
    -------
    Path
    """
    names = snapshot_fields(sim, fields)
    meta = run_metadata(sim)
    ids = sim.core.field("id")
    n, dim = sim.n, sim.dim
    comm = getattr(sim, "comm", None)
    rz = meta["settings"]["dim"] == GEOMETRY_RZ
    axes = _AXES_RZ if rz else _AXES
    if comm is not None and parallel is None:
        parallel = compression is None and parallel_hdf5.available()
    if comm is None:
        lo, rows = 0, {name: _global_order(sim.core.field(name), ids) for name in names}
    elif parallel:  # every rank its own rows of one file
        meta = comm.bcast(meta, root=0)  # the attributes: the same on every rank
        lo, rows = parallel_hdf5.rows_by_id(comm, {name: sim.core.field(name) for name in names}, ids, n)
    else:  # every field gathered to rank 0, which writes the file
        from ..parallel import gather_field
        lo, rows = 0, {name: gather_field(comm, sim.core.field(name), ids) for name in names}
        if comm.rank != 0:
            return path
    with (parallel_hdf5.parallel_file(comm, path) if comm is not None and parallel
          else hdf5_file(path)) as f:
        write_attributes(f.attrs, meta, FORMAT, FORMAT_VERSION)
        f.attrs["geometry"] = "rz" if rz else "cartesian"
        f.attrs["coordinates"] = " ".join(axes[:dim])
        group = f.create_group("fields")
        for name in names:
            info = sim.core.field_info(name)
            ds = _put(group, name, rows[name], lo, n, compression)
            ds.attrs["units"] = info["units"]
            ds.attrs["doc"] = info["doc"]
            ds.attrs["shape"] = info["shape"]
            ds.attrs["components"] = _components(info, dim, axes)
        count = rows["x"].shape[0]
        _put(f, "topology", np.arange(lo, lo + count, dtype=np.int32 if n < 2**31 else np.int64), lo, n)
        if dim == 1:
            xy = np.zeros((count, 2))
            xy[:, 0] = rows["x"][:, 0]
            _put(f, "geometry", xy, lo, n)
        if rz:
            named = f.create_group("rz")  # the coordinates and velocity components as named
            for field, components in (("x", ("r", "z")), ("v", ("u_r", "u_z"))):  # scalars, for
                if field in rows:  # the XDMF index (a viewer shows r >= 0 as x = r, y = z)
                    for k, component in enumerate(components):
                        _put(named, component, np.ascontiguousarray(rows[field][:, k]), lo, n)
    return path


def _put(parent, name, rows, lo, n, compression=None):
    """A dataset of n rows of which this process holds rows [lo, lo + len(rows)): all of them
    (one process writes the file) or its own (each rank writes its rows of a parallel file)."""
    if rows.shape[0] == n:
        return parent.create_dataset(name, data=rows, compression=compression)
    ds = parent.create_dataset(name, shape=(n,) + rows.shape[1:], dtype=rows.dtype,
                               compression=compression)
    ds[lo:lo + rows.shape[0]] = rows
    return ds


class Snapshots(OutputSeries):
    """A series of snapshots in a directory, with an XDMF index.

    Parameters
    ----------
    directory : str or Path
        Where the files go (created if needed): ``<prefix>_<step>.h5`` and
        the index ``<prefix>.xdmf``.
    every : float, optional
        Interval of simulated time (s): snapshots at t = 0, every, 2 every,
        ...; the run stops exactly on these times.
    every_steps : int, optional
        Interval of steps: snapshots at steps 0, every_steps, ... When
        neither interval is given the cadence is ``every_steps = 100``
        (:data:`DEFAULT_EVERY_STEPS`).
    fields : None, "all" or sequence of str
        What each snapshot holds (:func:`snapshot_fields`); default every
        input and state field plus the sound speed.
    at_end : bool
        Also write the state at the end of each run (default True), and the
        last good state when a run stops with an error.
    prefix : str
        Stem of the file names (default "snapshot").
    compression : None or "gzip"
        HDF5 compression of the fields.

    Notes
    -----
    The first snapshot is the initial state (step 0); a run that starts on
    an output time or step writes its state first, one restarted between
    two writes its first snapshot at the next output time, as the
    uninterrupted run did. The directory holds one run: when the series is attached
    to a simulation, files of the series with a step after the
    simulation's are removed (a restarted run recomputes them), and files
    at the steps it reaches are replaced.
    """

    kind = "snapshot"

    def __init__(self, directory, every=None, every_steps=None, fields=None, at_end=True,
                 prefix="snapshot", compression=None):
        if every is None and every_steps is None:
            every_steps = DEFAULT_EVERY_STEPS
        super().__init__(directory, every, every_steps, at_end, prefix)
        if compression not in (None, "gzip"):
            raise ValueError(f"Snapshots: compression = {compression!r} must be None or 'gzip'")
        self.fields = fields
        self.compression = compression
        self._entries = {}

    def _options(self):
        fields = self.fields if self.fields is None or isinstance(self.fields, str) else list(self.fields)
        return {"fields": fields, "compression": self.compression}

    @property
    def index(self):
        """Path of the XDMF index of the series."""
        return self.directory / f"{self.prefix}.xdmf"

    def bind(self, sim, event=None):
        known = self._sim is not None and self._sim() is sim
        super().bind(sim, event)
        if known:
            return
        snapshot_fields(sim, self.fields)  # a bad field list fails before the run
        if not _writes(sim):
            return
        h5py = require_h5py()
        self._entries = {}
        for step, path in self.files():
            try:
                with h5py.File(path, "r") as f:
                    self._entries[step] = grid_entry(f, path.name)
            except (OSError, KeyError) as err:
                self._event(f"{path} is not a readable snapshot ({err}); left out of the index")
        write_index(self.index, list(self._entries.values()))

    def write_file(self, sim, path):
        write_snapshot(sim, path, self.fields, self.compression)
        if not _writes(sim):
            return path
        with require_h5py().File(path, "r") as f:
            self._entries[sim.step] = grid_entry(f, path.name)
        write_index(self.index, list(self._entries.values()))
        return path
