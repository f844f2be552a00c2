"""Measured drifts of the conserved and non-conserved totals, per scheme, in 2D and 3D.

Two scenes of 20 %-jittered particles with random rho (0.8-1.2), p (0.5-1.5)
and v (|v_i| < 0.3) in the unit box, as in tests/python/test_tkc_muscl.py:

- periodic box, 100 steps (t about 3 in 2D, 5 in 3D, several sound crossings):
  relative drifts of momentum and total energy (pycsph Simulation.drift), and
  of the total volume sum m/rho, whose exact value is the box volume;
- free block (no boundary, no periodic images), 100 steps of dt = 1e-3
  (t = 0.1, an eighth of the time sound needs to cross the block, so the
  block stays compact while its edges expand): drift of the angular momentum
  sum m x cross v, relative to sum m |x| |v|.

Writes benchmarks/results/verification_conservation.csv.
Usage: python benchmarks/verification/conservation.py
"""

import sys

import numpy as np

import pycsph as cs

from _common import RESULTS, Table, environment

CSV = RESULTS / "verification_conservation.csv"
FIELDS = ("dim", "scheme", "particles", "t_periodic", "momentum", "energy", "volume",
          "angular_momentum")
_FIRST, _MUSCL, _TKC = dict(reconstruction="none"), dict(reconstruction="muscl"), dict(correction="tkc")
_NONE = dict(correction="none")
SCHEMES = {  # every option spelled out: independent of the defaults of pycsph.Scheme
    "csph (euler)": dict(integrator="euler", **_FIRST, **_NONE),
    "csph-rk2": dict(integrator="rk2", **_FIRST, **_NONE),
    "muscl (euler)": dict(integrator="euler", **_MUSCL, **_NONE),
    "muscl": dict(integrator="rk2", **_MUSCL, **_NONE),
    "tkc": dict(integrator="rk2", **_FIRST, **_TKC),
    "tkc-muscl": dict(integrator="rk2", limiter="vanleer", **_MUSCL, **_TKC),
    "tkc-muscl minmod": dict(integrator="rk2", limiter="minmod", **_MUSCL, **_TKC),
    "tkc-muscl (euler)": dict(integrator="euler", limiter="vanleer", **_MUSCL, **_TKC),
}
SIDE = {2: 16, 3: 8}


def box(dim, settings, seed, periodic):
    rng = np.random.default_rng(seed)
    n = SIDE[dim]
    cells = np.stack(np.meshgrid(*[np.arange(n)] * dim, indexing="ij"), axis=-1).reshape(-1, dim)
    x = (cells + 0.5 + 0.2 * (2.0 * rng.random(cells.shape) - 1.0)) / n
    rho = 0.8 + 0.4 * rng.random(len(x))
    scene = cs.Scene(dim=dim, scheme=cs.Scheme(**settings))
    scene.add_particles(cs.IdealGas(), x=x, m=rho / n**dim, rho=rho,
                        p=0.5 + rng.random(len(x)), v=0.6 * (rng.random(x.shape) - 0.5))
    if periodic:
        for axis in range(dim):
            scene.set_boundary(axis, "periodic", "periodic", bounds=(0.0, 1.0))
    return cs.Simulation(scene, threads=1, progress=False)


def angular_momentum(sim):
    x, v, m = sim.x.T, sim.v.T, sim.m
    scale = float(np.sum(m * np.linalg.norm(x, axis=1) * np.linalg.norm(v, axis=1)))
    if sim.dim == 2:
        return np.array([np.sum(m * (x[:, 0] * v[:, 1] - x[:, 1] * v[:, 0]))]), scale
    return np.sum(m[:, None] * np.cross(x, v), axis=0), scale


def main():
    table = Table(CSV, FIELDS)
    print(environment(), flush=True)
    for dim in (2, 3):
        for name, settings in SCHEMES.items():
            sim = box(dim, settings, 11 + dim, periodic=True)
            volume0 = float(np.sum(sim.m / sim.rho))
            end = sim.run(1e30, max_steps=100)
            drift = sim.drift(end)
            volume = float(np.sum(sim.m / sim.rho)) / volume0 - 1.0
            free = box(dim, settings, 11 + dim, periodic=False)
            l0, scale = angular_momentum(free)
            free.run(0.1, dt_max=1e-3)
            l1, _ = angular_momentum(free)
            row = dict(dim=dim, scheme=name, particles=sim.n, t_periodic=f"{end['t']:.3f}",
                       momentum=f"{drift['momentum']:.1e}", energy=f"{drift['energy']:.1e}",
                       volume=f"{volume:+.2e}",
                       angular_momentum=f"{np.linalg.norm(l1 - l0) / scale:.1e}")
            table.record(row)
    return 0


if __name__ == "__main__":
    sys.exit(main())
