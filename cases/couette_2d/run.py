"""Start-up Couette and plane Poiseuille flow between no-slip walls of prescribed particles, 2D (METHOD sec. 6.1, 14 problem 4; issue 19).

Morris, Fox & Zhu (1997): a channel 0 < y < L = 1e-3 m of a fluid with rho = 1e3 kg/m^3 and
nu = 1e-6 m^2/s at rest; Couette: the upper plate is set moving at U0 = 1.25e-5 m/s at t = 0;
Poiseuille (--flow poiseuille): both plates at rest, the body force F = 1e-4 m/s^2 along x
switched on at t = 0. n particles across the channel, periodic along x (8 spacings), the plates
are WALL_LAYERS rows of prescribed particles of the same fluid moving with the plate. The fluid
is cs.LinearElastic (p = rho0 c^2 (rho/rho0 - 1), no background pressure: METHOD 6.4) with the
sound speed chosen so that the scheme's estimated numerical viscosity (METHOD 6.2,
pycsph.viscosity) is `ratio` times the physical one. Exact: pycsph.analytic.channel. Measured:
max |u - u_exact| / u_peak over the fluid particles at t = 0.0225, 0.045, 0.1125 s and at
t_end. Usage: python run.py [--n 40] [--flow couette] [--ratio 0.1] [--scheme csph-rk2]
[--t-end 1.0] [--control off|on] [--out FILE.png]; python run.py --table prints the README table.
"""

import dataclasses
import math
import sys

import numpy as np

import pycsph as cs
from pycsph import cases
from pycsph.analytic import channel
from pycsph.viscosity import lattice_coefficient

L, RHO, NU = 1e-3, 1e3, 1e-6
ETA = RHO * NU
U0, FORCE = 1.25e-5, 1e-4
WALL_LAYERS = 4          # more than the kernel's reach 2 h = 3.1 dx at k_h = 1.55
PERIOD = 8               # spacings along x
TIMES = (0.0225, 0.045, 0.1125)
T_END = 1.0              # ten diffusion times L^2 / (pi^2 nu): the steady state to 5e-5 of the peak
K_H = 1.55               # the library's 2D default


def sound_speed(n, ratio, k_h=K_H):
    """The sound speed whose first-order estimate eta_num = c_d rho c h is ratio * eta."""
    return ratio * ETA / (lattice_coefficient(2, k_h) * RHO * k_h * L / n)


def exact(flow, y, t):
    """The exact velocity u(y, t) and its peak (U0, or the steady Poiseuille maximum)."""
    if flow == "couette":
        return channel.couette(y, t, L, U0, NU), U0
    return channel.poiseuille(y, t, L, FORCE, NU), FORCE * L * L / (8.0 * NU)


def scene(n, flow="couette", ratio=0.1, scheme="csph-rk2", control="off"):
    """The channel at rest, the plates as prescribed particles (the upper one moving in Couette);
    control: the scheme's viscosity_control (METHOD 6.3)."""
    c = sound_speed(n, ratio)
    fluid = cs.LinearElastic(rho0=RHO, c0=c, viscosity=ETA, name="fluid")
    sc = cs.Scene(dim=2, scheme=cases.scheme(scheme, k_h=K_H, viscosity_control=control))
    dx = L / n
    width = PERIOD * dx
    sc.set_boundary(0, "periodic", "periodic", bounds=(0.0, width))
    sc.add_block(fluid, (0.0, 0.0), (width, L), rho=RHO, e=0.0, dx=dx)
    top = (U0 if flow == "couette" else 0.0, 0.0)
    sc.add_block(cs.Prescribed(fluid, name="lower plate"), (0.0, -WALL_LAYERS * dx), (width, 0.0), rho=RHO, e=0.0, dx=dx)
    sc.add_block(cs.Prescribed(fluid, name="upper plate"), (0.0, L), (width, L + WALL_LAYERS * dx), rho=RHO, e=0.0, dx=dx,
                 v=top)
    if flow == "poiseuille":
        sc.gravity = (FORCE, 0.0)
    return sc


