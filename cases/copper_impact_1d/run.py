"""Elastic-plastic impact of two copper slabs at 400 m/s against the exact wave structure (METHOD sec. 14, problem 1).

Two copper slabs of 10 mm, at +200 m/s (x < 0) and -200 m/s (x > 0), meet
at x = 0 at t = 0 (1D uniaxial strain, free outer ends, p = 0, S = 0). Each
slab carries an elastic precursor to the Hugoniot elastic limit followed by
a plastic shock to rest; the run ends when the precursor has crossed a third
of a slab. Usage: python run.py [--n 1600] [--scheme tkc-muscl] [--out
FILE.png]; python run.py --table prints the README table and writes the
PNG files of this directory.
"""

import dataclasses
import pathlib
import sys

import numpy as np

import pycsph as cs
from pycsph import cases, norms
from pycsph.analytic import elastoplastic as ep

# Copper, the test-problem set of METHOD sec. 11.3: elastic-perfectly plastic, no spall cut-off.
COPPER = cs.MieGruneisen(rho0=8930.0, c0=3940.0, s=1.49, gamma0=2.0, shear_modulus=45.0e9,
                         yield_stress=90.0e6, name="copper")
EXACT_MATERIAL = ep.EPMaterial.copper()
U0 = 200.0      # speed of each slab (m/s): closing speed 400 m/s
SLAB = 10.0e-3  # slab thickness (m)
STRUCTURE = ep.impact_structure(EXACT_MATERIAL, U0)
T_END = SLAB / (3.0 * STRUCTURE.precursor.speed)  # precursor a third into each slab, 0.737 us
HERE = pathlib.Path(__file__).resolve().parent


def _crossing(x, q, level):
    """Outermost x > 0 where q (ordered in x) rises through level from below (the
    undisturbed side is q = 0 > level); linear interpolation, NaN if none."""
    below = np.flatnonzero(q <= level)
    if below.size == 0 or below[-1] + 1 >= q.size:
        return float("nan")
    i = below[-1]
    return float(x[i] + (level - q[i]) * (x[i + 1] - x[i]) / (q[i + 1] - q[i]))


def _mean(q, volume, mask):
    return float(np.sum(q[mask] * volume[mask]) / np.sum(volume[mask])) if mask.any() else float("nan")


@dataclasses.dataclass
class ImpactRun(cases.CaseRun):
    """A finished impact run compared with the exact structure.

    x, volume, sigma, u: particle positions, volumes m/rho, sigma_xx = -p + S_xx
    and velocity, sorted by x; exact: ep.ImpactProfile at x; errors: L1 of
    sigma_xx (relative to |plateau|) and of u (relative to u0) over |x| <= SLAB/2;
    metrics: measured plateau, precursor and front positions (see README.md).
    """

    x: np.ndarray
    volume: np.ndarray
    sigma: np.ndarray
    u: np.ndarray
    exact: ep.ImpactProfile

    title = "copper impact, 400 m/s"
    tag = "copper_impact_1d"

    def setup(self):
        return (f" (limiter {self.sim.core.config()['limiter']}), {self.n} particles across "
                f"2 x {SLAB * 1e3:g} mm (dx = {2 * SLAB / self.n * 1e6:.4g} um), "
                f"t = {self.t * 1e6:.4g} us")

    def findings(self):
        m = self.metrics
        return [
            f"plateau sigma_xx {m['plateau'] / 1e9:.4f} GPa (exact "
            f"{STRUCTURE.final.sigma_xx / 1e9:.4f}, error {m['plateau error']:+.2%})",
            f"precursor sigma_xx {m['precursor'] / 1e9:.4f} GPa (exact "
            f"{STRUCTURE.hel.sigma_xx / 1e9:.4f}, error {m['precursor error']:+.1%})",
            f"fronts (half-jump crossings, worst side): precursor {m['precursor front error']:+.2%}, "
            f"plastic {m['plastic front error']:+.2%}",
            f"L1 error over |x| <= {SLAB / 2 * 1e3:g} mm: sigma_xx/|plateau| "
            f"{self.errors['sigma_xx']:.3e}, u/u0 {self.errors['u']:.3e}",
            f"energy drift {self.sim.drift()['energy']:.1e}",
        ]

    def plot(self, path):
        """sigma_xx and velocity against the exact solution, whole slabs and near the right fronts."""
        return plot_profiles(path, [self], f"{self.title}, {self.scheme}, {self.n} particles, "
                             f"t = {self.t * 1e6:.3g} us")


