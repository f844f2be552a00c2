"""The verdicts of cases/poiseuille_pipe_rz/README.md, coarse (20 particles across the radius,
to t = 0.1125 s; the README's rows at n = 20 and 40 run to the steady state):

- the start-up pipe flow with the physical viscosity and the wall of prescribed particles, control
  off at eta_num / eta = 0.1, within 0.5 % of the peak at the three times (measured 0.06 / 0.17 /
  0.38 %);
- with the control at eta_num / eta = 1, within 0.4 % (measured 0.04 / 0.14 / 0.23 %; without it
  1.25 / 1.80 / 2.56 %);
- the largest error is the rings nearest the axis, which lag the exact centre-line velocity by
  as much (the first column's mean error bounded alike)."""

import pytest

from pycsph import cases

pipe = cases.load("poiseuille_pipe_rz")


# (the run with the control is marked slow: 6 s in the release build, 50 s under the sanitizers)
@pytest.mark.parametrize("ratio, control, bound", [(0.1, "off", 0.005),
                                                   pytest.param(1.0, "on", 0.004, marks=pytest.mark.slow)])
def test_start_up_pipe_flow(ratio, control, bound):
    run = pipe.run(20, "tkc-muscl", t_end=0.1125, threads=1, ratio=ratio, control=control)
    assert [t for t, _, _ in run.samples] == [0.0225, 0.045, 0.1125]
    assert max(e for _, e, _ in run.samples) <= bound
    assert max(abs(a) for _, _, a in run.samples) <= bound
    assert run.sim.core.pair_loop()["compiled"]
