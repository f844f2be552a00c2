"""Reading runs back: one snapshot (or checkpoint) as numpy arrays, a run directory as a series."""

import collections.abc
import pathlib

import numpy as np

from ._files import attr_value, error_text, get_json, require_h5py
from . import checkpoint, integrity, snapshots

__all__ = ["Snapshot", "Run", "load", "open_run"]

_JSON_KEYS = ("clock", "settings", "scheme", "materials", "boundaries", "gravity", "metadata")


class Snapshot(collections.abc.Mapping):
    """The fields of one snapshot, a read-only mapping of name to numpy array.

    Arrays have the layout of :class:`pycsph.Simulation` fields, shape
    ``(n,)`` for scalars and ``(ncomp, n)`` otherwise, in global-id order:
    entry k belongs to the particle with ``id = k``.

    Attributes
    ----------
    path : Path
    kind : {"snapshot", "checkpoint"}
    t : float
        Simulated time.
    step : int
    dim, n : int
    units : dict
        Units of each field.
    meta : dict
        Run metadata (:func:`pycsph.io.metadata.run_metadata`): versions,
        settings, scheme, materials, boundaries, user ``metadata``, ...
    """

    def __init__(self, path, kind, meta, fields, units):
        self.path = pathlib.Path(path)
        self.kind = kind
        self.meta = meta
        self.t = float(meta["t"])
        self.step = int(meta["step"])
        self.dim = int(meta["dim"])
        self.n = int(meta["n"])
        self.units = units
        self._fields = fields

    def __getitem__(self, name):
        try:
            return self._fields[name]
        except KeyError:
            raise KeyError(f"{self.path} has no field {name!r}; its fields: "
                           f"{', '.join(self._fields)}") from None

    def __iter__(self):
        return iter(self._fields)

    def __len__(self):
        return len(self._fields)

    def __repr__(self):
        return (f"<pycsph {self.kind} {self.path.name} t={self.t:.6g} step={self.step} "
                f"n={self.n} fields={','.join(self._fields)}>")

    @property
    def metadata(self):
        """The user metadata of the run (``Simulation.metadata``)."""
        return self.meta.get("metadata") or {}


def _load_snapshot(path):
    h5py = require_h5py()
    with h5py.File(path, "r") as f:
        meta = {key: attr_value(value) for key, value in f.attrs.items()}
        for key in _JSON_KEYS:
            meta[key] = get_json(f.attrs, key)
        fields, units = {}, {}
        for name, ds in f["fields"].items():
            data = ds[()]
            fields[name] = data if data.ndim == 1 else np.ascontiguousarray(data.T)
            units[name] = attr_value(ds.attrs.get("units", ""))
    return Snapshot(path, "snapshot", meta, fields, units)


def _load_checkpoint(path):
    state = checkpoint.read_checkpoint(path)
    ids = state["fields"]["id"]
    fields = {}
    for name, data in state["fields"].items():
        out = np.empty_like(data)
        out[..., ids] = data
        fields[name] = out
    return Snapshot(path, "checkpoint", state["meta"], fields, state["units"])


def load(path):
    """Read one snapshot or checkpoint file.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    Snapshot
        Fields as numpy arrays in global-id order, with ``t``, ``step``,
        ``units`` and the run metadata. A checkpoint is validated and its
        fields are put in global-id order.

    Raises
    ------
    FileNotFoundError, ValueError
        Missing file, or not a pycsph snapshot or checkpoint.
    pycsph.io.CheckpointError
        A damaged checkpoint.
    """
    path = pathlib.Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no snapshot file {path}")
    h5py = require_h5py()
    leading = integrity.file_kind(path)
    if leading == "sealed":  # a checkpoint: read_checkpoint checks it before HDF5 opens it
        return _load_checkpoint(path)
    if leading == "other":
        raise ValueError(f"{path} is not a pycsph snapshot or checkpoint: it starts with neither "
                         "the HDF5 signature nor an integrity block (another file, or damaged)")
    try:
        with h5py.File(path, "r") as f:
            kind = attr_value(f.attrs.get("format"))
    except Exception as err:  # noqa: BLE001 - h5py's errors on a damaged file are of many types
        raise ValueError(f"{path}: not a readable HDF5 file, probably truncated or corrupt "
                         f"({error_text(err)})") from None
    if kind == snapshots.FORMAT:
        return _load_snapshot(path)
    if kind == checkpoint.FORMAT:
        return _load_checkpoint(path)
    raise ValueError(f"{path} is not a pycsph snapshot or checkpoint (format {kind!r})")


