"""The 2D Sedov blast (cases/sedov_2d) at n = 20, the coarse version of its README's verdict:
tkc-muscl-strong keeps the core behind the shock and the gas ahead undisturbed, the default
stops at the gas guard. Bounds: the measured values with 10 % headroom (deterministic runs)."""

import pathlib

import pytest

from pycsph import cases
from pycsph.errors import PhysicsError

SEDOV = cases.load("sedov_2d", pathlib.Path(__file__).resolve().parents[2] / "cases")
HEADROOM = 1.1


@pytest.mark.slow  # a minute under the sanitizers; the 3D octant below drives the same two-shock loops
def test_two_shock_scheme_keeps_the_core_behind_the_shock():
    # measured at n = 20: radius by the density peak -2.89 %, by the outer half height +2.07 %,
    # no particle beyond the shock, the gas ahead within 0.28 % (n = 40: -1.65 %, +0.23 %, 0, 0.13 %)
    r = SEDOV.run(20, "tkc-muscl-strong", threads=1)
    m = r.metrics
    assert r.t == SEDOV.T_END
    assert m["exact radius"] == pytest.approx(1.0040, abs=1e-4)
    assert abs(m["peak radius error"]) < HEADROOM * 0.0289
    assert abs(m["half-height radius error"]) < HEADROOM * 0.0207
    assert m["beyond the shock"] == 0
    assert m["ahead deviation"] < 0.01
    assert m["min e"] > 0.0


def test_the_default_stops_at_the_gas_guard():
    # the face pressure MUSCL borrows from the hot core drives a neighbour's e below 0 in the
    # RK2 predictor of the first step (docs/theory/strong-shocks.md, "The gas guard")
    with pytest.raises(PhysicsError, match=r"step 0, t = 0: particle \d+ \(material 0\) has internal energy"):
        SEDOV.run(20, "tkc-muscl", threads=1)


def test_three_d_octant_keeps_the_core_behind_the_shock():
    # the octant of the 3D blast (symmetry planes at 0) at n = 10 to t = 0.2 (exact radius
    # 0.5425): no particle beyond the shock, e > 0, the radius by the density peak within 5 %
    # (one spacing is 18 % of it). Its conduction in the gas at rest of the first step keeps the
    # core's neighbours' e positive (without it the octant at n = 30 stops at the gas guard in
    # step 0, docs/theory/strong-shocks.md)
    r = SEDOV.run(10, "tkc-muscl-strong", t_end=0.2, threads=1, dim=3)
    m = r.metrics
    assert r.t == pytest.approx(0.2)
    assert m["exact radius"] == pytest.approx(0.5425, abs=1e-4)
    assert abs(m["peak radius error"]) < 0.05
    assert m["beyond the shock"] == 0
    assert m["min e"] > 0.0
