"""The material library: every metal is a valid solid whose sound speed at the reference state is
its Hugoniot intercept c0 and whose Hugoniot elastic limit follows from K0 = rho0 c0^2 and G;
every liquid a fluid at rest at rho0 with its sound speed and viscosity, kinematic viscosities
as tabulated."""

import math

import pytest

from pycsph import material_library as lib


@pytest.mark.parametrize("make", [lib.copper_test_set, lib.copper_ofhc, lib.aluminium_6061, lib.steel_4340])
def test_metal_reference_state(make):
    m = make()
    # at rho0 and e = 0 the Mie-Grueneisen pressure is 0 and c_b = c0 (METHOD 11.3)
    assert m.pressure(m.rho0, 0.0) == pytest.approx(0.0, abs=1e-6)
    assert m.sound_speed(m.rho0, 0.0) == pytest.approx(m.c0, rel=1e-12)
    assert m.shear_modulus > 0 and math.isfinite(m.yield_stress)


def test_copper_hugoniot_elastic_limit():
    # sigma_HEL = Y0 (K0/(2G) + 2/3) = 199 MPa for the test set (METHOD 11.3)
    m = lib.copper_test_set()
    k0 = m.rho0 * m.c0 ** 2
    assert m.yield_stress * (k0 / (2 * m.shear_modulus) + 2 / 3) == pytest.approx(199e6, rel=5e-3)


@pytest.mark.parametrize("make, nu", [(lib.water, 1.0034e-6), (lib.glycerol, 1.120e-3), (lib.silicone_oil, 1.0e-3)])
def test_liquid_reference_state(make, nu):
    m = make()
    assert m.pressure(m.rho0, 0.0) == 0.0
    assert m.sound_speed(m.rho0, 0.0) == pytest.approx(m.c0, rel=1e-12)
    assert m.shear_modulus == 0.0
    assert m.viscosity / m.rho0 == pytest.approx(nu, rel=2e-3)  # water 1.0034 cSt, glycerol 1120 cSt
