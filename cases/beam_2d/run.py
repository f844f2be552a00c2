"""Free-free elastic beam in its first bending mode, 2D plane strain: period, energy loss and bending moment (METHOD sec. 1.3, 3.3, 5.4; issue 16).

A steel-like beam (E = 200 GPa, nu = 0.3, rho0 = 7850 kg/m^3, cs.LinearElastic without
yield), length L = 0.1 m and thickness H = 0.01 m (L/H = 10), free everywhere, starts
undeformed with the velocity field of its first bending mode (the finite-element mode of
pycsph.analytic.beam, rigid motion removed) at a tip amplitude of H/100. Exact (linear
elasticity): it swings at the mode's period for ever, with its mechanical energy (kinetic +
stored elastic) constant. n particles through the thickness, 10 n along. Usage: python run.py
[--n 6] [--scheme tkc-muscl] [--t-end 5.71e-4 (three periods; default two)] [--limiter vanleer]
[--artificial-stress 1] [--out FILE.png]; python run.py --table prints the README table;
python run.py --square [--n 6] runs the same beam in 3D with a square section H x H.
"""

import dataclasses
import functools
import math
import sys

import numpy as np

import pycsph as cs
from pycsph import cases
from pycsph.analytic import beam

RHO0, YOUNG, POISSON = 7850.0, 200.0e9, 0.3
G = YOUNG / (2.0 * (1.0 + POISSON))
K = YOUNG / (3.0 * (1.0 - 2.0 * POISSON))  # plane strain keeps the 3D bulk modulus
LENGTH, THICKNESS = 0.1, 0.01
AMPLITUDE = 0.01 * THICKNESS                # tip deflection of the mode
STEEL = cs.LinearElastic(rho0=RHO0, c0=math.sqrt(K / RHO0), shear_modulus=G, name="steel")
SAMPLES_PER_PERIOD = 40
FE_ELEMENTS = 40                            # along the half length of the reference's quarter


@functools.lru_cache(maxsize=None)
def reference():
    """The finite-element mode (omega converged to 1e-7, tests/python/test_analytic_beam.py)."""
    return beam.fe_mode(LENGTH, THICKNESS, YOUNG, POISSON, RHO0, nx=FE_ELEMENTS)


def lattice(n, dim=2):
    """Particle positions (N, dim) of a 10 n x n (x n in 3D: the square section) lattice filling
    the beam centred at the origin, and the particle's area (2D) or volume (3D)."""
    half = (0.5 * LENGTH,) + (0.5 * THICKNESS,) * (dim - 1)
    x, spacing = cs.lattice.cell_centres(tuple(-h for h in half), half, THICKNESS / n)
    return x, float(np.prod(spacing))


def timoshenko_square():
    """Timoshenko's omega of the free-free square section H x H (uniaxial stress: E, not E';
    kappa = 10 (1 + nu) / (12 + 11 nu)), from pycsph.analytic.beam's plane-strain equation with E'
    and kappa G rescaled to those values."""
    kappa = 10.0 * (1.0 + POISSON) / (12.0 + 11.0 * POISSON)
    squeeze = 1.0 - POISSON ** 2  # E' of E (1 - nu^2) is E; G of it is (1 - nu^2) G
    return beam.timoshenko(LENGTH, THICKNESS, YOUNG * squeeze, POISSON, RHO0, kappa=kappa / squeeze)


def mode_shape(x, m):
    """The reference mode at positions x (N, 2) with the rigid motions the particle masses m
    see in it removed (so the beam carries no momentum or angular momentum)."""
    phi = reference().displacement(x[:, :2])
    rigid = [np.c_[np.ones(len(x)), np.zeros(len(x))], np.c_[np.zeros(len(x)), np.ones(len(x))],
             np.c_[-x[:, 1], x[:, 0]]]
    for r in rigid:  # M-orthogonal on the symmetric lattice, so one pass removes all three
        phi = phi - np.sum(m[:, None] * phi * r) / np.sum(m[:, None] * r * r) * r
    # 3D: the plane-strain mode, uniform through the depth (not the square beam's own mode: its
    # Poisson contraction differs), without a z part; the rigid motions out of the plane are
    # orthogonal to it on the symmetric lattice
    return np.c_[phi, np.zeros((len(x), x.shape[1] - 2))]


