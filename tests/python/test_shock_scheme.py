"""The two fluid options of the shock scheme (cases.SCHEMES["tkc-muscl-shock"],
docs/theory/sod-oscillation.md): the heat conduction term has the value of its formula
(Price 2008) and removes the density dip at Sod's contact; the vanleer-shock limiter lowers the
overshoot behind the shock; both are checked and refused in scenes with strength. Their
conservation is in test_conservation.py, their compiled variants in tests/c/test_variants.c."""

import pathlib

import numpy as np
import pytest

import pycsph as cs
from pycsph import cases

from test_strength_conservation import SOLID

SOD = cases.load("sod_1d", pathlib.Path(__file__).resolve().parents[2] / "cases")
ALPHA = 0.5


def cubic_f(r, h):
    """F = -dW/dr of the 1D cubic B-spline (support 2h, sigma 2/3; METHOD 2.1)."""
    q = r / h
    dw = np.where(q < 1.0, -3.0 * q + 2.25 * q**2, np.where(q < 2.0, -0.75 * (2.0 - q) ** 2, 0.0))
    return -(2.0 / 3.0) / h**2 * dw


def one_euler_step(conduction, x, rho, p):
    scene = cs.Scene(dim=1, scheme=cs.Scheme(integrator="euler", reconstruction="none",
                                             correction="none", conduction=conduction))
    scene.add_particles(cs.IdealGas(), x=x, m=rho * 0.01, rho=rho, p=p)
    sim = cs.Simulation(scene, threads=1, progress=False)
    order = np.argsort(sim.id)
    before = {key: sim.field(key)[..., order].copy() for key in ("x", "m", "rho", "p", "e", "h", "E")}
    sim.run(1e30, max_steps=1)
    after = sim.field("E")[np.argsort(sim.id)]
    return before, after, sim.stats()["dt"]


def test_conduction_rate_is_its_formula():
    """One Euler step with and without the term from the same state: the difference of E / dt
    is alpha sum_b (m_b / rho-bar) v_sig (e_b - e_a) F_ab, v_sig = sqrt(|p_a - p_b| / rho-bar)."""
    rng = np.random.default_rng(5)
    x = (np.arange(60) + 0.3 * (rng.random(60) - 0.5)) * 0.01
    rho = 1.0 + 0.5 * rng.random(60)
    p = 1.0 + rng.random(60)
    state, e_off, dt_off = one_euler_step(0.0, x, rho, p)
    _, e_on, dt_on = one_euler_step(ALPHA, x, rho, p)
    assert dt_on == dt_off
    xs, m, rho, p, e, h = (state[k] for k in ("x", "m", "rho", "p", "e", "h"))
    xs = xs[0]
    r = np.abs(xs[None, :] - xs[:, None])
    rho_bar = 0.5 * (rho[:, None] + rho[None, :])
    vsig = np.sqrt(np.abs(p[:, None] - p[None, :]) / rho_bar)
    F = cubic_f(r, 0.5 * (h[:, None] + h[None, :]))
    expected = ALPHA * (m[None, :] / rho_bar * vsig * (e[None, :] - e[:, None]) * F).sum(axis=1)
    measured = (e_on - e_off) / dt_on
    scale = np.abs(expected).max()
    assert scale > 0.0
    # E_on - E_off is a difference of two O(1) numbers: round-off 1e-16 / dt against a rate ~ scale
    assert np.abs(measured - expected).max() < 1e-9 * scale + 1e-13 / dt_on


def test_conduction_removes_the_contact_dip():
    # exact rho = 0.26557 between the contact (x = 0.186) and the shock (x = 0.350) at t = 0.2;
    # measured minimum there at n = 400: 0.2480 without (a dip of 2.0 % of the jump at the first
    # particle right of the contact) and 0.2604 with (the plateau's 0.4 % deficit, no dip)
    window = lambda r: r.profile["rho"][(r.x > 0.185) & (r.x < 0.34)]  # noqa: E731
    without = window(SOD.run(400, "tkc-muscl", threads=1)).min()
    with_ = window(SOD.run(400, cases.scheme("tkc-muscl", conduction=ALPHA), threads=1)).min()
    assert without < 0.26557 - 0.015 * SOD.JUMP["rho"]
    assert with_ > 0.26557 - 0.01 * SOD.JUMP["rho"]


def test_shock_limiter_lowers_the_overshoot_behind_the_shock():
    # largest pressure between the contact and the shock at n = 400 (exact p* = 0.30313):
    # measured 0.3225 with van Leer, 0.3146 with vanleer-shock (0.59 of the excess)
    peak = lambda r: r.profile["p"][(r.x > 0.19) & (r.x < 0.36)].max()  # noqa: E731
    vanleer = peak(SOD.run(400, "tkc-muscl", threads=1))
    shock = peak(SOD.run(400, cases.scheme("tkc-muscl", limiter="vanleer-shock"), threads=1))
    assert shock - 0.30313 < 0.7 * (vanleer - 0.30313)


@pytest.mark.parametrize("option", [dict(conduction=ALPHA), dict(limiter="vanleer-shock")])
def test_refused_with_strength(option):
    scene = cs.Scene(dim=1, scheme=cases.scheme("tkc-muscl", **option))
    scene.add_block(SOLID, lo=(0.0,), hi=(1e-3,), rho=SOLID.rho0, p=0.0, dx=1e-5)
    name = "heat conduction" if "conduction" in option else "the vanleer-shock limiter"
    with pytest.raises(NotImplementedError, match=f"{name} cannot be combined with strength"):
        cs.Simulation(scene, threads=1, progress=False)


@pytest.mark.parametrize("value,error", [(-0.1, ValueError), (2.5, ValueError),
                                         (float("nan"), ValueError), (None, TypeError),
                                         (True, TypeError)])
def test_conduction_checked(value, error):
    with pytest.raises(error, match="conduction"):
        cs.Scheme(conduction=value)
