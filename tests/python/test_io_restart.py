"""Checkpoints and restarts: bit-for-bit continuation, damaged files refused.

A run checkpointed at step N and restarted must reproduce the uninterrupted
run exactly: the checkpoint holds every input and state field in the
library's memory order with the neighbour-list references x_ref, h_ref, and
the clock, so the restarted library makes the same floating-point
operations in the same order. Equality is tested with np.array_equal, no
tolerance.
"""

import numpy as np
import pytest

import pycsph as cs

pytest.importorskip("h5py")

THREADS = 2
SCHEMES = {
    "euler": cs.Scheme(integrator="euler"),
    "rk2": cs.Scheme(integrator="rk2"),
    "tkc-muscl": cs.Scheme(integrator="rk2", reconstruction="muscl", correction="tkc"),
    "tkc-muscl-shock": cs.Scheme(integrator="rk2", reconstruction="muscl", correction="tkc",
                                 limiter="vanleer-shock", conduction=0.5),
}


def sod_1d(scheme):
    """Sod tube between walls, 160 particles."""
    gas = cs.IdealGas(gamma=1.4)
    scene = cs.Scene(dim=1, scheme=scheme)
    scene.add_block(gas, lo=(-0.5,), hi=(0.0,), rho=1.0, p=1.0, dx=1 / 160)
    scene.add_block(gas, lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, dx=1 / 160)
    scene.set_boundary(0, "wall", "wall", bounds=(-0.5, 0.5))
    return scene


def box_2d(scheme, spacing=1 / 20):
    """A 2D box with walls: a pressure jump and a shear flow, the particles given in
    random order so that the library's spatial sort reorders them."""
    x, cell = cs.lattice.cell_centres((0.0, 0.0), (1.0, 1.0), spacing)
    x = x[np.random.default_rng(3).permutation(len(x))]
    scene = cs.Scene(dim=2, scheme=scheme)
    for axis in (0, 1):
        scene.set_boundary(axis, "wall", "wall", bounds=(0.0, 1.0))
    v = np.stack([0.5 * np.sin(np.pi * x[:, 1]), 0.2 * np.sin(np.pi * x[:, 0])], axis=1)
    scene.add_particles(cs.IdealGas(), x=x, m=np.prod(cell), rho=1.0,
                        p=np.where(x[:, 0] < 0.4, 2.0, 1.0), v=v)
    return scene


SCENES = {"1d": sod_1d, "2d": box_2d}


def state(sim):
    """Every input and state field (x_ref, h_ref included) in global-id order."""
    order = np.argsort(sim.id)
    return {name: sim.field(name)[..., order].copy() for name in sim.field_names()
            if sim.field_info(name)["access"] in ("input", "state")}


def assert_same_state(a, b):
    sa, sb = state(a), state(b)
    assert sa.keys() == sb.keys()
    differ = [name for name in sa if not np.array_equal(sa[name], sb[name])]
    assert not differ, f"fields differ after the restart: {differ}"
    assert a.core.clock() == b.core.clock()


@pytest.mark.parametrize("dim", SCENES)
@pytest.mark.parametrize("scheme", SCHEMES)
def test_restart_continues_bit_for_bit(tmp_path, dim, scheme):
    """Run to step 20, checkpoint, restart, run to t_end: the same state as a run
    straight to t_end, field by field and bit by bit."""
    t_end = 0.12 if dim == "1d" else 0.8
    scene = SCENES[dim](SCHEMES[scheme])
    whole = cs.Simulation(scene, threads=THREADS, progress=False)
    whole.run(t_end)
    first = cs.Simulation(scene, threads=THREADS, progress=False)
    first.run(t_end, max_steps=20)
    assert first.step == 20 and first.t < t_end
    path = first.checkpoint(tmp_path / "at20.h5")
    restarted = cs.Simulation.restart(path, threads=THREADS, progress=False, scene=scene)
    assert restarted.step == 20 and restarted.t == first.t
    assert_same_state(first, restarted)
    assert restarted.stats() == first.stats()  # the last step's dt, its limit and particle too
    assert restarted.stats()["dt"] > 0.0
    restarted.run(t_end)
    assert restarted.step == whole.step > 30
    assert_same_state(whole, restarted)
    assert restarted.stats() == whole.stats()
    assert restarted.drift() == whole.drift()


