"""Spherical Sod in the axisymmetric (r, z) geometry (cases/sod_spherical_rz) against the 1D
spherical reference of pycsph.analytic.radial (its convergence: test_analytic_radial.py).

Bounds: the brief's 1 % on the shock radius at 50 and 100 particles per unit with TKC-MUSCL
(measured -0.13 % and -0.11 %), and L1(rho) at the measured values of the case's README with
10 % headroom (deterministic runs; the headroom absorbs compiler and platform differences).
"""

import pathlib

import pytest

from pycsph import cases

SPH = cases.load("sod_spherical_rz", pathlib.Path(__file__).resolve().parents[2] / "cases")
HEADROOM = 1.1
MEASURED_L1_RHO = {50: 3.699e-3, 100: 2.701e-3}


@pytest.fixture(scope="module")
def reference():
    return SPH.reference()


@pytest.mark.slow
@pytest.mark.parametrize("n", sorted(MEASURED_L1_RHO))
def test_shock_radius_within_one_percent(n, reference):
    r = SPH.run(n, "tkc-muscl", threads=1, ref=reference)
    assert r.sim.core.pair_loop()["compiled"]
    assert abs(r.metrics["error"]) < 0.01
    assert r.errors["L1(rho)"] < HEADROOM * MEASURED_L1_RHO[n]


def test_reference_shock_radius_is_converged(reference):
    coarse = SPH.reference(cells=SPH.REFERENCE_CELLS // 2)
    fine = SPH.shock_radius(reference.r, reference.rho, SPH.OUTSIDE[0])
    assert abs(SPH.shock_radius(coarse.r, coarse.rho, SPH.OUTSIDE[0]) / fine - 1.0) < 1e-3


def test_shock_scheme_with_conduction(reference):
    """tkc-muscl-shock (heat conduction with the ring weights): measured -0.007 % and L1(rho)
    4.688e-3 at n = 50."""
    r = SPH.run(50, "tkc-muscl-shock", threads=1, ref=reference)
    assert r.sim.core.pair_loop()["compiled"]
    assert abs(r.metrics["error"]) < 0.01
    assert r.errors["L1(rho)"] < HEADROOM * 4.688e-3
