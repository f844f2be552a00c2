"""Start-up axial Poiseuille flow in a pipe, axisymmetric r-z (METHOD 6.1, 7.4, 14 problem 4; issue 19).

A pipe 0 < r < R = 0.5e-3 m of a fluid with rho = 1e3 kg/m^3 and nu = 1e-6 m^2/s at rest, the
body force G = 1.6e-4 m/s^2 along the axis z switched on at t = 0, so that the steady peak
G R^2 / (4 nu) is 1e-5 m/s (the plane channel's Morris, Fox & Zhu 1997 parameters, cases/couette_2d).
n particles across the radius (the rings r_i = (i + 1/2) R / n), periodic along z over 8
spacings, the wall WALL_LAYERS columns of prescribed particles at rest beyond r = R, the axis the
mirror boundary of r-z (METHOD 7.5). The fluid is cs.LinearElastic (no background pressure) with
the sound speed chosen so that the scheme's estimated numerical viscosity (METHOD 6.2,
pycsph.viscosity) is `ratio` times the physical one. Exact: pycsph.analytic.pipe. Measured:
max |u - u_exact| / u_peak over the fluid particles at t = 0.0225, 0.045, 0.1125 s and t_end,
and the rings of the first column (nearest the axis) against the exact u there. Usage:
python run.py [--n 20] [--ratio 0.1] [--scheme tkc-muscl] [--t-end 0.5] [--control off|on]
[--out FILE.png]; python run.py --table prints the README table.
"""

import dataclasses
import sys

import numpy as np

import pycsph as cs
from pycsph import cases
from pycsph.analytic import pipe
from pycsph.viscosity import lattice_coefficient

R, RHO, NU = 0.5e-3, 1e3, 1e-6
ETA = RHO * NU
FORCE = 1.6e-4           # G: the steady peak G R^2 / (4 nu) = 1e-5 m/s
PEAK = FORCE * R * R / (4.0 * NU)
WALL_LAYERS = 4          # more than the kernel's reach 2 h = 3.1 dx at k_h = 1.55
PERIOD = 8               # spacings along z
TIMES = (0.0225, 0.045, 0.1125)
T_END = 0.5              # 11.6 diffusion times R^2 / (lambda_1^2 nu): steady to 1e-5 of the peak
K_H = 1.55               # the library's 2D (and r-z) default


def sound_speed(n, ratio, k_h=K_H):
    """The sound speed whose first-order estimate eta_num = c_d rho c h is ratio * eta."""
    return ratio * ETA / (lattice_coefficient(2, k_h) * RHO * k_h * R / n)


def scene(n, ratio=0.1, scheme="tkc-muscl", control="off"):
    """The pipe at rest, its wall as prescribed particles at rest, the body force along z."""
    fluid = cs.LinearElastic(rho0=RHO, c0=sound_speed(n, ratio), viscosity=ETA, name="fluid")
    sc = cs.Scene(geometry="rz", scheme=cases.scheme(scheme, k_h=K_H, viscosity_control=control))
    dx = R / n
    length = PERIOD * dx
    sc.set_boundary(1, "periodic", "periodic", bounds=(0.0, length))
    sc.add_block(fluid, (0.0, 0.0), (R, length), rho=RHO, e=0.0, dx=dx)
    sc.add_block(cs.Prescribed(fluid, name="wall"), (R, 0.0), (R + WALL_LAYERS * dx, length), rho=RHO, e=0.0, dx=dx)
    sc.gravity = (0.0, FORCE)
    return sc


def profile_error(sim):
    """max |u - u_exact| / u_peak over the fluid particles, and the first column's mean
    (u - u_exact) / u_peak (the rings nearest the axis)."""
    fluid = sim.mat == 0
    r, u = sim.x[0][fluid], sim.v[1][fluid]
    diff = (u - pipe.poiseuille(r, sim.t, R, FORCE, NU)) / PEAK
    first = r < r.min() + 0.5 * R / (np.count_nonzero(fluid) / PERIOD)
    return float(np.max(np.abs(diff))), float(np.mean(diff[first]))


