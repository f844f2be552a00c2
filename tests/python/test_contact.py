"""Open interfaces between bodies (cases/bar_rebound_1d, docs/theory/contact.md): two elastic
bars collide and part with their velocities reversed (exact: -V and +V at t = 2L/C_l); with
bonded interfaces they stick.

Bounds: the rebound deficit 1 - u/V measured for cases/bar_rebound_1d/README.md with 10 %
headroom (deterministic runs), its decrease with resolution, conservation to round-off.
"""

import pathlib

import pytest

from pycsph import cases

BARS = cases.load("bar_rebound_1d", pathlib.Path(__file__).resolve().parents[2] / "cases")
HEADROOM = 1.1
# measured 1 - rebound/V at 50, 100, 200 particles per bar
DEFICIT = {"csph": (1.52e-1, 1.09e-1, 7.72e-2), "tkc-muscl": (6.61e-2, 4.16e-2, 2.64e-2)}
RESOLUTIONS = (50, 100, 200)


@pytest.fixture(scope="module", params=list(DEFICIT))
def rebounds(request):
    return request.param, [BARS.run(n, request.param, threads=1) for n in RESOLUTIONS]


def test_bars_rebound_and_part(rebounds):
    name, runs = rebounds
    for r, measured in zip(runs, DEFICIT[name]):
        assert r.errors["rebound"] < HEADROOM * measured
        assert abs(r.metrics["rebound right"] - r.metrics["rebound"]) < 1e-9  # symmetric
        assert r.metrics["gap end/dx"] > 0.9 * r.metrics["gap exact/dx"]    # flying apart
        assert abs(r.errors["energy drift"]) < 1e-12
        assert abs(r.errors["momentum drift"]) < 1e-12


def test_rebound_converges(rebounds):
    _, runs = rebounds
    deficits = [r.errors["rebound"] for r in runs]
    assert deficits[0] > deficits[1] > deficits[2] > 0.0


def test_bonded_bars_stick():
    r = BARS.run(100, "tkc-muscl", threads=1, interfaces="bonded")
    assert r.metrics["gap end/dx"] < 0.5 * r.metrics["gap exact/dx"]
    assert r.metrics["rebound"] < 0.0  # pulled back together
