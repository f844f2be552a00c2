"""The axisymmetric (r-z) geometry for gas (METHOD 7, docs/theory/axisymmetric.md).

- Closed box: total axial momentum sum m U^z and total energy sum m E (ring masses) drift less
  than 1e-12 relative over 200 steps from a random state (METHOD 7.3), for first-order CSPH and
  TKC-MUSCL; the radial momentum is not conserved (the hoop force is a source).
- A uniform gas at rest next to the axis: the pair sum of a uniform pressure and the hoop force
  cancel to round-off at every particle (the axis mirror included), so the state stays at rest
  to round-off; the 1/r_a hoop force of METHOD 7.2 would push the first column at once.
- Scene API: ring masses, the axis as the lower end of r, what r-z refuses (viscosity in r-z:
  test_rz_viscosity.py).
"""

import numpy as np
import pytest

import pycsph as cs
from pycsph import cases

N = 16


def rz_box(scheme, material=None, state="random", seed=3, n=N, **block):
    """The box [0, 1]^2 in (r, z) of material (a gas by default), scheme a Scheme or a name of
    pycsph.cases.SCHEMES: the axis at r = 0, a symmetry plane at r = 1, periodic in z; a random
    state or a uniform block (block: its rho, p, e)."""
    material = cs.IdealGas() if material is None else material
    rng = np.random.default_rng(seed)
    scene = cs.Scene(geometry="rz", scheme=scheme if isinstance(scheme, cs.Scheme) else cases.scheme(scheme))
    if state == "random":
        cells = np.stack(np.meshgrid(np.arange(n), np.arange(n), indexing="ij"), axis=-1).reshape(-1, 2)
        x = (cells + 0.5 + 0.4 * (rng.random(cells.shape) - 0.5)) / n
        rho = 0.8 + 0.4 * rng.random(len(x))
        scene.add_particles(material, x=x, m=2 * np.pi * x[:, 0] * rho / n**2, rho=rho,
                            p=0.5 + rng.random(len(x)), v=0.6 * (rng.random(x.shape) - 0.5))
    else:
        scene.add_block(material, lo=(0, 0), hi=(1, 1), dx=1 / n, **(block or {"rho": 1.0, "p": 1.0}))
    scene.set_boundary(0, hi="symmetry", bounds=(0.0, 1.0))
    scene.set_boundary(1, "periodic", "periodic", bounds=(0.0, 1.0))
    return cs.Simulation(scene, threads=1, progress=False)


def totals(sim):
    m, v = sim.m, sim.v
    return np.sum(m * v[1]), np.sum(m * sim.field("E")), np.sum(m * np.abs(v[1])), np.sum(m * v[0])


@pytest.mark.parametrize("scheme", ["csph", "tkc-muscl"])
def test_axial_momentum_and_energy_are_conserved(scheme):
    sim = rz_box(scheme)
    assert sim.core.pair_loop()["compiled"]
    pz0, e0, scale, pr0 = totals(sim)
    sim.run(1e9, max_steps=200)
    assert sim.step == 200
    pz, e, _, pr = totals(sim)
    assert abs(pz - pz0) < 1e-12 * scale
    assert abs(e - e0) < 1e-12 * abs(e0)
    assert abs(pr - pr0) > 1e-6 * scale  # the radial momentum has a source: the test sees the motion
    assert sim.drift()["momentum"] < 1e-12  # the drift of the run reports the axial momentum


@pytest.mark.parametrize("scheme", ["csph", "tkc-muscl"])
def test_uniform_gas_at_rest_next_to_the_axis_stays_at_rest(scheme):
    sim = rz_box(scheme, state="uniform")
    c = np.sqrt(1.4)
    sim.run(1e9, max_steps=50)
    print(scheme, np.abs(sim.v).max() / c, np.abs(sim.rho - 1.0).max())
    assert np.abs(sim.v).max() < 1e-12 * c
    assert np.abs(sim.rho - 1.0).max() < 1e-12
    first = sim.x[0] < 1.0 / N  # the column next to the axis, with its mirror images
    assert first.sum() == N and np.abs(sim.field("dv")[0][first]).max() < 1e-12