def scene(n, scheme="tkc-muscl", limiter=None, artificial_stress=0.0, dim=2):
    """The beam at rest in its undeformed shape with the mode's velocity omega A phi."""
    sc = cs.Scene(dim=dim, scheme=cases.scheme(scheme, limiter=limiter,
                                               artificial_stress=artificial_stress))
    x, area = lattice(n, dim)
    m = np.full(len(x), RHO0 * area)
    v = reference().omega * AMPLITUDE * mode_shape(x, m)
    sc.add_particles(STEEL, x=x, m=m, rho=RHO0, e=0.0, v=v)
    return sc


def elastic_energy(sim):
    """Stored elastic energy sum V (p^2/(2K) + S:S/(4G)) (per unit depth)."""
    s = sim.field("S")
    ss = s[0] ** 2 + s[1] ** 2 + s[2] ** 2 + 2.0 * (s[3] ** 2 + s[4] ** 2 + s[5] ** 2)
    return float(np.sum(sim.m / sim.rho * (sim.p ** 2 / (2.0 * K) + ss / (4.0 * G))))


def midspan_moment(sim, x0, dx):
    """Bending moment -sum sigma_xx y dy over the two particle columns nearest x = 0 (their
    mean: the moment at the midspan section to O(dx^2)), per unit depth (in 3D the mean over
    the depth)."""
    centre = np.abs(x0[:, 0]) < dx
    sxx = sim.field("S")[0][centre] - sim.p[centre]
    depth = (dx / THICKNESS) ** (x0.shape[1] - 2)
    return float(-np.sum(sxx * sim.x[1][centre]) * dx / 2.0 * depth)


def crossings(t, q):
    """Times where q changes sign, linearly interpolated."""
    k = np.flatnonzero(np.sign(q[:-1]) * np.sign(q[1:]) < 0)
    return t[k] - q[k] * (t[k + 1] - t[k]) / (q[k + 1] - q[k])


@dataclasses.dataclass
class BeamRun(cases.CaseRun):
    """A finished beam run; history rows are (t/T, q/A, mechanical energy/E0, M/M_ref), with q
    the modal coordinate of the displacement and M_ref the reference's midspan moment at the
    tip amplitude A."""

    history: np.ndarray

    title = "free-free elastic beam, first bending mode"
    tag = "beam_2d"

    def setup(self):
        return (f", {self.n} particles through the thickness, {self.sim.n} particles, "
                f"{self.metrics['periods run']:g} reference periods")

    def findings(self):
        m = self.metrics
        return [
            f"period {m['period']:.5g} s against the FE reference {m['period ref']:.5g} s "
            f"(Timoshenko {m['period timoshenko']:.5g} s): error {m['period error']:+.2%}",
            f"mechanical energy lost per period {m['loss per period']:.2%}; at the end "
            f"{m['energy end']:.2%} of the initial",
            f"first peak: tip amplitude {m['amplitude peak']:.3f} A, midspan moment "
            f"{m['moment peak']:.3f} of the reference's at A",
            self.drift_line(),
        ]

    def plot(self, path):
        """Modal coordinate, mechanical energy and midspan moment against t/T (PNG)."""
        from pycsph.plot import figure as _figure, save as _save
        fig, axes = _figure(1, 1, 9.0, 4.0)
        ax = axes[0, 0]
        h = self.history
        ax.plot(h[:, 0], h[:, 1], label="q / A")
        ax.plot(h[:, 0], h[:, 2], label="mechanical energy / E0")
        ax.plot(h[:, 0], h[:, 3], label="midspan moment / M_ref")
        ax.plot(h[:, 0], np.sin(2.0 * math.pi * h[:, 0]), "k:", lw=0.8, label="exact q / A")
        ax.set_xlabel("t / T (FE reference)")
        ax.legend(fontsize="small")
        fig.suptitle(f"{self.title}, {self.scheme}, {self.n} particles through the thickness")
        return _save(fig, path)


def analyse(history, period_ref):
    """The measured numbers of a history with rows (t in s, q/A, mechanical energy/E0,
    M/M_ref): the period (twice the mean spacing of the zero crossings of q, t = 0 included:
    q starts at 0), the energy lost per reference period (from a least-squares line through
    log E against t/T) and the first peaks of q/A and |M|/M_ref (t <= T/2)."""
    t, q, energy, moment = history.T
    zeros = np.r_[0.0, crossings(t[1:], q[1:])]
    period = 2.0 * (zeros[-1] - zeros[0]) / (len(zeros) - 1) if len(zeros) > 1 else math.nan
    slope = np.polyfit(t / period_ref, np.log(energy), 1)[0]
    first = t <= 0.5 * period_ref
    return {"period": period, "loss per period": float(-np.expm1(slope)),
            "amplitude peak": float(np.max(q[first])),
            "moment peak": float(np.max(np.abs(moment[first])))}


