"""Candidates for the default scheme on every case of cases/: does it finish, and how accurate is it.

Runs each case's run() at a moderate resolution with the current default
(first-order CSPH with RK2, "csph-rk2") and with TKC-MUSCL under both limiters
(van Leer "tkc-muscl", minmod "tkc-muscl-minmod"), one thread, and writes
benchmarks/results/verification_default_scheme.csv: case, variant, scheme,
limiter, status ("ok" or the exception), the case's error norms and metrics
(JSON), run time. Cases whose run() takes a limiter (the strength cases) get it
through run(limiter=...); the gas cases' tkc-muscl is van Leer, and minmod is the
registered name tkc-muscl-minmod.

Usage: python benchmarks/verification/default_scheme.py [--cases ...]
"""

import argparse
import inspect
import json
import math
import sys

from _common import RESULTS, Table, environment, load_case

CSV = RESULTS / "verification_default_scheme.csv"
FIELDS = ("case", "variant", "scheme", "limiter", "n", "particles", "status", "errors", "metrics",
          "wall_s")
CANDIDATES = (("csph-rk2", "vanleer"), ("tkc-muscl", "vanleer"), ("tkc-muscl", "minmod"))
# case -> list of (variant label, run keyword arguments)
RUNS = {
    "sod_1d": [("equal spacing", dict(n=400)), ("equal mass", dict(n=400, equal_mass=True))],
    "toro_1d": [(f"test {k}", dict(test=k, n=400)) for k in range(1, 6)],
    "sod_cylindrical_2d": [("lattice", dict(n=50))],
    "sod_cylindrical_3d": [("lattice", dict(n=20)), ("jittered 30%", dict(n=20, jitter=0.3))],
    "copper_impact_1d": [("", dict(n=1600))],
    "elastic_wave": [("", dict(n=400))],
    "rings_2d": [("", dict(n=5))],
}


def _plain(value):
    """JSON-friendly copy of a metrics value (numpy scalars, bools, non-finite floats)."""
    if isinstance(value, (bool, int, str)) or value is None:
        return value
    try:
        f = float(value)
    except (TypeError, ValueError):
        return str(value)
    return f if math.isfinite(f) else str(f)


def run_one(module, scheme, limiter, kwargs):
    kwargs = dict(kwargs, scheme=scheme, threads=1)
    if "limiter" in inspect.signature(module.run).parameters:
        kwargs["limiter"] = limiter
    elif limiter == "minmod" and scheme == "tkc-muscl":
        kwargs["scheme"] = "tkc-muscl-minmod"  # registered by _common
    return module.run(**kwargs)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", nargs="+", default=list(RUNS))
    args = parser.parse_args(argv)
    table = Table(CSV, FIELDS, append=True)
    print(environment(), flush=True)
    for name in args.cases:
        module = load_case(name)
        for variant, kwargs in RUNS[name]:
            for scheme, limiter in CANDIDATES:
                if scheme == "csph-rk2" and limiter != "vanleer":
                    continue
                row = dict(case=name, variant=variant, scheme=scheme,
                           limiter=limiter if "muscl" in scheme else "", n=kwargs.get("n", ""))
                try:
                    r = run_one(module, scheme, limiter, kwargs)
                except Exception as err:  # noqa: BLE001 - a failure is a result here
                    row["status"] = f"{type(err).__name__}: {err}"
                else:
                    row.update(status="ok", particles=r.sim.n, wall_s=f"{r.timing.wall:.2f}",
                               errors=json.dumps({k: _plain(v) for k, v in r.errors.items()}),
                               metrics=json.dumps({k: _plain(v) for k, v in r.metrics.items()}))
                table.add(row)
                print(" | ".join(str(row.get(k, "")) for k in FIELDS), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