def fitted_viscosity(flow, y, u, t):
    """nu_eff / nu: the viscosity whose exact profile at t is closest to u(y) (least squares; a
    golden-section search on log nu_eff over [0.3, 300] nu): the viscosity a run's profile implies,
    meaningful while the flow still develops (not for steady Couette, which is nu's)."""
    def misfit(log_ratio):
        nu = NU * math.exp(log_ratio)
        ue = channel.couette(y, t, L, U0, nu) if flow == "couette" else channel.poiseuille(y, t, L, FORCE, nu)
        return float(np.sum((u - ue) ** 2))
    lo, hi, g = math.log(0.3), math.log(300.0), (math.sqrt(5.0) - 1.0) / 2.0
    a, b = hi - g * (hi - lo), lo + g * (hi - lo)
    fa, fb = misfit(a), misfit(b)
    for _ in range(60):
        if fa < fb:
            hi, b, fb = b, a, fa
            a = hi - g * (hi - lo)
            fa = misfit(a)
        else:
            lo, a, fa = a, b, fb
            b = lo + g * (hi - lo)
            fb = misfit(b)
    return math.exp(0.5 * (lo + hi))


def profile_error(sim, flow):
    """max |u - u_exact| / u_peak over the fluid particles, and the sampled profile (y, u)."""
    fluid = sim.mat == 0
    y, u = sim.x[1][fluid], sim.v[0][fluid]
    ue, peak = exact(flow, y, sim.t)
    return float(np.max(np.abs(u - ue)) / peak), y, u


@dataclasses.dataclass
class ChannelRun(cases.CaseRun):
    """A finished channel run; samples are (t, max error / peak)."""

    flow: str
    ratio: float
    samples: list
    control: str = "off"

    title = "start-up channel flow"
    tag = "couette_2d"

    def setup(self):
        return (f", {self.flow}, {self.n} particles across, eta_num / eta = {self.ratio:g} "
                f"(c = {self.metrics['c']:.4g} m/s), viscosity control {self.control}")

    def findings(self):
        m = self.metrics
        lines = [", ".join(f"t = {t:.4g}: {e:.2%}" for t, e in self.samples) + " (max |u - u_exact| / u_peak)",
                 f"at t = {self.t:.4g}: largest u {m['u max']:.4g} of the exact {m['u max exact']:.4g}, "
                 f"slip at the plates {m['slip']:.2%} of u_peak"]
        lines.append(f"the exact profile closest at t = {m['nu fit t']:.4g} has {m['nu fit']:.4f} nu "
                     f"(eta + eta_num: {1.0 + self.ratio:.4f}; with the control: 1)")
        if self.flow == "poiseuille":
            lines.append(f"effective viscosity from the profile's curvature {m['eta eff']:.4f} eta "
                         f"(eta + eta_num: {1.0 + self.ratio:.4f} eta; steady state only)")
        return lines

    def plot(self, path):
        """u(y) against the exact profile (PNG)."""
        from pycsph.plot import figure as _figure, save as _save
        fig, axes = _figure(1, 1, 6.0, 4.5)
        ax = axes[0, 0]
        _, y, u = profile_error(self.sim, self.flow)
        ys = np.linspace(0.0, L, 401)
        ax.plot(u, y, ".", ms=3, label="csph")
        ax.plot(exact(self.flow, ys, self.sim.t)[0], ys, "k-", lw=0.8, label="exact")
        ax.set_xlabel("u (m/s)")
        ax.set_ylabel("y (m)")
        ax.legend(fontsize="small")
        fig.suptitle(f"{self.flow}, {self.scheme}, n = {self.n}, eta_num/eta = {self.ratio:g}, t = {self.sim.t:.3g} s")
        return _save(fig, path)