def run(n=6, scheme="tkc-muscl", t_end=None, threads=None, progress=False, periods=2.0,
        limiter=None, artificial_stress=0.0, dim=2):
    """Run the beam with n particles through the thickness for `periods` reference periods
    (or to t_end); returns a :class:`BeamRun`. dim = 3: the square section, n x n particles
    across it, measured against the same (plane-strain) reference; :func:`square` reads its
    period against Timoshenko's for the square section."""
    ref = reference()
    t_end = periods * ref.period if t_end is None else float(t_end)
    sim = cs.Simulation(scene(n, scheme, limiter, artificial_stress, dim), threads=threads,
                        progress=progress)
    x0 = sim.x.T.copy()
    m = sim.m.copy()
    phi = mode_shape(x0, m)
    norm = np.sum(m[:, None] * phi * phi)
    dx = THICKNESS / n
    m_ref = ref.moment(0.0) * AMPLITUDE
    e0 = sim.stats()["kinetic"]

    def row():
        q = np.sum(m[:, None] * (sim.x.T - x0) * phi) / norm
        mech = sim.stats()["kinetic"] + elastic_energy(sim)
        history.append([sim.t, q / AMPLITUDE, mech / e0, midspan_moment(sim, x0, dx) / m_ref])

    history = []
    row()
    samples = max(1, int(round(SAMPLES_PER_PERIOD * t_end / ref.period)))
    timing = cases.sampled_run(sim, t_end, samples, row)
    history = np.array(history)
    metrics = analyse(history, ref.period)
    metrics.update({"period ref": ref.period, "period error": metrics["period"] / ref.period - 1.0,
                    "period timoshenko": 2.0 * math.pi / beam.timoshenko(
                        LENGTH, THICKNESS, YOUNG, POISSON, RHO0),
                    "energy end": float(history[-1, 2]), "periods run": t_end / ref.period})
    drift = sim.drift()
    errors = {"period error": metrics["period error"], "energy drift": drift["energy"]}
    variant = ([limiter] if limiter else []) + \
        ([f"artificial stress {artificial_stress:g}"] if artificial_stress else [])
    label = scheme + (f" ({', '.join(variant)})" if variant else "")
    history[:, 0] /= ref.period
    return BeamRun(n, label, sim, timing, errors, metrics, history)


def square(n=6, t_end=None, threads=1):
    """Run the 3D square-section beam (n x n particles across it, two periods or to t_end) and
    print its period against Timoshenko's for the square section and its energy loss."""
    r = run(n, t_end=t_end, threads=threads, dim=3)
    m = r.metrics
    period_ref = 2.0 * math.pi / timoshenko_square()
    print(f"square-section beam in 3D, {n} x {n} particles across it, {r.sim.n} particles, "
          f"{m['periods run']:g} plane-strain reference periods")
    print(f"period {m['period']:.5g} s against Timoshenko's for the square section "
          f"{period_ref:.5g} s: error {m['period'] / period_ref - 1.0:+.2%}")
    loss = -math.expm1(period_ref / r.metrics["period ref"] * math.log1p(-m["loss per period"]))
    print(f"mechanical energy lost per period of the square section {loss:.2%}, largest "
          f"{np.max(r.history[:, 2]):.4f} of the initial, {m['energy end']:.2%} at the end")
    print(r.drift_line())
    print(f"run time {r.timing.wall:.0f} s")


# the README table: (limiter, artificial stress) at each resolution, three periods
VARIANTS = ((None, 0.0), ("vanleer", 0.0), (None, 1.0), ("vanleer", 1.0))


def table(resolutions=(6, 10, 16), periods=3.0, threads=1):
    """Print the README table (about half an hour on one core)."""
    print("| scheme | n | period error | loss per period | energy at 3 T | q peak | moment peak | "
          "run time (s) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for n in resolutions:
        for limiter, eps in VARIANTS:
            r = run(n, threads=threads, periods=periods, limiter=limiter, artificial_stress=eps)
            m = r.metrics
            print(f"| {r.scheme} | {n} | {m['period error']:+.1%} | {m['loss per period']:.1%} | "
                  f"{m['energy end']:.1%} | {m['amplitude peak']:.3f} | {m['moment peak']:.3f} | "
                  f"{r.timing.wall:.0f} |", flush=True)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table, "square": square}))
