"""Memory: a simulation estimates what it needs before allocating and refuses, with a MemoryError
saying how much it needs and how much there is, a scene that does not fit (8e6 ... 1e9 particles
under a 3 GiB limit were killed by the OS); the estimate is checked against the resident size."""

import os
import subprocess
import sys
import textwrap

import pytest

pytestmark = [pytest.mark.skipif(not os.path.exists("/proc/self/statm"), reason="needs Linux /proc"),
              pytest.mark.skipif("libasan" in os.environ.get("LD_PRELOAD", ""),
                                 reason="AddressSanitizer reserves terabytes of address space and keeps freed "
                                        "memory resident")]


MEASURE = textwrap.dedent("""
    import gc, os, sys
    import pycsph as cs
    dim, cells = int(sys.argv[1]), int(sys.argv[2])
    def resident():
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    scene = cs.Scene(dim=dim)
    for k in range(dim):
        scene.set_boundary(k, "periodic", "periodic", bounds=(0.0, 1.0))
    scene.add_block(cs.IdealGas(), lo=(0.0,) * dim, hi=(1.0,) * dim, dx=1.0 / cells, rho=1.0, p=1.0)
    gc.collect()
    before = resident()
    sim = cs.Simulation(scene, threads=1, progress=False)
    sim.run(1e30, max_steps=2)
    print(sim.core.memory_estimate(sim.n), resident() - before)
""")


@pytest.mark.parametrize("dim, cells", [(1, 200000), (2, 450), (3, 60)])
def test_estimate_is_the_resident_size(dim, cells, tmp_path):
    """Uniform periodic boxes of ~2e5 particles, each in a fresh process (memory freed by earlier
    work would be reused unseen): the estimate (fields, lists, cells; the scene's joined arrays) is
    within 30 % of the growth of the resident size over creating the simulation and two steps
    (measured 0.85-1.15)."""
    out = subprocess.run([sys.executable, "-c", MEASURE, str(dim), str(cells)], capture_output=True, text=True,
                         timeout=120, cwd=tmp_path, env=dict(os.environ, OMP_NUM_THREADS="1"))
    assert out.returncode == 0, out.stderr
    estimate, grown = map(int, out.stdout.split())
    assert 0.7 < estimate / grown < 1.3, f"estimate {estimate / 2**20:.1f} MiB, resident {grown / 2**20:.1f} MiB"


def test_scene_larger_than_the_address_space_limit_is_refused(tmp_path):
    """Under an address-space limit 300 MB above the process's size, 2e6 particles in 3D (about
    2 GB) fail with the sizes in the message, before the library allocates them."""
    code = textwrap.dedent("""
        import os, resource
        import numpy as np
        import pycsph as cs
        n = 2_000_000
        x = np.random.default_rng(1).random((n, 3))
        scene = cs.Scene(dim=3)
        scene.add_particles(cs.IdealGas(), x=x, m=1.0 / n, rho=1.0, p=1.0)
        with open("/proc/self/statm") as f:
            size = int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
        resource.setrlimit(resource.RLIMIT_AS, (size + 300 * 2**20, resource.RLIM_INFINITY))
        try:
            cs.Simulation(scene, threads=1, progress=False)
        except MemoryError as err:
            print("MemoryError:", err)
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                         cwd=tmp_path, env=dict(os.environ, OMP_NUM_THREADS="1"))  # the installed pycsph
    assert out.returncode == 0, out.stderr
    assert "MemoryError: the simulation of 2000000 particles needs about" in out.stdout, out.stdout
    assert "GiB is free (address space left under the process limit)" in out.stdout, out.stdout


def test_block_whose_lattice_does_not_fit_is_refused_before_it_is_made(tmp_path):
    """add_block of 1000^3 cells (1e9 particles, 45 GiB of coordinates) was killed by the OS while
    numpy filled the lattice; a block is now kept as its description (nothing of it is made when
    it is added), and under a 300 MB address-space headroom the simulation of it is a
    MemoryError with the sizes before any particle is made."""
    code = textwrap.dedent("""
        import os, resource
        import pycsph as cs
        with open("/proc/self/statm") as f:
            size = int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
        resource.setrlimit(resource.RLIMIT_AS, (size + 300 * 2**20, resource.RLIM_INFINITY))
        scene = cs.Scene(dim=3)
        scene.add_block(cs.IdealGas(), lo=(0, 0, 0), hi=(1, 1, 1), dx=1e-3, rho=1.0, p=1.0)
        print("added", scene.n)
        try:
            cs.Simulation(scene, threads=1, progress=False)
        except MemoryError as err:
            print("MemoryError:", err)
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                         cwd=tmp_path, env=dict(os.environ, OMP_NUM_THREADS="1"))  # the installed pycsph
    assert out.returncode == 0, out.stderr
    assert "added 1000000000" in out.stdout, out.stdout
    assert "MemoryError: the simulation of 1000000000 particles needs about" in out.stdout, out.stdout
