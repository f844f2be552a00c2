"""Lame's thick-walled cylinder in r-z (cases/lame_rz): strength with the hoop stress (METHOD 7.4)
against the exact plane-strain shrink fit.

Bounds, TKC-MUSCL, n = 20 spacings across the wall, t = 20 (the case's README): the radial stress
within the issue's 2 % of the contact pressure P at every wall particle at least 2 h from both
surfaces (measured 0.9 %); the hoop stress there and the contact pressure at the measured values
of the default's filtered traction jump with 10 % headroom (measured 2.85 % and -1.80 %; 2.2 % and
-1.3 % at n = 40, 1.9 % and -1.0 % at n = 80: `python run.py --n 80` in the case, too long for
this suite; before the filtered jump 6.7 % and -8.6 %).
"""

import pathlib

import pytest

from pycsph import cases

LAME = cases.load("lame_rz", pathlib.Path(__file__).resolve().parents[2] / "cases")
HEADROOM = 1.1


@pytest.fixture(scope="module")
def result():
    return LAME.run(20, "tkc-muscl", threads=1)


@pytest.mark.slow  # the r-z strength run: 2 s in the release build, over two minutes under the sanitizers
def test_radial_stress_within_two_percent(result):
    assert result.sim.core.pair_loop()["compiled"]
    assert result.errors["sigma_rr interior, exact P"] < 0.02


@pytest.mark.slow
def test_hoop_stress_and_contact_pressure_at_the_measured_accuracy(result):
    assert result.errors["sigma_tt interior, exact P"] < HEADROOM * 0.0285
    assert abs(result.metrics["P error"]) < HEADROOM * 0.0180
    assert result.metrics["P error"] < 0.0  # the plug's pressure is released, not gained


def test_exact_fit_is_consistent():
    """The exact solution of the case: the plug's final radial stress is the tube's at r = a and
    its axial stress the tube's lambda 2 C1 (no in-plane stress jump at r = a)."""
    p, z0 = LAME.fit()
    srr_a, stt_a = LAME.lame(LAME.A_IN, p)
    assert srr_a == pytest.approx(-p, rel=1e-14)
    assert stt_a > 0.0 and p < LAME.Q
    c1 = p / (2 * (LAME.LAM + LAME.G) * (LAME.B_OUT**2 / LAME.A_IN**2 - 1))
    alpha = (LAME.Q - p) / (2 * (LAME.LAM + LAME.G))
    assert z0 + 2 * LAME.LAM * alpha == pytest.approx(2 * LAME.LAM * c1, rel=1e-12)
