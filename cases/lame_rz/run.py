"""Lame's thick-walled cylinder under internal pressure in the axisymmetric (r, z) geometry.

A linear elastic tube a < r < b (a = 0.5, b = 1, K = 1, G = 0.3, rho0 = 1), long in z (periodic,
plane strain), loaded on its inner surface by a plug r < a of the same material with a uniform
initial stress (a shrink fit, README.md): the static state is Lame's, sigma_rr = A (1 - b^2/r^2),
sigma_tt = A (1 + b^2/r^2), A = P a^2 / (b^2 - a^2), with the contact pressure P of the fit. The
static state is reached by dynamic relaxation (the velocities damped with time constant TAU).
Usage: python run.py [--n 20] [--scheme tkc-muscl] [--at-rest | --exact-at-rest]; python run.py --table (README.md).
"""

import dataclasses
import sys

import numpy as np

import pycsph as cs
from pycsph import cases

A_IN, B_OUT = 0.5, 1.0        # inner and outer radius of the tube
K, G = 1.0, 0.3               # bulk and shear modulus (LinearElastic: K = rho0 c0^2)
LAM = K - 2.0 * G / 3.0       # Lame's first parameter
Q = 1e-3                      # the plug's initial radial and hoop compression
T_END = 20.0                  # about 4 periods of the breathing mode, 10 damping times
TAU, DT_DAMP = 2.0, 0.05      # damping time constant, and the interval of its application
ROWS = 8                      # lattice rows in z (the period is 8 dx)


def fit():
    """The exact shrink fit (plane strain): the plug r < a with initial stress (-Q, -Q, Z0) in (rr,
    tt, zz) expands by u = alpha r into the tube, u = C1 r + C2 / r with sigma_rr(b) = 0; u and
    sigma_rr continuous at a. Z0 makes the plug's final axial stress the tube's (lambda 2 C1), so
    that no in-plane stress jumps at r = a (README.md). Returns (P, Z0): the contact pressure."""
    c = LAM + G
    per_p = 1.0 / (2.0 * c * (B_OUT**2 / A_IN**2 - 1.0))      # C1 / P
    alpha_per_p = per_p * (1.0 + c * B_OUT**2 / (G * A_IN**2))  # alpha / P = u(a) / (a P)
    p = Q / (1.0 + 2.0 * c * alpha_per_p)                      # -Q + 2 c alpha = -P
    return p, 2.0 * LAM * (per_p - alpha_per_p) * p


def lame(r, p):
    """Lame's radial and hoop stress at r for the internal pressure p."""
    a2, b2 = A_IN**2, B_OUT**2
    coef = p * a2 / (b2 - a2)
    return coef * (1.0 - b2 / r**2), coef * (1.0 + b2 / r**2)


def scene(n, scheme, pressure=None):
    """n lattice columns across the wall (spacing (b - a) / n), the plug on the same lattice; the
    density that gives the pressure pressure(r) (default: the prestressed plug's, the tube's 0)."""
    dx = (B_OUT - A_IN) / n
    _, z0 = fit()
    p_plug = (2.0 * Q - z0) / 3.0  # the plug's pressure -tr(sigma)/3
    if pressure is None:
        pressure = lambda r: np.where(r < A_IN, p_plug, 0.0)  # noqa: E731
    solid = cs.LinearElastic(rho0=1.0, c0=np.sqrt(K), shear_modulus=G)
    sc = cs.Scene(geometry="rz", scheme=cases.scheme(scheme))
    sc.add_block(solid, lo=(0.0, 0.0), hi=(B_OUT, ROWS * dx), dx=dx, e=0.0,
                 rho=lambda x: 1.0 + pressure(x[:, 0]) / K)
    sc.set_boundary(0, hi="free", bounds=(0.0, 2.0 * B_OUT))
    sc.set_boundary(1, "periodic", "periodic", bounds=(0.0, ROWS * dx))
    return sc


