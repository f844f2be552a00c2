"""Checkpoint files under damage and accidents: byte flips, truncation, another build, a
killed writer, a full disk. Every failure is a CheckpointError (or an OSError of the
disk) naming the file; nothing escapes as an HDF5 internal error or crashes later."""

import collections
import json
import re

import numpy as np
import pytest

import pycsph as cs

pytest.importorskip("h5py")


def sod_tube(n=80):
    gas = cs.IdealGas(gamma=1.4)
    scene = cs.Scene(dim=1)
    scene.add_block(gas, lo=(-0.5,), hi=(0.0,), rho=1.0, p=1.0, dx=1 / n)
    scene.add_block(gas, lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, dx=1 / n)
    scene.set_boundary(0, "wall", "wall", bounds=(-0.5, 0.5))
    return scene


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory):
    sim = cs.Simulation(sod_tube(), threads=1, progress=False, metadata={"case": "flips"})
    sim.run(0.02)
    return sim.checkpoint(tmp_path_factory.mktemp("ckpt") / "c.h5")


def restored(sim):
    """Everything a restart restores: fields (memory order), clock, scheme,
    materials, metadata and the drift reference."""
    fields = {name: sim.field(name).copy() for name in sim.field_names()
              if sim.field_info(name)["access"] in ("input", "state")}
    return fields, sim.core.clock(), sim.scheme, sim.materials, sim.metadata, sim.drift()


def same(a, b):
    fa, fb = a[0], b[0]
    return (fa.keys() == fb.keys() and all(np.array_equal(fa[k], fb[k]) for k in fa)
            and a[1:] == b[1:])


def loaded(snap):
    return ({name: snap[name] for name in snap}, snap.units, snap.meta["clock"], snap.metadata)


def refused(path, problem="", load=True):
    """Restart refuses path with a CheckpointError naming it and problem (returned), and
    load with a ValueError naming it (a CheckpointError when the file's first bytes still
    say it is a checkpoint)."""
    with pytest.raises(cs.CheckpointError) as info:
        cs.Simulation.restart(path, progress=False)
    message = str(info.value)
    message.encode("utf-8")  # printable
    assert message.startswith(f"checkpoint {path}: ") and problem in message, message
    if load:
        with pytest.raises(ValueError, match=re.escape(str(path))):
            cs.load(path)
    return message


def test_every_bit_flip_is_refused_by_name_before_hdf5_opens_the_file(checkpoint, tmp_path,
                                                                       monkeypatch):
    """One bit flipped at 600 seeded random offsets (three seeds) and in every byte of the
    integrity block (the first 512 bytes): each is a CheckpointError naming the file from
    restart and from load, and h5py never opens the damaged file (a flip in HDF5's metadata
    could crash the process inside HDF5: seed 17's flip 176 did, before the block)."""
    import h5py

    from pycsph.io import integrity

    data = checkpoint.read_bytes()
    damaged = tmp_path / "damaged.h5"
    opened = []
    real_file = h5py.File
    monkeypatch.setattr(h5py, "File",
                        lambda name, *a, **k: opened.append(name) or real_file(name, *a, **k))
    flips = [(int(offset), int(bit)) for seed in (17, 1, 2)
             for rng in [np.random.default_rng(seed)]
             for offset, bit in zip(rng.integers(len(data), size=200), rng.integers(8, size=200))]
    rng = np.random.default_rng(3)
    flips += [(offset, int(rng.integers(8))) for offset in range(integrity.SIZE)]
    problems = collections.Counter()
    for offset, bit in flips:
        flipped = bytearray(data)
        flipped[offset] ^= 1 << bit
        damaged.write_bytes(flipped)
        message = refused(damaged)
        problems[next(kind for kind in ("SHA-256 differs", "integrity block (the first",
                                        "neither an HDF5", "when written", "")
                      if kind in message)] += 1
    assert opened == [], opened[:3]
    # the flips after the block fail the digest; those in it break its form (one in the
    # magic: not even a checkpoint's start), change its size or its digest
    assert problems["SHA-256 differs"] > 600 and problems["integrity block (the first"] > 300, problems
    assert problems[""] == 0, problems


