"""A scene set up on every rank for its own share (docs/parallel.md), under ``mpirun -n N python
-m pytest tests/mpi`` (N = 1 .. 4): each rank makes only the particles of its contiguous range
of ids, from the blocks' descriptions, and the run is the one whose particles rank 0 made and
scattered (``scatter=True``), bit for bit, at the start and after some steps; the digests of the
initial state that a restart checks are those of the whole scene."""

import numpy as np
import pytest

MPI = pytest.importorskip("mpi4py.MPI")
import pycsph as cs  # noqa: E402
from pycsph import _core  # noqa: E402
from pycsph.cases import scheme  # noqa: E402
from pycsph.io.restart import initial_state_digests  # noqa: E402
from pycsph.parallel import gather_field  # noqa: E402
from ranks import checked_on_rank_0  # noqa: E402

COMM = MPI.COMM_WORLD
FIELDS = ("x", "v", "m", "rho", "e", "p", "E", "h", "mat")

try:
    _core.Context(COMM.py2f())
except NotImplementedError:
    pytest.skip("libcsph was built without MPI", allow_module_level=True)


def mixed_scene(n=40):
    """Gas in [0, 1) x (0, 0.6): a block with a density and a velocity given as functions of
    the position, a disc (clipped block, e given) in the lattice of its complement (clipped by
    the complement, p given, so p becomes e per share), and a jittered row of particles given as
    arrays; periodic in x, rigid walls in y, TKC-MUSCL."""
    dx = 1.0 / n
    gas = cs.IdealGas(gamma=1.4)
    scene = cs.Scene(dim=2, scheme=scheme("tkc-muscl"))
    scene.add_block(gas, lo=(0.0, 0.0), hi=(0.5, 0.5), dx=dx, p=1.0,
                    rho=lambda x: 1.0 + 0.2 * np.sin(2 * np.pi * x[:, 0]),
                    v=lambda x: np.stack([0.3 * np.sin(4 * np.pi * x[:, 1]), 0.0 * x[:, 1]], axis=1))
    disc = lambda x: (x[:, 0] - 0.75) ** 2 + (x[:, 1] - 0.25) ** 2 < 0.15 ** 2  # noqa: E731
    scene.add_block(gas, lo=(0.5, 0.0), hi=(1.0, 0.5), dx=dx, rho=2.0, e=2.0, shape=disc)
    scene.add_block(gas, lo=(0.5, 0.0), hi=(1.0, 0.5), dx=dx, rho=0.5, p=1.0,
                    shape=lambda x: ~disc(x))
    rng = np.random.default_rng(3)
    i, j = np.meshgrid(np.arange(n), np.arange(4), indexing="ij")
    x = np.stack([(i.ravel() + 0.5 + 0.2 * (rng.random(i.size) - 0.5)) * dx,
                  0.5 + (j.ravel() + 0.5) * dx], axis=1)
    scene.add_particles(gas, x, m=dx * dx, rho=1.0, p=1.0 + 0.1 * rng.random(i.size))
    scene.set_boundary(0, "periodic", "periodic", bounds=(0.0, 1.0))
    scene.set_boundary(1, "rigid", "rigid", bounds=(0.0, 0.5 + 4 * dx))
    return scene


def by_id(sim):
    return {name: gather_field(COMM, sim.field(name), sim.id) for name in FIELDS}


def test_each_rank_makes_only_its_share():
    scene = mixed_scene()
    made = []
    original = scene.particles
    scene.particles = lambda *args: made.append(args) or original(*args)
    cs.Simulation(scene, threads=1, progress=False, comm=COMM)
    n = scene.n
    assert made == [(n * COMM.rank // COMM.size, n * (COMM.rank + 1) // COMM.size)]


def test_a_run_set_up_per_rank_is_the_scattered_run_bit_for_bit():
    split = cs.Simulation(mixed_scene(), threads=1, progress=False, comm=COMM)
    scattered = cs.Simulation(mixed_scene(), threads=1, progress=False, comm=COMM, scatter=True)
    assert split._initial_state == scattered._initial_state

    def whole_scene():
        assert split._initial_state == initial_state_digests(mixed_scene().particles())

    checked_on_rank_0(COMM, whole_scene)
    for when in ("start", "after 20 steps"):
        got, want = by_id(split), by_id(scattered)

        def check():
            for name in FIELDS:
                assert np.array_equal(got[name], want[name]), f"{name} at the {when}"

        checked_on_rank_0(COMM, check)
        split.run(10.0, max_steps=20)
        scattered.run(10.0, max_steps=20)
    assert split.stats()["rebuilds"] == scattered.stats()["rebuilds"] > 1


def test_ranks_with_different_scenes_are_refused_on_every_rank():
    if COMM.size == 1:
        pytest.skip("needs several ranks")
    scene = mixed_scene(40 if COMM.rank == 0 else 20)
    with pytest.raises(ValueError, match="different particle counts"):
        cs.Simulation(scene, threads=1, progress=False, comm=COMM)


def refuse_the_end(x):
    """Raises for particle 97 (x = 0.975) only, which the probe of add_block does not try."""
    if np.any((x[:, 0] > 0.97) & (x[:, 0] < 0.98)):
        raise ValueError("no gas at x = 0.975")
    return np.ones(x.shape[0])


@pytest.mark.parametrize("rho, error, match", [
    (lambda x: np.where(x[:, 0] > 0.99, -1.0, 1.0), cs.InputError, "particle 99"),  # the library's check
    (refuse_the_end, ValueError, "no gas at"),  # the scene's callable, on the last rank alone
], ids=["negative density", "callable raises"])
def test_an_error_of_one_share_is_raised_on_every_rank(rho, error, match):
    """A particle of the last rank's share is bad: every rank raises the error."""
    if COMM.size == 1:
        pytest.skip("needs several ranks")
    scene = cs.Scene(dim=1)
    scene.add_block(cs.IdealGas(), lo=(0.0,), hi=(1.0,), dx=0.01, p=1.0, rho=rho)
    with pytest.raises(error, match=match):
        cs.Simulation(scene, threads=1, progress=False, comm=COMM)