def measure(x, sigma, u, volume, t):
    """Errors and metrics of sorted particle profiles at time t (README.md, "Measures")."""
    exact = ep.sample(EXACT_MATERIAL, U0, x, t)
    hel, final = STRUCTURE.hel.sigma_xx, STRUCTURE.final.sigma_xx
    x_e, x_p = STRUCTURE.precursor.speed * t, STRUCTURE.plastic.speed * t
    r = np.abs(x)
    plateau = _mean(sigma, volume, (r > 0.2 * x_p) & (r < 0.8 * x_p))
    width = x_e - x_p
    precursor = _mean(sigma, volume, (r > x_p + width / 3.0) & (r < x_p + 2.0 * width / 3.0))
    front = {"precursor": [], "plastic": []}
    for side in (1.0, -1.0):
        keep = side * x > 0.0
        xs, qs = side * x[keep], sigma[keep]
        order = np.argsort(xs)
        xs, qs = xs[order], qs[order]
        front["precursor"].append(_crossing(xs, qs, 0.5 * hel) / x_e - 1.0)
        front["plastic"].append(_crossing(xs, qs, 0.5 * (hel + final)) / x_p - 1.0)
    worst = {k: max(v, key=abs) for k, v in front.items()}
    window = r <= SLAB / 2.0
    errors = {"sigma_xx": norms.l1((sigma - exact.sigma_xx)[window], volume[window]) / abs(final),
              "u": norms.l1((u - exact.u)[window], volume[window]) / U0}
    metrics = {"plateau": plateau, "plateau error": plateau / final - 1.0,
               "precursor": precursor, "precursor error": precursor / hel - 1.0,
               "precursor front error": worst["precursor"],
               "plastic front error": worst["plastic"]}
    return exact, errors, metrics


def scene(n, scheme="tkc-muscl", limiter=None):
    """The two slabs with n particles in all (n/2 per slab, equal spacing); scheme a name of
    pycsph.cases.SCHEMES (with the MUSCL limiter, default the solids' minmod) or a Scheme."""
    if n < 2 or n % 2:
        raise ValueError(f"n = {n} must be an even number of particles (n/2 per slab)")
    sc = cs.Scene(dim=1, scheme=cases.scheme(scheme, limiter=limiter)
                  if isinstance(scheme, str) else scheme)
    dx = 2.0 * SLAB / n
    sc.add_block(COPPER, lo=(-SLAB,), hi=(0.0,), rho=COPPER.rho0, p=0.0, v=(U0,), dx=dx)
    sc.add_block(COPPER, lo=(0.0,), hi=(SLAB,), rho=COPPER.rho0, p=0.0, v=(-U0,), dx=dx)
    return sc


def run(n=1600, scheme="tkc-muscl", t_end=None, threads=None, progress=False, limiter=None):
    """Run the impact with n particles and a scheme name of pycsph.cases.SCHEMES (MUSCL with
    the limiter given, default the solids' minmod); returns an :class:`ImpactRun`."""
    t_end = T_END if t_end is None else float(t_end)
    sim = cs.Simulation(scene(n, scheme, limiter), threads=threads, progress=progress)
    timing = cases.timed_run(sim, t_end)
    x = sim.x[0]
    order = np.argsort(x)
    x = x[order]
    sigma = (sim.field("S")[0] - sim.p)[order]
    u = sim.v[0][order]
    volume = (sim.m / sim.rho)[order]
    exact, errors, metrics = measure(x, sigma, u, volume, sim.t)
    return ImpactRun(n, scheme, sim, timing, errors, metrics, x, volume, sigma, u, exact)


