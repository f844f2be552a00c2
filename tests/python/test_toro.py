"""Toro's Riemann problems (cases/toro_1d) run to their end times.

Bounds: the L1(rho) measured at n = 200 for cases/toro_1d/README.md with
15 % headroom (deterministic runs; the headroom absorbs compiler and platform
differences), and density and pressure that stay positive and finite.
"""

import pathlib

import numpy as np
import pytest

from pycsph import cases

TORO = cases.load("toro_1d", pathlib.Path(__file__).resolve().parents[2] / "cases")
HEADROOM = 1.15

# measured L1(rho) at n = 200
MEASURED = {
    "tkc-muscl": {1: 5.572e-3, 2: 1.580e-2, 3: 5.134e-2, 4: 4.905e-2, 5: 2.570e-1},
    "tkc-muscl-shock": {1: 6.955e-3, 2: 1.713e-2, 3: 5.414e-2, 4: 5.021e-2, 5: 3.550e-1},
    "csph": {2: 6.344e-2, 3: 4.342e-1, 4: 3.737e-1, 5: 2.740},
}


@pytest.mark.parametrize("scheme,test", [(s, t) for s in MEASURED for t in MEASURED[s]])
def test_runs_to_the_end_time(scheme, test):
    r = TORO.run(test, 200, scheme, threads=1)
    assert r.t == TORO.TESTS[test].t_end
    for key in ("rho", "p", "e"):
        values = r.sim.field(key)
        assert np.all(np.isfinite(values)) and values.min() > 0.0, key
    assert r.errors["rho"] < HEADROOM * MEASURED[scheme][test]


def test_near_vacuum_density_tkc_muscl():
    # test 2: the exact minimum is rho = 0.02185 at x = 0.5; measured 0.0417 at n = 200 and
    # 0.0295 at n = 400: the smeared minimum must approach it from above
    low = [TORO.run(2, n, "tkc-muscl", threads=1).metrics["min rho"] for n in (200, 400)]
    assert 0.02185 < low[1] < low[0] < HEADROOM * 0.0417


def test_unknown_test_number():
    with pytest.raises(ValueError, match="test = 6"):
        TORO.run(6)
