"""Strength in the axisymmetric (r-z) geometry (METHOD 7.4, docs/theory/axisymmetric.md).

- Closed elastoplastic box: total axial momentum and total energy drift less than 1e-12 relative
  over 200 steps from a random state (METHOD 7.3), first-order CSPH and TKC-MUSCL, with plastic
  flow and a hoop deviator S_tt (the zz component of S).
- A uniform elastic solid at rest next to the axis, under a hydrostatic pressure and a uniform
  deviator with S_rr = S_tt (sigma_rr = sigma_tt, sigma_rz = 0: the cylindrical divergence is
  zero): its pair sums and the hoop force -sigma_tt k_a / rho cancel at every particle, so it
  stays at rest and its stress stays uniform over 1000 steps (the shear stiffness keeps the lattice
  from the round-off growth of a gas at rest). A hoop force with -p alone (the gas one) fails it.
- Uniform radial expansion u_r = a r of an elastic solid: the hoop strain rate U^r k_a is a (k_a r
  = 1 away from the axis), so dS_tt/dt = 2 G (a - 2a/3) there (METHOD 7.4); a Jaumann rate without
  the hoop rate gives -2 G a / 3.
"""

import numpy as np
import pytest

import pycsph as cs
from pycsph.analytic import lattice
from test_rz import N, rz_box

PLASTIC = cs.MieGruneisen(rho0=1.0, c0=1.0, s=1.5, gamma0=2.0, shear_modulus=0.5, yield_stress=0.05)
ELASTIC = cs.LinearElastic(rho0=1.0, c0=1.0, shear_modulus=0.3)


@pytest.mark.parametrize("scheme", ["csph", "tkc-muscl"])
def test_axial_momentum_and_energy_of_an_elastoplastic_box_are_conserved(scheme):
    sim = rz_box(scheme, PLASTIC, seed=5)
    assert sim.core.pair_loop()["compiled"]
    m = sim.m
    pz0, e0, scale = np.sum(m * sim.v[1]), np.sum(m * sim.field("E")), np.sum(m * np.abs(sim.v[1]))
    sim.run(1e9, max_steps=200)
    assert sim.step == 200
    pz, e = np.sum(sim.m * sim.v[1]), np.sum(sim.m * sim.field("E"))
    print(scheme, abs(pz - pz0) / scale, abs(e - e0) / abs(e0))
    assert abs(pz - pz0) < 1e-12 * scale
    assert abs(e - e0) < 1e-12 * abs(e0)
    assert sim.drift()["momentum"] < 1e-12
    assert sim.field("eps_p").max() > 0.0  # the radial return ran
    S = sim.field("S")
    assert np.abs(S[2]).max() > 1e-3  # a hoop deviator
    np.testing.assert_allclose(S[0] + S[1] + S[2], 0.0, atol=1e-14)  # S stays traceless with S_tt


@pytest.mark.parametrize("scheme", ["csph", "tkc-muscl"])
def test_uniformly_stressed_solid_at_rest_next_to_the_axis_stays_at_rest(scheme):
    steps = 1000
    sim = rz_box(scheme, ELASTIC, state="uniform", rho=1.2, e=0.0)  # p = rho0 c0^2 (rho/rho0 - 1) = 0.2
    s_rr = 0.05
    S = sim.field("S")
    S[:] = 0.0
    S[0] = S[2] = s_rr  # rr, tt
    S[1] = -2.0 * s_rr  # zz
    stress0 = S.copy()
    c = sim.field("cl").max()  # longitudinal sound speed
    sim.run(1e9, max_steps=steps)
    vmax = np.abs(sim.v).max() / c
    dS = np.abs(sim.field("S") - stress0).max() / s_rr
    print(scheme, steps, vmax, dS, np.abs(sim.rho - 1.2).max())
    assert vmax < 1e-12
    assert dS < 1e-12
    assert np.abs(sim.rho - 1.2).max() < 1e-12


def test_hoop_rate_of_a_uniform_radial_expansion():
    """u_r = a r: D_rr = D_tt = a, D_zz = 0, so dS_tt/dt = dS_rr/dt = 2 G a / 3 and dS_zz/dt =
    -4 G a / 3 away from the axis (METHOD 7.4); the hoop rate is U^r k_a."""
    sim = rz_box("tkc-muscl", ELASTIC, state="uniform", rho=1.0, e=0.0)
    a, G = 1e-3, 0.3
    sim.v[0] = a * sim.x[0]
    sim.v[1] = 0.0
    sim.run(1e9, max_steps=1)
    # full supports away from the axis (k_a r_a = 0.40, 0.90, 0.9996 on the first three columns) and
    # from the symmetry plane r = 1, whose images reverse u_r (this field is not symmetric about it)
    inner = (sim.x[0] > 3.0 / N) & (sim.x[0] < 0.6)
    hoop = sim.field("hoop_rate")
    np.testing.assert_allclose(hoop[inner], a, rtol=1e-4)
    rates = sim.field("dS")
    np.testing.assert_allclose(rates[2][inner], 2 * G * a / 3, rtol=1e-3)
    np.testing.assert_allclose(rates[1][inner], -4 * G * a / 3, rtol=1e-3)
    np.testing.assert_allclose(rates[0][inner], 2 * G * a / 3, rtol=1e-3)


def test_hoop_factor_of_the_columns_next_to_the_axis():
    """k_a r_a on the first three lattice columns (first-order CSPH, planar normals) is the lattice
    sum of pycsph.analytic.lattice.hoop_factor with the axis images at their owners' |r|: 0.398,
    0.898, 0.999 (docs/theory/axisymmetric.md, 'Mirror images at |r|')."""
    sim = rz_box("csph", ELASTIC, state="uniform", rho=1.0, e=0.0)
    a = 1e-3
    sim.v[0] = a * sim.x[0]
    sim.v[1] = 0.0
    sim.run(1e9, max_steps=1)
    factor = sim.field("hoop_rate") / a  # U^r k_a / a = k_a r_a
    for column in (1, 2, 3):
        here = np.abs(sim.x[0] - (column - 0.5) / N) < 0.1 / N
        assert here.sum() == N
        np.testing.assert_allclose(factor[here], sum(lattice.hoop_factor(column)), rtol=1e-12)
