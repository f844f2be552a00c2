"""File helpers of the output modules: h5py import, atomic replacement, JSON attributes."""

import contextlib
import errno
import json
import os
import pathlib
import re
import shutil
import socket
import uuid

import numpy as np

from . import integrity

__all__ = ["require_h5py", "atomic_file", "hdf5_file", "remove_stale_temporaries", "put_json",
           "get_json", "attr_value", "error_text"]

# the temporary of atomic_file: .<name>.<host>-<pid>-<12 hex digits>.tmp
_TMP = re.compile(r"\.(?P<name>.+)\.(?P<host>[A-Za-z0-9-]*)-(?P<pid>\d+)-[0-9a-f]{12}\.tmp$")


def _host():
    return re.sub(r"[^A-Za-z0-9-]", "-", socket.gethostname().split(".")[0])


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


def require_h5py():
    """The h5py module, or ImportError saying how to install it."""
    try:
        import h5py
    except ImportError:
        raise ImportError("HDF5 output needs h5py: pip install h5py "
                          "(or the package extra: pip install 'pycsph[io]')") from None
    return h5py


@contextlib.contextmanager
def atomic_file(path, fsync=False):
    """Write a file under a temporary name in the same directory, then rename it.

    Yields the temporary path; when the block ends normally the file replaces
    ``path`` with ``os.replace`` (atomic on POSIX and Windows), so readers see
    either the old file or the complete new one. On an exception the
    temporary file is removed; the temporary of a process killed while writing
    stays, and :func:`remove_stale_temporaries` removes it later (its name holds
    the host and the process id). ``fsync`` flushes the data to the disk before
    the rename, so that a crash of the machine cannot leave a renamed but
    empty file.
    """
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{_host()}-{os.getpid()}-{uuid.uuid4().hex[:12]}.tmp")
    try:
        yield tmp
        if fsync:
            with open(tmp, "rb+") as f:
                os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


@contextlib.contextmanager
def hdf5_file(path, fsync=False, seal=None):
    """Write an HDF5 file: built in memory, then written to disk atomically.

    Yields an ``h5py.File`` held in memory (HDF5's core driver); when the block
    ends normally its image is written with :func:`atomic_file`. HDF5 itself
    never writes to the disk, so a full disk cannot leave h5py objects in a
    state that crashes their later clean-up: it is a plain ``OSError``
    (``errno.ENOSPC``) naming the file and the space it needs, raised before
    writing when the disk has less free space than the file's size, and no
    temporary is left. The cost is a copy of the file in memory while it is
    written.

    ``seal``, a callable ``f -> (format, step, t)`` called on the finished file,
    gives the file an integrity block (:mod:`pycsph.io.integrity`): an HDF5 user
    block holding these values and the SHA-256 of the file's bytes.
    """
    h5py = require_h5py()
    path = pathlib.Path(path)
    options = {} if seal is None else {"userblock_size": integrity.SIZE}
    with h5py.File(f"{path}.{uuid.uuid4().hex}", "w", driver="core", backing_store=False,
                   **options) as f:
        yield f
        f.flush()
        image = f.id.get_file_image()  # without the user block: its addresses start after it
        parts = [image] if seal is None else [integrity.block(image, *seal(f)), image]
    size = sum(len(part) for part in parts)
    path.parent.mkdir(parents=True, exist_ok=True)
    free = shutil.disk_usage(path.parent).free
    if free < size:
        raise OSError(errno.ENOSPC, f"no space left for {path}: it needs {_size(size)}, "
                      f"the disk of {path.parent} has {_size(free)} free", str(path))
    try:
        with atomic_file(path, fsync=fsync) as tmp:
            with open(tmp, "wb") as out:
                for part in parts:
                    out.write(part)
    except OSError as err:
        if err.errno != errno.ENOSPC:
            raise
        raise OSError(errno.ENOSPC, f"no space left for {path}: the disk filled while writing "
                      f"its {_size(size)}", str(path)) from None


def _size(nbytes):
    return f"{nbytes / 2**20:.3g} MiB" if nbytes >= 2**20 else f"{nbytes / 2**10:.3g} KiB"


def remove_stale_temporaries(directory, name_pattern):
    """Remove the temporaries of :func:`atomic_file` in a directory left by processes of
    this host that no longer run, for target names matching ``name_pattern`` (a
    compiled regex). Returns the paths removed."""
    removed = []
    directory = pathlib.Path(directory)
    if not directory.is_dir():
        return removed
    host = _host()
    for path in directory.iterdir():
        match = _TMP.match(path.name)
        if (match and name_pattern.match(match["name"]) and match["host"] == host
                and not _alive(int(match["pid"]))):
            with contextlib.suppress(FileNotFoundError):
                path.unlink()
                removed.append(path)
    return removed


def put_json(attrs, key, value):
    """Store a JSON-serialisable value as a string attribute (infinities as Infinity)."""
    attrs[key] = json.dumps(value, sort_keys=True)


def get_json(attrs, key, default=None):
    """Decode an attribute written by :func:`put_json`."""
    if key not in attrs:
        return default
    value = attrs[key]
    if isinstance(value, bytes):
        value = value.decode()
    return json.loads(value)


def attr_value(value):
    """An HDF5 attribute value as a plain Python value (str, int, float, list)."""
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value


def error_text(err):
    """An exception's type and message, printable whatever bytes a damaged file put into it."""
    text = str(err).encode("utf-8", "backslashreplace").decode("utf-8")
    return f"{type(err).__name__}: {text}"
