"""Tests of the free-free beam references, pycsph.analytic.beam."""

import math

import numpy as np
import pytest

from pycsph.analytic import beam

STEEL = (200.0e9, 0.3, 7850.0)  # E, nu, rho


def test_fe_converges_as_h4():
    # quadratic elements: eigenvalue error ~ h^4, so each halving divides the change by ~16;
    # measured successive relative changes 1.43e-4 and 9.2e-6 (ratio 15.6; 5.8e-7 more to
    # nx = 80), so nx = 40 (cases/beam_2d) is converged to ~6e-7 in omega
    w = [beam.fe_mode(0.1, 0.01, *STEEL, nx=nx).omega for nx in (10, 20, 40)]
    d1, d2 = abs(w[1] - w[0]) / w[2], abs(w[2] - w[1]) / w[2]
    assert d1 < 2e-4 and d2 < 1.5e-5
    assert d1 / d2 > 12.0  # h^4 would be 16; h^3, 8


def test_fe_quarter_and_full_models_agree():
    # the same mesh spacing on the whole beam (three rigid modes deflated) and on its quarter
    # (the mode's symmetry imposed): the same eigenvalue to the iteration's tolerance
    quarter = beam.fe_mode(0.1, 0.01, *STEEL, nx=10, ny=2)
    full = beam.fe_mode(0.1, 0.01, *STEEL, nx=20, ny=4, model="full")
    assert full.omega == pytest.approx(quarter.omega, rel=1e-9)
    # inside elements (the stresses of neighbouring elements differ on their common edge)
    points = np.array([[0.05, 0.0], [-0.0312, 0.0041], [0.0123, -0.0047], [0.0001, 0.0001]])
    assert np.allclose(full.displacement(points), quarter.displacement(points), atol=1e-8)
    assert np.allclose(full.stress(points), quarter.stress(points),
                       atol=1e-6 * np.abs(quarter.stress(points)).max())


def test_slender_beam_is_euler_bernoulli():
    # L/H = 50: shear and rotary inertia lower omega by ~ 0.2 %; FE and Timoshenko agree with
    # each other to 2e-5 and with Euler-Bernoulli to 0.3 %
    args = (0.5, 0.01, *STEEL)
    eb, ti, fe = beam.euler_bernoulli(*args), beam.timoshenko(*args), beam.fe_mode(*args, nx=50).omega
    assert fe == pytest.approx(ti, rel=1e-4)
    assert fe < eb and fe == pytest.approx(eb, rel=3e-3)


def test_timoshenko_beside_fe_at_ten():
    # L/H = 10, plane strain: FE 0.065350 E-scaled, Timoshenko (kappa 5/6) 0.08 % below it,
    # Euler-Bernoulli 3.6 % above
    args = (0.1, 0.01, *STEEL)
    fe, ti, eb = beam.fe_mode(*args, nx=40).omega, beam.timoshenko(*args), beam.euler_bernoulli(*args)
    assert ti == pytest.approx(fe, rel=2e-3)
    assert eb / fe - 1.0 == pytest.approx(0.036, abs=3e-3)


def test_mode_shape_and_moment_are_those_of_a_bending_mode():
    mode = beam.fe_mode(0.1, 0.01, *STEEL, nx=20)
    tip = mode.displacement([[0.05, 0.0], [-0.05, 0.0]])
    assert np.allclose(tip, [[0.0, 1.0], [0.0, 1.0]], atol=1e-12)
    # Euler-Bernoulli: phi = cosh bx + cos bx - s (sinh bx + sin bx) from an end, phi(0) = 2;
    # midspan deflection -0.608 of the tip's (FE: -0.617, shear deformation), midspan moment
    # E'I phi''/2 per unit tip deflection (FE 2.6 % lower, as Timoshenko's omega is lower)
    b = beam.BETA_L
    s = (math.cosh(b) - math.cos(b)) / (math.sinh(b) - math.sin(b))
    half = 0.5 * b
    mid = (math.cosh(half) + math.cos(half) - s * (math.sinh(half) + math.sin(half))) / 2.0
    curvature = (b / 0.1) ** 2 * (math.cosh(half) - math.cos(half)
                                  - s * (math.sinh(half) - math.sin(half))) / 2.0
    assert mode.displacement([[0.0, 0.0]])[0, 1] == pytest.approx(mid, abs=0.015)
    ei = beam.plane_strain_modulus(*STEEL[:2]) * 0.01 ** 3 / 12.0
    assert mode.moment(0.0) == pytest.approx(ei * curvature, rel=0.04)
    assert mode.moment(0.0) < ei * curvature
    # sigma_xx antisymmetric across the midspan section; the free ends carry no moment
    top, bottom = mode.stress([[0.0, 0.005], [0.0, -0.005]])[:, 0]
    assert top == pytest.approx(-bottom) and top < 0.0
    assert abs(mode.moment(0.05)) < 5e-3 * mode.moment(0.0)  # weakly imposed: 2.2e-3


def test_bad_input_is_named():
    with pytest.raises(ValueError, match="poisson"):
        beam.timoshenko(0.1, 0.01, 1.0, 0.5, 1.0)
    with pytest.raises(ValueError, match="thickness"):
        beam.fe_mode(0.1, -0.01, 1.0, 0.3, 1.0, nx=4)
    with pytest.raises(ValueError, match="outside"):
        beam.fe_mode(0.1, 0.01, 1.0, 0.3, 1.0, nx=4).displacement([[0.06, 0.0]])
    assert math.isfinite(beam.euler_bernoulli(0.1, 0.01, *STEEL))
