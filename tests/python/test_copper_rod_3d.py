"""The copper rod of issue 16 in 3D, a quarter with two symmetry planes (cases/copper_rod_3d), 4 particles
per radius, with the solids' default limiters (superbee on the tangential components of yielded pairs).

Total energy is conserved to round-off, the body's mass is rho times the quarter cylinder's volume (to
the clipping's sampling error) and no particle leaves the body; the final length and foot radius are
the case README's values to 0.5 % (deterministic runs; the margin absorbs compiler and platform
differences), and the length is the r-z run's at the same resolution to 2.5 % (cases/copper_rod_rz:
18.930 mm at 4 per radius, the 3D quarter 2.0 % shorter). The foot is not: the quarter's lattice
corners reach 17 % further out than the r-z rings (README). The energy balance is the README's
-12.2 % to a point: minmod in the yielded pairs too (-20.8 %) fails it.
"""

import pathlib

import pytest

from pycsph import cases

pytestmark = pytest.mark.slow

ROD = cases.load("copper_rod_3d", pathlib.Path(__file__).resolve().parents[2] / "cases")


@pytest.fixture(scope="module")
def result():
    return ROD.run(4, "tkc-muscl", threads=1)


def test_energy_and_mass(result):
    m = result.metrics
    assert result.sim.core.pair_loop()["compiled"]
    assert abs(result.sim.drift()["energy"]) < 1e-12
    assert m["mass change"] == 0.0
    assert abs(m["mass error"]) < 1e-3
    assert m["loose"] == 0


def test_final_shape_at_the_measured_values(result):
    m = result.metrics
    assert m["length"] == pytest.approx(18.553e-3, rel=5e-3)
    assert m["foot radius"] == pytest.approx(6.762e-3, rel=5e-3)
    assert m["length"] == pytest.approx(18.930e-3, rel=2.5e-2)
    assert m["max eps_p"] > 0.4
    assert m["energy balance"] == pytest.approx(-0.1222, abs=0.01)
