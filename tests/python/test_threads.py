"""Results do not depend on the thread count: every particle's sums have a fixed order, the
time-step minima are merged by value and then by index, the diagnostics are summed over fixed
blocks, and the rebuilds (sort, lists) give the same order on any team. A run on one thread and
the same run on two must agree bit for bit, fields and diagnostics."""

import numpy as np
import pytest

import pycsph as cs
from pycsph import _core, cases

SIDE = 72  # 5184 particles: above the 4096 items below which a loop runs on one thread


def shear_box(scheme, strength, threads, walls=False):
    """A 2D box (periodic, or with walls in y), jittered, with a shear flow and a pressure bump, fast enough that the
    neighbour lists are rebuilt (and the particles re-sorted) during the run."""
    rng = np.random.default_rng(2024)
    cells = np.stack(np.meshgrid(np.arange(SIDE), np.arange(SIDE), indexing="ij"), axis=-1).reshape(-1, 2)
    x = (cells + 0.5 + 0.3 * (rng.random(cells.shape) - 0.5)) / SIDE
    r2 = np.sum((x - 0.5) ** 2, axis=1)
    v = np.stack([np.sin(2 * np.pi * x[:, 1]), 0.2 * np.cos(2 * np.pi * x[:, 0])], axis=1)
    if strength:
        mat = cs.LinearElastic(rho0=1.0, c0=4.0, shear_modulus=2.0, name="solid")
        state = dict(rho=1.0 + 0.01 * np.exp(-50 * r2), e=np.zeros(len(x)))
    else:
        mat = cs.IdealGas()
        state = dict(rho=np.ones(len(x)), p=1.0 + 2.0 * np.exp(-50 * r2))
    scene = cs.Scene(dim=2, scheme=cases.scheme(scheme))
    scene.add_particles(mat, x=x, m=np.full(len(x), SIDE ** -2.0), v=v, **state)
    scene.set_boundary(0, "periodic", "periodic", bounds=(0.0, 1.0))
    kind = "wall" if walls else "periodic"
    scene.set_boundary(1, kind, kind, bounds=(0.0, 1.0))
    return cs.Simulation(scene, threads=threads, progress=False)


@pytest.mark.parametrize("clone", _core.isa_clones())  # each instruction-set clone (test_isa.py)
@pytest.mark.parametrize("scheme,strength,walls", [("csph", False, False), ("tkc-muscl", False, False),
                                                   ("tkc-muscl", True, False), ("tkc-muscl", False, True)])
def test_one_and_two_threads_agree_bitwise(scheme, strength, walls, clone):
    runs = [shear_box(scheme, strength, t, walls) for t in (1, 2)]
    for sim in runs:
        sim.core.context.isa = clone
    ends = [sim.run(1e30, max_steps=40) for sim in runs]
    assert ends[0]["rebuilds"] >= 2  # the run re-sorted the particles at least once
    assert ends[0] == ends[1]
    for name in ("id", "x", "v", "rho", "e", "p", "h"):
        a, b = (np.asarray(getattr(sim, name)) for sim in runs)
        assert np.array_equal(a, b), name