def _scan(directory, wanted):
    """``[(step, t, path)]`` of the files of one format in a directory, sorted by step."""
    h5py = require_h5py()
    out = []
    if not directory.is_dir():
        return out
    for path in directory.glob("*.h5"):
        try:
            leading = integrity.file_kind(path)
            if leading == "sealed":  # listed from its integrity block, without HDF5
                sealed = integrity.header(path)
                if sealed["format"] == wanted:
                    out.append((sealed["step"], sealed["t"], path))
            if leading != "hdf5":
                continue
            with h5py.File(path, "r") as f:
                if attr_value(f.attrs.get("format")) == wanted:
                    out.append((int(f.attrs["step"]), float(f.attrs["t"]), path))
        except (OSError, KeyError, integrity.Damaged):
            continue  # not ours, or damaged: listed by neither series
    return sorted(out)


class Run(collections.abc.Sequence):
    """The snapshots of a run directory, in step order; indexing loads one.

    Attributes
    ----------
    directory : Path
    paths : list of Path
        The snapshot files.
    times : numpy.ndarray
        Their simulated times.
    steps : list of int
    checkpoints : list of Path
        Checkpoint files in the directory and in its subdirectories (one
        level, e.g. ``checkpoints/``), by step.
    log : Path or None
        The run log ``run.log``, if present.
    index : Path or None
        The XDMF index, if present.
    """

    def __init__(self, directory):
        self.directory = pathlib.Path(directory)
        found = _scan(self.directory, snapshots.FORMAT)
        self.paths = [p for _, _, p in found]
        self.steps = [s for s, _, _ in found]
        self.times = np.array([t for _, t, _ in found])
        ckpts = _scan(self.directory, checkpoint.FORMAT)
        for sub in sorted(p for p in self.directory.iterdir() if p.is_dir()):
            ckpts += _scan(sub, checkpoint.FORMAT)
        self.checkpoints = [p for _, _, p in sorted(ckpts)]
        log = self.directory / "run.log"
        self.log = log if log.is_file() else None
        xdmf = sorted(self.directory.glob("*.xdmf"))
        self.index = xdmf[0] if xdmf else None

    def __len__(self):
        return len(self.paths)

    def __getitem__(self, k):
        if isinstance(k, slice):
            return [load(p) for p in self.paths[k]]
        return load(self.paths[k])

    def __repr__(self):
        span = f" t={self.times[0]:.6g}..{self.times[-1]:.6g}" if len(self) else ""
        return (f"<pycsph run {self.directory}: {len(self)} snapshots{span}, "
                f"{len(self.checkpoints)} checkpoints>")

    @property
    def latest_checkpoint(self):
        """The most recent checkpoint (by step), or None."""
        return self.checkpoints[-1] if self.checkpoints else None

    def at(self, t):
        """The snapshot closest in time to t."""
        if not len(self):
            raise IndexError(f"{self.directory} holds no snapshots")
        return self[int(np.argmin(np.abs(self.times - t)))]


def open_run(directory):
    """List the snapshots of a run directory.

    Parameters
    ----------
    directory : str or Path
        The run's output directory (an XDMF index inside it is accepted
        too: its directory is used).

    Returns
    -------
    Run
        A sequence of the snapshots sorted by step: ``len(run)``,
        ``run[k]`` (a :class:`Snapshot`), ``for snap in run``, ``run.times``,
        ``run.checkpoints``.
    """
    path = pathlib.Path(directory)
    if path.is_file() and path.suffix == ".xdmf":
        path = path.parent
    if not path.is_dir():
        raise FileNotFoundError(f"no run directory {path}")
    return Run(path)
