"""The neighbour lists hold exactly the pairs closer than (kappa + skin) h_ab, h_ab the mean of the
two smoothing lengths (METHOD 13), counted against all pairs by brute force: random points whose h
varies by 2x (the cell search trims its rows by the largest h per cell), periodic images included.
With the heavier particles 15 % of the points, the largest h is 1.7 (3D) to 3.9 (1D) times the mean,
and the search cells are finer than the largest reach over their usual count (neighbor_lists.c)."""
import numpy as np
import pytest

import pycsph as cs


def brute_force_pairs(x, h, reach):
    """Ordered pairs a != b (periodic unit box, minimum image) with |x_a - x_b| < reach (h_a + h_b) / 2."""
    total = 0
    for a in range(len(x)):
        d = x - x[a]
        d -= np.round(d)
        near = np.sum(d * d, axis=1) < (reach * 0.5 * (h + h[a])) ** 2
        total += int(np.count_nonzero(near)) - 1  # a itself
    return total


@pytest.mark.parametrize("dim,n", [(1, 300), (2, 900), (3, 3000)])
@pytest.mark.parametrize("skin", [0.1, 0.25])
@pytest.mark.parametrize("heavy", [0.5, 0.15])
def test_lists_hold_the_pairs_within_reach(dim, n, skin, heavy):
    rng = np.random.default_rng(7 + dim)
    x = rng.random((n, dim))
    m = (1.0 + 7.0 * (x[:, 0] < heavy)) / n  # 8x the mass on a slab: 2x h in 3D, 8x in 1D
    scene = cs.Scene(dim=dim, scheme=cs.Scheme(skin=skin, correction="none", reconstruction="none"))
    scene.add_particles(cs.IdealGas(gamma=1.4), x=x, m=m, rho=np.ones(n), p=np.ones(n))
    for k in range(dim):
        scene.set_boundary(axis=k, lo="periodic", hi="periodic", bounds=(0.0, 1.0))
    sim = cs.Simulation(scene, threads=1, progress=False, log=None)
    x_ref, h_ref = np.array(sim.x).T.reshape(-1, dim), np.array(sim.h)
    assert np.ptp(h_ref) > 0.2 * h_ref.max()
    assert sim.stats()["pairs"] == brute_force_pairs(x_ref, h_ref, 2.0 + skin)
