"""Verification cases: named schemes, the case registry and run timing.

A case is a directory ``<root>/<name>/`` holding ``run.py`` and ``README.md``.
The first line of the module docstring of run.py describes the case; its
``run(n=..., scheme=..., t_end=None, threads=None, progress=False, ...)``
returns a result with the attributes ``sim`` (the Simulation at the end),
``scheme`` (name), ``timing`` (:class:`Timing`), ``errors`` (dict of error
norms) and ``tag`` (file-name stem), and the methods ``lines()`` (the report,
a list of str) and ``plot(path)`` (writes a PNG, returns its path). The root
is ``$CSPH_CASES`` if set, else the ``cases/`` directory shipped with the
package.
"""

import ast
import dataclasses
import importlib.util
import os
import pathlib
import time

from .scheme import Scheme

__all__ = ["SCHEMES", "scheme", "case_root", "case_names", "describe", "load", "Timing",
           "timed_run"]

# Named schemes (METHOD sec. 3 first-order CSPH, sec. 4 MUSCL, sec. 5 TKC; sec. 10
# integrators), all with the library's per-dimension smoothing-length factor k_h.
SCHEMES = {
    "csph": dict(integrator="euler", reconstruction="none", correction="none"),
    "csph-rk2": dict(integrator="rk2", reconstruction="none", correction="none"),
    "muscl": dict(integrator="rk2", reconstruction="muscl", limiter="vanleer", correction="none"),
    "tkc": dict(integrator="rk2", reconstruction="none", correction="tkc"),
    "tkc-muscl": dict(integrator="rk2", reconstruction="muscl", limiter="vanleer",
                      correction="tkc"),
    # fluids: minmod for the normal velocity of approaching pairs and heat conduction at half
    # Price's alpha_u = 1 (docs/theory/sod-oscillation.md, "What was shipped")
    "tkc-muscl-shock": dict(integrator="rk2", reconstruction="muscl", limiter="vanleer-shock",
                            correction="tkc", conduction=0.5),
}


def scheme(name, **overrides):
    """The :class:`~pycsph.Scheme` of a name in :data:`SCHEMES`, with optional overrides."""
    if name not in SCHEMES:
        raise ValueError(f"unknown scheme {name!r}; choose one of {', '.join(SCHEMES)}")
    return Scheme(**{**SCHEMES[name], **overrides})


def case_root():
    """Directory holding the case directories."""
    env = os.environ.get("CSPH_CASES")
    root = pathlib.Path(env) if env else pathlib.Path(__file__).with_name("_cases")
    if not root.is_dir():
        raise FileNotFoundError(f"no case directory {root}: set CSPH_CASES to the cases/ "
                                "directory of a csph checkout")
    return root


def case_names(root=None):
    """Names of the cases (directories with a run.py), sorted."""
    root = case_root() if root is None else pathlib.Path(root)
    return sorted(d.name for d in root.iterdir() if (d / "run.py").is_file())


def _script(name, root):
    root = case_root() if root is None else pathlib.Path(root)
    path = root / name / "run.py"
    if not path.is_file():
        raise ValueError(f"unknown case {name!r}; cases: {', '.join(case_names(root))}")
    return path


def describe(name, root=None):
    """First line of a case's docstring, read without importing it."""
    doc = ast.get_docstring(ast.parse(_script(name, root).read_text())) or ""
    return doc.strip().splitlines()[0] if doc.strip() else ""


def load(name, root=None):
    """Import a case's run.py as a module (``module.run(...)`` runs it)."""
    path = _script(name, root)
    spec = importlib.util.spec_from_file_location(f"csph_case_{name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@dataclasses.dataclass(frozen=True)
class Timing:
    """Wall time of a run and its throughput."""

    wall: float
    steps: int
    particles: int

    @property
    def rate(self):
        """Particle-steps per second."""
        return self.particles * self.steps / self.wall if self.wall > 0 else float("inf")

    def line(self):
        """One line: wall time, steps, particles, particle-steps/s."""
        return (f"run time {self.wall:.3g} s, {self.steps} steps of {self.particles} particles, "
                f"{self.rate:.3g} particle-steps/s")


def timed_run(sim, t_end):
    """Advance a :class:`~pycsph.Simulation` to t_end; returns its :class:`Timing`."""
    step0, start = sim.step, time.perf_counter()
    sim.run(t_end)
    return Timing(time.perf_counter() - start, sim.step - step0, sim.n)

