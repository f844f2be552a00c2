"""The equivalent plastic strain of the radial return (METHOD 1.4) under a known deformation.

A 1D bar compressed homogeneously, v = -a x: until the release waves from its free ends reach
the middle (t < L / (2 C_l)), the middle particles are in uniaxial strain eps_xx = ln(rho0 / rho)
(compressive), whose equivalent strain is (2/3) |eps_xx|. On the yield surface sigma_eq = 3 G
times the elastic part of it, and sigma_eq = Y0 + H eps_p, so

    eps_p = ((2/3) |eps_xx| - Y0 / (3 G)) / (1 + H / (3 G)).

With RK2 the plastic strain must count half of the predictor's return (it survives in Heun's
average of S) besides the corrector's: counting the corrector's return alone gives about half of
this eps_p (and half of its hardening), the error docs/theory/bending.md's rod balance measured.
"""

import numpy as np
import pytest

import pycsph as cs

G, Y0, H = 40e9, 0.2e9, 2e9
SOLID = cs.LinearElastic(rho0=8000.0, c0=4000.0, shear_modulus=G, yield_stress=Y0, hardening=H)
LENGTH, N, RATE = 1.0, 400, 200.0  # m, particles, 1/s: eps_xx 0.02 at t = 1e-4 s, before the ends arrive


SCHEMES = {"tkc-muscl-rk2": dict(correction="tkc", reconstruction="muscl", limiter="minmod"),
           "default": dict()}


@pytest.mark.parametrize("scheme", list(SCHEMES))
def test_plastic_strain_of_a_homogeneous_compression(scheme):
    dx = LENGTH / N
    scene = cs.Scene(dim=1, scheme=cs.Scheme(**SCHEMES[scheme]))
    scene.add_block(SOLID, lo=(-0.5 * LENGTH,), hi=(0.5 * LENGTH,), dx=dx, rho=SOLID.rho0, e=0.0, v=(0.0,))
    sim = cs.Simulation(scene, threads=1, progress=False)
    sim.v[0] = -RATE * sim.x[0]
    c_l = np.sqrt(SOLID.c0 ** 2 + 4.0 * G / (3.0 * SOLID.rho0))
    t_end = 0.25 * LENGTH / c_l  # the release waves have crossed half of each half
    sim.run(t_end)
    middle = np.abs(sim.x[0]) < 0.1 * LENGTH
    strain = np.log(sim.rho[middle] / SOLID.rho0)
    exact = (2.0 / 3.0 * strain - Y0 / (3.0 * G)) / (1.0 + H / (3.0 * G))
    eps_p = sim.field("eps_p")[middle]
    print(scheme, sim.step, strain.mean(), exact.mean(), eps_p.mean())
    assert exact.min() > 2.0 * Y0 / (3.0 * G)  # well into the plastic range
    # uniaxial strain keeps the deviator's direction, on which the radial return with linear
    # hardening is exact: eps_p follows the density's strain to round-off (measured 1e-13)
    np.testing.assert_allclose(eps_p, exact, rtol=1e-9)
