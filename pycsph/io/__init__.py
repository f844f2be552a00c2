"""Output, restart and reading back: snapshots, XDMF index, checkpoints, run log.

Writing (needs h5py)::

    import pycsph as cs

    out = [cs.Snapshots("run1", every=0.05),
           cs.Checkpoints("run1/checkpoints", every_steps=500, keep=2)]
    sim = cs.Simulation(scene, output=out)    # or sim.run(t_end, output=out)
    sim.run(0.2)                              # run1/snapshot_*.h5, run1/snapshot.xdmf, run1/run.log

Restarting::

    path = "run1/checkpoints/checkpoint_000000500.h5"
    sim = cs.Simulation.restart(path, output=cs.io.stored_outputs(path))
    sim.run(0.2)                              # bit for bit the uninterrupted run

Reading::

    snap = cs.load("run1/snapshot_000000100.h5")   # fields in global-id order
    run = cs.open_run("run1")                      # len(run), run[k], run.times

The XDMF index opens in ParaView or VisIt as a time-dependent point cloud
with every field. See ``docs/output.md``.
"""

from .checkpoint import (CheckpointError, CheckpointWarning, Checkpoints, read_checkpoint,
                         stored_outputs, write_checkpoint)
from .metadata import riemann_metadata, run_metadata
from .reader import Run, Snapshot, load, open_run
from .snapshots import DEFAULT_EVERY_STEPS, Snapshots, snapshot_fields, write_snapshot

__all__ = ["CheckpointError", "CheckpointWarning", "Checkpoints", "DEFAULT_EVERY_STEPS", "Run", "Snapshot", "Snapshots",
           "load", "open_run", "read_checkpoint", "riemann_metadata", "run_metadata",
           "snapshot_fields", "stored_outputs", "write_checkpoint", "write_snapshot"]
