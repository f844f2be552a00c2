"""Sod shock tube (cases/sod_1d): first-order CSPH and TKC-MUSCL against the exact solution.

The bounds are the values measured for cases/sod_1d/README.md with 10 %
headroom (the runs are deterministic; the headroom absorbs compiler and
platform differences), so a loss of accuracy of the scheme fails. Where the
issue's target is stricter than what the code reaches, the README says so.
"""

import functools
import pathlib

import pytest

from pycsph import cases, norms

SOD = cases.load("sod_1d", pathlib.Path(__file__).resolve().parents[2] / "cases")
RESOLUTIONS = (200, 400, 800)
HEADROOM = 1.1

# (scheme, cfl, k_h): measured L1(rho) at 400 and the largest oscillation (rho, p) relative to
# the jump, any n; None is the scheme's default (cfl 0.3 for csph's Euler, 0.5 for RK2; k_h 1.45)
SHOCK = ("tkc-muscl-shock", None, SOD.SHOCK_K_H)
MEASURED = {
    ("csph", None, None): dict(l1_400=1.105e-2, oscillation=0.0422),
    ("csph", 0.7, None): dict(l1_400=9.380e-3, oscillation=0.0388),
    ("tkc-muscl", None, None): dict(l1_400=2.977e-3, oscillation=0.0330),
    SHOCK: dict(l1_400=3.483e-3, oscillation=0.0185),
}
# PySPH 1.0b2's GSPH on the equal-mass tube with 225 particles (docs/verification.md sec. 2,
# benchmarks/peers/pysph_sod.py)
PYSPH_GSPH_225 = 1.096e-2


@functools.lru_cache(maxsize=None)
def sod_runs(name, cfl, k_h):
    return {n: SOD.run(n, name, threads=1, cfl=cfl, k_h=k_h) for n in RESOLUTIONS}


@pytest.fixture(scope="module", params=list(MEASURED), ids=lambda key: "-".join(map(str, key)))
def runs(request):
    return request.param, sod_runs(*request.param)


def test_no_undershoot_below_the_undisturbed_states(runs):
    # the smallest exact density and pressure are the right state's; allow 1 % of the jump
    for r in runs[1].values():
        assert r.metrics["min rho"] > 0.125 - 0.01 * SOD.JUMP["rho"]
        assert r.metrics["min p"] > 0.1 - 0.01 * SOD.JUMP["p"]


def test_oscillations_bounded(runs):
    name, by_n = runs
    for r in by_n.values():
        for key in ("rho", "p"):
            assert r.metrics[f"oscillation {key}/jump"] < HEADROOM * MEASURED[name]["oscillation"]


def test_l1_density_at_400(runs):
    name, by_n = runs
    assert by_n[400].errors["rho"] < HEADROOM * MEASURED[name]["l1_400"]


def test_first_order_csph_target():
    """The foundation issue's target, first-order CSPH L1(rho) <= 1e-2 at 400 (h = 1.45 dx),
    met at a Courant number of 0.7 (measured 9.38e-3); no oscillation above 5 % of the jump."""
    r = sod_runs("csph", 0.7, None)[400]
    assert r.errors["rho"] <= 1e-2
    assert r.metrics["oscillation rho/jump"] < 0.05 and r.metrics["oscillation p/jump"] < 0.05


def test_l1_density_decreases_with_resolution(runs):
    errors = [runs[1][n].errors["rho"] for n in RESOLUTIONS]
    assert errors[0] > errors[1] > errors[2]


def test_shock_scheme_meets_every_target():
    """The accuracy issue's Sod targets, met by TKC-MUSCL with the vanleer-shock limiter and heat
    conduction at k_h = 1.3 (measured: L1(rho) 3.48e-3 at 400, order 0.76 over 200-800,
    oscillation 1.17 % rho and 1.85 % p at most)."""
    by_n = sod_runs(*SHOCK)
    assert by_n[400].errors["rho"] <= 4e-3
    assert norms.convergence_order(200, by_n[200].errors["rho"], 800, by_n[800].errors["rho"]) >= 0.7
    for r in by_n.values():
        assert r.metrics["oscillation rho/jump"] <= 0.02
        assert r.metrics["oscillation p/jump"] <= 0.02


def test_shock_scheme_equal_mass_beats_pysph():
    # measured 6.08e-3 at 225 particles (n = 400)
    r = SOD.run(400, SHOCK[0], equal_mass=True, threads=1, k_h=SHOCK[2])
    assert r.sim.n == 225
    assert r.errors["rho"] < PYSPH_GSPH_225
    assert r.errors["rho"] < HEADROOM * 6.08e-3


def test_tkc_muscl_order():
    # measured 0.74 from 200 to 800 (issue target >= 0.7)
    by_n = sod_runs("tkc-muscl", None, None)
    r200, r800 = by_n[200], by_n[800]
    assert norms.convergence_order(200, r200.errors["rho"], 800, r800.errors["rho"]) >= 0.7


def test_tkc_muscl_equal_mass():
    # measured L1(rho) 1.09e-2 / 5.49e-3 / 3.07e-3 at 200 / 400 / 800
    errors = [SOD.run(n, "tkc-muscl", equal_mass=True, threads=1).errors["rho"]
              for n in RESOLUTIONS]
    assert errors[0] > errors[1] > errors[2]
    assert errors[1] < HEADROOM * 5.49e-3


def test_star_state_of_tkc_muscl():
    # plateau means between the rarefaction tail and the shock against the exact p* = 0.30313,
    # u* = 0.92745. Measured -1.1 % (p = 0.2998) and +0.04 %; METHOD sec. 14 quotes 0.303 for
    # its prototype, so p is held to 1.5 % and u to 0.5 %.
    r = sod_runs("tkc-muscl", None, None)[400]
    plateau = (r.x > 0.02) & (r.x < 0.32)
    assert abs(r.profile["p"][plateau].mean() / 0.30313 - 1.0) < 0.015
    assert abs(r.profile["u"][plateau].mean() / 0.92745 - 1.0) < 0.005


def test_the_strong_scheme_error_at_400_is_partly_its_start_up():
    # docs/theory/strong-shocks.md, "the start-up": tkc-muscl-strong at k_h 1.3 ends at 2.810e-3
    # from the step at rest, 2.400e-3 started from the exact solution at t = 0.002; the shock's
    # part is the same from both (3.26e-4, 3.76e-4), the fan's and the contact's fall
    from_rest = SOD.started(400, "tkc-muscl-strong", 0.0, k_h=SOD.SHOCK_K_H)
    later = SOD.started(400, "tkc-muscl-strong", 0.002, k_h=SOD.SHOCK_K_H)
    assert from_rest["L1(rho)"] == pytest.approx(2.810e-3, rel=0.02)
    assert later["L1(rho)"] < 2.5e-3
    assert later["fan"] < 0.85 * from_rest["fan"]
    assert later["contact"] < 0.85 * from_rest["contact"]
