"""Physical viscosity in the axisymmetric (r-z) geometry (METHOD 1.5, 6.1, 7.4;
docs/theory/viscosity.md, "The r-z geometry").

- Closed viscous box: total axial momentum sum m U^z and total energy sum m E (ring masses) drift
  less than 1e-12 relative over 200 steps from a random state with the viscosity several times
  the scheme's own, with and without the control; the kinetic energy falls below the inviscid
  box's.
- A uniform viscous stress is in equilibrium: the velocity u_r = a r, u_z = 0 has tau_rr = tau_tt
  = 2 eta a / 3, tau_zz = -4 eta a / 3, whose cylindrical divergence is zero; the viscous
  acceleration is zero to round-off (2e-13 of one pair's term) from the fourth lattice column on
  (without the viscous hoop stress in the radial momentum it is not, anywhere). On the first three
  columns the hoop stress takes the hoop strain rate U^r k_a of the continuity equation (k_a r =
  0.40, 0.90, 0.9996; docs/theory/axisymmetric.md), the form whose hoop force is its adjoint: it
  reads 0.64, 0.082 and 2e-4 of one pair's term there (U^r / r_a in the hoop stress would be in
  equilibrium there too, but made the pipe flow unstable at the axis at eta_num / eta = 0.1).
- The viscous r-z scene runs a compiled pair loop.
"""

import numpy as np
import pytest

import pycsph as cs

from test_rz import rz_box, totals

ETA = 0.05  # against the scheme's eta_num = 0.134 x rho c h ~ 0.016 on the 16 x 16 box


@pytest.mark.parametrize("control", ["off", "on"])
def test_closed_viscous_box_conserves_axial_momentum_and_energy(control):
    scheme = cs.Scheme(integrator="rk2", reconstruction="muscl", correction="tkc", viscosity_control=control)
    sim = rz_box(scheme, cs.IdealGas(viscosity=ETA))
    assert sim.core.pair_loop()["compiled"]
    pz0, e0, scale, _ = totals(sim)
    sim.run(1e9, max_steps=200)
    assert sim.step == 200
    pz, e, _, _ = totals(sim)
    assert abs(pz - pz0) < 1e-12 * scale
    assert abs(e - e0) < 1e-12 * abs(e0)
    inviscid = rz_box(cs.Scheme(integrator="rk2", reconstruction="muscl", correction="tkc"))
    inviscid.run(sim.t)
    kinetic = lambda s: np.sum(s.m * (s.v[0] ** 2 + s.v[1] ** 2))
    assert kinetic(sim) < 0.9 * kinetic(inviscid)


def expansion_rate(viscosity, n=16, a=0.01):
    """The acceleration of a lattice of gas (uniform rho, p) in [0, 1]^2 moving with u_r = a r,
    u_z = 0, a free outer surface, periodic z, first-order TKC with Euler: the field dv after one
    step is the rate of the initial state. In the particles' order."""
    scene = cs.Scene(geometry="rz", scheme=cs.Scheme(integrator="euler", correction="tkc"))
    dx = 1 / n
    r, z = np.meshgrid((np.arange(n) + 0.5) * dx, (np.arange(n) + 0.5) * dx, indexing="ij")
    x = np.c_[r.ravel(), z.ravel()]
    v = np.c_[a * x[:, 0], np.zeros(len(x))]
    scene.add_particles(cs.IdealGas(viscosity=viscosity), x=x, m=2 * np.pi * x[:, 0] * dx * dx, rho=1.0, p=1.0, v=v)
    scene.set_boundary(1, "periodic", "periodic", bounds=(0.0, 1.0))
    sim = cs.Simulation(scene, threads=1, progress=False)
    sim.run(1e9, max_steps=1)
    return x[:, 0], sim.field("dv")[:, np.argsort(sim.field("id"))]


def test_a_uniform_viscous_stress_is_in_equilibrium_next_to_the_axis():
    n, a = 16, 0.01
    r, with_eta = expansion_rate(ETA, n, a)
    _, without = expansion_rate(0.0, n, a)
    dv = with_eta - without  # the viscous part of the rate: the tractions add
    inner = (r > 3.0 / n) & (r < 1.0 - 4.0 * 1.55 / n)  # off the axis columns and the free outer surface
    scale = ETA * a * n  # one pair's viscous term, eta a / (rho dx)
    assert np.max(np.abs(dv[:, inner])) < 1e-10 * scale
    near = [np.max(np.abs(dv[0, np.isclose(r, (c + 0.5) / n)])) / scale for c in range(3)]
    assert near == pytest.approx([0.639, 0.0815, 2.03e-4], rel=0.01)  # the k_a r of the first columns
    assert np.max(np.abs(dv[1, r < 3.0 / n])) < 1e-10 * scale  # no axial part
    # the outer surface is not in equilibrium (no traction-free condition): the test sees the term
    assert np.max(np.abs(dv[:, ~inner])) > 1e-3 * scale