def plot_profiles(path, runs, title):
    """sigma_xx (GPa) and u (m/s) of one or more runs against the exact solution (PNG)."""
    from pycsph.plot import figure as _figure, save as _save
    fig, axes = _figure(2, 2, 11.0, 7.0)
    t = runs[0].t
    x_e = STRUCTURE.precursor.speed * t
    fine = np.linspace(-SLAB, SLAB, 4001)
    zoom = np.linspace(0.8 * STRUCTURE.plastic.speed * t, 1.15 * x_e, 2001)
    colours = ("tab:red", "tab:blue", "tab:green")
    for col, xs in enumerate((fine, zoom)):
        exact = ep.sample(EXACT_MATERIAL, U0, xs, t)
        for row, (key, scale, label) in enumerate((("sigma_xx", 1e-9, "sigma_xx (GPa)"),
                                                   ("u", 1.0, "velocity (m/s)"))):
            ax = axes[row, col]
            ax.plot(xs * 1e3, getattr(exact, key) * scale, "k-", lw=1.0, label="exact")
            for run_, colour in zip(runs, colours):
                keep = (run_.x >= xs[0]) & (run_.x <= xs[-1])
                q = run_.sigma if key == "sigma_xx" else run_.u
                ax.plot(run_.x[keep] * 1e3, q[keep] * scale, ".-", ms=2.5, lw=0.4, color=colour,
                        label=f"{run_.scheme}, {run_.n}")
            ax.set_xlabel("x (mm)")
            ax.set_ylabel(label)
            if col == 1 and key == "sigma_xx":
                lo = STRUCTURE.hel.sigma_xx * scale
                ax.set_ylim(6.0 * lo, -1.5 * lo)
                ax.set_title("fronts of the right slab")
            if col == 1 and key == "u":
                ax.set_ylim(-U0 - 2.0, -U0 + 10.0)
    axes[0, 0].legend(loc="best", fontsize="small")
    fig.suptitle(title)
    return _save(fig, path)


def plot_convergence(path, table_rows):
    """L1(sigma_xx)/|plateau| against particles along x, one line per scheme (log-log, PNG)."""
    from pycsph.plot import figure as _figure, save as _save
    fig, axes = _figure(1, 1, 6.0, 4.5)
    ax = axes[0, 0]
    for name, marker in (("csph", "o-"), ("tkc-muscl", "s-")):
        rows = [r for r in table_rows if r.scheme == name]
        ax.loglog([r.n for r in rows], [r.errors["sigma_xx"] for r in rows], marker,
                  label={"csph": "CSPH (Euler)", "tkc-muscl": "TKC-MUSCL (minmod, RK2)"}[name])
    ax.set_xlabel("particles along x")
    ax.set_ylabel("L1(sigma_xx) / |sigma_plateau|")
    ax.set_title(f"copper impact 400 m/s, t = {table_rows[0].t * 1e6:.3g} us")
    ax.grid(True, which="both", lw=0.3)
    ax.legend()
    return _save(fig, path)


def table(schemes=("csph", "tkc-muscl"), resolutions=(400, 800, 1600, 3200, 6400), threads=1,
          directory=HERE):
    """Print the README table; write l1_convergence.png and profiles.png into directory."""
    print("| scheme | particles | dx (um) | plateau (GPa) | error | precursor (GPa) | error | "
          "precursor front | plastic front | L1(sigma_xx) | order | run time (s) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    done = []
    for name in schemes:
        previous = None
        for n in resolutions:
            r = run(n, name, threads=threads)
            order = "" if previous is None else \
                f"{norms.convergence_order(previous.n, previous.errors['sigma_xx'], n, r.errors['sigma_xx']):.2f}"
            previous = r
            m = r.metrics
            print(f"| {name} | {n} | {2 * SLAB / n * 1e6:.3g} | {m['plateau'] / 1e9:.4f} | "
                  f"{m['plateau error']:+.2%} | {m['precursor'] / 1e9:.4f} | "
                  f"{m['precursor error']:+.1%} | {m['precursor front error']:+.2%} | "
                  f"{m['plastic front error']:+.2%} | {r.errors['sigma_xx']:.3e} | {order} | "
                  f"{r.timing.wall:.2f} |", flush=True)
            done.append(r)
    print(f"wrote {plot_convergence(pathlib.Path(directory) / 'l1_convergence.png', done)}")
    pick = [r for r in done if r.n == 1600] or done[-len(schemes):]
    title = f"copper impact 400 m/s, t = {pick[0].t * 1e6:.3g} us"
    print(f"wrote {plot_profiles(pathlib.Path(directory) / 'profiles.png', pick, title)}")
    return done


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table}))
