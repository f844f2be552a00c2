"""cases/beam_2d: the free-free elastic beam in its first bending mode (issue 16), with the
default scheme for solids (tkc-muscl, minmod), CI-sized: 6 particles through the thickness,
two reference periods.

The run is deterministic: the bounds are the measured values (docs/theory/bending.md) with
room for compiler and platform differences, so a change of the scheme's bending behaviour
fails here. The issue's targets, which the scheme misses, are strict expected failures.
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
    return BEAM.run(6, threads=1, periods=2.0)


def test_the_start_is_the_reference_mode(coarse):
    # the initial velocity is omega A phi with no net momentum: kinetic energy equals the
    # modal energy, and the modal coordinate starts at 0 with slope omega A
    h = coarse.history
    assert h[0, 1] == 0.0 and h[0, 2] == pytest.approx(1.0)
    assert abs(coarse.sim.drift()["energy"]) < 1e-12
    assert np.abs(coarse.sim.stats()["momentum"]).max() < 1e-12 * coarse.sim.m.sum()


def test_the_measured_numbers_of_the_default_scheme(coarse):
    # measured (docs/theory/bending.md, "The default"): period +13.2 %, energy lost per period
    # 12.1 %, first peak of the tip 1.12 A with a midspan moment 1.00 of the reference's at A
    # (before the filtered traction jump: +6.1 %, 84 %, 1.22 A, 0.83)
    m = coarse.metrics
    assert m["period error"] == pytest.approx(0.132, abs=0.01)
    assert m["loss per period"] == pytest.approx(0.121, abs=0.02)
    assert m["amplitude peak"] == pytest.approx(1.12, abs=0.03)
    assert m["moment peak"] == pytest.approx(1.00, abs=0.03)


def test_the_period_is_read_from_zero_crossings():
    t = np.linspace(0.0, 3.0, 121)
    q = np.sin(2.0 * math.pi * t / 1.1)
    zeros = BEAM.crossings(t[1:], q[1:])
    assert zeros == pytest.approx([0.55, 1.1, 1.65, 2.2, 2.75], abs=2e-3)
    energy = np.exp(-0.1 * t)  # loses 1 - e^-0.1 per unit of the reference period
    found = BEAM.analyse(np.c_[t, q, energy, q], 1.0)
    assert found["period"] == pytest.approx(1.1, rel=1e-3)
    assert found["loss per period"] == pytest.approx(-math.expm1(-0.1), rel=1e-9)


@pytest.mark.xfail(strict=True, reason="issue 16: at 6 particles through the thickness the beam "
                   "loses 12 % of its energy per period (4.0 % at 10) and is too soft (period +13 %, "
                   "the lattice's error, about 6 / n^2)")
def test_issue_16_targets(coarse):
    m = coarse.metrics
    assert abs(m["period error"]) < 0.03 and m["loss per period"] < 0.02
