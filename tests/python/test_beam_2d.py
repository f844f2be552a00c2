"""cases/beam_2d: the free-free elastic beam in its first bending mode (issue 16), with the
default scheme for solids (tkc-muscl, minmod), CI-sized: 6 particles through the thickness,
one reference period.

The loss and the period have upper bounds derived from the issue's targets and the measured
convergence (docs/theory/bending.md), so a change that damps or softens the beam fails here; the
first peaks are the measured values with room for compiler and platform differences. The issue's
targets hold at 10 and 16 particles for the loss and at 16 for the period, not at 6: there they
are a strict expected failure.
"""

import math
import pathlib

import numpy as np
import pytest

from pycsph import cases

ROOT = pathlib.Path(__file__).resolve().parents[2] / "cases"
BEAM = cases.load("beam_2d", ROOT)


@pytest.fixture(scope="module")
def coarse():
    return BEAM.run(6, threads=1, periods=1.0)


def test_the_start_is_the_reference_mode(coarse):
    # the initial velocity is omega A phi with no net momentum: kinetic energy equals the
    # modal energy, and the modal coordinate starts at 0 with slope omega A
    h = coarse.history
    assert h[0, 1] == 0.0 and h[0, 2] == pytest.approx(1.0)
    assert abs(coarse.sim.drift()["energy"]) < 1e-12
    assert np.abs(coarse.sim.stats()["momentum"]).max() < 1e-12 * coarse.sim.m.sum()


def test_the_beam_keeps_its_energy_and_stiffness(coarse):
    # measured (docs/theory/bending.md, "The default"), one period: energy lost per period 3.1 %
    # (4.9 % over three), period +13.6 % (+13.1 % over three), first peak of the tip 1.13 A with a
    # midspan moment 1.01 of the reference's at A; before the filtered shear dissipation the loss
    # was 12.5 % per period, before the filtered traction jump 84 %.
    # The loss bound: the issue's 2 % per period at n = 10, carried to n = 6 at second order
    # (2 % (10/6)^2 = 5.6 %); the scheme converges faster (4.9 % at 6, 0.94 % at 10).
    # The period bound: the period error is the lattice's, 4.6 / n^2 at n = 6, 10 and 16 (13.1,
    # 4.6, 1.8 %), and one period reads it 0.5 points high; 15 % leaves 1.4 points, a beam about
    # 2.5 % softer in bending.
    m = coarse.metrics
    assert m["loss per period"] < 0.056
    assert 0.0 < m["period error"] < 0.15
    assert np.max(coarse.history[:, 2]) < 1.06  # the first half period's overshoot, 1.052
    assert m["amplitude peak"] == pytest.approx(1.13, abs=0.03)
    assert m["moment peak"] == pytest.approx(1.01, abs=0.03)


def test_the_period_is_read_from_zero_crossings():
    t = np.linspace(0.0, 3.0, 121)
    q = np.sin(2.0 * math.pi * t / 1.1)
    zeros = BEAM.crossings(t[1:], q[1:])
    assert zeros == pytest.approx([0.55, 1.1, 1.65, 2.2, 2.75], abs=2e-3)
    energy = np.exp(-0.1 * t)  # loses 1 - e^-0.1 per unit of the reference period
    found = BEAM.analyse(np.c_[t, q, energy, q], 1.0)
    assert found["period"] == pytest.approx(1.1, rel=1e-3)
    assert found["loss per period"] == pytest.approx(-math.expm1(-0.1), rel=1e-9)


@pytest.mark.xfail(strict=True, reason="issue 16: at 6 particles through the thickness the beam is "
                   "too soft (period +13 %, the lattice's error, about 4.6 / n^2: +4.6 % at 10) and "
                   "loses 3-5 % of its energy per period (0.9 % at 10)")
def test_issue_16_targets(coarse):
    m = coarse.metrics
    assert abs(m["period error"]) < 0.03 and m["loss per period"] < 0.02
