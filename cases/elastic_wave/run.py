"""Small-amplitude elastic pulse crossing a periodic bar five times: wave speed and wave energy (METHOD sec. 1.3, 1.6, 14).

1D uniaxial strain in a linear elastic solid (cs.LinearElastic with copper's
rho0, c0 and G = 45 GPa, no yield), so the pulse must travel at
C_l = sqrt((K + 4G/3)/rho0) = 4716 m/s. A right-going Gaussian velocity pulse
of width 10 mm crosses a 100 mm periodic domain five times. Usage: python
run.py [--n 400] [--scheme tkc-muscl] [--out FILE.png]; python run.py --table
prints the README table.
"""

import dataclasses
import sys

import numpy as np

import pycsph as cs
from pycsph import cases, norms
from pycsph.analytic import elastic

RHO0, C0, G = 8930.0, 3940.0, 45.0e9
K = RHO0 * C0 ** 2
C_L = float(elastic.longitudinal_speed(K, G, RHO0))
LENGTH = 0.1        # periodic domain (m)
WIDTH = LENGTH / 10  # Gaussian standard deviation (m); its tails at +-5 widths are 4e-6
AMPLITUDE = 0.01     # peak velocity (m/s): strain ~ 2e-6, linear
X0 = LENGTH / 2
TRANSITS = 5
SAMPLES = 40         # positions recorded for the speed fit


def material(shear=True):
    """The elastic solid, or with shear=False the acoustic control: G = 0 and c0 = C_l,
    the same wave speed carried by the pressure alone."""
    if shear:
        return cs.LinearElastic(rho0=RHO0, c0=C0, shear_modulus=G, name="elastic")
    return cs.LinearElastic(rho0=RHO0, c0=C_L, name="acoustic")


def pulse(x):
    """Initial velocity, the Gaussian with its periodic images."""
    return sum(elastic.gaussian(AMPLITUDE, WIDTH, X0 + k * LENGTH)(x) for k in (-1, 0, 1))


def scene(n, scheme="tkc-muscl", shear=True, limiter="minmod"):
    """n equally spaced particles on the periodic domain, the pulse right-going.

    A right-going plane wave has sigma_xx = -rho0 C_l u (pycsph.analytic.elastic).
    The deviator starts at zero, so sigma_xx = -p and the density is set from the
    linear EOS p = K (rho/rho0 - 1); the linear wave equations for (u, sigma_xx),
    rho du/dt = dsigma/dx and dsigma/dt = rho0 C_l^2 du/dx, do not depend on how
    sigma splits into p and S (METHOD 1.3: dS_xx/dt = 4/3 G du/dx).

    The MUSCL limiter is minmod in both media: the solid's default, and set for the
    acoustic control (a fluid, whose default is van Leer), so the two differ in G alone.
    """
    sc = cs.Scene(dim=1, scheme=cases.scheme(scheme, limiter=limiter))
    dx = LENGTH / n
    x = (np.arange(n) + 0.5) * dx
    u = pulse(x)
    k_bulk = K if shear else RHO0 * C_L ** 2
    rho = RHO0 * (1.0 + RHO0 * C_L * u / k_bulk)
    sc.add_particles(material(shear), x=x, m=rho * dx, rho=rho, e=0.0, v=u.reshape(-1, 1))
    sc.set_boundary(0, "periodic", "periodic", bounds=(0.0, LENGTH))
    return sc


def sigma_xx(sim):
    """-p + S_xx (S is absent for the acoustic control)."""
    return -sim.p + (sim.field("S")[0] if "S" in sim.field_names() else 0.0)


def wave_energy(sim):
    """Kinetic plus elastic energy of the wave per unit area,
    sum V (rho u^2/2 + sigma_xx^2 / (2 rho0 C_l^2)) (J/m^2)."""
    vol = sim.m / sim.rho
    return float(np.sum(vol * (0.5 * sim.rho * sim.v[0] ** 2
                               + sigma_xx(sim) ** 2 / (2.0 * RHO0 * C_L ** 2))))


def centre(sim):
    """Pulse centre on the periodic domain: circular mean of x weighted by u^2."""
    phase = np.angle(np.sum(sim.v[0] ** 2 * np.exp(2j * np.pi * sim.x[0] / LENGTH)))
    return float(phase / (2.0 * np.pi) * LENGTH) % LENGTH


