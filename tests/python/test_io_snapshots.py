"""Snapshots: contents in global-id order, cadences, the XDMF index read by meshio."""

import pathlib
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import pycsph as cs

h5py = pytest.importorskip("h5py")


def shuffled_box(scheme=None, spacing=1 / 16):
    """2D box with walls, particles in random order (the library's sort reorders them)."""
    x, cell = cs.lattice.cell_centres((0.0, 0.0), (1.0, 1.0), spacing)
    x = x[np.random.default_rng(5).permutation(len(x))]
    scene = cs.Scene(dim=2, scheme=scheme or cs.Scheme(integrator="euler"))
    for axis in (0, 1):
        scene.set_boundary(axis, "wall", "wall", bounds=(0.0, 1.0))
    v = np.stack([0.5 * np.sin(np.pi * x[:, 1]), np.zeros(len(x))], axis=1)
    scene.add_particles(cs.IdealGas(), x=x, m=np.prod(cell), rho=1.0,
                        p=np.where(x[:, 0] < 0.5, 2.0, 1.0), v=v)
    return scene


def sod(n=100):
    scene = cs.Scene(dim=1, scheme=cs.Scheme(integrator="euler"))
    gas = cs.IdealGas()
    scene.add_block(gas, lo=(-0.5,), hi=(0.0,), rho=1.0, p=1.0, dx=1 / n)
    scene.add_block(gas, lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, dx=1 / n)
    scene.set_boundary(0, "wall", "wall", bounds=(-0.5, 0.5))
    return scene


def test_snapshot_holds_the_fields_in_global_id_order_with_units_and_metadata(tmp_path):
    sim = cs.Simulation(shuffled_box(), threads=1, progress=False, metadata={"case": "box"})
    sim.run(1.0, max_steps=15)
    assert not np.array_equal(sim.id, np.arange(sim.n))  # the library did reorder
    path = cs.io.write_snapshot(sim, tmp_path / "s.h5")
    snap = cs.load(path)
    order = np.argsort(sim.id)
    expected = ["x", "v", "m", "rho", "e", "p", "h", "mat", "id", "rho0", "eps", "E", "cs"]
    assert sorted(snap) == sorted(expected)
    for name in expected:
        assert np.array_equal(snap[name], sim.field(name)[..., order]), name
        assert snap.units[name] == sim.field_info(name)["units"]
    assert np.array_equal(snap["id"], np.arange(sim.n))
    assert (snap.t, snap.step, snap.dim, snap.n) == (sim.t, 15, 2, sim.n)
    meta = snap.meta
    assert meta["csph_version"] == cs.__version__ and meta["build_info"] == cs._core.build_info()
    assert meta["scheme"]["integrator"] == "euler" and meta["settings"]["k_h"] == 1.55
    assert meta["materials"][0]["type"] == "IdealGas"
    assert meta["materials"][0]["library"] == sim.core.material(0)
    assert meta["boundaries"][0] == {"axis": 0, "lo": "symmetry", "hi": "symmetry", "bounds": [0.0, 1.0]}
    assert meta["clock"] == sim.core.clock() and snap.metadata == {"case": "box"}
    with h5py.File(path, "r") as f:  # on disk: particle-major rows for the viewers
        assert f["fields/x"].shape == (sim.n, 2) and f["fields/x"].attrs["components"] == "x y"
        assert f["fields/rho"].attrs["units"] == "kg/m^3"
    assert not list(tmp_path.glob(".*.tmp"))  # the temporary file was renamed


def test_solid_snapshot_holds_stress_and_plastic_strain(tmp_path):
    steel = cs.LinearElastic(rho0=7800.0, c0=4500.0, shear_modulus=80e9, yield_stress=3e8)
    scene = cs.Scene(dim=2, scheme=cs.Scheme(integrator="euler"))
    scene.add_block(steel, lo=(0.0, 0.0), hi=(0.01, 0.01), rho=7800.0, p=0.0, dx=1e-3,
                    v=lambda x: np.stack([50.0 * (x[:, 1] - 0.005) / 0.005, 0 * x[:, 0]], axis=1))
    sim = cs.Simulation(scene, threads=1, progress=False)
    sim.run(1.0, max_steps=5)
    snap = cs.load(cs.io.write_snapshot(sim, tmp_path / "solid.h5"))
    order = np.argsort(sim.id)
    for name in ("S", "eps_p"):
        assert np.array_equal(snap[name], sim.field(name)[..., order])
    assert snap["S"].shape == (6, sim.n) and snap.units["S"] == "Pa"
    with h5py.File(snap.path, "r") as f:
        assert f["fields/S"].attrs["components"] == "xx yy zz xy xz yz"
    everything = cs.load(cs.io.write_snapshot(sim, tmp_path / "all.h5", fields="all"))
    assert {"dS", "cl", "ct", "grad_u", "dv", "S"} <= set(everything)
    assert "x_ref" not in everything and "x0" not in everything


