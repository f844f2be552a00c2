"""Prescribed particles and the wall kinds (docs/boundaries.md).

A piston of prescribed particles driven into gas at rest (cases/piston_1d) gives the exact shock
of the piston problem within 1 % in 1D and 2D, and its work closes the energy balance to 1e-10
(measured: 2e-15, cases/piston_1d/README.md). A bar against a rigid wall is the mirror image of
two bars colliding (cases/bar_rebound_1d) and must give their numbers to round-off; against a
symmetry plane it sticks.
"""

import pathlib

import numpy as np
import pytest

import pycsph as cs
from pycsph import cases

ROOT = pathlib.Path(__file__).resolve().parents[2] / "cases"
PISTON = cases.load("piston_1d", ROOT)
BARS = cases.load("bar_rebound_1d", ROOT)


@pytest.mark.parametrize("dim, n", [(1, 200), (2, 200)])
def test_piston_gives_the_exact_shock_and_closes_the_energy_balance(dim, n):
    """Shock speed and the state behind it within 1 % (measured at these resolutions: at most
    0.09 % for the speed and 0.9 % for rho and p in 2D, README.md); the balance to 1e-10."""
    r = PISTON.run(n, dim=dim, threads=1)
    for key in ("shock speed", "rho", "u", "p"):
        assert abs(r.errors[key]) < 0.01, (key, r.errors)
    # the work is the exact force times the distance, p* U t per unit area (width 0.1 in 2D)
    _, _, _, p_star = PISTON.exact()
    area = 1.0 if dim == 1 else PISTON.WIDTH_2D
    assert r.sim.stats()["work"] == pytest.approx(p_star * PISTON.SPEED * r.sim.t * area, rel=0.01)
    assert abs(r.errors["energy drift"]) < 1e-10


def test_without_the_work_the_balance_does_not_close():
    """The work term is what closes it: the gas's own energy grows by it (by 10 %)."""
    r = PISTON.run(100, threads=1)
    s, s0 = r.sim.stats(), r.sim._initial
    assert abs((s["energy"] - s0["energy"]) / s0["energy"]) > 0.05
    assert s["energy"] - s0["energy"] == pytest.approx(s["work"], rel=1e-12)


def test_prescribed_particles_keep_their_velocity_and_state():
    """x advances with the given velocity; v, E, rho never change (e = E - v^2/2 to round-off)."""
    sim = cs.Simulation(PISTON.scene(100, 1), threads=1)

    def piston():
        """x, v, E, rho of the piston particles in id order."""
        mask = sim.mat == 1
        order = np.argsort(sim.id[mask])
        return [np.array(f[mask][order]) for f in (sim.x[0], sim.v[0], sim.field("E"), sim.rho)]

    x0, v0, energy0, rho0 = piston()
    sim.run(0.1)
    x, v, energy, rho = piston()
    assert np.all(v == v0) and np.all(rho == rho0) and np.all(energy == energy0)
    np.testing.assert_allclose(x, x0 + PISTON.SPEED * sim.t, rtol=0, atol=1e-14)
    # the stats are the gas's: the piston's mass is not in them
    assert sim.stats()["mass"] == pytest.approx(1.0, rel=1e-14)


def test_a_scene_without_prescribed_particles_has_no_work():
    r = BARS.run(20, "csph", threads=1)
    assert r.sim.stats()["work"] == 0.0


def test_prescribed_material_wraps_a_material():
    gas = cs.IdealGas(gamma=1.4)
    piston = cs.Prescribed(gas)
    assert piston.params() == dict(gas.params(), motion="prescribed")
    assert piston.label == "prescribed IdealGas(gamma=1.4)" and piston.eos == "ideal"
    assert piston.gamma == 1.4 and piston != gas
    with pytest.raises(TypeError, match="not a Prescribed one"):
        cs.Prescribed(piston)
    with pytest.raises(TypeError, match="must be a pycsph material"):
        cs.Prescribed("air")


@pytest.mark.parametrize("scheme", ["csph", "tkc-muscl"])
def test_bar_rebounds_from_a_rigid_wall_as_from_its_mirror_image(scheme):
    """The rigid wall's images are the right bar of the two-bar collision, so at first order the
    numbers agree to round-off; with MUSCL the wall's pairs are reconstructed (the image is its
    owner's material, the two bars are two bodies), so the bar loses less at the wall and rebounds
    faster; against the symmetry plane the bar sticks and swings back (rebound < 0)."""
    two = BARS.run(50, scheme, threads=1)
    rigid = BARS.run(50, scheme, threads=1, wall="rigid")
    if scheme == "csph":
        for key in ("rebound", "kinetic", "gap end/dx"):
            assert rigid.metrics[key] == pytest.approx(two.metrics[key], rel=1e-12, abs=1e-12), key
    else:
        assert rigid.metrics["rebound"] > two.metrics["rebound"] + 1e-3
    assert rigid.metrics["rebound"] > 0.8
    assert abs(rigid.errors["energy drift"]) < 1e-12
    symmetry = BARS.run(50, scheme, threads=1, wall="symmetry")
    assert symmetry.metrics["rebound"] < 0.0 and symmetry.metrics["gap end/dx"] < 1.01


