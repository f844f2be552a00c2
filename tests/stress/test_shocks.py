"""Strong shocks and near vacuum in 1D: Toro's blast waves (pressure ratios 1e5 and 1e4), the
collision of two strong shocks, a 1000:1 tube and Toro's 123 problem (two rarefactions leaving a
near vacuum), compared with the exact Riemann solution.

Each runs in a periodic box [-1, 1) (stresslib.tube), so momentum and total energy must be
conserved to round-off; the L1 errors are compared where the exact solution of the problem at
x = 0 holds, |x| < 0.45. The error bounds are regression bounds: the errors measured at the CI
resolution (docs/robustness.md) plus about 30%, not accuracy claims.
"""

import numpy as np
import pytest

import pycsph as cs
from pycsph.analytic import riemann

import stresslib as sl

GAS = cs.IdealGas(gamma=1.4)
WINDOW = 0.45

# name: left (rho, u, p), right, end time (Toro 2009, table 4.1 and sec. 4.3.3)
PROBLEMS = {
    "toro3-left-blast": ((1.0, 0.0, 1000.0), (1.0, 0.0, 0.01), 0.012),
    "toro4-right-blast": ((1.0, 0.0, 0.01), (1.0, 0.0, 100.0), 0.035),
    "toro5-shock-collision": ((5.99924, 19.5975, 460.894), (5.99242, -6.19633, 46.0950), 0.035),
    "ratio-1000": ((1.0, 0.0, 1000.0), (1.0, 0.0, 1.0), 0.012),
    "toro123-near-vacuum": ((1.0, -2.0, 0.4), (1.0, 2.0, 0.4), 0.15),
}

SCHEMES = {
    "csph": cs.Scheme(reconstruction="none", correction="none"),
    "muscl-tkc": cs.Scheme(reconstruction="muscl", correction="tkc"),
}

# measured L1 errors (rho, p) at dx = 0.005: csph / muscl-tkc
# toro3 0.62 0.27 / 0.11 0.05; toro4 0.57 0.24 / 0.10 0.05; toro5 0.35 0.33 / 0.05 0.05;
# ratio-1000 0.52 0.21 / 0.10 0.05; toro123 0.12 0.14 / 0.03 0.03
BOUNDS = {
    ("toro3-left-blast", "csph"): (0.80, 0.35), ("toro3-left-blast", "muscl-tkc"): (0.14, 0.07),
    ("toro4-right-blast", "csph"): (0.75, 0.32), ("toro4-right-blast", "muscl-tkc"): (0.13, 0.06),
    ("toro5-shock-collision", "csph"): (0.46, 0.43), ("toro5-shock-collision", "muscl-tkc"): (0.07, 0.06),
    ("ratio-1000", "csph"): (0.68, 0.28), ("ratio-1000", "muscl-tkc"): (0.13, 0.06),
    ("toro123-near-vacuum", "csph"): (0.16, 0.18), ("toro123-near-vacuum", "muscl-tkc"): (0.04, 0.045),
}


def run_problem(name, scheme, dx):
    left, right, t_end = PROBLEMS[name]
    sim = sl.start(sl.tube(left, right, GAS, GAS, dx, SCHEMES[scheme]))
    sim.run(t_end)
    return sim, left, right


@pytest.mark.parametrize("scheme", sorted(SCHEMES))
@pytest.mark.parametrize("name", sorted(PROBLEMS))
def test_riemann_problem(name, scheme, full):
    dx = 0.00125 if full else 0.005
    sim, left, right = run_problem(name, scheme, dx)
    sl.assert_finite(sim)
    drift = sim.drift()
    # periodic box: the pair fluxes cancel exactly, what remains is round-off of ~1e3 steps
    assert abs(drift["momentum"]) < 1e-12
    assert abs(drift["energy"]) < 1e-12
    x = sl.wrapped(sim.x[0], -1.0, 1.0)
    ref = riemann.sample(left, right, 1.4, x, sim.t)
    inside = np.abs(x) < WINDOW
    err_rho = sl.l1_relative(sim.rho[inside], ref.rho[inside])
    err_p = sl.l1_relative(sim.p[inside], ref.p[inside])
    bound_rho, bound_p = BOUNDS[(name, scheme)]
    assert err_rho < bound_rho, f"L1(rho) = {err_rho:.3f}"
    assert err_p < bound_p, f"L1(p) = {err_p:.3f}"


