"""Heat conduction (Price's artificial conduction, pair/conduction.h) in the axisymmetric geometry.

- Conservation: the ring weight makes m_a times the pair's rate odd in a, b, so total energy of a
  closed r-z box with the fluid shock scheme (conduction 0.5) drifts less than 1e-12 relative over
  200 steps, and the conduction moves energy (the run differs from one without it).
- The cylindrical operator: the pair sum is a flux difference with diffusivity K |e'|^(1/2)
  (v_sig from the pressure jump, p = (gamma - 1) rho e at uniform rho). In the plane a quadratic
  e(x) gives de/dt = 3/2 K |e'|^(1/2) e'' and calibrates K; in r-z a linear e(r) has no planar
  part and must give the cylindrical term (1/r) K |e'|^(1/2) e' with the same K. The weight of the
  plane (m_b) gives 0 there, the ring weight with r_b / r_a in place of r_c / r_a twice the value.
"""

import numpy as np
import pytest

import pycsph as cs
from pycsph import cases

from test_rz import rz_box, totals

N = 16
ALPHA = 0.5


def conduction_rate(geometry, e_of_r, n=N):
    """(r, the conduction part of dE/dt) of a lattice at rest, rho = 1, e = e_of_r(x_0) (r in
    r-z, x in the plane): the rate of the first Euler step with ALPHA minus that without."""
    out = []
    for alpha in (ALPHA, 0.0):
        scheme = cases.scheme("csph", conduction=alpha)
        scene = cs.Scene(geometry="rz", scheme=scheme) if geometry == "rz" else cs.Scene(2, scheme=scheme)
        cells = np.stack(np.meshgrid(np.arange(n), np.arange(n), indexing="ij"), axis=-1).reshape(-1, 2)
        x = (cells + 0.5) / n
        area = np.full(len(x), 1.0 / n**2)
        m = 2 * np.pi * x[:, 0] * area if geometry == "rz" else area
        scene.add_particles(cs.IdealGas(), x=x, m=m, rho=1.0, e=e_of_r(x[:, 0]))
        scene.set_boundary(0, "axis" if geometry == "rz" else "symmetry", "symmetry", bounds=(0.0, 1.0))
        scene.set_boundary(1, "periodic", "periodic", bounds=(0.0, 1.0))
        sim = cs.Simulation(scene, threads=1, progress=False)
        sim.run(1e9, max_steps=1)
        out.append(sim.field("dE"))
    return sim.x[0], out[0] - out[1]


def test_rz_conduction_conserves_energy():
    sim = rz_box("tkc-muscl-shock")
    plain = rz_box(cases.scheme("tkc-muscl-shock", conduction=0.0))
    _, e0, _, _ = totals(sim)
    sim.run(1e9, max_steps=200)
    plain.run(1e9, max_steps=200)
    assert sim.step == plain.step == 200
    _, e, _, _ = totals(sim)
    assert abs(e - e0) < 1e-12 * abs(e0)
    assert np.max(np.abs(sim.field("e") - plain.field("e"))) > 1e-4  # the conduction did move energy


def test_rz_conduction_is_the_cylindrical_operator():
    g, c = 1.0, 4.0
    x, planar = conduction_rate("2d", lambda r: 2.0 + g * r + 0.5 * c * r * r)
    k_planar = planar / (1.5 * c * np.sqrt(g + c * x))
    r, ring = conduction_rate("rz", lambda r: 2.0 + g * r)
    k_rz = ring * r / (g * np.sqrt(g))
    inside = (x > 0.3) & (x < 0.7)  # away from the axis (where e(|r|) has a kink) and the plane r = 1
    assert np.ptp(k_planar[inside]) < 1e-3 * np.mean(k_planar[inside])  # the calibration is one K
    # measured 4.5e-4 at n = 16, 1.1e-4 at 32, 2.8e-5 at 64 (second order)
    assert np.max(np.abs(k_rz[inside] / np.mean(k_planar[inside]) - 1.0)) < 2e-3