def run(n=40, scheme="csph-rk2", t_end=None, threads=None, progress=False, flow="couette", ratio=0.1, control="off"):
    """The channel run; the error is sampled at TIMES (those before t_end) and at t_end; control:
    the scheme's viscosity_control."""
    if flow not in ("couette", "poiseuille"):
        raise ValueError(f"flow = {flow!r} must be 'couette' or 'poiseuille'")
    t_end = T_END if t_end is None else float(t_end)
    sim = cs.Simulation(scene(n, flow, ratio, scheme, control), threads=threads, progress=progress)
    samples, wall, steps = [], 0.0, 0
    nu_fit = fit_t = None
    for t in [t for t in TIMES if t < t_end] + [t_end]:
        part = cases.timed_run(sim, t)
        wall, steps = wall + part.wall, steps + part.steps
        error, y, u = profile_error(sim, flow)
        samples.append((t, error))
        if nu_fit is None:  # the first sample time: the flow develops, its profile is the viscosity's
            nu_fit, fit_t = fitted_viscosity(flow, y, u, sim.t), t
    errors = {f"t={t:g}": e for t, e in samples}
    fluid = sim.mat == 0
    y, u = sim.x[1][fluid], sim.v[0][fluid]
    ue, peak = exact(flow, y, sim.t)
    near = np.abs(y - y.min()) < 1e-9 * L  # the row next to the lower plate (at rest)
    metrics = {"c": sound_speed(n, ratio), "u max": float(u.max()), "u max exact": float(ue.max()),
               "slip": float(np.mean(u[near] - ue[near]) / peak), "nu fit": nu_fit, "nu fit t": fit_t}
    if flow == "poiseuille":  # u = a y (L - y) + b in the steady state: eta_eff = rho F / (2 a)
        a, _ = np.linalg.lstsq(np.c_[y * (L - y), np.ones_like(y)], u, rcond=None)[0]
        metrics["eta eff"] = float(RHO * FORCE / (2.0 * a) / ETA)
    return ChannelRun(n, scheme, sim, cases.Timing(wall, steps, sim.n), errors, metrics, flow, ratio, samples, control)


def table(ratios=(0.1, 1.0, 10.0), schemes=("csph-rk2", "tkc-muscl"), controls=("off",), n=40, t_end=None,
          threads=1):
    """Print the README table: the error at the sample times and at t_end (default T_END, the
    steady state) per flow, scheme, control and ratio; the viscosity of the exact profile closest
    at the first sample time and the excess it implies as a share of the estimate eta_num; for
    Poiseuille the effective viscosity of the profile's curvature at t_end (the steady state)."""
    t_end = T_END if t_end is None else float(t_end)
    times = [t for t in TIMES if t < t_end] + [t_end]
    print("| flow | scheme | control | eta_num / eta | c (m/s) | " + " | ".join(f"t = {t:g}" for t in times)
          + f" | nu fit at t = {times[0]:g} | excess / eta_num | steady eta_eff / eta | run time (s) |")
    print("|---|---|---|---:|---:|" + "---:|" * len(times) + "---:|---:|---:|---:|")
    for flow in ("couette", "poiseuille"):
        for name in schemes:
            for control in controls:
                for ratio in ratios:
                    r = run(n, name, t_end=t_end, threads=threads, flow=flow, ratio=ratio, control=control)
                    e = " | ".join(f"{err:.2%}" for _, err in r.samples)
                    fit = r.metrics["nu fit"]
                    eff = r.metrics.get("eta eff")
                    print(f"| {flow} | {name} | {control} | {ratio:g} | {r.metrics['c']:.4g} | {e} | {fit:.4f} | "
                          f"{(fit - 1.0) / ratio:+.4f} | {'-' if eff is None else f'{eff:.4f}'} | "
                          f"{r.timing.wall:.1f} |", flush=True)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table}))