def test_snapshot_names_the_components_of_a_tensor_gradient(tmp_path):
    steel = cs.LinearElastic(rho0=7800.0, c0=4500.0, shear_modulus=80e9)
    scene = cs.Scene(dim=2, scheme=cs.Scheme(integrator="euler", reconstruction="muscl"))
    scene.add_block(steel, lo=(0.0, 0.0), hi=(0.01, 0.01), rho=7800.0, p=0.0, dx=1e-3)
    sim = cs.Simulation(scene, threads=1, progress=False)
    sim.run(1.0, max_steps=1)
    with h5py.File(cs.io.write_snapshot(sim, tmp_path / "all.h5", fields="all"), "r") as f:
        grad = f["fields/grad_S"]
        assert grad.shape == (sim.n, 12) and grad.attrs["shape"] == "tensor_gradient"
        assert grad.attrs["components"].split()[:3] == ["xx,x", "xx,y", "yy,x"]


def test_xdmf_of_a_2d_run_opens_as_a_time_series_in_meshio(tmp_path):
    """meshio's XDMF TimeSeriesReader (an independent reader) finds every snapshot with
    every field on all particles. meshio keeps the points of the first grid only (its
    time series have a fixed mesh), so the moving positions are checked in the XML:
    each grid takes its geometry from its own snapshot file."""
    meshio = pytest.importorskip("meshio")
    sim = cs.Simulation(shuffled_box(), threads=1, progress=False,
                        output=cs.Snapshots(tmp_path, every=0.05))
    sim.run(0.2)
    run = cs.open_run(tmp_path)
    assert len(run) == 5
    fields = set(run[0])
    with meshio.xdmf.TimeSeriesReader(tmp_path / "snapshot.xdmf") as reader:
        points, cells = reader.read_points_cells()
        assert points.shape == (sim.n, 2)
        np.testing.assert_array_equal(points, run[0]["x"].T)
        assert cells[0].type == "vertex" and len(cells[0].data) == sim.n
        assert reader.num_steps == len(run)
        for k in range(reader.num_steps):
            t, point_data, _ = reader.read_data(k)
            assert t == run.times[k]
            assert set(point_data) == fields
            snap = run[k]
            for name, data in point_data.items():
                assert data.shape[0] == sim.n, name
                np.testing.assert_array_equal(data, snap[name].T)
    root = ET.parse(tmp_path / "snapshot.xdmf").getroot()
    grids = root.find("Domain/Grid").findall("Grid")
    for grid, path in zip(grids, run.paths):
        assert grid.find("Geometry/DataItem").text == f"{path.name}:/fields/x"


def test_1d_series_pads_the_geometry_for_the_viewers(tmp_path):
    sim = cs.Simulation(sod(), threads=1, progress=False, output=cs.Snapshots(tmp_path, every=0.1))
    sim.run(0.2)
    run = cs.open_run(tmp_path)
    with h5py.File(run.paths[-1], "r") as f:
        xy = f["geometry"][()]
    np.testing.assert_array_equal(xy[:, 0], run[-1]["x"][0])
    assert np.all(xy[:, 1] == 0.0)
    item = ET.parse(run.index).getroot().find("Domain/Grid/Grid/Geometry/DataItem")
    assert item.text.endswith(":/geometry") and item.get("Dimensions") == f"{sim.n} 2"


def test_cadence_in_time_lands_on_the_output_times(tmp_path):
    sim = cs.Simulation(sod(), threads=1, progress=False,
                        output=cs.Snapshots(tmp_path, every=0.03))
    sim.run(0.2)
    run = cs.open_run(tmp_path)
    # k * 0.03 exactly (the library lands on them), then the end of the run
    assert list(run.times) == [k * 0.03 for k in range(7)] + [0.2]
    assert run.steps == sorted(set(run.steps))


def test_cadence_in_steps_does_not_change_the_run(tmp_path):
    plain = cs.Simulation(sod(), threads=1, progress=False)
    plain.run(0.1)
    out = cs.Snapshots(tmp_path, every_steps=7)
    sim = cs.Simulation(sod(), threads=1, progress=False, output=out)
    sim.run(0.1)
    run = cs.open_run(tmp_path)
    assert run.steps == list(range(0, sim.step, 7)) + [sim.step]
    for name in ("x", "v", "rho", "e", "h"):
        assert np.array_equal(plain.field(name)[..., np.argsort(plain.id)],
                              sim.field(name)[..., np.argsort(sim.id)])
    assert cs.Snapshots(tmp_path).every_steps == cs.io.DEFAULT_EVERY_STEPS == 100


def test_run_level_output_and_both_cadences(tmp_path):
    sim = cs.Simulation(sod(), threads=1, progress=False)
    sim.run(0.05)  # no output
    out = cs.Snapshots(tmp_path, every=0.04, every_steps=25, at_end=False, fields=["rho"])
    sim.run(0.2, output=out)
    run = cs.open_run(tmp_path)
    steps, times = run.steps, list(run.times)
    # the run started between output points: nothing at its start, t = 0.05
    assert 0.05 < times[0] <= 0.08 and 0.08 in times
    assert all(t == round(t / 0.04) * 0.04 or s % 25 == 0 for s, t in zip(steps, times))
    assert any(s % 25 == 0 and t != round(t / 0.04) * 0.04 for s, t in zip(steps, times))
    assert set(run[0]) == {"x", "id", "rho"}
    with pytest.raises(ValueError, match="already writes the output of another simulation"):
        cs.Simulation(sod(), threads=1, progress=False).run(0.01, output=out)


