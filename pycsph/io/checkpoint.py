"""Checkpoints: everything needed to continue a run bit for bit, validated on reading.

Layout of a checkpoint file (HDF5)
    user block (the first 512 bytes)
        the integrity block (:mod:`pycsph.io.integrity`): the file's format,
        size, step and t and the SHA-256 of all its bytes after the block.
    root attributes
        as in a snapshot (``format = "csph-checkpoint"``, versions, ``t``,
        ``step``, ``dim``, ``n``, JSON ``clock``, ``settings``, ``scheme``,
        ``materials`` with the library's resolved parameters,
        ``boundaries``, ``metadata``), plus ``python`` (JSON: the initial
        stats and scales of ``Simulation.drift``, ``canonical``: whether the
        run had a communicator and so the canonical neighbour order,
        ``ranks``: how many ranks wrote it), ``fields`` (JSON list of
        the stored fields) and ``digest``.
    ``/fields/<name>``
        every input and state field the scheme uses, including the
        neighbour-list references ``x_ref`` and ``h_ref``, in the library's
        layout (``(n,)`` or ``(ncomp, n)``): in its current memory order for a
        run without a communicator, in id order (gathered on rank 0) for a run
        with one; each dataset has HDF5 Fletcher-32 checksums and an
        attribute ``sha256`` of its bytes.

``digest`` is the SHA-256 of every other root attribute (name and value)
and the field digests, so a changed attribute is caught as well as changed
data. Files are built in memory, written under a temporary name, flushed to
disk and renamed, so a crash leaves the previous checkpoint intact; a file
damaged later (truncated copy, bad disk) is refused by
:func:`read_checkpoint` with a :class:`CheckpointError` naming the file and
what is wrong. The integrity block is checked first, with plain file I/O,
so that HDF5 never parses a damaged file (damaged HDF5 metadata can crash the
process inside HDF5). A checkpoint written before the block existed (one that
starts with the HDF5 signature) is read as before: HDF5 opens it and the
digests inside it are checked after.
"""

import hashlib
import json
import os
import pathlib

import numpy as np

from . import integrity
from ._files import attr_value, error_text, hdf5_file, put_json, require_h5py
from .metadata import run_metadata
from .series import OutputSeries
from .snapshots import Snapshots, write_attributes

__all__ = ["CheckpointError", "CheckpointWarning", "Checkpoints", "write_checkpoint", "read_rows",
           "read_checkpoint", "checkpoint_fields", "stored_outputs", "FORMAT", "FORMAT_VERSION"]

FORMAT = "csph-checkpoint"
FORMAT_VERSION = 2
# version 2: the digest covers every root attribute (version 1 left the scheme and others out)
_JSON_KEYS = ("clock", "settings", "materials", "python", "fields", "scheme", "boundaries",
              "gravity", "metadata")


class CheckpointError(ValueError):
    """A checkpoint file that cannot be used: missing, truncated, corrupt, or of
    another format or version. The message names the file and the problem."""


class CheckpointWarning(UserWarning):
    """A checkpoint that can be used, but without the bit-for-bit promise: it was
    written by another build of the library (``pycsph.build_info()``)."""


def checkpoint_fields(sim):
    """Names of the fields a checkpoint of sim stores: every input and state field
    its scheme uses (x_ref and h_ref included)."""
    return [name for name in sim.core.field_names()
            if sim.core.field_info(name)["access"] in ("input", "state")]


def _sha256(array):
    return hashlib.sha256(np.ascontiguousarray(array).tobytes()).hexdigest()


def _digest(attrs, field_digests, units):
    """SHA-256 over every root attribute but the digest (names and plain values), the
    field digests and the fields' units."""
    h = hashlib.sha256()
    for key in sorted(k for k in attrs if k != "digest"):
        h.update(key.encode() + b"=" + json.dumps(attrs[key]).encode() + b"\n")
    for name in sorted(field_digests):
        h.update(f"{name}:{field_digests[name]}:{units[name]}\n".encode())
    return h.hexdigest()


