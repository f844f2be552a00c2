"""Monaghan's artificial stress (Gray, Monaghan & Swift 2001; docs/theory/artificial-stress.md):
the particle tensor R_art is -eps times the tensile part of the in-plane stress -p I + S, it
exists only when switched on in a scene with strength, and the option is checked."""

import numpy as np
import pytest

import pycsph as cs

from test_strength_conservation import SCHEMES, SOLID, random_box

EPS = SCHEMES["csph-as"]["artificial_stress"]


def expected_R(p, S, dim):
    """-EPS sum_i max(sigma_i, 0) e_i e_i^T of the dim x dim block of -p I + S, as (6, n)."""
    idx = np.array([[0, 3, 4], [3, 1, 5], [4, 5, 2]])
    out = np.zeros((6, len(p)))
    for a in range(len(p)):
        sig = np.array([[S[idx[i, k], a] for k in range(dim)] for i in range(dim)]) - p[a] * np.eye(dim)
        lam, vec = np.linalg.eigh(sig)
        ten = (vec * np.maximum(lam, 0.0)) @ vec.T
        for i in range(dim):
            for k in range(i, dim):
                out[idx[i, k], a] = -EPS * ten[i, k]
    return out


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_R_is_the_tensile_part_of_the_stress(dim):
    sim = random_box(dim, "csph-as", seed=99 + dim)  # Euler: one right-hand side per step
    rng = np.random.default_rng(7)
    S = sim.field("S")
    S[:] = 1e9 * (rng.random(S.shape) - 0.5)
    S[:3] -= S[:3].mean(axis=0)  # deviatoric
    if dim < 3:
        S[[4, 5] if dim == 2 else [3, 4, 5]] = 0.0  # the components the dimension has
    p0, S0, id0 = sim.p.copy(), S.copy(), sim.id.copy()
    sim.run(1.0, max_steps=1)  # its right-hand side saw this p and S (in its own particle order)
    order = np.argsort(id0)
    R = sim.field("R_art")[:, np.argsort(sim.id)]
    want = expected_R(p0[order], S0[:, order], dim)
    assert np.any(want != 0.0) and np.any(want == 0.0)  # tension and compression both present
    scale = np.abs(want).max()
    assert np.allclose(R, want, rtol=0.0, atol=1e-12 * scale)


def test_R_exists_only_when_on_with_strength():
    def sim_of(material, eps, rho=SOLID.rho0):
        sc = cs.Scene(dim=2, scheme=cs.Scheme(artificial_stress=eps))
        sc.add_particles(material, x=[[0.0, 0.0], [1e-3, 0.0]], m=1e-3, rho=rho, e=1.0)
        return cs.Simulation(sc, threads=1)
    assert "R_art" in sim_of(SOLID, 0.5).field_names()
    assert "R_art" not in sim_of(SOLID, 0.0).field_names()
    assert "R_art" not in sim_of(cs.IdealGas(gamma=1.4), 0.5, rho=1.0).field_names()