def test_a_truncated_or_extended_checkpoint_is_refused_by_name(checkpoint, tmp_path):
    data = checkpoint.read_bytes()
    damaged = tmp_path / "damaged.h5"
    for size in (0, 10, 100, 511, 512, 513, len(data) // 2, len(data) - 1):
        damaged.write_bytes(data[:size])
        refused(damaged, "truncated", load=size > 0)
    damaged.write_bytes(data + b"\0")
    refused(damaged, f"{len(data) + 1} bytes, {len(data)} when written (its integrity block): "
                     "bytes were added")
    for content in (b"", b"x" + data):  # not known to be a checkpoint: load() says what it is not
        damaged.write_bytes(content)
        with pytest.raises(ValueError, match="is not a pycsph snapshot or checkpoint: it starts "
                                             "with neither the HDF5 signature nor"):
            cs.load(damaged)
    refused(damaged, "neither an HDF5 file nor a checkpoint with an integrity block", load=False)


def test_a_checkpoint_without_the_block_is_read_as_before(checkpoint, unsealed):
    """A checkpoint as written before the integrity block (the HDF5 signature at byte 0) is
    read by HDF5 as before: it restarts into the same state, and the digests inside it
    still catch a changed value."""
    import h5py

    old = unsealed(checkpoint)
    assert old.read_bytes()[:8] == b"\x89HDF\r\n\x1a\n"
    clean = restored(cs.Simulation.restart(checkpoint, progress=False))
    assert same(restored(cs.Simulation.restart(old, progress=False)), clean)
    snap, clean_load = loaded(cs.load(old)), loaded(cs.load(checkpoint))
    assert snap[1:] == clean_load[1:] and all(np.array_equal(snap[0][k], clean_load[0][k])
                                              for k in clean_load[0])
    with h5py.File(old, "r+") as f:
        f["fields/e"][3] += 1e-9
    refused(old, "field 'e' fails its SHA-256 checksum")


def test_a_checkpoint_from_before_the_background_pressure_restarts_the_same_state(checkpoint,
                                                                                 unsealed):
    """Its settings and scheme lack background_pressure (with its digest as written then):
    the setting takes its default 0 and the run continues as from the new file."""
    import h5py

    from pycsph.io import checkpoint as ckpt
    from pycsph.io._files import attr_value

    old = unsealed(checkpoint)
    with h5py.File(old, "r+") as f:
        for key in ("settings", "scheme"):
            stored = json.loads(f.attrs[key])
            assert stored.pop("background_pressure") == 0.0
            f.attrs[key] = json.dumps(stored, sort_keys=True)
        fields = f["fields"]
        f.attrs["digest"] = ckpt._digest({k: attr_value(v) for k, v in f.attrs.items()},
                                         {n: attr_value(fields[n].attrs["sha256"]) for n in fields},
                                         {n: attr_value(fields[n].attrs["units"]) for n in fields})
    runs = [cs.Simulation.restart(path, progress=False) for path in (old, checkpoint)]
    for sim in runs:
        sim.run(0.03)
    assert runs[0].scheme.background_pressure == 0.0 and same(restored(runs[0]), restored(runs[1]))


def test_a_checkpoint_of_another_build_restarts_with_a_warning(tmp_path, monkeypatch):
    import warnings

    sim = cs.Simulation(sod_tube(), threads=1, progress=False)
    sim.run(0.01)
    same_build = sim.checkpoint(tmp_path / "same.h5")
    with monkeypatch.context() as m:
        m.setattr(cs._core, "build_info", lambda: "version=0.0.9 optimization=0 flags=-O0")
        other_build = sim.checkpoint(tmp_path / "other.h5")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cs.Simulation.restart(same_build, progress=False)
    with pytest.warns(cs.CheckpointWarning, match=r"checkpoint .*other\.h5 was written by another "
                                                  r"build of csph \(version=0\.0\.9 .*not "
                                                  r"necessarily bit for bit") as record:
        again = cs.Simulation.restart(other_build, progress=False)
    assert record[0].filename == __file__  # reported at the caller's line
    assert again.step == sim.step


_KILLED_WRITER = """
import os, sys, time
import pycsph as cs
sys.path.insert(0, {test_dir!r})
from test_io_checkpoint_files import sod_tube

def stop_in_fsync(fd):  # the file is written, not yet renamed: tell the test, wait to be killed
    open({marker!r}, "w").close()
    time.sleep(60)

os.fsync = stop_in_fsync
sim = cs.Simulation(sod_tube(), threads=1, progress=False, output=cs.Checkpoints({directory!r}))
sim.run(0.01)
"""


def test_the_temporary_of_a_killed_writer_is_removed_by_the_next_run(tmp_path):
    """A writer process killed (SIGKILL) while writing a checkpoint leaves its temporary;
    the next run with checkpoints in that directory removes it and logs it, and a
    temporary of a process that still runs is left alone."""
    import os
    import pathlib
    import signal
    import subprocess
    import sys
    import time

    directory, marker = tmp_path / "ckpt", tmp_path / "in-fsync"
    code = _KILLED_WRITER.format(test_dir=str(pathlib.Path(__file__).parent), marker=str(marker),
                                 directory=str(directory))
    child = subprocess.Popen([sys.executable, "-c", code], cwd=tmp_path)  # the installed pycsph, not the checkout
    deadline = time.monotonic() + 60
    while not marker.exists() and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    assert marker.exists(), "the writer did not reach the fsync of its checkpoint"
    child.send_signal(signal.SIGKILL)
    child.wait()
    stale = list(directory.glob(".checkpoint_*.tmp"))
    assert len(stale) == 1 and stale[0].stat().st_size > 10_000
    # a temporary of this (running) process looks the same but is not stale
    mine = directory / stale[0].name.replace(f"-{child.pid}-", f"-{os.getpid()}-")
    mine.write_bytes(b"being written")
    events = []
    out = cs.Checkpoints(directory)
    sim = cs.Simulation(sod_tube(), threads=1, progress=False)
    out.bind(sim, events.append)
    assert not stale[0].exists() and mine.exists()
    assert events == [f"removed {stale[0]} (the temporary of a write that was killed)"]
    sim.run(0.005, output=out)
    assert sorted(p.name for p in directory.glob("*.h5*")) == [mine.name, out.files()[0][1].name]


def test_a_full_disk_is_an_oserror_naming_the_file_and_the_space_it_needs(tmp_path, monkeypatch):
    """Files are built in memory and written with plain file I/O, so a full disk is
    an OSError (ENOSPC) naming the file and its size, the previous file stays, no
    temporary is left, and h5py's objects are clean (a garbage collection after the
    error once crashed inside h5py)."""
    import collections
    import errno
    import gc
    import os

    from pycsph.io import _files

    sim = cs.Simulation(sod_tube(), threads=1, progress=False)
    path = sim.checkpoint(tmp_path / "c.h5")
    before = path.read_bytes()
    sim.run(0.01)
    usage = collections.namedtuple("usage", "total used free")
    with monkeypatch.context() as m:  # a disk with 1000 bytes free: refused before writing
        m.setattr(_files.shutil, "disk_usage", lambda p: usage(10**9, 10**9 - 1000, 1000))
        with pytest.raises(OSError, match=rf"no space left for {path}: it needs \d+(\.\d+)? KiB, "
                                          rf"the disk of {tmp_path} has 0.977 KiB free") as info:
            sim.checkpoint(path)
        assert info.value.errno == errno.ENOSPC
        with pytest.raises(OSError, match=r"no space left for .*snap\.h5"):
            cs.io.write_snapshot(sim, tmp_path / "snap.h5")

    def full(fd):  # the disk fills while the data are flushed
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    with monkeypatch.context() as m:
        m.setattr(_files.os, "fsync", full)
        with pytest.raises(OSError, match=rf"no space left for {path}: the disk filled while "
                                          "writing its"):
            sim.checkpoint(path)
    gc.collect()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.h5"] and path.read_bytes() == before
    assert cs.load(sim.checkpoint(path)).step == sim.step  # and the next write works
