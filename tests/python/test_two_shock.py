"""The two-shock contact solver (Scheme(solver="two-shock"), docs/theory/strong-shocks.md):
its setting, its compiled loops, and what it changes on the strong-shock problems.

The solver's formulas are tested against exact Riemann states in tests/c/test_contact.c, its
pair symmetry in tests/c/test_pair_symmetry.c, the named scheme tkc-muscl-strong's
conservation in test_conservation.py and its Noh numbers in test_noh_1d.py.
"""

import pathlib

import numpy as np
import pytest

import pycsph as cs
from pycsph import cases
from test_strength_conservation import SOLID

ROOT = pathlib.Path(__file__).resolve().parents[2] / "cases"
TORO = cases.load("toro_1d", ROOT)
TUBES = cases.load("strong_tubes_1d", ROOT)


def test_setting_names_and_default():
    assert cs.Scheme().solver == "acoustic"
    assert cases.SCHEMES["tkc-muscl-strong"]["solver"] == "two-shock"
    with pytest.raises(ValueError, match="solver"):
        cs.Scheme(solver="exact")


def test_refused_with_strength():
    scene = cs.Scene(dim=1, scheme=cs.Scheme(solver="two-shock"))
    scene.add_block(SOLID, lo=(0.0,), hi=(1e-3,), rho=SOLID.rho0, p=0.0, dx=1e-5)
    with pytest.raises(NotImplementedError,
                       match="the two-shock contact solver cannot be combined with strength"):
        cs.Simulation(scene, threads=1, progress=False)


def test_named_scheme_runs_a_compiled_loop():
    r = TORO.run(1, 50, "tkc-muscl-strong", t_end=0.01, threads=1)
    info = r.sim.core.pair_loop()
    assert info["compiled"] and "twoshock" in info["terms"]


@pytest.mark.parametrize("test", [3, 4, 5])
def test_blast_waves_better_than_the_acoustic_shock_scheme(test):
    # n = 400: Toro 3 2.19e-2 against 4.28e-2, Toro 4 2.06e-2 against 3.94e-2, Toro 5 0.140
    # against 0.334 (tkc-muscl-shock); at n = 200 the two-shock error must stay below 0.75 of
    # the acoustic one
    strong = TORO.run(test, 200, "tkc-muscl-strong", threads=1)
    acoustic = TORO.run(test, 200, "tkc-muscl-shock", threads=1)
    assert strong.errors["rho"] < 0.75 * acoustic.errors["rho"]
    for key in ("rho", "p", "e"):
        assert strong.sim.field(key).min() > 0.0


@pytest.mark.parametrize("scheme", ["tkc-muscl", "tkc-muscl-strong"])
def test_the_100_to_1_tube_runs_through(scheme):
    # both run to the end with the shock within 2 % at n = 400 and e > 0 (measured at n = 200:
    # -0.95 % with the two-shock scheme (-0.86 % before its face bound of the first light
    # particle), -2.10 % before its conduction acted only in approaching
    # pairs, -0.74 % with the default; one particle spacing is 1.8 % of the 0.28 the shock
    # travels; at 400 +1.29 % with the default). The default's time step
    # collapsed on it (t = 0.0085 of 0.1) until its MUSCL face pressures were bounded on
    # expanding sides (csph_bound_face; docs/theory/strong-shocks.md, "Positivity of e")
    r = TUBES.run(1, 400, scheme, threads=1)
    assert r.t == TUBES.TUBES[1][1].t_end
    assert abs(r.metrics["shock error"]) < 0.02
    assert r.metrics["min e"] > 0.0 and np.all(np.isfinite(r.sim.e))


def test_leblanc_tube_runs_through():
    # LeBlanc's tube (density 1000:1, pressure 1e9:1) stopped at the gas guard in step 0 (particle
    # 600, e = -0.70) until the face pressure of the first light particle was held in its
    # neighbours' range and at the pair's first-order contact pressure (csph_bound_range;
    # docs/theory/strong-shocks.md, "LeBlanc: the face pressure of the first light particle").
    # Measured at n = 100: e >= e0 = 1e-7, no inversion, contact -1.39 %, shock +6.37 % (+3.28 %
    # at 200, +1.74 % at 400: the shock error halves with the spacing)
    r = TUBES.run(2, 100, "tkc-muscl-strong", threads=1)
    assert r.t == TUBES.TUBES[2][1].t_end
    assert r.metrics["min e"] > 0.0 and r.metrics["inversions"] == 0
    assert abs(r.metrics["contact error"]) < 0.02
    assert 0.0 < r.metrics["shock error"] < 0.08


@pytest.mark.parametrize("tube, waves", [
    (TUBES.TUBES[1][1], {"right shock", "contact"}),      # the 100:1 tube
    (TUBES.TUBES[4][1], {"right shock", "contact"}),      # 1000:1
    (TORO.TESTS[2], set()),                               # two fans, no contact to read
    (TORO.TESTS[4], {"left shock", "contact"}),
    (TORO.TESTS[5], {"left shock", "right shock", "contact"}),
])
def test_wave_errors_read_the_exact_profile(tube, waves):
    # wave_errors (cases/strong_tubes_1d) on the exact solution sampled every 1e-5: each wave
    # where the exact one is, to a sampling interval against the distance it travelled (Toro 5's
    # left shock travels 0.028, its 1e-5 is 4e-4 of that); a shock on the wrong side, a mirror
    # image read the wrong way or a contact read on a shock's ramp are off by 10 % or more
    x = np.linspace(*tube.view, 100001)
    errors = TUBES.wave_errors(tube, x, tube.exact(x).rho, tube.t_end)
    assert set(errors) == waves
    for name, error in errors.items():
        assert abs(error) < 1e-3, f"{name}: {error:+.2e}"