def test_restart_from_a_cadence_checkpoint_reproduces_the_snapshots(tmp_path):
    """Snapshots every 0.05 s and checkpoints every 5 steps; a restart from the second
    checkpoint with the same outputs rewrites the later snapshots identically."""
    scene = box_2d(SCHEMES["rk2"])
    t_end = 0.5

    def outputs(d):
        return [cs.Snapshots(d, every=0.05), cs.Checkpoints(d / "ckpt", every_steps=5, keep=50)]

    whole = cs.Simulation(scene, threads=THREADS, progress=False, output=outputs(tmp_path / "a"))
    whole.run(t_end)
    run_a = cs.open_run(tmp_path / "a")
    assert len(run_a.checkpoints) >= 3
    restart_from = run_a.checkpoints[1]
    first = cs.load(restart_from)
    assert first.step == 10 and first.t not in run_a.times  # between two snapshot times
    # the restarted run writes into a copy of the directory holding only the early files
    b = tmp_path / "b"
    (b / "ckpt").mkdir(parents=True)
    for snap in run_a.paths:
        if cs.load(snap).step <= first.step:
            (b / snap.name).write_bytes(snap.read_bytes())
    sim = cs.Simulation.restart(restart_from, threads=THREADS, progress=False, output=outputs(b))
    sim.run(t_end)
    assert_same_state(whole, sim)
    run_b = cs.open_run(b)
    np.testing.assert_array_equal(run_b.times, run_a.times)
    assert run_b.steps == run_a.steps
    for sa, sb in zip(run_a, run_b):
        for name in sa:
            assert np.array_equal(sa[name], sb[name]), (sa.path.name, name)


def test_checkpoint_holds_the_state_in_memory_order(tmp_path):
    sim = cs.Simulation(box_2d(SCHEMES["euler"]), threads=THREADS, progress=False)
    sim.run(1.0, max_steps=12)
    path = sim.checkpoint(tmp_path / "c.h5")
    stored = cs.io.read_checkpoint(path)
    assert set(stored["fields"]) == set(state(sim)) and {"x_ref", "h_ref"} <= set(stored["fields"])
    for name, data in stored["fields"].items():
        assert np.array_equal(data, sim.field(name)), name
    meta = stored["meta"]
    assert meta["clock"] == sim.core.clock()
    assert meta["materials"][0]["library"]["cs_floor"] == sim.core.material(0)["cs_floor"] > 0
    assert meta["settings"] == {k: list(v) if isinstance(v, tuple) else v
                                for k, v in sim.core.config().items()}
    # load() gives the same state in global-id order
    snap = cs.load(path)
    assert snap.kind == "checkpoint" and snap.step == 12
    for name, data in state(sim).items():
        assert np.array_equal(snap[name], data), name