def prestress(sim):
    """The plug's initial deviator: sigma = (-Q, -Q, Z0) in (rr, tt, zz) with its pressure."""
    _, z0 = fit()
    plug = sim.x[0] < A_IN
    p = sim.p[plug]
    S = sim.field("S")
    S[:, plug] = 0.0
    S[0, plug] = -Q + p
    S[2, plug] = -Q + p
    S[1, plug] = z0 + p


def measure(sim, n):
    """The wall's stresses against Lame's for the exact contact pressure and for the measured one
    (the plug's mean radial stress), as max |error| / P over all wall particles and over those at
    least 3 spacings (2 h) from both surfaces."""
    dx = (B_OUT - A_IN) / n
    r = sim.x[0]
    S = sim.field("S")
    srr, stt = S[0] - sim.p, S[2] - sim.p
    p_exact, _ = fit()
    wall = r > A_IN
    inner = wall & (r > A_IN + 3 * dx) & (r < B_OUT - 3 * dx)
    p_meas = -np.mean(srr[r < A_IN - 3 * dx])
    errors, metrics = {}, {"P exact": p_exact, "P measured": p_meas, "P error": p_meas / p_exact - 1.0}
    for name, p in (("exact P", p_exact), ("measured P", p_meas)):
        err, ett = lame(r, p)
        for where, keep in (("all", wall), ("interior", inner)):
            errors[f"sigma_rr {where}, {name}"] = np.abs(srr - err)[keep].max() / p
            errors[f"sigma_tt {where}, {name}"] = np.abs(stt - ett)[keep].max() / p
    return errors, metrics


@dataclasses.dataclass
class LameRun(cases.CaseRun):
    """A finished run: ``errors`` and ``metrics`` of :func:`measure`."""

    title = "Lame cylinder in r-z"

    @property
    def tag(self):
        return f"lame_rz_n{self.n}"

    def setup(self):
        return f", n = {self.n} across the wall, {self.sim.n} rings, t = {self.t:.6g}"

    def findings(self):
        m = self.metrics
        return [f"contact pressure {m['P measured']:.5e} (exact {m['P exact']:.5e}, {m['P error']:+.2%})",
                "max |sigma - Lame| / P: " + ", ".join(f"{k} {v:.3f}" for k, v in self.errors.items())]

    def plot(self, path):
        """sigma_rr and sigma_tt of the wall against r with Lame's (PNG)."""
        from pycsph import plot
        r = self.sim.x[0]
        S = self.sim.field("S")
        p = self.metrics["P exact"]
        fig, axes = plot.figure(1, 1, 7.0, 4.5)
        ax = axes[0, 0]
        line = np.linspace(A_IN, B_OUT, 200)
        err, ett = lame(line, p)
        ax.plot(line, err / p, "k-", lw=1, label="Lame sigma_rr")
        ax.plot(line, ett / p, "k--", lw=1, label="Lame sigma_tt")
        ax.plot(r, (S[0] - self.sim.p) / p, ".", ms=3, label="CSPH sigma_rr")
        ax.plot(r, (S[2] - self.sim.p) / p, ".", ms=3, label="CSPH sigma_tt")
        ax.set_xlabel("r")
        ax.set_ylabel("stress / P")
        ax.legend(fontsize="small")
        ax.set_title(f"{self.title}, {self.scheme}, n = {self.n}, t = {self.t:.4g}", fontsize="small")
        return plot.save(fig, path)


def run(n=20, scheme="tkc-muscl", t_end=None, threads=None, progress=False):
    """The relaxed shrink fit with n columns across the wall; returns a :class:`LameRun`."""
    t_end = T_END if t_end is None else float(t_end)
    sim = cs.Simulation(scene(n, scheme), threads=threads, progress=progress)
    prestress(sim)
    damp = np.exp(-DT_DAMP / TAU)
    wall = steps = 0.0
    t = 0.0
    while t < t_end - 1e-12:  # dynamic relaxation: damp the velocities every DT_DAMP
        t = min(t + DT_DAMP, t_end)
        part = cases.timed_run(sim, t)
        wall, steps = wall + part.wall, steps + part.steps
        sim.v[:] *= damp
    errors, metrics = measure(sim, n)
    return LameRun(n, scheme, sim, cases.Timing(wall, int(steps), sim.n), errors, metrics)