def test_near_vacuum_density_floor():
    """Toro 123: the centre empties to rho = 0.022 (exact); the run must stay positive and
    reach a deep minimum without the guard tripping."""
    sim, left, right = run_problem("toro123-near-vacuum", "muscl-tkc", 0.005)
    sl.assert_finite(sim)
    assert 0.0 < sim.rho.min() < 0.1
    assert sim.p.min() >= 0.0


@pytest.mark.parametrize("scheme", [
    "csph",
    pytest.param("muscl-tkc", marks=pytest.mark.xfail(strict=True, reason=(
        "26 neighbour inversions near the vacuum with the 1D default k_h = 1.45 "
        "(none with k_h = 1.3): particles of the emptying centre cross"))),
])
def test_near_vacuum_keeps_particle_order(scheme):
    sim, _, _ = run_problem("toro123-near-vacuum", scheme, 0.005)
    assert sl.order_violations(sim) == 0


BLASTS = ["toro3-left-blast", "toro4-right-blast", "toro5-shock-collision", "ratio-1000"]


@pytest.mark.xfail(strict=True, reason=(
    "particles interpenetrate at the contact of strong blast waves: the hot, low-density "
    "particle next to the contact (h up to 15x its cold neighbour's) runs through the shocked "
    "shell, because the pair weight F(r, h_ab) vanishes as r -> 0 with h_ab the mean of very "
    "different h; 2-30 pairs swap order (docs/robustness.md)"))
@pytest.mark.parametrize("scheme", sorted(SCHEMES))
@pytest.mark.parametrize("name", BLASTS)
def test_blast_keeps_particle_order(name, scheme):
    sim, _, _ = run_problem(name, scheme, 0.005)
    assert sl.order_violations(sim) == 0


# tkc-muscl-strong: the shock scheme with the two-shock contact solver; the default scheme with the
# pair weight held near r -> 0 (docs/theory/strong-shocks.md)
ORDERED = {
    "tkc-muscl-strong": cs.Scheme(limiter="vanleer-shock", conduction=0.5, conduction_pairs="approaching",
                                  solver="two-shock"),
    "muscl-tkc-core": cs.Scheme(reconstruction="muscl", correction="tkc", kernel_core="peak"),
}


@pytest.mark.parametrize("scheme", sorted(ORDERED))
@pytest.mark.parametrize("name", [
    "toro3-left-blast", "toro4-right-blast", "ratio-1000",
    pytest.param("toro5-shock-collision", marks=pytest.mark.xfail(strict=True, reason=(
        "one pair still swaps at the contact of the two shocks' collision"))),
])
def test_blast_particle_order_kept_by_two_shock_or_core(name, scheme):
    """The blast waves whose contact particles cross with the default scheme (2-32 pairs): the
    two-shock impedances in the shock scheme, or the default with kernel_core = "peak", keep them
    in order. L1(rho) measured 0.057-0.063 (tkc-muscl-strong) and 0.044-0.051 (core) on toro3,
    toro4 and ratio-1000, against 0.087-0.093 with the default."""
    left, right, t_end = PROBLEMS[name]
    sim = sl.start(sl.tube(left, right, GAS, GAS, 0.005, ORDERED[scheme]))
    sim.run(t_end)
    drift = sim.drift()  # both options keep the pair fluxes exactly opposite
    assert abs(drift["momentum"]) < 1e-12 and abs(drift["energy"]) < 1e-12
    assert sl.order_violations(sim) == 0
    x = sl.wrapped(sim.x[0], -1.0, 1.0)
    ref = riemann.sample(left, right, 1.4, x, sim.t)
    inside = np.abs(x) < WINDOW
    assert sl.l1_relative(sim.rho[inside], ref.rho[inside]) < 0.08


def test_near_vacuum_particle_order_kept_by_core():
    """Toro 123 (26 inversions with the default, xfail above): none with kernel_core = "peak"."""
    left, right, t_end = PROBLEMS["toro123-near-vacuum"]
    sim = sl.start(sl.tube(left, right, GAS, GAS, 0.005, ORDERED["muscl-tkc-core"]))
    sim.run(t_end)
    assert sl.order_violations(sim) == 0