@dataclasses.dataclass
class PipeRun(cases.CaseRun):
    """A finished pipe run; samples are (t, max error / peak, first column's error / peak)."""

    ratio: float
    samples: list
    control: str = "off"

    title = "start-up pipe Poiseuille flow (r-z)"
    tag = "poiseuille_pipe_rz"

    def setup(self):
        return (f", {self.n} particles across the radius, eta_num / eta = {self.ratio:g} "
                f"(c = {self.metrics['c']:.4g} m/s), viscosity control {self.control}")

    def findings(self):
        m = self.metrics
        return [", ".join(f"t = {t:.4g}: {e:.2%}" for t, e, _ in self.samples) + " (max |u - u_exact| / u_peak)",
                ", ".join(f"t = {t:.4g}: {a:+.2%}" for t, _, a in self.samples)
                + " (the first column, r = dx / 2: mean (u - u_exact) / u_peak)",
                f"at t = {self.t:.4g}: largest u {m['u max']:.4g} of the exact {m['u max exact']:.4g}; "
                f"effective viscosity from the profile's curvature {m['eta eff']:.4f} eta (steady state only)"]

    def plot(self, path):
        """u(r) against the exact profile (PNG)."""
        from pycsph.plot import figure as _figure, save as _save
        fig, axes = _figure(1, 1, 6.0, 4.5)
        ax = axes[0, 0]
        fluid = self.sim.mat == 0
        rs = np.linspace(0.0, R, 401)
        ax.plot(self.sim.x[0][fluid], self.sim.v[1][fluid], ".", ms=3, label="csph")
        ax.plot(rs, pipe.poiseuille(rs, self.sim.t, R, FORCE, NU), "k-", lw=0.8, label="exact")
        ax.set_xlabel("r (m)")
        ax.set_ylabel("u_z (m/s)")
        ax.legend(fontsize="small")
        fig.suptitle(f"pipe, {self.scheme}, n = {self.n}, eta_num/eta = {self.ratio:g}, control {self.control}, "
                     f"t = {self.sim.t:.3g} s")
        return _save(fig, path)


def run(n=20, scheme="tkc-muscl", t_end=None, threads=None, progress=False, ratio=0.1, control="off"):
    """The pipe run; the error is sampled at TIMES (those before t_end) and at t_end."""
    t_end = T_END if t_end is None else float(t_end)
    sim = cs.Simulation(scene(n, ratio, scheme, control), threads=threads, progress=progress)
    samples, wall, steps = [], 0.0, 0
    for t in [t for t in TIMES if t < t_end] + [t_end]:
        part = cases.timed_run(sim, t)
        wall, steps = wall + part.wall, steps + part.steps
        samples.append((t, *profile_error(sim)))
    fluid = sim.mat == 0
    r, u = sim.x[0][fluid], sim.v[1][fluid]
    ue = pipe.poiseuille(r, sim.t, R, FORCE, NU)
    a, _ = np.linalg.lstsq(np.c_[R * R - r * r, np.ones_like(r)], u, rcond=None)[0]  # u = a (R^2 - r^2) + b
    metrics = {"c": sound_speed(n, ratio), "u max": float(u.max()), "u max exact": float(ue.max()),
               "eta eff": float(RHO * FORCE / (4.0 * a) / ETA)}
    errors = {f"t={t:g}": e for t, e, _ in samples}
    return PipeRun(n, scheme, sim, cases.Timing(wall, steps, sim.n), errors, metrics, ratio, samples, control)


def table(ratios=(0.1, 1.0), controls=("off", "on"), ns=(20, 40), scheme="tkc-muscl", t_end=None, threads=1):
    """Print the README table: per ratio, control and n the error at the sample times and at t_end
    (default T_END, the steady state), the convergence order from the previous n, the first
    column's error at t_end and the steady effective viscosity."""
    t_end = T_END if t_end is None else float(t_end)
    times = [t for t in TIMES if t < t_end] + [t_end]
    print("| control | eta_num / eta | n | " + " | ".join(f"t = {t:g}" for t in times)
          + " | order (each time) | first column at t_end | eta_eff / eta | run time (s) |")
    print("|---|---:|---:|" + "---:|" * len(times) + "---|---:|---:|---:|")
    for control in controls:
        for ratio in ratios:
            previous = None
            for n in ns:
                r = run(n, scheme, t_end=t_end, threads=threads, ratio=ratio, control=control)
                errs = [e for _, e, _ in r.samples]
                order = ("-" if previous is None else
                         " / ".join(f"{np.log(p / e) / np.log(n / previous[0]):.2f}" for p, e in zip(previous[1], errs)))
                print(f"| {control} | {ratio:g} | {n} | " + " | ".join(f"{e:.2%}" for e in errs)
                      + f" | {order} | {r.samples[-1][2]:+.2%} | {r.metrics['eta eff']:.4f} | {r.timing.wall:.1f} |",
                      flush=True)
                previous = (n, errs)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table}))
