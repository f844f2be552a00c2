"""Mass of blocks clipped by shape=: the cells kept have the lattice's volume, not the
shape's; the scene warns above 0.5 % and exact_mass=True scales the masses."""

import math
import re
import warnings

import numpy as np
import pytest

import pycsph as cs
from pycsph.clipping import clipped_volume


def disc(x):
    return np.sum(x[:, :2] ** 2, axis=1) < 1.0


def disc_scene(per_radius, exact_mass=False, quarter=False):
    scene = cs.Scene(dim=2)
    lo = (0.0, 0.0) if quarter else (-1.0, -1.0)
    scene.add_block(cs.IdealGas(), lo=lo, hi=(1.0, 1.0), rho=2.0, p=1.0, dx=1.0 / per_radius,
                    shape=disc, exact_mass=exact_mass)
    return scene


@pytest.mark.parametrize("per_radius, off", [(6, -0.0097), (8, +0.0345), (10, +0.0059)])
def test_a_disc_of_lattice_cells_warns_of_its_mass_and_exact_mass_fixes_it(per_radius, off):
    """The cells kept of a unit disc at 6 / 8 / 10 particles per radius have -0.97 /
    +3.45 / +0.59 % of its area (counted exactly here); the scene says so, and with
    exact_mass=True the body has rho * pi R^2 to within the estimate's error."""
    scene = disc_scene(per_radius)
    expected = f"add_block #0: the volume of the lattice cells kept by shape= differs by {off:+.2%}"
    with pytest.warns(UserWarning, match=re.escape(expected)) as record:
        m = scene.particles()["m"]
    assert record[0].filename == __file__
    assert m.sum() / (2.0 * math.pi) - 1.0 == pytest.approx(off, abs=5e-5)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        scene.particles()  # warned once
        exact = disc_scene(per_radius, exact_mass=True).particles()["m"]
    assert exact.sum() == pytest.approx(2.0 * math.pi, rel=5e-4)
    assert np.ptp(exact) == 0.0  # one factor for the block


def test_the_warning_names_the_line_that_creates_the_simulation():
    with pytest.warns(UserWarning, match="add_block #0") as record:
        cs.Simulation(disc_scene(8), threads=1, progress=False)
    assert record[0].filename == __file__


def test_no_warning_within_half_a_per_cent_or_for_a_complementary_tiling():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        disc_scene(40).particles()  # -0.05 %
        scene = cs.Scene(dim=2)
        gas = cs.IdealGas()
        scene.add_block(gas, lo=(-1, -1), hi=(1, 1), rho=1.0, p=1.0, dx=1 / 8, shape=disc)
        scene.add_block(gas, lo=(-1, -1), hi=(1, 1), rho=1.0, p=1.0, dx=1 / 8,
                        shape=lambda x: ~disc(x))
        m = scene.particles()["m"]
    assert m.sum() == pytest.approx(4.0, rel=1e-14)  # the box's mass: the tiling is exact
    # the same disc without its complement is warned about
    alone = cs.Scene(dim=2)
    alone.add_block(gas, lo=(-1, -1), hi=(1, 1), rho=1.0, p=1.0, dx=1 / 8, shape=disc)
    alone.add_block(gas, lo=(2, 2), hi=(3, 3), rho=1.0, p=1.0, dx=1 / 8)
    with pytest.warns(UserWarning, match=r"\+3.45%"):
        alone.particles()


@pytest.mark.parametrize("case", ["disc 6", "disc 8", "quarter 10", "cylinder 3d", "ball 3d"])
def test_the_volume_estimate_is_within_its_stated_error(case):
    """Against the exact volume: the difference is below 4 stated standard errors,
    and the stated error is small against the 0.5 % tolerance."""
    if case.startswith("disc"):
        n = int(case.split()[1])
        lo, hi, shape, exact = (-1.0, -1.0), (1.0, 1.0), disc, math.pi
    elif case.startswith("quarter"):
        n, lo, hi, shape, exact = 10, (0.0, 0.0), (1.0, 1.0), disc, math.pi / 4
    elif case == "cylinder 3d":
        n, lo, hi, shape, exact = 7, (0.0, -1.0, 0.0), (1.0, 1.0, 1.0), disc, math.pi / 2
    else:
        n, lo, hi, exact = 6, (-1.0,) * 3, (1.0,) * 3, 4 * math.pi / 3

        def shape(x):
            return np.sum(x**2, axis=1) < 1.0
    x, spacing = cs.lattice.cell_centres(lo, hi, 1.0 / n)
    volume, error = clipped_volume(shape, np.array(lo), np.array(hi), spacing)
    assert 0.0 < error < 1e-3 * exact
    assert abs(volume - exact) < 4.0 * error, (volume / exact - 1.0, error / exact)
