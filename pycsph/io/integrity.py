"""The integrity block of a checkpoint: its SHA-256, checked before HDF5 parses the file.

HDF5 parses a file's metadata (object headers, B-trees, heaps, attribute messages) with
little defence: a damaged byte there can crash the process inside the HDF5 library, before
any checksum of the data is reached. A checkpoint therefore starts with an HDF5 user block
of :data:`SIZE` bytes (bytes HDF5 reserves to the application; its superblock follows) that
holds, in plain ASCII::

    csph-integrity 1 sha256 <64 hex digits>\\n
    {"format": "csph-checkpoint", "size": <bytes of the file>, "step": <int>, "t": <float>}\\n
    zero bytes up to SIZE

The SHA-256 is that of the JSON line (with its newline) followed by every byte of the file
after the block. :func:`verify` reads the file with plain Python I/O, recomputes it and
refuses a file whose block is malformed, whose size differs (truncated or extended) or
whose digest differs, before any HDF5 call: a change of any bit of a checkpoint is refused.

A file that starts with the HDF5 signature has no block: a checkpoint written before the
block existed. It is read as before (HDF5 parses it; the digests inside the file are
checked after) and :func:`verify` returns None for it.
"""

import hashlib
import json
import re

__all__ = ["SIZE", "HDF5_SIGNATURE", "Damaged", "block", "file_kind", "header", "verify"]

SIZE = 512
HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
_MAGIC = b"csph-integrity 1 sha256 "
_BLOCK = re.compile(re.escape(_MAGIC) + rb"(?P<digest>[0-9a-f]{64})\n(?P<header>\{[^\n]*\}\n)")
_PIECE = 2**20  # bytes hashed at once


class Damaged(ValueError):
    """The integrity block or the bytes it covers are damaged (the message says how)."""


def block(image, fmt, step, t):
    """The SIZE bytes of the integrity block of a file whose bytes after the block are image
    (an HDF5 file image created with ``userblock_size=SIZE``)."""
    if bytes(image[:len(HDF5_SIGNATURE)]) != HDF5_SIGNATURE:
        raise ValueError("the HDF5 file image does not start with the HDF5 signature (an image "
                         "that includes its user block?)")
    line = json.dumps({"format": fmt, "size": SIZE + len(image), "step": int(step), "t": float(t)},
                      sort_keys=True).encode() + b"\n"
    digest = hashlib.sha256(line)
    digest.update(image)
    out = _MAGIC + digest.hexdigest().encode() + b"\n" + line
    if len(out) > SIZE:
        raise ValueError(f"the integrity block needs {len(out)} bytes, more than its {SIZE}")
    return out.ljust(SIZE, b"\0")


def _parse(head):
    """(digest, header line, header dict) of the first SIZE bytes of a file, or Damaged."""
    if len(head) < len(_MAGIC) and _MAGIC.startswith(head):
        raise Damaged(f"truncated to {len(head)} bytes")
    if not head.startswith(_MAGIC):
        raise Damaged("neither an HDF5 file nor a checkpoint with an integrity block: its first "
                      "bytes are neither the HDF5 signature nor 'csph-integrity' (another file, or "
                      "damaged)")
    if len(head) < SIZE:
        raise Damaged(f"truncated: {len(head)} bytes, shorter than its integrity block")
    match = _BLOCK.match(head)
    if match is None or head[match.end():].strip(b"\0"):
        raise Damaged(f"its integrity block (the first {SIZE} bytes) is damaged")
    try:
        info = json.loads(match["header"])
        if not (isinstance(info.get("format"), str) and type(info.get("size")) is int
                and type(info.get("step")) is int and isinstance(info.get("t"), float)):
            raise ValueError
    except ValueError:
        raise Damaged(f"its integrity block (the first {SIZE} bytes) is damaged") from None
    return match["digest"].decode(), match["header"], info


def file_kind(path):
    """What a file's first bytes say it is: "sealed" (an integrity block, or the start of one
    in a truncated file), "hdf5" (the HDF5 signature: a file without a block) or "other".
    Raises OSError when it cannot be read."""
    with open(path, "rb") as f:
        head = f.read(len(_MAGIC))
    if head.startswith(HDF5_SIGNATURE):
        return "hdf5"
    return "sealed" if head and _MAGIC.startswith(head) else "other"  # a prefix: truncated


def header(path):
    """The header of a sealed file's integrity block (format, size, step, t), without checking
    the digest. Raises Damaged for a malformed block and OSError when the file cannot be read."""
    with open(path, "rb") as f:
        return _parse(f.read(SIZE))[2]


def verify(path):
    """Check a file against its integrity block with plain file I/O (no HDF5).

    Returns
    -------
    dict or None
        The block's header (format, size, step, t), or None for a file without a block
        (one that starts with the HDF5 signature).

    Raises
    ------
    Damaged
        The block is malformed, the file's size or its SHA-256 differs from the block's.
    OSError
        The file cannot be read (FileNotFoundError when it does not exist).
    """
    with open(path, "rb") as f:
        head = f.read(SIZE)
        if head.startswith(HDF5_SIGNATURE):
            return None
        stored, line, info = _parse(head)
        digest = hashlib.sha256(line)
        size = len(head)
        while piece := f.read(_PIECE):
            digest.update(piece)
            size += len(piece)
    if size < info["size"]:
        raise Damaged(f"truncated: {size} bytes of the {info['size']} written (its integrity block)")
    if size > info["size"]:
        raise Damaged(f"{size} bytes, {info['size']} when written (its integrity block): bytes "
                      "were added")
    if digest.hexdigest() != stored:
        raise Damaged("its SHA-256 differs from the one in its integrity block: the file was "
                      "changed or damaged after it was written")
    return info
