"""Planar Noh problem (cases/noh_1d): the exact solution, and the schemes against it.

The run bounds are the values measured for cases/noh_1d/README.md with headroom (10 % of the
error, or the stated margin); the runs are deterministic. The issue's targets that a scheme meets
are asserted as targets, with the measured value named next to them.
"""

import functools
import pathlib

import numpy as np
import pytest

from pycsph import cases
from pycsph.errors import PhysicsError
from pycsph.analytic.noh import Noh, jump_residuals

NOH_CASE = cases.load("noh_1d", pathlib.Path(__file__).resolve().parents[2] / "cases")
HEADROOM = 1.1


def test_exact_plateau_and_shock_speed_are_the_cold_limit():
    # gamma 5/3, p0 = 1e-6: rho 4, p 4/3, e 1/2 and D = 1/3 to within the O(p0) correction
    noh = Noh()
    rho, u, p, e = noh.plateau()
    assert rho == pytest.approx(4.0, rel=1e-5)
    assert u == 0.0
    assert p == pytest.approx(4.0 / 3.0, rel=1e-5)
    assert e == pytest.approx(0.5, rel=1e-5)
    assert noh.shock_speed() == pytest.approx(1.0 / 3.0, rel=1e-5)
    # gamma 1.4: rho (gamma + 1)/(gamma - 1) = 6, D = 0.2
    assert Noh(gamma=1.4).plateau()[0] == pytest.approx(6.0, rel=1e-5)
    assert Noh(gamma=1.4).shock_speed() == pytest.approx(0.2, rel=1e-5)


def test_exact_profile_ahead_and_behind():
    noh = Noh()
    s = noh.sample([0.1, 0.3], 0.6)
    assert s.rho[0] == pytest.approx(4.0, rel=1e-5) and s.rho[1] == pytest.approx(1.0)
    assert s.u[0] == pytest.approx(0.0, abs=1e-12) and s.u[1] == pytest.approx(-1.0)
    with pytest.raises(ValueError, match="positions must be >= 0"):
        noh.sample([-0.1], 0.6)


def test_jump_residuals_vanish_on_the_hugoniot_only():
    noh = Noh()
    ahead = (noh.rho0, -noh.u0, noh.p0)
    rho, u, p, _ = noh.plateau()
    exact = jump_residuals(ahead, (rho, u, p), noh.shock_speed(), noh.gamma)
    assert max(exact) < 1e-9
    # the first-order CSPH plateau of the issue (rho 2.52 with the shock at 0.267) is far off
    wrong = jump_residuals(ahead, (2.52, 0.0, p), 0.267 / 0.6, noh.gamma)
    assert min(wrong) > 0.05


@functools.lru_cache(maxsize=None)
def noh_run(scheme, n):
    return NOH_CASE.run(n, scheme, threads=1)


# measured (cases/noh_1d/README.md): plateau error and L1(rho) at n = 100 and 200
MEASURED = {
    "tkc-muscl-strong": dict(plateau=-0.0107, l1={100: 6.172e-2, 200: 4.502e-2}),
    "tkc-muscl-shock": dict(plateau=-0.0616, l1={100: 1.837e-1, 200: 1.758e-1}),
}


@pytest.mark.parametrize("scheme", sorted(MEASURED))
def test_plateau_and_l1_no_worse_than_measured(scheme):
    for n in (100, 200):
        r = noh_run(scheme, n)
        assert abs(r.metrics["plateau error"]) < HEADROOM * abs(MEASURED[scheme]["plateau"])
        assert r.errors["rho"] < HEADROOM * MEASURED[scheme]["l1"][n]


def test_the_gas_guard_stops_the_default_where_its_e_leaves_the_ideal_gas():
    # ahead of the shock the default's reconstructed face pressures cross and its pair work drives
    # particle 3's e below 0 in step 3 (measured -2.4e-6 in the RK2 predictor; e0 = 1.5e-6); the
    # run had gone on with p clamped at 0 (plateau -2.43 %, min e -3.3e-6;
    # docs/theory/strong-shocks.md, "The gas guard")
    with pytest.raises(PhysicsError, match=r"step 3, .*particle 3 \(material 0\) has internal "
                       r"energy e = -\S+ below the lowest its EOS admits there, 0 "):
        NOH_CASE.run(100, "tkc-muscl", threads=1)


def test_two_shock_scheme_meets_the_noh_targets():
    # issue 15: plateau within 2 % of 4, the shock at 0.200 +/- 1 %, L1 decreasing, and no
    # particle passing another; measured -1.05 %, -0.86 % / -0.43 %, 0 inversions
    runs = [noh_run("tkc-muscl-strong", n) for n in (100, 200)]
    for r in runs:
        assert abs(r.metrics["plateau error"]) < 0.02
        assert abs(r.metrics["shock error"]) < 0.01
        assert r.metrics["inversions"] == 0
        assert r.metrics["min e"] > 0.0
        assert max(r.metrics[k] for k in ("jump mass", "jump momentum", "jump energy")) < 0.05
    assert runs[1].errors["rho"] < runs[0].errors["rho"]


def test_two_shock_solver_raises_the_first_order_plateau():
    # the acoustic solver's contact pressure collapses in the cold gas ahead (rho c -> 0):
    # first-order csph keeps rho 2.43 (-39 %); the two-shock impedances give 3.26 (-18.5 %)
    acoustic = noh_run("csph", 100).metrics["plateau error"]
    two_shock = NOH_CASE.run(100, cases.scheme("csph", solver="two-shock"), threads=1)
    assert acoustic < -0.35
    assert -0.20 < two_shock.metrics["plateau error"] < -0.17


def test_spacing_density_is_mass_over_the_neighbours_half_distance():
    # unsorted positions, spacing 0.1 then 0.05: interior m / ((x_{i+1} - x_{i-1}) / 2), ends one-sided
    x = np.array([0.3, 0.0, 0.1, 0.2, 0.25])
    rho = NOH_CASE.spacing_density(x, np.full(5, 0.1))
    assert rho == pytest.approx([2.0, 1.0, 1.0, 0.1 / 0.075, 2.0])


def test_plateau_deficit_is_the_evolved_density_not_the_spacing(capsys):
    """docs/theory/strong-shocks.md, "The plateau deficit": behind the shock the particles'
    positions give the exact density and e is exact, while the evolved density is about 1 %
    low (-1.01 % measured at n = 100-800; here n = 100, t = 0.3)."""
    NOH_CASE.deficit(100, "tkc-muscl-strong", times=(0.3,))
    row = capsys.readouterr().out.splitlines()[2].split("|")
    evolved, spacing, e = (float(row[k].strip(" %")) for k in (2, 3, 4))
    assert -1.3 < evolved < -0.7
    assert abs(spacing) < 0.1 and abs(e) < 0.1