@pytest.mark.parametrize("scheme", ["csph", "tkc-muscl"])
def test_uniform_gas_at_rest_stays_at_rest_over_1000_steps_on_a_stable_lattice(scheme):
    """METHOD 7.5's test over the issue's 1000 steps, at k_h = 1.2: the default k_h = 1.55 lies in
    a band of k_h where the square lattice at rest is unstable, in 2D Cartesian as in r-z
    (docs/theory/axisymmetric.md, 'Round-off growth'; the next test)."""
    sim = rz_box(cases.scheme(scheme, k_h=1.2), state="uniform")
    sim.run(1e9, max_steps=1000)
    assert sim.step == 1000
    assert np.abs(sim.v).max() < 1e-12 * np.sqrt(1.4)
    assert np.abs(sim.rho - 1.0).max() < 1e-12


@pytest.mark.parametrize("k_h, grows", [(1.2, False), (1.55, True)])
def test_a_perturbed_lattice_at_rest_decays_at_k_h_1_2_and_grows_at_1_55(k_h, grows):
    """A random velocity of 1e-8 c on the uniform r-z box (first-order CSPH): measured max |v| / c
    after 400 steps 2.6e-10 at k_h = 1.2 (it decays) and 9.2e-2 at 1.55 (the lattice rearranges)."""
    c = np.sqrt(1.4)
    rng = np.random.default_rng(1)
    sim = rz_box(cases.scheme("csph", k_h=k_h), state="uniform", rho=1.0, p=1.0,
                 v=lambda x: 1e-8 * c * (rng.random(x.shape) - 0.5))
    sim.run(1e9, max_steps=400)
    vmax = np.abs(sim.v).max() / c
    assert (vmax > 1e-4) if grows else (vmax < 1e-9)


def rest_box(geometry, scheme):
    """The uniform gas box at rest (rho = p = 1) of rz_box, in 'rz' or in 2D Cartesian (symmetry
    planes in x, periodic in y): the box of cases/sod_spherical_rz/rest.py."""
    if geometry == "rz":
        return rz_box(scheme, state="uniform")
    scene = cs.Scene(2, scheme=scheme)
    scene.add_block(cs.IdealGas(), lo=(0, 0), hi=(1, 1), dx=1 / N, rho=1.0, p=1.0)
    scene.set_boundary(0, "symmetry", "symmetry", bounds=(0.0, 1.0))
    scene.set_boundary(1, "periodic", "periodic", bounds=(0.0, 1.0))
    return cs.Simulation(scene, threads=1, progress=False)


@pytest.mark.parametrize("geometry", ["rz", "2d"])
@pytest.mark.parametrize("scheme", ["csph", "tkc-muscl"])
def test_a_gas_at_rest_stays_at_rest_over_1000_steps_at_the_default_k_h_with_its_background_pressure(geometry,
                                                                                                     scheme):
    """The issue's test at the default k_h = 1.55: with background_pressure = p the uniform
    pressure exerts no force on any arrangement of the particles, so the lattice's shear waves do
    not grow (measured max |v| = 0 after 1000 steps: T* + p n~ is 0 to the bit for equal states;
    without it 1e-1 in r-z, 2e-3 in 2D, growing by 1e6 per 100 steps, cases/sod_spherical_rz/rest.py)."""
    sim = rest_box(geometry, cases.scheme(scheme, background_pressure=1.0))
    assert "bgpress" in sim.core.pair_loop()["terms"].split()
    sim.run(1e9, max_steps=1000)
    assert sim.step == 1000
    assert np.abs(sim.v).max() < 1e-12 * np.sqrt(1.4)
    assert np.abs(sim.rho - 1.0).max() < 1e-12


def test_a_perturbed_lattice_at_rest_does_not_grow_at_the_default_k_h_with_the_background_pressure():
    """The seeded box of the test above it (1e-8 c, first-order CSPH, 400 steps) at k_h = 1.55: 9.2e-2
    without the background pressure, below the seed with p_ref = p (the shear waves are neutral)."""
    c = np.sqrt(1.4)
    rng = np.random.default_rng(1)
    sim = rz_box(cases.scheme("csph", background_pressure=1.0), state="uniform", rho=1.0, p=1.0,
                 v=lambda x: 1e-8 * c * (rng.random(x.shape) - 0.5))
    sim.run(1e9, max_steps=400)
    assert np.abs(sim.v).max() / c < 1e-8


