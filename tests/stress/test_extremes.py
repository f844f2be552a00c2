"""Extreme and tiny values: each is named at its own particle when the simulation starts (or, for a
particle that flies off, at the step where doubles stop resolving its position), and valid states
at the edge of an EOS's range are accepted.

Found by a hostile test: v = 1e150 in a free 1D scene segfaulted (the cell count overflowed int64),
a static particle at x = 1e18 gave "out of memory for neighbour lists (2.6e15 entries)" for 16
particles; h = 1e-300, m = 1e-320 and p = 1e300 made a neighbour's rates NaN and the guard named
the neighbour; rho = 1e-320 named no particle; Mie-Grueneisen copper at 1.01 rho0 and p = 0, and a
linear-elastic body at e = -1, failed in Simulation() with "math domain error"."""

import numpy as np
import pytest

import pycsph as cs
from pycsph.material_library import copper_ofhc

import stresslib as sl

N = 16


def row(field=None, index=9, value=None, bc="wall"):
    """N gas particles on the cell centres of [0, 1] (walls, or free boundaries) with one value replaced."""
    data = dict(x=(np.arange(N) + 0.5) / N, v=np.zeros(N), m=np.full(N, 1.0 / N), rho=np.ones(N),
                p=np.ones(N), h=np.full(N, 1.5 / N))
    if field is not None:
        data[field][index] = value
    scene = cs.Scene(dim=1)
    if bc != "free":
        scene.set_boundary(0, bc, bc, bounds=(0.0, 1.0))
    scene.add_particles(cs.IdealGas(name="air"), **data)
    return scene


@pytest.mark.parametrize("field, value, rule", [
    ("h", 1e-300, r"is outside \[1.49e-154, 6.7e\+153\]"),
    ("m", 1e-320, r"is outside \[1.49e-154"),
    ("rho", 1e-320, r"is outside \[1.49e-154"),
    ("p", 1e300, r"is above 6.7e\+153"),
    ("h", 1e200, r"is outside \[1.49e-154"),
])
def test_tiny_and_huge_values_name_their_particle(field, value, rule):
    with pytest.raises(cs.InputError, match=rf"^particle 9: field '{field}' = .*{rule}.*its particle 9\]"):
        sl.start(row(field, 9, value))


def test_far_static_particle_is_named():
    with pytest.raises(cs.InputError, match=r"particle 7: field 'x'\[0\] = 1e\+18 is too far out for its "
                                            r"smoothing length h = 0.09375 \(\|x\| must stay below 2\^32 h"):
        sl.start(row("x", 7, 1e18, bc="free"))


def test_particle_flying_off_is_named_where_doubles_stop_resolving_it():
    # a lone particle: with neighbours, the work of its pairs drives their e below 0 in the first
    # step, and the gas guard stops the run there (the error table's row)
    scene = cs.Scene(dim=1)
    scene.add_particles(cs.IdealGas(), x=[[0.0], [100.0]], m=[0.01, 0.01], rho=1.0, p=1.0,
                        v=[[0.0], [1e150]])
    sim = sl.start(scene)
    with pytest.raises(cs.PhysicsError, match=r"step \d+, t = .*: particle 1: field 'x'\[0\] = .* is too far out "
                                              r"for its smoothing length"):
        sim.run(0.01)
    sl.assert_finite(sim)  # the last good step


@pytest.mark.parametrize("dim", [1, 2])
def test_large_free_scene_far_from_the_origin_runs(dim):
    """The guard leaves room: a scene 1e6 smoothing lengths from the origin runs as at the origin."""
    scene = cs.Scene(dim=dim)
    n = 12
    axes = [(np.arange(n) + 0.5) / n] * dim
    x = np.stack([g.ravel() for g in np.meshgrid(*axes, indexing="ij")], axis=1)
    scene.add_particles(cs.IdealGas(), x=x + 1e5, m=1.0 / n**dim, rho=1.0, p=1.0)
    sim = sl.start(scene)
    sim.run(0.01)
    sl.assert_finite(sim)


def test_compressed_copper_at_zero_pressure_is_valid():
    """1.01 rho0 at p = 0: e < 0 and E0 < 0, so the momentum scale of a body at rest is sum m c_s."""
    copper = copper_ofhc()
    rho = 1.01 * copper.rho0
    scene = cs.Scene(dim=1)
    scene.set_boundary(0, "wall", "wall", bounds=(0.0, 1e-2))
    scene.add_block(copper, lo=(0.0,), hi=(1e-2,), dx=5e-4, rho=rho, p=0.0)
    sim = sl.start(scene)
    assert sim.stats()["energy"] < 0.0
    sim.run(1e-7)
    sl.assert_finite(sim)
    drift = sim.drift()
    assert np.isfinite(drift["momentum"]) and np.isfinite(drift["energy"])


def test_elastic_body_with_negative_internal_energy_is_valid():
    solid = cs.LinearElastic(rho0=1000.0, c0=1000.0, shear_modulus=1e6)
    scene = cs.Scene(dim=1)
    scene.set_boundary(0, "wall", "wall", bounds=(0.0, 1.0))
    scene.add_particles(solid, x=(np.arange(N) + 0.5) / N, m=1000.0 / N, rho=1000.0, e=-1.0)
    sim = sl.start(scene)
    sim.run(1e-4)
    sl.assert_finite(sim)
    assert np.isfinite(sim.drift()["momentum"])