def test_wall_is_the_old_name_of_the_symmetry_plane():
    scene = cs.Scene(dim=1)
    scene.set_boundary(0, "wall", "rigid", bounds=(0.0, 1.0))
    assert scene.boundary(0) == ("symmetry", "rigid", (0.0, 1.0))


@pytest.mark.parametrize("scheme", ["csph", "tkc-muscl"])
def test_an_anvil_of_prescribed_particles_acts_as_the_rigid_wall(scheme):
    """A dense anvil at rest gives the rigid wall's rebound within 1 % (measured 3e-5 and 1.4e-4
    at 100 particles per bar); what it absorbs is in its work, so the balance closes."""
    rigid = BARS.run(100, scheme, threads=1, wall="rigid")
    anvil = BARS.run(100, scheme, threads=1, wall="anvil")
    for key in ("rebound", "kinetic"):
        assert anvil.metrics[key] == pytest.approx(rigid.metrics[key], rel=0.01), key
    assert abs(anvil.errors["energy drift"]) < 1e-12


def _slide(anvil_shear_modulus):
    """A 2D elastic block (20 x 6 particles) sliding at 10 m/s along an anvil of prescribed particles
    at rest (a million times denser, its shear modulus given) while pressed onto it at 1 m/s, for
    20 us: the simulation and the block's mean velocity."""
    dx, rho, c0 = 1e-3, 8930.0, 3940.0
    scene = cs.Scene(dim=2, scheme=cases.scheme("tkc-muscl"))
    block = cs.LinearElastic(rho0=rho, c0=c0, shear_modulus=45e9, name="block")
    scene.add_block(block, lo=(0.0, 0.0), hi=(20 * dx, 6 * dx), dx=dx, rho=rho, e=0.0, v=(10.0, -1.0))
    body = cs.LinearElastic(rho0=1e6 * rho, c0=c0, shear_modulus=anvil_shear_modulus, name="anvil body")
    scene.add_block(cs.Prescribed(body, name="anvil"), lo=(-10 * dx, -4 * dx), hi=(40 * dx, 0.0), dx=dx,
                    rho=1e6 * rho, e=0.0)
    sim = cs.Simulation(scene, threads=1)
    sim.run(20e-6)
    return sim, sim.v[:, sim.mat == 0].mean(axis=1)


def test_a_block_slides_freely_along_an_anvil_without_strength():
    """A prescribed body without strength is frictionless (docs/boundaries.md, term FREESLIP): the
    block keeps its tangential velocity (measured +0.46 % in 20 us) and the anvil's work closes the
    balance. An anvil of a solid of 1e-6 times the block's shear modulus keeps its particles' own
    velocity in the pairs: the oblique pairs of the sliding block with its particles at rest stop it
    (measured -0.31 m/s), the lattice friction the frictionless rule removes."""
    sim, v = _slide(0.0)
    assert sim.core.pair_loop()["terms"] == "muscl tkc strength contact freeslip"
    assert v[0] == pytest.approx(10.0, rel=0.01)
    assert abs(sim.drift()["energy"]) < 1e-12
    _, v_rough = _slide(45e3)
    assert v_rough[0] < 1.0


def test_a_piston_that_stops_between_runs():
    """set_velocity between runs: the piston stops where it is, the gas's energy then stays, and
    the balance with the work still closes."""
    sim = cs.Simulation(PISTON.scene(100, 1), threads=1)
    sim.run(0.1)
    sim.set_velocity("piston", (0.0,))
    x_stop = sim.x[0][sim.mat == 1].max()
    work = sim.stats()["work"]
    sim.run(0.2)
    assert sim.x[0][sim.mat == 1].max() == x_stop and np.all(sim.v[0][sim.mat == 1] == 0.0)
    assert abs(sim.stats()["work"] - work) < 1e-3 * work  # a piston at rest does (almost) no work
    assert abs(sim.drift()["energy"]) < 1e-10
    with pytest.raises(ValueError, match="material 0 is not prescribed"):
        sim.set_velocity("gas", (1.0,))
    with pytest.raises(ValueError, match="must be 1 finite numbers"):
        sim.set_velocity(1, (float("nan"),))


