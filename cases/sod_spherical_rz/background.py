"""The background pressure on the shock rows: do shocks lose with background_pressure = p_ambient?

Runs the spherical Sod of this case (run.py, r-z, n = 50 and 100) and the 1D Sod tube
(cases/sod_1d, n = 400) with the scheme's background_pressure 0 and 0.1 (the ambient pressure of
both, the lowest of their flows), and prints the case reports' numbers: the shock radius, L1(rho)
and L1(p), in r-z also L1(rho) by distance from the axis (axis.py). Noh's ambient pressure is
zero, so its only admissible background pressure is 0 (the default) and it is not run.
Usage: python background.py [--scheme tkc-muscl] [--n 50 100]
"""

import pathlib
import sys

import pycsph.cases as cases

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import axis  # noqa: E402
import run as sphere  # noqa: E402

P_AMBIENT = 0.1


def with_background(p_ref):
    """Make cases.scheme (which the case scripts call by name) add background_pressure = p_ref."""
    plain = getattr(cases.scheme, "plain", cases.scheme)

    def scheme(name, **over):
        return plain(name, **{"background_pressure": p_ref, **over})

    scheme.plain = plain
    cases.scheme = scheme


def sod_1d(name, n=400):
    """The 1D Sod case's errors (cases/sod_1d/run.py) with the scheme of cases.scheme(name)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("sod_1d_run", HERE.parent / "sod_1d" / "run.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    r = module.run(n, cases.scheme(name), threads=1)
    return r.errors


def main(argv):
    name = argv[argv.index("--scheme") + 1] if "--scheme" in argv else "tkc-muscl"
    ns = [int(a) for a in argv[argv.index("--n") + 1:]] if "--n" in argv else [50, 100]
    ref = sphere.reference()
    for p_ref in (0.0, P_AMBIENT):
        with_background(p_ref)
        for n in ns:
            r = sphere.run(n, name, threads=1, ref=ref)
            bands = axis.axis_region(n, name, ref=ref)["l1"]
            print(f"spherical Sod r-z {name} n = {n}, background_pressure {p_ref}: "
                  + ", ".join(f"{k} {v:.4e}" for k, v in {**r.errors, **r.metrics}.items() if isinstance(v, float))
                  + f"; steps {r.sim.step}; L1(rho) by band " + ", ".join(f"{v:.2e}" for v in bands.values()),
                  flush=True)
        errors = sod_1d(name)
        print(f"Sod 1D {name} n = 400, background_pressure {p_ref}: "
              + ", ".join(f"{k} {v:.4e}" for k, v in errors.items() if isinstance(v, float)), flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
