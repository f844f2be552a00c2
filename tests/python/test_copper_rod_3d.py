"""The copper rod of issue 16 in 3D, a quarter with two symmetry planes (cases/copper_rod_3d), 4 particles
per radius on rings.

Total energy is conserved to round-off, the body's mass is rho times the quarter cylinder's volume (to
round-off: the rings' masses are the annulus sectors') and no particle leaves the body; the final length
and foot radius are the case README's values to 0.5 % (deterministic runs; the margin absorbs compiler
and platform differences), and the length is the r-z run's at the same resolution to 2.5 %
(cases/copper_rod_rz: 18.930 mm at 4 per radius, the 3D quarter 2.0 % shorter). The foot is the r-z
run's (5.768 mm) to 13 %: on rings it is 9.7 % wider at 4 per radius (4.6 % at 10); cut from a cubic
lattice, whose staircase corners at the rod's surface flow out as fingers at the foot's rim (at 10 per
radius they are where the run stops at the solid energy guard, docs/theory/bending.md, "The 3D rod at
10 per radius"), it is 17.2 % wider. The solids' default limiters (superbee on the tangential
components of yielded pairs) give the balance -12.2 %; minmod there too gives -21.0 %.
"""

import pathlib

import numpy as np
import pytest

import pycsph as cs
from pycsph import cases

pytestmark = pytest.mark.slow

ROD = cases.load("copper_rod_3d", pathlib.Path(__file__).resolve().parents[2] / "cases")


def test_rings_fill_the_quarter_cylinder():
    x, m = ROD.rings(6)
    r = np.hypot(x[:, 0], x[:, 1])
    assert np.all((x[:, 0] > 0.0) & (x[:, 1] > 0.0) & (r < ROD.RADIUS))
    assert np.all((x[:, 2] > 0.0) & (x[:, 2] < ROD.LENGTH))
    assert m.sum() == pytest.approx(ROD.RHO * np.pi * ROD.RADIUS ** 2 * ROD.LENGTH / 4.0, rel=1e-13)
    # the outermost ring lies half a spacing inside the surface at every azimuth: no lattice corners
    outer = r > ROD.RADIUS * (1.0 - 1.0 / 6.0)
    assert np.allclose(r[outer], ROD.RADIUS * (1.0 - 0.5 / 6.0), rtol=1e-12)


def test_the_quarter_has_one_image_per_mirror_at_the_corners():
    # The ghosts of the planes x = 0, y = 0 and the wall z = 0 are composed per axis (ghosts of ghosts
    # at the corners): each particle within the lists' reach of a set of the three gets exactly one
    # image for each nonempty subset of them, none twice (the axis column of the rings lies within
    # reach of both planes; docs/theory/bending.md, "The 3D rod at 16 per radius"). The reach is
    # boundaries.c's: (kappa + skin) (h_a + h_max) / 2, kappa = 2.
    sim = cs.Simulation(ROD.scene(6, "tkc-muscl"), threads=1, progress=False)
    x, h = sim.x, sim.field("h")
    skin = sim.core.config()["skin"]
    near = x < (2.0 + skin) * 0.5 * (h + h.max())
    expected = sum(int(np.all(near[[k for k in range(3) if mask >> k & 1]], axis=0).sum()) for mask in range(1, 8))
    assert near[0].sum() > 0 and np.all(near[:2], axis=0).sum() > 0 and np.all(near, axis=0).sum() > 0
    assert sim.stats()["ghosts"] == expected


@pytest.fixture(scope="module")
def result():
    return ROD.run(4, "tkc-muscl", threads=1)


def test_energy_and_mass(result):
    m = result.metrics
    assert result.sim.core.pair_loop()["compiled"]
    assert abs(result.sim.drift()["energy"]) < 1e-12
    assert m["mass change"] == 0.0
    assert abs(m["mass error"]) < 1e-12
    assert m["loose"] == 0


def test_final_shape_at_the_measured_values(result):
    m = result.metrics
    assert m["length"] == pytest.approx(18.549e-3, rel=5e-3)
    assert m["foot radius"] == pytest.approx(6.325e-3, rel=5e-3)
    assert m["length"] == pytest.approx(18.930e-3, rel=2.5e-2)
    assert m["foot radius"] == pytest.approx(5.768e-3, rel=0.13)
    assert m["max eps_p"] > 0.4
    assert m["energy balance"] == pytest.approx(-0.1223, abs=0.01)


def test_the_foot_by_azimuth_covers_the_quarter(result):
    # every 22.5-degree sector has particles at the wall (the outer ring's 5 particles at 4 per radius),
    # the widest sector's foot is the foot, and on rings the sectors differ by little (by 7.5-degree
    # sector 0.9 % at 16 per radius at 50 us, README)
    feet = ROD.foot_by_azimuth(result.sim, 4, sectors=4)
    assert np.all(np.isfinite(feet))
    assert feet.max() == pytest.approx(result.metrics["foot radius"], rel=1e-12)
    assert feet.min() > 0.9 * feet.max()