def write_checkpoint(sim, path, python_state=None):
    """Write a checkpoint of a simulation (atomically, flushed to disk).

    Parameters
    ----------
    sim : Simulation
    path : str or Path
        File to write; replaced if it exists.
    python_state : dict, optional
        JSON-serialisable state of the Python layer restored with the run
        (``Simulation`` passes its initial stats).

    Returns
    -------
    Path
    """
    meta = run_metadata(sim)
    names = checkpoint_fields(sim)
    comm = getattr(sim, "comm", None)
    if comm is None:
        fields = {name: np.ascontiguousarray(sim.core.field(name)) for name in names}
    else:  # a split run (collective): every rank's particles in id order, written by rank 0
        from ..parallel import gather_by_id
        ids = sim.core.field("id")
        fields = {name: gather_by_id(comm, sim.core.field(name), ids) for name in names}
        if comm.rank != 0:
            return path
    with hdf5_file(path, fsync=True, seal=lambda f: (FORMAT, f.attrs["step"], f.attrs["t"])) as f:
        write_attributes(f.attrs, meta, FORMAT, FORMAT_VERSION)
        put_json(f.attrs, "python", python_state or {})
        put_json(f.attrs, "fields", names)
        group = f.create_group("fields")
        digests, units = {}, {}
        for name in names:
            data = fields[name]
            ds = group.create_dataset(name, data=data, chunks=True, fletcher32=True)
            digests[name] = _sha256(data)
            units[name] = sim.core.field_info(name)["units"]
            ds.attrs["sha256"] = digests[name]
            ds.attrs["units"] = units[name]
        attrs = {key: attr_value(value) for key, value in f.attrs.items()}
        f.attrs["digest"] = _digest(attrs, digests, units)
    return path


def read_checkpoint(path, rows=None):
    """Read and validate a checkpoint.

    Parameters
    ----------
    path : str or Path
    rows : (int, int), optional
        Keep only the particles rows[0] .. rows[1] - 1 (in the stored order) of every field: the
        whole file is still validated, read in pieces of at most 2^20 values a field, so that the
        memory holds only those rows (a rank's part of a checkpoint larger than one node;
        ``(0, 0)`` validates the file and keeps no particle).

    Returns
    -------
    dict
        ``meta`` (root attributes decoded: dim, n, t, step, clock, settings,
        scheme, materials, boundaries, metadata, python, ...), ``fields``
        (name: array in the stored memory order) and ``units`` (name: units).

    Raises
    ------
    CheckpointError
        The file is missing, is not HDF5 or is truncated, is not a pycsph
        checkpoint of a known version, lacks a field, fails a checksum, or is
        damaged so that HDF5 cannot read it.
    """
    h5py = require_h5py()
    try:
        integrity.verify(path)  # before HDF5 parses anything
    except FileNotFoundError:
        _fail(path, "no such file")
    except integrity.Damaged as err:
        _fail(path, str(err))
    except OSError as err:
        _fail(path, f"the file cannot be read ({error_text(err)})")
    try:
        f = h5py.File(path, "r")
    except Exception as err:  # noqa: BLE001 - OSError mostly; any error of h5py's opening
        _fail(path, f"not a readable HDF5 file, probably truncated or corrupt ({error_text(err)})")
    try:
        with f:
            return _read(f, path, rows)
    except CheckpointError:
        raise
    except Exception as err:  # noqa: BLE001 - h5py's errors on damaged metadata are of many types
        # (KeyError, RuntimeError, OSError, TypeError, OverflowError, UnicodeDecodeError, ...)
        _fail(path, f"the file is damaged, HDF5 cannot read it ({error_text(err)})")


def read_rows(path, names, rows):
    """The particles rows[0] .. rows[1] - 1 of the fields names of a checkpoint that
    :func:`read_checkpoint` validated (name: array in the stored memory order)."""
    h5py = require_h5py()
    try:
        with h5py.File(path, "r") as f:
            return {name: f["fields"][name][..., rows[0]:rows[1]] for name in names}
    except Exception as err:  # noqa: BLE001 - as in read_checkpoint
        _fail(path, f"the fields cannot be read ({error_text(err)})")


_PIECE = 2**20  # values of a field read at once when only some rows are kept


def _field(ds, rows):
    """A field's SHA-256 (of its bytes in the stored order) and its data, or with rows only
    those particles, read piece by piece."""
    if rows is None:
        data = ds[()]
        return _sha256(data), data
    h = hashlib.sha256()
    n = ds.shape[-1]
    for lead in np.ndindex(*ds.shape[:-1]):
        for start in range(0, n, _PIECE):
            h.update(np.ascontiguousarray(ds[lead + (slice(start, min(start + _PIECE, n)),)]))
    return h.hexdigest(), ds[..., rows[0]:rows[1]]


def _fail(path, problem):
    raise CheckpointError(f"checkpoint {path}: {problem}") from None