@dataclasses.dataclass
class WaveRun(cases.CaseRun):
    """A finished pulse run: measured speed, wave energy and profile errors; times and
    positions of the pulse centre."""

    shear: bool
    times: np.ndarray
    positions: np.ndarray

    tag = "elastic_wave"

    @property
    def title(self):
        kind = "elastic, G = 45 GPa" if self.shear else "acoustic control, G = 0"
        return f"elastic pulse, 5 transits ({kind})"

    def setup(self):
        return (f", {self.n} particles on {LENGTH * 1e3:g} mm ({WIDTH * self.n / LENGTH:.3g} per "
                f"pulse width), t = {self.t * 1e6:.4g} us")

    def findings(self):
        m = self.metrics
        return [
            f"speed {m['speed']:.2f} m/s, C_l = {C_L:.2f} m/s, error {m['speed error']:+.3%}",
            f"wave energy change {m['energy change']:+.3%}, peak velocity {m['peak ratio']:.4f} of the "
            f"initial, total energy drift {m['total energy drift']:.1e}",
            f"L1 error of u / amplitude {self.errors['u']:.3e}",
        ]

    def plot(self, path):
        """Velocity and stress at the end against the exact travelling pulse (PNG)."""
        from pycsph.plot import figure as _figure, save as _save
        fig, axes = _figure(2, 1, 8.0, 6.0)
        order = np.argsort(self.sim.x[0])
        x = self.sim.x[0][order]
        fine = np.linspace(0.0, LENGTH, 2001)
        exact = exact_profile(fine, self.t)
        for ax, q, ref, label in ((axes[0, 0], self.sim.v[0][order], exact.u, "velocity (m/s)"),
                                  (axes[1, 0], sigma_xx(self.sim)[order] / 1e6, exact.sigma / 1e6,
                                   "sigma_xx (MPa)")):
            ax.plot(fine * 1e3, ref, "k-", lw=1.0, label="exact")
            ax.plot(x * 1e3, q, ".", ms=3.0, color="tab:red", label=f"CSPH ({self.scheme})")
            ax.set_xlabel("x (mm)")
            ax.set_ylabel(label)
        axes[0, 0].legend(loc="best", fontsize="small")
        fig.suptitle(f"{self.title}, {self.scheme}, n = {self.n}, wave energy "
                     f"{self.metrics['energy change']:+.2%}")
        return _save(fig, path)


def exact_profile(x, t):
    """The exact right-going pulse at time t on the periodic domain."""
    return elastic.travelling_pulse(lambda y: pulse(np.mod(y, LENGTH)), RHO0, C_L, x, t)


def run(n=400, scheme="tkc-muscl", t_end=None, threads=None, progress=False, shear=True,
        limiter="minmod"):
    """Run the pulse with n particles; returns a :class:`WaveRun`."""
    t_end = TRANSITS * LENGTH / C_L if t_end is None else float(t_end)
    sim = cs.Simulation(scene(n, scheme, shear, limiter), threads=threads, progress=progress)
    energy0 = wave_energy(sim)
    times, positions = [0.0], [centre(sim)]

    def sample():
        step = (centre(sim) - positions[-1]) % LENGTH  # the pulse moves < LENGTH per sample
        times.append(sim.t)
        positions.append(positions[-1] + step)

    timing = cases.sampled_run(sim, t_end, SAMPLES, sample)
    times, positions = np.array(times), np.array(positions)
    speed = float(np.polyfit(times, positions, 1)[0])
    exact = exact_profile(sim.x[0], sim.t)
    errors = {"u": norms.l1(sim.v[0] - exact.u, sim.m / sim.rho) / AMPLITUDE}
    metrics = {"speed": speed, "speed error": speed / C_L - 1.0,
               "energy change": wave_energy(sim) / energy0 - 1.0,
               "peak ratio": float(np.max(np.abs(sim.v[0])) / AMPLITUDE),
               "total energy drift": sim.drift()["energy"]}
    return WaveRun(n, scheme, sim, timing, errors, metrics, shear, times, positions)


def table(schemes=("csph", "tkc", "muscl", "tkc-muscl"), resolutions=(200, 400, 800), threads=1):
    """Print the README table (elastic runs, then the acoustic control)."""
    print("| medium | scheme | particles | per width | speed error | wave energy | peak u | "
          "L1(u)/amplitude | total energy drift | run time (s) |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for shear in (True, False):
        for name in schemes:
            for n in resolutions:
                r = run(n, name, threads=threads, shear=shear)
                m = r.metrics
                print(f"| {'elastic' if shear else 'acoustic (G = 0)'} | {name} | {n} | "
                      f"{WIDTH * n / LENGTH:.3g} | {m['speed error']:+.3%} | "
                      f"{m['energy change']:+.2%} | {m['peak ratio']:.3f} | {r.errors['u']:.2e} | "
                      f"{m['total energy drift']:.0e} | {r.timing.wall:.2f} |", flush=True)


if __name__ == "__main__":
    from pycsph.cli import script_main
    sys.exit(script_main(sys.modules[__name__], commands={"table": table}))
