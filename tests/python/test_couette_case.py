"""The verdicts of cases/couette_2d/README.md's table at eta_num / eta = 10, coarse: 20 particles
across instead of 40 (the sound speed follows, so the scheme's estimated viscosity is still ten
times the physical one). With the viscosity control (METHOD 6.3) TKC-MUSCL stays within 3 % of the
peak velocity to t = 0.1125 s (measured at n = 20: Couette 2.46 / 1.18 / 0.58 %, Poiseuille
1.08 / 1.28 / 1.47 %; 2 % is the verdict at n = 40, where the Couette start-up's boundary layer at
t = 0.0225 s has six spacings instead of three), without it Couette is 21.7 % off at t = 0.0225 s
and its profile is that of about twice the physical viscosity (measured nu fit 1.997: the
first-order pairs with the plates and MUSCL's residual)."""

import pytest

from pycsph import cases

channel = cases.load("couette_2d")


@pytest.mark.parametrize("flow", ["couette", "poiseuille"])
def test_ratio_10_with_the_control(flow):
    on = channel.run(20, "tkc-muscl", t_end=0.1125, threads=1, flow=flow, ratio=10.0, control="on")
    assert [t for t, _ in on.samples] == [0.0225, 0.045, 0.1125]
    assert max(error for _, error in on.samples) <= 0.03


def test_ratio_10_without_the_control():
    off = channel.run(20, "tkc-muscl", t_end=0.0225, threads=1, flow="couette", ratio=10.0, control="off")
    assert off.samples[0][1] > 0.15
    assert off.metrics["nu fit"] == pytest.approx(2.0, abs=0.2)
