"""The recorded reference runs (tests/checksums/) give the same bits as when they were recorded.

A change that alters no arithmetic must leave every field of every run bit for bit equal; one
that changes numbers on purpose re-records them (tests/checksums/record.py) in a commit of its
own that says what changed. A mismatch reports the largest difference in units in the last
place (ulp) of the field's largest value, after the first step and after the last, so a reordering of sums (a few ulp after
one step) is told apart from a change of the scheme. Bits are compared only in a build whose
arithmetic is the recording build's (the same optimisation level, sanitizers, dispatch and flags:
a debug or -march=native build contracts and vectorises differently).
"""

import hashlib
import json
import pathlib
import sys

import numpy as np
import pytest

from pycsph import _core

HERE = pathlib.Path(__file__).resolve().parents[1] / "checksums"
sys.path.insert(0, str(HERE))
import runs  # noqa: E402

REFERENCE = json.loads((HERE / "reference.json").read_text())



def arithmetic(info):
    """The parts of a build description that decide the bits of a run: the optimisation level,
    the sanitizers, the instruction-set dispatch and the floating-point flags (not the version, nor
    MPI: a run without a communicator takes the one-rank path of comm_mpi.c, docs/parallel.md)."""
    return [item for item in info.split() if not item.startswith(("version=", "mpi="))]


pytestmark = pytest.mark.skipif(
    arithmetic(_core.build_info()) != arithmetic(REFERENCE["build"]),
    reason="bits are compared only in a build like the recording one (optimisation, sanitizers, "
           f"dispatch, flags): recorded in {REFERENCE['build']!r}")


def ulps(a, b):
    """Largest difference between a and b in units of the last place of the field's largest
    magnitude (per component row): values that are round-off of a cancellation (a rate near
    zero in a region at rest) count at the scale of the field, not at their own."""
    scale = np.spacing(np.max(np.abs(b), axis=-1, keepdims=True))
    return float(np.max(np.abs(a - b) / np.where(scale > 0, scale, np.finfo(float).tiny)))


@pytest.mark.parametrize("name", sorted(runs.RUNS))
def test_run_equals_its_recorded_bits(name):
    recorded = REFERENCE["runs"][name]
    result = runs.run(name)
    fresh = {f"{when}/{field}": data for when, fields in result.items() for field, data in fields.items()}
    assert sorted(fresh) == sorted(recorded), "the run records other fields than the reference"
    changed = [key for key, data in fresh.items()
               if hashlib.sha256(np.ascontiguousarray(data, dtype="<f8").tobytes()).hexdigest() != recorded[key]]
    if changed:
        arrays = np.load(HERE / "reference.npz")
        worst = {key: ulps(fresh[key], arrays[f"{name}/{key}"]) for key in changed}
        report = ", ".join(f"{key} {d:.3g} ulp" for key, d in sorted(worst.items(), key=lambda kv: -kv[1]))
        pytest.fail(f"{name}: {len(changed)} of {len(fresh)} fields differ from the recorded bits: {report}")
