"""Fields written between runs: the writable views (x, v, m, e, mat, S, h with h_mode constant)
are checked before the next step and taken; the derived and identity views are read-only.

Found by a hostile test: sim.mat[3] = -1000000 then run segfaulted, mat = 1 with one material read
out of bounds, sim.rho[:] = 2 and sim.p[:] = 10 were silently reverted, NaN written to e was
ignored and sim.id[:] = 0 made a snapshot write uninitialised memory."""

import math

import numpy as np
import pytest

import pycsph as cs

import stresslib as sl

N = 32


def box(h_mode="evolve", material=None):
    """1D periodic gas (or solid) box [0, 1) at rest with a small velocity wave."""
    scene = cs.Scene(dim=1, scheme=cs.Scheme(h_mode=h_mode))
    scene.set_boundary(0, "periodic", "periodic", bounds=(0.0, 1.0))
    x = (np.arange(N) + 0.5) / N
    rho = 1000.0 if material else 1.0
    scene.add_particles(material or cs.IdealGas(name="air"), x=x, m=rho / N, rho=rho, p=1.0,
                        v=0.01 * np.sin(2 * math.pi * x))
    return scene


def walls():
    scene = cs.Scene(dim=1)
    scene.set_boundary(0, "wall", "wall", bounds=(0.0, 1.0))
    scene.add_particles(cs.IdealGas(name="air"), x=(np.arange(N) + 0.5) / N, m=1.0 / N, rho=1.0, p=1.0)
    return scene


def index_of(sim, pid):
    return int(np.flatnonzero(sim.id == pid)[0])


@pytest.mark.parametrize("field, value, comp, match", [
    ("mat", -1000000, None, r"particle 3: field 'mat' = -1000000 is not a registered material \(1 exist\)"),
    ("mat", 1, None, r"particle 3: field 'mat' = 1 is not a registered material"),
    ("e", math.nan, None, r"particle 3: field 'e' = nan is not finite"),
    ("e", -1.0, None, r"particle 3: field 'e' = -1 gives a pressure below the range of its material's EOS"),
    ("m", -1.0, None, r"particle 3: field 'm' = -1 must be positive and finite"),
    ("v", math.inf, 0, r"particle 3: field 'v'\[0\] = inf is not finite"),
    ("x", math.nan, 0, r"particle 3: field 'x'\[0\] = nan is not finite"),
    ("x", 5.0, 0, r"particle 3: field 'x'\[0\] = 5 lies more than a box length outside the periodic box"),
    ("v", 1e200, 0, r"particle 3: field 'v'\[0\] = 9.9999999999999997e\+199 is above 6.7e\+153"),
    ("e", 1e200, None, r"particle 3: field 'e' = 9.9999999999999997e\+199 is above 6.7e\+153"),
])
def test_bad_written_value_is_named_at_the_next_run(field, value, comp, match):
    sim = sl.start(box())
    sim.run(0.01)
    view = sim.field(field)
    i = index_of(sim, 3)
    if comp is None:
        view[i] = value
    else:
        view[comp, i] = value
    with pytest.raises(cs.InputError, match=match + r".*\[add_particles #0 \(air\), its particle 3\]"):
        sim.run(0.02)
    assert sim.t == 0.01  # no step was taken


def test_written_position_outside_a_wall():
    sim = sl.start(walls())
    sim.x[0, index_of(sim, 7)] = 1.5
    with pytest.raises(cs.InputError, match=r"particle 7: field 'x'\[0\] = 1.5 is above the upper wall"):
        sim.run(0.01)


def test_written_position_far_out_of_a_free_scene():
    scene = cs.Scene(dim=1)
    scene.add_particles(cs.IdealGas(name="air"), x=(np.arange(N) + 0.5) / N, m=1.0 / N, rho=1.0, p=1.0)
    sim = sl.start(scene)
    sim.x[0, index_of(sim, 7)] = 1e30
    with pytest.raises(cs.InputError, match=r"particle 7: field 'x'\[0\] = 1e\+30 is too far out "
                                            r"for its smoothing length"):
        sim.run(0.01)
    assert sim.t == 0.0


