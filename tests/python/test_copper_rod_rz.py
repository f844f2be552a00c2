"""The copper rod of issue 16 on a rigid wall in r-z (cases/copper_rod_rz), 6 particles per radius.

Total energy is conserved to round-off (the rigid wall's images do no net work: their tensile
contacts are cut and the others are frictionless mirrors), the rod plastifies and shortens, and
its final length and foot radius stay at the case README's values to 0.5 % (deterministic runs;
the margin absorbs compiler and platform differences, far below the 2 % change between
resolutions the README reports).
"""

import pathlib

import pytest

from pycsph import cases

ROD = cases.load("copper_rod_rz", pathlib.Path(__file__).resolve().parents[2] / "cases")


@pytest.fixture(scope="module")
def result():
    return ROD.run(6, "tkc-muscl", threads=1)


def test_energy_is_conserved_and_the_loop_is_compiled(result):
    assert result.sim.core.pair_loop()["compiled"]
    assert abs(result.sim.drift()["energy"]) < 1e-12


def test_final_shape_at_the_measured_values(result):
    m = result.metrics
    assert m["length"] == pytest.approx(18.663e-3, rel=5e-3)
    assert m["foot radius"] == pytest.approx(6.124e-3, rel=5e-3)
    assert m["max eps_p"] > 0.5
    lengths = [length for _, length, _ in result.history]
    assert lengths[0] < ROD.LENGTH and min(lengths) < 0.75 * ROD.LENGTH


def test_no_particle_leaves_and_the_energy_balance_is_the_measured_one(result):
    """Every particle keeps a neighbour within two spacings; kinetic + elastic + plastic work is
    the README's 12.1 % short of the impact's kinetic energy at 6 per radius (the scheme's own
    dissipation, falling with the resolution; issue 16's target is 2 %), to half a point: minmod
    in the yielded pairs too (16.7 %, plastic_limiter "same", docs/theory/bending.md, "The limiter
    of yielded pairs") fails it, and so does superbee in all their components (+1.2 %: energy
    made)."""
    m = result.metrics
    assert m["loose"] == 0
    assert m["energy balance"] == pytest.approx(-0.1213, abs=0.005)


@pytest.fixture(scope="module")
def anvil():
    return ROD.run(6, "tkc-muscl", threads=1, wall="anvil")


def test_an_anvil_of_prescribed_particles_gives_the_wall_impact(result, anvil):
    """Issue 16's target: the anvil (a prescribed fluid: frictionless, the term FREESLIP; its lattice
    at half the rod's spacing) gives the rigid wall's final length and foot radius within 1 % at 6
    per radius (measured +0.40 %, +0.75 %, cases/copper_rod_rz/README.md, 'On an anvil'); without
    the frictionless rule the foot was 12.3 % short (the anvil at the rod's spacing; -15.4 % at half
    of it, an anvil of a solid of 1e-6 times copper's shear modulus). The anvil's work closes the
    energy balance to round-off, and the loop is compiled."""
    a, w = anvil.metrics, result.metrics
    assert anvil.sim.core.pair_loop() == {"terms": "muscl tkc strength contact plastic freeslip", "compiled": True}
    assert a["length"] == pytest.approx(w["length"], rel=0.01)
    assert a["foot radius"] == pytest.approx(w["foot radius"], rel=0.01)
    assert a["loose"] == 0
    assert abs(anvil.sim.drift()["energy"]) < 1e-12


def test_the_anvil_is_checked():
    with pytest.raises(ValueError, match="wall must be"):
        ROD.scene(6, "tkc-muscl", wall="floor")