def _read(f, path, rows=None):
    """read_checkpoint of an open file: attributes and digest first, then the fields."""
    meta = {key: attr_value(value) for key, value in f.attrs.items()}
    if meta.get("format") != FORMAT:
        _fail(path, f"not a pycsph checkpoint (format {meta.get('format')!r}, expected {FORMAT!r})")
    if meta.get("format_version") != FORMAT_VERSION:
        _fail(path, f"format version {meta.get('format_version')!r} is not supported "
                    f"(this pycsph reads version {FORMAT_VERSION})")
    missing = [key for key in ("digest", "dim", "n", *_JSON_KEYS) if key not in meta]
    if missing:
        _fail(path, f"attribute(s) {', '.join(missing)} missing")
    stored_digest = meta["digest"]
    fields, digests, units = {}, {}, {}
    names = json.loads(meta["fields"])
    if not isinstance(names, list) or not all(isinstance(name, str) for name in names):
        _fail(path, "attribute 'fields' is not a list of field names")
    for name in names:
        if f"fields/{name}" not in f:
            _fail(path, f"field {name!r} is missing")
        ds = f["fields"][name]
        try:
            digests[name], data = _field(ds, rows)
        except Exception as err:  # noqa: BLE001 - as in read_checkpoint
            _fail(path, f"field {name!r} cannot be read, the data are corrupt "
                        f"({error_text(err)})")
        if digests[name] != attr_value(ds.attrs.get("sha256")):
            _fail(path, f"field {name!r} fails its SHA-256 checksum: the data were changed or damaged")
        fields[name] = data
        units[name] = attr_value(ds.attrs.get("units"))
    if _digest(meta, digests, units) != stored_digest:
        _fail(path, "the digest of the attributes (settings, materials, scheme, clock, ...) and "
                    "the fields does not match: the file was changed or damaged")
    for key in _JSON_KEYS:
        meta[key] = json.loads(meta[key])
    n = int(meta["n"])
    for name in fields:
        if f["fields"][name].shape[-1] != n:
            _fail(path, f"field {name!r} has shape {f['fields'][name].shape}, expected {n} particles")
    return {"meta": meta, "fields": fields, "units": units}


class Checkpoints(OutputSeries):
    """Checkpoints at a cadence, keeping the last few.

    Parameters
    ----------
    directory : str or Path
        Where the files ``<prefix>_<step>.h5`` go (created if needed).
    every : float, optional
        Interval of simulated time (s); the run stops exactly on these times.
    every_steps : int, optional
        Interval of steps. With neither interval, a checkpoint is written only
        at the end of each run.
    keep : int
        Number of most recent checkpoints kept (default 2); older ones are
        removed after a new one is written.
    at_end : bool
        Also write one when a run ends, stops with an error (the last good
        state) or is interrupted with Ctrl-C (default True).
    prefix : str
        Stem of the file names (default "checkpoint").

    Notes
    -----
    Continue with :meth:`pycsph.Simulation.restart`. A continuation is bit
    for bit identical to the uninterrupted run when it has the same outputs
    in simulated time (a run stops exactly on output times, which shortens
    the step landing there); outputs every so many steps do not change the
    run.
    """

    kind = "checkpoint"
    at_start = False

    def __init__(self, directory, every=None, every_steps=None, keep=2, at_end=True,
                 prefix="checkpoint"):
        super().__init__(directory, every, every_steps, at_end, prefix)
        if isinstance(keep, bool) or not isinstance(keep, int) or keep < 1:
            raise ValueError(f"Checkpoints: keep = {keep!r} must be an integer >= 1")
        self.keep = keep

    def _options(self):
        return {"keep": self.keep}

    def latest(self):
        """Path of the most recent checkpoint on disk, or None."""
        files = self.files()
        return files[-1][1] if files else None

    def write_file(self, sim, path):
        sim.checkpoint(path)
        if getattr(sim, "comm", None) is not None and sim.comm.rank != 0:
            return path  # rank 0 of a split run owns the files
        for _, old in self.files()[:-self.keep]:
            old.unlink()
            self._event(f"removed old checkpoint {old}")
        return path


def stored_outputs(path):
    """The output series of the run a checkpoint was taken from, recreated.

    A restart with these outputs (``Simulation.restart(path,
    output=stored_outputs(path))``) writes the same files at the same times
    as the interrupted run would have, and so continues it bit for bit.

    Parameters
    ----------
    path : str or Path
        The checkpoint.

    Returns
    -------
    list of Snapshots and Checkpoints
        Directories are taken relative to the checkpoint's directory, as
        they were stored; empty if the run had no output series.
    """
    state = read_checkpoint(path)
    base = pathlib.Path(path).parent
    out = []
    for rec in state["meta"]["python"].get("outputs", []):
        rec = dict(rec)
        kind = rec.pop("kind")
        directory = pathlib.Path(os.path.normpath(base / rec.pop("directory")))
        if kind == "snapshot":
            out.append(Snapshots(directory, **rec))
        elif kind == "checkpoint":
            out.append(Checkpoints(directory, **rec))
    return out