def test_truncated_checkpoint_is_refused_and_snapshots_stay_readable(tmp_path):
    scene = sod_1d(SCHEMES["rk2"])
    sim = cs.Simulation(scene, threads=THREADS, progress=False,
                        output=[cs.Snapshots(tmp_path, every=0.02),
                                cs.Checkpoints(tmp_path / "checkpoints", every=0.04)])
    sim.run(0.08)
    run = cs.open_run(tmp_path)
    latest = run.latest_checkpoint
    data = latest.read_bytes()
    latest.write_bytes(data[: len(data) // 2])
    with pytest.raises(cs.CheckpointError) as info:
        cs.Simulation.restart(latest)
    message = str(info.value)
    assert message.startswith(f"checkpoint {latest}: truncated: ")
    print(message)
    # the snapshots written before are intact
    again = cs.open_run(tmp_path)
    assert len(again) == 5 and again.times[-1] == 0.08
    for snap in again:
        assert snap["rho"].shape == (sim.n,) and np.all(snap["rho"] > 0)


def test_changed_checkpoint_data_fail_the_checksum(tmp_path, unsealed):
    """A valid HDF5 file with one changed value: the integrity block refuses it; without
    the block (a checkpoint written before it) the field's own SHA-256 does."""
    h5py = pytest.importorskip("h5py")
    sim = cs.Simulation(sod_1d(SCHEMES["euler"]), threads=THREADS, progress=False)
    sim.run(0.05)
    path = sim.checkpoint(tmp_path / "c.h5")
    old = unsealed(path)
    for changed in (path, old):
        with h5py.File(changed, "r+") as f:
            f["fields/e"][3] += 1e-9
    with pytest.raises(cs.CheckpointError, match=r"its SHA-256 differs from the one in its "
                                                 "integrity block"):
        cs.Simulation.restart(path)
    with pytest.raises(cs.CheckpointError, match=r"field 'e' fails its SHA-256 checksum"):
        cs.Simulation.restart(old)
    with h5py.File(old, "r+") as f:
        f.attrs["format"] = "something else"
    with pytest.raises(cs.CheckpointError, match="not a pycsph checkpoint"):
        cs.io.read_checkpoint(old)
    with pytest.raises(cs.CheckpointError, match="no such file"):
        cs.io.read_checkpoint(tmp_path / "missing.h5")


def test_checkpoints_keep_the_last_k_and_restart_needs_a_matching_scene(tmp_path):
    scene = sod_1d(SCHEMES["euler"])
    out = cs.Checkpoints(tmp_path, every_steps=10, keep=2)
    sim = cs.Simulation(scene, threads=THREADS, progress=False, output=out)
    sim.run(1.0, max_steps=45)
    assert [p.name for _, p in out.files()] == ["checkpoint_000000040.h5",
                                                 "checkpoint_000000045.h5"]
    with pytest.raises(ValueError, match="80 particles in the scene, 160 in the checkpoint"):
        cs.Simulation.restart(out.latest(), scene=_half_tube())
    with pytest.raises(ValueError, match="setting integrator = 'rk2' in the scene"):
        cs.Simulation.restart(out.latest(), scene=sod_1d(SCHEMES["rk2"]))


def _half_tube():
    scene = cs.Scene(dim=1, scheme=SCHEMES["euler"])
    scene.add_block(cs.IdealGas(), lo=(-0.5,), hi=(0.0,), rho=1.0, p=1.0, dx=1 / 160)
    scene.set_boundary(0, "wall", "wall", bounds=(-0.5, 0.5))
    return scene


def test_restart_keeps_scheme_materials_metadata_and_drift(tmp_path):
    gas = cs.StiffenedGas(gamma=4.4, p_inf=6e8, name="water")
    scene = cs.Scene(dim=1, scheme=cs.Scheme(integrator="euler", cfl=0.25))
    scene.add_block(gas, lo=(0.0,), hi=(1.0,), rho=1000.0, p=1e5, v=(10.0,), dx=0.01)
    sim = cs.Simulation(scene, threads=1, progress=False, metadata={"case": "water"})
    sim.run(1e-4, max_steps=5)
    again = cs.Simulation.restart(sim.checkpoint(tmp_path / "w.h5"), progress=False)
    assert again.scheme == sim.scheme and again.materials == sim.materials
    assert again.metadata == {"case": "water"} and again.restarted_from == tmp_path / "w.h5"
    assert again.drift() == sim.drift() and again.scene is None


def periodic_box():
    """A 2D periodic box with a shear flow: particles cross the box faces."""
    x, cell = cs.lattice.cell_centres((0.0, 0.0), (1.0, 1.0), 1 / 16)
    scene = cs.Scene(dim=2, scheme=SCHEMES["euler"])
    for axis in (0, 1):
        scene.set_boundary(axis, "periodic", "periodic", bounds=(0.0, 1.0))
    v = np.stack([np.sin(2 * np.pi * x[:, 1]), np.cos(2 * np.pi * x[:, 0])], axis=1)
    scene.add_particles(cs.IdealGas(), x=x, m=np.prod(cell), rho=1.0, p=1.0, v=v)
    return scene


def test_restart_of_a_periodic_box_with_a_particle_across_a_face(tmp_path):
    scene = periodic_box()
    whole = cs.Simulation(scene, threads=THREADS, progress=False)
    whole.run(1.0, max_steps=40)
    sim = cs.Simulation(scene, threads=THREADS, progress=False)
    while sim.step < 40 and np.all((sim.x >= 0.0) & (sim.x < 1.0)):
        sim.run(1.0, max_steps=1)
    assert np.any((sim.x < 0.0) | (sim.x >= 1.0)), "no particle outside the box: test setup"
    restarted = cs.Simulation.restart(sim.checkpoint(tmp_path / "p.h5"), threads=THREADS,
                                      progress=False)
    restarted.run(1.0, max_steps=40 - restarted.step)
    assert_same_state(whole, restarted)


def _tube(gamma=1.4, p_left=1.0, v_right=0.0):
    gas = cs.IdealGas(gamma=gamma)
    scene = cs.Scene(dim=1, scheme=SCHEMES["euler"])
    scene.add_block(gas, lo=(-0.5,), hi=(0.0,), rho=1.0, p=p_left, dx=1 / 40)
    scene.add_block(gas, lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, v=(v_right,), dx=1 / 40)
    scene.set_boundary(0, "wall", "wall", bounds=(-0.5, 0.5))
    return scene


def test_restart_refuses_a_scene_of_other_parameters_or_initial_state(tmp_path):
    """A scene that differs only in a material constant or in the initial particle
    state is not the run's scene: each difference is named."""
    sim = cs.Simulation(_tube(), threads=1, progress=False)
    sim.run(1.0, max_steps=5)
    path = sim.checkpoint(tmp_path / "c.h5")
    with pytest.raises(ValueError, match=r"material 0 \(IdealGas\) gamma = 1.67 in the scene, "
                                         r"1.4 in the checkpoint"):
        cs.Simulation.restart(path, scene=_tube(gamma=1.67))
    with pytest.raises(ValueError, match=r"initial particle field\(s\) p differ"):
        cs.Simulation.restart(path, scene=_tube(p_left=1.01))
    with pytest.raises(ValueError, match=r"initial particle field\(s\) v differ"):
        cs.Simulation.restart(path, scene=_tube(v_right=1e-12))
    # the scene itself is accepted, also by the checkpoint of a restarted run
    again = cs.Simulation.restart(path, scene=_tube(), progress=False)
    again.run(1.0, max_steps=3)
    cs.Simulation.restart(again.checkpoint(tmp_path / "d.h5"), scene=_tube(), progress=False)
    with pytest.raises(ValueError, match=r"initial particle field\(s\) p differ"):
        cs.Simulation.restart(tmp_path / "d.h5", scene=_tube(p_left=2.0))