def rates_at_rest(sim, n):
    """The relaxed state with its velocities set to 0, one more step of dt 1e-9 (an RK2 step stores
    its second stage's rates, at the predicted state: a full step would mix in its velocity dt dv,
    README.md): per lattice column near
    r = a, (r, dv_r / P, dS_tt / P, dS_rr / P), the rates per unit time the discrete equations give
    a body at rest (README.md, "Relaxation"). Changes sim."""
    dx = (B_OUT - A_IN) / n
    p_exact, _ = fit()
    sim.v[:] = 0.0
    sim.run(1e9, max_steps=sim.step + 1, dt_max=1e-9)  # the stage rates of the state itself
    col = np.round(sim.x[0] / dx - 0.5).astype(int)
    dv, dS = sim.field("dv"), sim.field("dS")
    first = int(round(A_IN / dx))
    return [(sim.x[0][col == k].mean(), dv[0][col == k].mean() / p_exact, dS[2][col == k].mean() / p_exact,
             dS[0][col == k].mean() / p_exact) for k in range(first - 3, first + 4)]


def exact_state(r):
    """The exact final stress (sigma_rr, sigma_tt, sigma_zz) and pressure at r: the plug's uniform
    (-P, -P, lambda 2 C1), Lame's in the tube with the same axial stress."""
    p_exact, _ = fit()
    srr, stt = lame(np.maximum(r, A_IN), p_exact)
    plug = r < A_IN
    srr, stt = np.where(plug, -p_exact, srr), np.where(plug, -p_exact, stt)
    szz = np.full_like(r, 2.0 * LAM * p_exact / (2.0 * (LAM + G) * (B_OUT**2 / A_IN**2 - 1.0)))
    return srr, stt, szz, -(srr + stt + szz) / 3.0


def exact_at_rest(n=20, scheme="tkc-muscl", threads=1):
    """Print the rates at rest of the exact final state set on the lattice (positions undisplaced),
    per column near r = a (README.md, "Relaxation")."""
    sim = cs.Simulation(scene(n, scheme, pressure=lambda r: exact_state(r)[3]), threads=threads, progress=False)
    srr, stt, szz, _ = exact_state(sim.x[0])
    S = sim.field("S")
    S[:] = 0.0
    S[0], S[1], S[2] = srr + sim.p, szz + sim.p, stt + sim.p
    for row in rates_at_rest(sim, n):
        print("r = {:.4f}: at rest dv_r / P {:+.2e}, dS_tt / P {:+.2e}, dS_rr / P {:+.2e} per unit time".format(*row))


def table(resolutions=(10, 20, 40), scheme="tkc-muscl"):
    """Print the table of README.md."""
    print("| scheme | n | rings | steps | P (error) | sigma_rr all / interior | sigma_tt all / interior | "
          "run time (s) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for n in resolutions:
        r = run(n, scheme, threads=1)
        e, m = r.errors, r.metrics
        print(f"| {scheme} | {n} | {r.sim.n} | {r.sim.step} | {m['P measured']:.4e} ({m['P error']:+.1%}) | "
              f"{e['sigma_rr all, exact P']:.3f} / {e['sigma_rr interior, exact P']:.3f} | "
              f"{e['sigma_tt all, exact P']:.3f} / {e['sigma_tt interior, exact P']:.3f} | {r.timing.wall:.1f} |",
              flush=True)


def at_rest(n=20, scheme="tkc-muscl", threads=1):
    """Run, then print the rates the discrete equations give the relaxed body at rest, per
    column near r = a (README.md, "Relaxation")."""
    r = run(n, scheme, threads=threads)
    print("\n".join(r.lines()))
    for row in rates_at_rest(r.sim, r.n):
        print("r = {:.4f}: at rest dv_r / P {:+.2e}, dS_tt / P {:+.2e}, dS_rr / P {:+.2e} per unit time".format(*row))


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table, "at_rest": at_rest, "exact_at_rest": exact_at_rest}))
