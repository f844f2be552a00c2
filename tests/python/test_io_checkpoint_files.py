"""Checkpoint files under damage and accidents: byte flips, another build, a killed
writer, a full disk. Every failure is a CheckpointError (or an OSError of the
disk) naming the file; nothing escapes as an HDF5 internal error or crashes later."""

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


@pytest.mark.slow
def test_random_byte_flips_are_refused_by_name_or_change_nothing(checkpoint, tmp_path):
    """One bit flipped at each of 200 seeded random offsets. HDF5 leaves unused
    space in the file (free space of the chunk indices, padding), so a flip may
    not be seen at all: then a restart must give exactly the undamaged state, and
    load() the undamaged fields and units (every attribute and unit is in the
    digest and every field has its SHA-256, so a flip that reaches anything they
    use is caught). Every other flip must be a CheckpointError naming the file
    (load: a ValueError naming it when the file type itself is unreadable)."""
    clean = restored(cs.Simulation.restart(checkpoint, progress=False))
    clean_load = loaded(cs.load(checkpoint))
    data = checkpoint.read_bytes()
    rng = np.random.default_rng(17)
    damaged = tmp_path / "damaged.h5"
    outcomes = {"refused": 0, "unchanged": 0}
    for offset, bit in zip(rng.integers(len(data), size=200), rng.integers(8, size=200)):
        flipped = bytearray(data)
        flipped[offset] ^= 1 << int(bit)
        damaged.write_bytes(flipped)
        where = f"flip at byte {offset} bit {bit}"
        try:
            sim = cs.Simulation.restart(damaged, progress=False)
        except cs.CheckpointError as err:
            assert str(damaged) in str(err), (where, str(err))
            str(err).encode("utf-8")  # printable
            outcomes["refused"] += 1
            with pytest.raises(ValueError, match=re.escape(str(damaged))):
                cs.load(damaged)
        else:
            assert same(restored(sim), clean), f"{where} restarted a changed state"
            snap = loaded(cs.load(damaged))
            assert snap[0].keys() == clean_load[0].keys() and snap[1:] == clean_load[1:], where
            assert all(np.array_equal(snap[0][k], clean_load[0][k]) for k in snap[0]), where
            outcomes["unchanged"] += 1
    # both kinds occur, so the test exercises both branches
    assert outcomes["refused"] > 40 and outcomes["unchanged"] > 40, outcomes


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
