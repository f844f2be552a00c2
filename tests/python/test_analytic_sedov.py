"""The Sedov-Taylor similarity solution (pycsph.analytic.sedov) against the radii of issue 15
and the strong-shock jump it starts from."""

import numpy as np
import pytest

from pycsph.analytic.sedov import Sedov


def test_radii_at_unit_energy_density_and_time():
    # issue 15: 1.0040 (2D) and 1.0328 (3D) for gamma 1.4; Kamm & Timmes (2007): alpha 0.9840, 0.8510
    assert Sedov(nu=2).shock_radius(1.0) == pytest.approx(1.0040, abs=5e-5)
    assert Sedov(nu=3).shock_radius(1.0) == pytest.approx(1.0328, abs=5e-5)
    assert Sedov(nu=2).alpha() == pytest.approx(0.9840, abs=5e-4)
    assert Sedov(nu=3).alpha() == pytest.approx(0.8510, abs=5e-4)


def test_profile_jumps_at_the_shock_and_holds_the_energy():
    s = Sedov(nu=2)
    radius = s.shock_radius(1.0)
    behind = s.sample([radius * (1.0 - 1e-9)], 1.0)
    speed = 0.5 * radius  # dR/dt = R / 2 in 2D at t = 1
    assert behind.rho[0] == pytest.approx(6.0, rel=1e-6)
    assert behind.u[0] == pytest.approx(2.0 / 2.4 * speed, rel=1e-6)
    assert behind.p[0] == pytest.approx(2.0 / 2.4 * speed ** 2, rel=1e-6)
    ahead = s.sample([radius * 1.01], 1.0)
    assert ahead.rho[0] == 1.0 and ahead.u[0] == 0.0 and ahead.p[0] == 0.0
    # the kinetic and internal energy of the sampled profile is E
    r = np.linspace(0.0, radius, 20001)
    q = s.sample(r, 1.0)
    density = (0.5 * q.rho * q.u ** 2 + q.p / 0.4) * 2.0 * np.pi * r
    assert np.sum(0.5 * (density[1:] + density[:-1]) * np.diff(r)) == pytest.approx(1.0, rel=2e-3)
    with pytest.raises(ValueError, match="nu"):
        Sedov(nu=4)