def test_written_stress_must_be_finite():
    solid = cs.LinearElastic(rho0=1000.0, c0=100.0, shear_modulus=1e6, name="rubber")
    sim = sl.start(box(material=solid))
    sim.field("S")[3, index_of(sim, 5)] = math.nan
    with pytest.raises(cs.InputError, match=r"particle 5: field 'S'\[3\] = nan is not finite"):
        sim.run(1e-4)


@pytest.mark.parametrize("h_mode, writable", [("evolve", False), ("constant", True)])
def test_smoothing_length_is_writable_only_when_constant(h_mode, writable):
    sim = sl.start(box(h_mode))
    assert sim.field_info("h")["writable"] is writable
    if not writable:
        with pytest.raises(ValueError, match="read-only"):
            sim.h[0] = 0.1
        return
    sim.h[index_of(sim, 2)] = 0.0
    with pytest.raises(cs.InputError, match=r"particle 2: field 'h' = 0 must be positive"):
        sim.run(0.01)
    sim.h[index_of(sim, 2)] = 0.4  # the box of length 1 is shorter than twice the reach
    with pytest.raises(cs.InputError, match=r"periodic box length 1 is shorter than twice the interaction reach"):
        sim.run(0.01)


@pytest.mark.parametrize("name", ["rho", "p", "id", "cs", "E", "rho0", "eps", "x_ref", "h_ref", "vol"])
def test_derived_and_identity_views_are_read_only(name):
    sim = sl.start(box())
    assert not sim.field_info(name)["writable"]
    with pytest.raises(ValueError, match=f"field '{name}' is read-only after init"):
        sim.field(name)[0] = 2
    view = sim.field(name)
    with pytest.raises(ValueError, match=f"field '{name}' is read-only after init"):
        np.add(view, 1, out=view)
    assert type(view + 1) is np.ndarray and type(view[:1]) is type(view)  # computing gives plain arrays


def test_written_internal_energy_and_velocity_are_taken():
    """e written: the total energy grows by m de; v written: e is kept, E grows by the kinetic
    energy (before, e was overwritten from E and a written v changed e instead)."""
    sim = sl.start(box())
    sim.run(0.01)
    before = sim.stats()["energy"]
    i, k = index_of(sim, 4), index_of(sim, 9)
    m_i, m_k = sim.m[i], sim.m[k]
    e_i = sim.e[i]
    sim.e[i] = 2.0 * e_i
    v_old = sim.v[0, k]
    sim.v[0, k] = v_old + 0.1
    added = m_i * e_i + 0.5 * m_k * ((v_old + 0.1) ** 2 - v_old ** 2)
    sim.run(1.0, max_steps=1)
    # the box conserves energy to round-off over a step (docs/robustness.md: 1e-12)
    assert sim.stats()["energy"] == pytest.approx(before + added, rel=1e-12)


def test_reading_views_between_runs_changes_no_bit():
    """Handing out writable views marks the simulation for the check: with nothing written, the
    run is the same bit for bit as one without (the check keeps an untouched particle's E)."""
    plain, touched = sl.start(box()), sl.start(box())
    plain.run(1e30, max_steps=40)
    for _ in range(8):
        touched.x, touched.v, touched.e, touched.m, touched.mat  # noqa: B018 - views handed out
        touched.run(1e30, max_steps=5)
    assert plain.step == touched.step == 40
    for name in ("x", "v", "e", "E", "rho", "p", "h"):
        assert np.array_equal(plain.field(name), touched.field(name)), name


def test_ids_are_read_only():
    sim = sl.start(box())
    with pytest.raises(ValueError, match="read-only"):
        sim.id[:] = 0
    assert sorted(sim.id) == list(range(N))


def test_checkpoint_of_written_fields_restarts_as_the_run_continues(tmp_path):
    """A checkpoint taken after a write and before the next run holds the written e with the old
    total energy; the restarted run takes the write at its first step, as the original does."""
    sim = sl.start(box())
    sim.run(0.01)
    sim.e[index_of(sim, 4)] *= 1.5
    sim.v[0, index_of(sim, 9)] += 0.05
    path = sim.checkpoint(tmp_path / "written.h5")
    again = cs.Simulation.restart(path, threads=1, progress=False)
    for s in (sim, again):
        s.run(1e30, max_steps=10)
    assert sim.step == again.step
    for name in ("x", "v", "e", "E"):
        assert np.array_equal(sim.field(name), again.field(name)), name
