"""The continuity blend (Scheme(continuity_blend=..., continuity_blend_mach=...),
docs/theory/strong-shocks.md, "The continuity blend"): its setting, the loop it runs in, and
what it changes on the plateau behind a strong shock.

Off (the default) the pair loops are the ones without it, bit for bit (test_checksums.py); on, it
runs the generic loop (a research option: CSPH_T_GENERIC_ONLY, no compiled variant).
"""

import pathlib

import pytest

import pycsph as cs
from pycsph import cases
from pycsph.analytic.noh import Noh
from pycsph.shocktube import ShockTube, run_tube

ROOT = pathlib.Path(__file__).resolve().parents[2] / "cases"
NOH = cases.load("noh_1d", ROOT)


def strong(**blend):
    """tkc-muscl-strong at k_h 1.2 with conduction 0.25, where the plateau deficit is largest."""
    return cases.scheme("tkc-muscl-strong", k_h=1.2, conduction=0.25, **blend)


def test_setting_default_and_range():
    assert cs.Scheme().continuity_blend == 0.0 and cs.Scheme().continuity_blend_mach == 0.0
    with pytest.raises(ValueError, match="continuity_blend"):
        cs.Scheme(continuity_blend=1.5)
    with pytest.raises(ValueError, match="continuity_blend_mach"):
        cs.Scheme(continuity_blend_mach=-1.0)


def test_needs_the_two_shock_solver():
    scene = NOH.scene(20, cs.Scheme(continuity_blend=0.1))
    with pytest.raises(NotImplementedError,
                       match="the continuity blend .* needs the two-shock contact solver"):
        cs.Simulation(scene, threads=1, progress=False)


def test_runs_the_generic_loop_and_says_so():
    r = NOH.run(20, strong(continuity_blend=0.1, continuity_blend_mach=1.0), t_end=0.05, threads=1)
    info = r.sim.core.pair_loop()
    assert not info["compiled"] and "cblend" in info["terms"]


def test_noh_plateau_deficit_removed():
    # measured: -2.74 % without the blend, -0.08 % with a quarter of the step at the pairs that
    # approach at Mach 1 or faster (+0.03 % in every pair); the band is 4 times the deficit's
    # change per 0.01 of theta
    off = NOH.run(100, strong(), threads=1).metrics["plateau error"]
    on = NOH.run(100, strong(continuity_blend=0.25, continuity_blend_mach=1.0), threads=1).metrics
    assert off < -0.025
    assert abs(on["plateau error"]) < 0.005
    assert abs(on["shock error"]) < 0.01 and on["inversions"] == 0


def test_the_blend_is_tuned_to_gamma():
    # the same strong shock (Toro 3's states) with gamma 1.4 has no deficit (-0.19 %): the
    # quarter step that removes gamma 5/3's overshoots it (+6.1 %); docs/theory/strong-shocks.md
    tube = ShockTube(left=(1.0, 0.0, 1000.0), right=(1.0, 0.0, 0.01), x0=0.5, view=(0.0, 1.0),
                     t_end=0.012, gamma=1.4)
    exact = tube.exact([0.5], tube.t_end)
    _, _, contact, _, shock = exact.wave_speeds
    lo, hi = 0.5 + contact * tube.t_end, 0.5 + shock * tube.t_end

    def plateau(scheme):
        r = run_tube(tube, 400, scheme, threads=1)
        inside = (r.x > lo + 0.3 * (hi - lo)) & (r.x < hi - 0.3 * (hi - lo))
        return r.profile["rho"][inside].mean() / exact.rho_star_r - 1.0

    assert abs(plateau(strong())) < 0.005
    assert plateau(strong(continuity_blend=0.25, continuity_blend_mach=1.0)) > 0.04