def test_a_piston_run_restarts_bit_for_bit_with_its_work(tmp_path):
    """The work is in the checkpoint's clock and the Prescribed material in its materials."""
    scene = PISTON.scene(100, 1)
    whole = cs.Simulation(scene, threads=1, progress=False)
    whole.run(0.2)
    first = cs.Simulation(scene, threads=1, progress=False)
    first.run(0.2, max_steps=50)
    again = cs.Simulation.restart(first.checkpoint(tmp_path / "piston.h5"), threads=1, progress=False)
    assert again.stats() == first.stats() and again.stats()["work"] > 0.0
    assert again.materials == first.materials
    again.run(0.2)
    assert again.stats() == whole.stats() and again.drift() == whole.drift()


def block_collision(wall, scheme):
    """A 2D elastic block (plane strain, 20 x 8 particles) at 20 m/s against a second block
    moving at -20 m/s (wall None) or against a wall at x = 0: its mean velocity after 4 L/C_l."""
    solid = cs.LinearElastic(rho0=BARS.RHO0, c0=BARS.C0, shear_modulus=BARS.G, name="left")
    length, height, dx = 0.05, 0.02, 0.0025
    scene = cs.Scene(dim=2, scheme=cases.scheme(scheme))
    scene.add_block(solid, (-length, 0.0), (0.0, height), rho=BARS.RHO0, p=0.0, dx=dx, v=(20.0, 0.0))
    if wall is None:
        scene.add_block(cs.LinearElastic(rho0=BARS.RHO0, c0=BARS.C0, shear_modulus=BARS.G, name="right"),
                        (0.0, 0.0), (length, height), rho=BARS.RHO0, p=0.0, dx=dx, v=(-20.0, 0.0))
    else:
        scene.set_boundary(0, "free", wall, bounds=(-1.0, 0.0))
    sim = cs.Simulation(scene, threads=1)
    sim.run(4.0 * length / BARS.C_L)
    left = sim.mat == 0
    assert abs(sim.drift()["energy"]) < 1e-13
    return np.sum((sim.m * sim.v[0])[left]) / np.sum(sim.m[left])


@pytest.mark.parametrize("scheme", ["csph", "tkc-muscl"])
def test_a_2d_block_rebounds_from_a_rigid_wall_as_from_its_mirror_image(scheme):
    """At first order the wall and the second block give the same rebound to round-off; with
    TKC-MUSCL the wall's pairs are reconstructed (the two blocks' are not: two bodies), so the
    block rebounds faster from the wall (measured -16.807 against -16.718 m/s); against the
    symmetry plane the block is still pressed on it (+1.7 and +6.9 m/s)."""
    two, rigid = block_collision(None, scheme), block_collision("rigid", scheme)
    if scheme == "csph":
        assert rigid == pytest.approx(two, rel=1e-12)
    else:
        assert rigid < two - 0.05
    assert two < -10.0 and block_collision("symmetry", scheme) > 0.0


def test_the_work_has_the_same_bits_on_any_thread_count():
    runs = [cs.Simulation(PISTON.scene(100, 2), threads=t, progress=False) for t in (1, 2)]
    for sim in runs:
        sim.run(0.05)
    assert runs[0].stats() == runs[1].stats() and runs[0].stats()["work"] > 0.0


@pytest.mark.parametrize("kind", ["symmetry", "rigid"])
def test_a_particle_outside_a_wall_is_refused_by_name(kind):
    """Both mirror walls bound the domain: a particle beyond one is refused at the start, and one
    written there before the next step is refused too, each naming the particle and the field."""
    gas = cs.IdealGas()
    scene = cs.Scene(dim=1)
    scene.set_boundary(0, kind, kind, bounds=(0.0, 1.0))
    x = (np.arange(10) + 0.5) / 10
    x[3] = 1.5
    scene.add_particles(gas, x=x.reshape(-1, 1), m=0.1, rho=1.0, p=1.0)
    with pytest.raises(cs.InputError, match=r"particle 3: field 'x'\[0\] = 1.5 is not inside the upper wall"):
        cs.Simulation(scene, progress=False)
    x[3] = 0.35
    scene = cs.Scene(dim=1)
    scene.set_boundary(0, kind, kind, bounds=(0.0, 1.0))
    scene.add_particles(gas, x=x.reshape(-1, 1), m=0.1, rho=1.0, p=1.0)
    sim = cs.Simulation(scene, progress=False)
    sim.x[0, 5] = -0.5
    with pytest.raises(cs.InputError, match=r"particle 5: field 'x'\[0\] = -0.5 is below the lower wall"):
        sim.run(0.01)
