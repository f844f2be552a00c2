"""Verification cases: named schemes, the case registry, run timing and the result base.

A case is a directory ``<root>/<name>/`` holding ``run.py`` and ``README.md``.
The first line of the module docstring of run.py describes the case; its
``run(n=..., scheme=..., t_end=None, threads=None, progress=False, ...)``
returns a result with the attributes ``sim`` (the Simulation at the end),
``scheme`` (name), ``timing`` (:class:`Timing`), ``errors`` (dict of error
norms) and ``tag`` (file-name stem), and the methods ``lines()`` (the report,
a list of str) and ``plot(path)`` (writes a PNG, returns its path); the
results derive from :class:`CaseRun`. The root is ``$CSPH_CASES`` if set,
else the ``cases/`` directory shipped with the package.
"""

import ast
import dataclasses
import importlib.util
import os
import pathlib
import sys
import time

import numpy as np

from .progress import Span
from .scheme import Scheme

__all__ = ["SCHEMES", "scheme", "case_root", "case_names", "describe", "defaults", "load",
           "Timing", "timed_run", "sampled_run", "two_bodies", "CaseRun"]

# Named schemes (METHOD sec. 3 first-order CSPH, sec. 4 MUSCL, sec. 5 TKC; sec. 10
# integrators), all with the library's per-dimension smoothing-length factor k_h. A name means
# the same for every material: the MUSCL limiter is the materials' default (van Leer for
# fluids, minmod with strength; pycsph.Scheme) unless the name says otherwise.
SCHEMES = {
    "csph": dict(integrator="euler", reconstruction="none", correction="none"),
    "csph-rk2": dict(integrator="rk2", reconstruction="none", correction="none"),
    "muscl": dict(integrator="rk2", reconstruction="muscl", correction="none"),
    "tkc": dict(integrator="rk2", reconstruction="none", correction="tkc"),
    "tkc-muscl": dict(integrator="rk2", reconstruction="muscl", correction="tkc"),
    # fluids: minmod for the normal velocity of approaching pairs and heat conduction at half
    # Price's alpha_u = 1 (docs/theory/sod-oscillation.md, "What was shipped")
    "tkc-muscl-shock": dict(integrator="rk2", reconstruction="muscl", limiter="vanleer-shock",
                            correction="tkc", conduction=0.5),
    # the shock scheme with the two-shock contact solver, for strong shocks and cold gas, its
    # conduction only in approaching pairs (docs/theory/strong-shocks.md)
    "tkc-muscl-strong": dict(integrator="rk2", reconstruction="muscl", limiter="vanleer-shock",
                             correction="tkc", conduction=0.5, conduction_pairs="approaching",
                             solver="two-shock"),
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


def defaults(name, root=None):
    """The literal defaults of a case's ``run()`` keywords (e.g. ``{"n": 400, "scheme":
    "tkc-muscl", ...}``), read without importing it."""
    tree = ast.parse(_script(name, root).read_text())
    run = next((node for node in tree.body if isinstance(node, ast.FunctionDef)
                and node.name == "run"), None)
    if run is None:
        return {}
    args = run.args.args[len(run.args.args) - len(run.args.defaults):]
    out = {}
    for arg, value in zip(args, run.args.defaults):
        try:
            out[arg.arg] = ast.literal_eval(value)
        except ValueError:  # not a literal
            continue
    return out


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


def sampled_run(sim, t_end, samples, sample):
    """Advance a :class:`~pycsph.Simulation` to t_end in ``samples`` equal parts of time
    (each ends exactly on k t_end / samples), calling ``sample()`` after each; the
    progress line spans the whole run (:class:`pycsph.progress.Span`). Returns the
    :class:`Timing` of the parts together."""
    mode = sim.progress
    span = Span(mode, sys.stderr, sim.n, sim.t, t_end, sim.step)
    sim.progress = span
    wall = steps = 0
    try:
        for k in range(1, samples + 1):
            part = timed_run(sim, t_end * k / samples)
            wall, steps = wall + part.wall, steps + part.steps
            sample()
    finally:
        sim.progress = mode
        stats = sim.stats()
        span.close(stats, sim.drift(stats))
    return Timing(wall, steps, sim.n)


def two_bodies(sim, left):
    """Two bodies meeting along x, the first one's particles marked by the boolean array
    ``left``: their centre-of-mass velocities along x, and the gap between them (the
    second's leftmost particle minus the first's rightmost). Returns (u_left, u_right, gap)."""
    m, u, x = sim.m, sim.v[0], sim.x[0]
    u_left = np.sum((m * u)[left]) / np.sum(m[left])
    u_right = np.sum((m * u)[~left]) / np.sum(m[~left])
    return u_left, u_right, x[~left].min() - x[left].max()


@dataclasses.dataclass
class CaseRun:
    """A finished case run (the protocol of this module), the base of the case results.

    Attributes
    ----------
    n : int
        The resolution (the case's ``n``).
    scheme : str
        Name of the scheme (with the case's variant, if any).
    sim : pycsph.Simulation
        The simulation at the end.
    timing : Timing
    errors, metrics : dict
        Error norms, and further measured numbers (name: value).
    title, tag : str
        Description and file-name stem; class attributes a subclass or a case may override.

    Subclasses define :meth:`setup` (the heading after the scheme name), :meth:`findings`
    (the report lines between the heading and the run time) and ``plot(path)``.
    """

    n: int
    scheme: str
    sim: object
    timing: Timing
    errors: dict
    metrics: dict

    title = "case"
    tag = "case"

    @property
    def t(self):
        """The time reached."""
        return self.sim.t

    def setup(self):
        """Text after the scheme name in the heading (e.g. ", 400 particles")."""
        return ""

    def findings(self):
        """The report lines between the heading and the run time."""
        return []

    def lines(self):
        """The report: title, scheme and setup; the findings; the run time."""
        return [f"{self.title}: scheme {self.scheme}{self.setup()}", *self.findings(),
                self.timing.line()]

    def drift_line(self):
        """Total energy and momentum drift of the run, one line."""
        drift = self.sim.drift()
        return (f"total energy drift {drift['energy']:.1e}, momentum drift "
                f"{drift['momentum']:.1e}")
