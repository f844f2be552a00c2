"""read_checkpoint(path, rows=(a, b)): a rank's part of a checkpoint (docs/parallel.md), the
whole file validated piece by piece, the rows kept equal to those of the whole read."""

import numpy as np
import pytest

import pycsph as cs
from pycsph.io import checkpoint

h5py = pytest.importorskip("h5py")


@pytest.fixture(scope="module")
def path(tmp_path_factory):
    steel = cs.MieGruneisen(rho0=7800.0, c0=4570.0, s=1.49, gamma0=2.0, shear_modulus=80e9,
                            yield_stress=1e9)
    scene = cs.Scene(dim=2)
    scene.add_block(steel, lo=(0.0, 0.0), hi=(4e-3, 2e-3), rho=7800.0, p=0.0, dx=2e-4,
                    v=lambda x: np.stack([50.0 * np.sin(1e3 * x[:, 1]), 0.0 * x[:, 0]], axis=1))
    sim = cs.Simulation(scene, threads=1, progress=False)
    sim.run(1.0, max_steps=5)
    return sim.checkpoint(tmp_path_factory.mktemp("rows") / "c.h5")


def test_the_rows_are_those_of_the_whole_read(path, monkeypatch):
    monkeypatch.setattr(checkpoint, "_PIECE", 7)  # many pieces a field
    whole = checkpoint.read_checkpoint(path)
    n = int(whole["meta"]["n"])
    assert any(data.ndim > 1 for data in whole["fields"].values())
    for rows in [(0, 0), (0, n), (3, 58), (n - 1, n)]:
        part = checkpoint.read_checkpoint(path, rows=rows)
        assert part["meta"] == whole["meta"] and part["units"] == whole["units"]
        for name, data in whole["fields"].items():
            assert np.array_equal(part["fields"][name], data[..., rows[0]:rows[1]]), (name, rows)
        read = checkpoint.read_rows(path, list(whole["fields"]), rows)
        assert all(np.array_equal(read[name], part["fields"][name]) for name in read)


def test_a_changed_value_is_refused_when_reading_rows(path, monkeypatch, unsealed):
    """In a checkpoint without the integrity block (as written before it), so that the
    digest of the fields read in pieces is what refuses it."""
    monkeypatch.setattr(checkpoint, "_PIECE", 7)
    changed = unsealed(path)
    with h5py.File(changed, "r+") as f:
        f["fields/m"][-1] *= 1.0 + 2.0**-40  # the checksums of HDF5 recomputed: only the digest knows
    with pytest.raises(cs.io.CheckpointError, match="field 'm' fails its SHA-256 checksum"):
        checkpoint.read_checkpoint(changed, rows=(0, 0))