@pytest.mark.parametrize("scheme", ["csph", "tkc-muscl"])
def test_axial_momentum_and_energy_are_conserved_with_a_background_pressure(scheme):
    """T* + p_ref n~ is odd in a, b: the random box of the first test with p_ref = 0.4 (its p is 0.5
    to 1.5) keeps sum m U^z and sum m E as tightly, and its motion differs from p_ref = 0."""
    sim = rz_box(cases.scheme(scheme, background_pressure=0.4))
    plain = rz_box(scheme)
    pz0, e0, scale, _ = totals(sim)
    sim.run(1e9, max_steps=200)
    plain.run(1e9, max_steps=200)
    pz, e, _, _ = totals(sim)
    assert abs(pz - pz0) < 1e-12 * scale
    assert abs(e - e0) < 1e-12 * abs(e0)
    assert np.abs(sim.v - plain.v).max() > 1e-6


def test_a_negative_background_pressure_is_refused():
    with pytest.raises(ValueError, match="background_pressure"):
        cases.scheme("csph", background_pressure=-0.1)


def test_ring_masses_and_the_axis():
    scene = cs.Scene(geometry="rz")
    assert scene.dim == 2
    ids = scene.add_block(cs.IdealGas(), lo=(0, 0), hi=(1, 0.5), rho=2.0, p=1.0, dx=0.25)
    data = scene.particles()
    r = data["x"][ids, 0]
    np.testing.assert_allclose(data["m"][ids], 2 * np.pi * r * 2.0 * 0.25**2, rtol=1e-15)
    # the total ring mass is rho times the cylinder's volume
    assert np.isclose(data["m"].sum(), 2.0 * np.pi * 1.0**2 * 0.5, rtol=1e-14)
    assert scene.boundary(0)[:2] == ("symmetry", "free")
    with pytest.raises(ValueError, match="axis r = 0"):
        scene.set_boundary(0, lo="symmetry", hi="free")
    with pytest.raises(ValueError, match="start at 0"):
        scene.set_boundary(0, hi="symmetry", bounds=(0.1, 1.0))
    with pytest.raises(ValueError, match="mass="):
        scene.add_block(cs.IdealGas(), lo=(0, 0), hi=(1, 1), rho=1.0, p=1.0, mass=0.1)
    with pytest.raises(cs.InputError, match="r = "):
        scene.add_block(cs.IdealGas(), lo=(-0.5, 0), hi=(1, 1), rho=1.0, p=1.0, dx=0.25)
    with pytest.raises(ValueError, match="2 coordinates"):
        cs.Scene(3, geometry="rz")


def test_rz_refuses_a_particle_on_the_axis():
    scene = cs.Scene(geometry="rz")
    scene.add_particles(cs.IdealGas(), x=[[0.0, 0.5], [0.2, 0.5]], m=1.0, rho=1.0, p=1.0)
    with pytest.raises(cs.InputError, match="off the axis"):
        cs.Simulation(scene, threads=1, progress=False)


def test_a_restarted_rz_run_continues_bit_for_bit(tmp_path):
    """The state of r-z runs is the Cartesian one (the area is derived, its r floor from h_ref)."""
    sim = rz_box("tkc-muscl")
    sim.run(1e9, max_steps=20)
    sim.checkpoint(tmp_path / "c.h5")
    sim.run(1e9, max_steps=20)
    back = cs.Simulation.restart(tmp_path / "c.h5", threads=1, progress=False)
    assert back.core.config()["dim"] == cs._core.GEOMETRY_RZ
    back.run(1e9, max_steps=20)
    a, b = np.argsort(sim.field("id")), np.argsort(back.field("id"))
    assert np.array_equal(back.x[:, b], sim.x[:, a]) and np.array_equal(back.field("E")[b], sim.field("E")[a])
