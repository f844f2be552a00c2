"""Creating and destroying many simulations does not leak library memory; valid edge-case
inputs are accepted."""

import gc
import os

import numpy as np
import pytest

import pycsph as cs

import stresslib as sl


def resident_kib():
    """Resident set size of this process (Linux /proc), KiB."""
    with open(f"/proc/{os.getpid()}/statm") as f:
        pages = int(f.read().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") // 1024


@pytest.mark.skipif(not os.path.exists("/proc/self/statm"), reason="needs Linux /proc")
@pytest.mark.skipif("libasan" in os.environ.get("LD_PRELOAD", ""),
                    reason="AddressSanitizer keeps freed memory in quarantine, so the resident size grows")
def test_no_growth_over_many_simulations():
    def one():
        sim = sl.start(scene)
        sim.run(1e30, max_steps=2)

    scene = sl.random_state_box(2, 24, 0.4, 1, cs.Scheme(reconstruction="muscl", correction="tkc"))
    for _ in range(10):  # warm up the allocator and numpy
        one()
    gc.collect()
    before = resident_kib()
    for _ in range(150):
        one()
    gc.collect()
    growth = resident_kib() - before
    # one simulation holds ~0.7 MB (576 particles, ~40 field rows, neighbour lists): leaking a
    # tenth of it per run would add 10 MB over 150 runs; allocator noise stays below 4 MB
    assert growth < 4096, f"resident memory grew by {growth} KiB over 150 simulations"


@pytest.mark.parametrize("dim", [1, 2])
def test_particle_on_lower_edge_of_periodic_box(dim):
    scene = cs.Scene(dim=dim)
    n = 16  # the box must be longer than twice the list reach (2 + skin) h_max
    axes = [np.arange(n) / n] * dim  # the first particle sits exactly at the origin
    x = np.stack([g.ravel() for g in np.meshgrid(*axes, indexing="ij")], axis=1)
    for k in range(dim):
        scene.set_boundary(k, "periodic", "periodic", bounds=(0.0, 1.0))
    scene.add_particles(cs.IdealGas(), x=x, m=1.0 / n**dim, rho=1.0, p=1.0)
    sim = sl.start(scene)
    sim.run(0.1)
    sl.assert_finite(sim)


def test_particle_on_lower_edge_of_shifted_periodic_box():
    """The same edge case in a box [0.5, 1.5): accepted (the bug above needs x = 0 exactly)."""
    scene = cs.Scene(dim=1)
    scene.set_boundary(0, "periodic", "periodic", bounds=(0.5, 1.5))
    scene.add_particles(cs.IdealGas(), x=0.5 + np.arange(16) / 16, m=1.0 / 16, rho=1.0, p=1.0)
    sim = sl.start(scene)
    sim.run(0.1)
    sl.assert_finite(sim)
