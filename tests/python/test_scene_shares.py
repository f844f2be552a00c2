"""Scene.particles(start, stop): a range of ids made from the groups' descriptions (the share of
one rank of a split run, docs/parallel.md) equals those rows of the whole scene, value for value;
a block is kept as its description until then."""

import numpy as np
import pytest

import pycsph as cs


def scene_of_every_kind():
    """2D: a block with callables (p given), a clipped block (e given, so the others' p becomes
    e) and its complement with exact_mass, and particles given as arrays."""
    gas = cs.IdealGas(gamma=1.4)
    scene = cs.Scene(dim=2)
    scene.add_block(gas, lo=(0.0, 0.0), hi=(1.0, 0.5), dx=0.05, p=lambda x: 1.0 + x[:, 1],
                    rho=lambda x: 1.0 + 0.2 * np.sin(2 * np.pi * x[:, 0]), v=(0.1, -0.2))
    disc = lambda x: (x[:, 0] - 0.5) ** 2 + (x[:, 1] - 0.75) ** 2 < 0.2 ** 2  # noqa: E731
    scene.add_block(gas, lo=(0.0, 0.5), hi=(1.0, 1.0), dx=0.05, rho=2.0, e=2.0, shape=disc, exact_mass=True)
    scene.add_block(gas, lo=(0.0, 0.5), hi=(1.0, 1.0), dx=0.05, rho=0.5, p=1.0,
                    shape=lambda x: ~disc(x), exact_mass=True)
    x = np.random.default_rng(1).random((7, 2)) + (0.0, 1.0)
    scene.add_particles(gas, x, m=0.01, rho=1.0, p=1.0)
    return scene


def rz_scene():
    scene = cs.Scene(geometry="rz")
    scene.add_block(cs.IdealGas(), lo=(0.0, 0.0), hi=(0.3, 0.2), dx=0.02, rho=1.0, p=1.0)
    scene.add_block(cs.IdealGas(), lo=(0.0, 0.2), hi=(0.3, 0.4), dx=0.01, rho=2.0, e=1.0)
    return scene


def scene_of_whole_block_callables():
    """Callables that need the whole block: e normalised by a sum over it (the energy of a
    blast, 0 / 0 on the first particles alone: cases/sedov_2d), p of random numbers."""
    rng = np.random.default_rng(2)

    def blast(x):
        w = np.maximum(0.0, 0.1 - np.linalg.norm(x - 0.5, axis=1))
        return 1.0 + w / w.sum()

    scene = cs.Scene(dim=2)
    scene.add_block(cs.IdealGas(), lo=(0.0, 0.0), hi=(1.0, 1.0), dx=0.05, rho=1.0, e=blast)
    scene.add_block(cs.IdealGas(), lo=(1.0, 0.0), hi=(2.0, 1.0), dx=0.05, rho=1.0, e=2.0,
                    v=lambda x: rng.random(x.shape))
    return scene


@pytest.mark.parametrize("make", [scene_of_every_kind, rz_scene, scene_of_whole_block_callables],
                         ids=["2D", "r-z", "callables of the whole block"])
def test_every_range_is_those_rows_of_the_whole_scene(make):
    scene = make()
    whole = scene.particles()
    n = scene.n
    assert whole["x"].shape[0] == n
    cuts = [0, 1, 57, 200, 201, 230, n - 3, n]  # inside groups, at their edges, across them
    if make is scene_of_whole_block_callables:
        assert np.sum(whole["e"][:400] - 1.0) == pytest.approx(1.0, rel=1e-14)
    for a, b in zip(cuts[:-1], cuts[1:]):
        part = scene.particles(a, b)
        for name, value in whole.items():
            if isinstance(value, np.ndarray):
                assert np.array_equal(part[name], value[a:b]), (name, a, b)
            else:
                assert part[name] == value


def test_a_block_is_kept_as_its_description():
    calls = []
    scene = cs.Scene(dim=3)
    scene.add_block(cs.IdealGas(), lo=(0, 0, 0), hi=(1, 1, 1), dx=0.01, p=1.0,
                    rho=lambda x: calls.append(x.shape[0]) or np.ones(x.shape[0]))
    assert scene.n == 10**6 and calls == [8, 8 + 9]  # its callables tried on a few particles only
    part = scene.particles(500_000, 500_010)
    assert calls[-1] == 10 and part["x"].shape == (10, 3)
    assert np.allclose(part["x"][0], [0.505, 0.005, 0.005], rtol=1e-15, atol=0)


def test_a_range_outside_the_scene_is_refused():
    scene = rz_scene()
    with pytest.raises(ValueError, match="the scene has ids 0 .. "):
        scene.particles(0, scene.n + 1)