def test_a_new_run_replaces_the_series_in_its_directory(tmp_path):
    first = cs.Simulation(sod(), threads=1, progress=False, output=cs.Snapshots(tmp_path, every=0.05))
    first.run(0.2)
    assert len(cs.open_run(tmp_path)) == 5
    other = pathlib.Path(tmp_path / "notes.h5")
    other.write_bytes(b"not ours")
    second = cs.Simulation(sod(50), threads=1, progress=False,
                           output=cs.Snapshots(tmp_path, every=0.05))
    second.run(0.1)
    run = cs.open_run(tmp_path)
    assert len(run) == 3 and all(snap.n == 50 for snap in run)
    assert other.read_bytes() == b"not ours"


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match="every = -1"):
        cs.Snapshots("d", every=-1)
    with pytest.raises(ValueError, match="every_steps = 0.5"):
        cs.Checkpoints("d", every_steps=0.5)
    with pytest.raises(ValueError, match="keep = 0"):
        cs.Checkpoints("d", keep=0)
    with pytest.raises(ValueError, match="prefix"):
        cs.Snapshots("d", prefix="a/b")
    with pytest.raises(TypeError, match="expected pycsph.io.Snapshots or Checkpoints"):
        cs.Simulation(sod(), progress=False, output=["out"])
    sim = cs.Simulation(sod(), progress=False)
    with pytest.raises(cs.UnknownNameError, match="unknown field 'rhoo'"):
        cs.io.write_snapshot(sim, "never.h5", fields=["rhoo"])
    with pytest.raises(ValueError, match="not used by this simulation's scheme"):
        cs.io.write_snapshot(sim, "never.h5", fields=["S"])
    assert not pathlib.Path("never.h5").exists()


def test_rz_snapshots_and_xdmf_name_r_and_z(tmp_path):
    """An r-z run's snapshots name the coordinates r, z and the components r, z, t (the hoop
    direction); its XDMF index shows the half-plane (XY geometry, x = r >= 0, y = z) and carries
    r, z, u_r, u_z as named scalars, which meshio reads like every other attribute."""
    meshio = pytest.importorskip("meshio")
    scene = cs.Scene(geometry="rz")
    solid = cs.LinearElastic(rho0=1.0, c0=1.0, shear_modulus=0.3)
    scene.add_block(solid, lo=(0.0, 0.0), hi=(0.5, 1.0), rho=1.05, e=0.0, dx=1 / 8)
    sim = cs.Simulation(scene, threads=1, progress=False, output=cs.Snapshots(tmp_path, every_steps=5))
    sim.run(1e9, max_steps=10)
    run = cs.open_run(tmp_path)
    snap = run[-1]
    assert snap.meta["geometry"] == "rz" and snap.meta["coordinates"] == "r z"
    with h5py.File(run.paths[-1], "r") as f:
        assert f["fields/v"].attrs["components"] == "r z"
        assert f["fields/S"].attrs["components"] == "rr zz tt rz rt zt"
        np.testing.assert_array_equal(f["rz/r"][()], snap["x"][0])
        np.testing.assert_array_equal(f["rz/z"][()], snap["x"][1])
        np.testing.assert_array_equal(f["rz/u_r"][()], snap["v"][0])
        np.testing.assert_array_equal(f["rz/u_z"][()], snap["v"][1])
    assert np.all(snap["x"][0] > 0.0) and np.abs(snap["v"][0]).max() > 0.0  # the body moves in r
    grid = ET.parse(run.index).getroot().find("Domain/Grid/Grid")
    assert grid.find("Geometry").get("GeometryType") == "XY"
    names = {a.get("Name"): a.find("DataItem").text for a in grid.findall("Attribute")}
    assert names["r"].endswith(":/rz/r") and names["u_z"].endswith(":/rz/u_z")
    with meshio.xdmf.TimeSeriesReader(run.index) as reader:
        reader.read_points_cells()
        _, point_data, _ = reader.read_data(reader.num_steps - 1)
    np.testing.assert_array_equal(point_data["u_r"], snap["v"][0])
    np.testing.assert_array_equal(point_data["r"], snap["x"][0])

    # a Cartesian snapshot keeps its names
    cart = cs.Simulation(shuffled_box(), threads=1, progress=False)
    path = cs.io.snapshots.write_snapshot(cart, tmp_path / "cart.h5")
    with h5py.File(path, "r") as f:
        assert f.attrs["geometry"] == "cartesian" and "rz" not in f
        assert f["fields/v"].attrs["components"] == "x y"
