"""Behaviour of the pycsph Python API: scenes, field views, stats, runs."""

import gc
import io

import numpy as np
import pytest

import pycsph as cs
from pycsph import _core
from pycsph.progress import ProgressLine, format_duration


def sod_scene(n_left=100, scheme=None):
    """1D Sod shock tube: equal-mass particles, n_left on the left half."""
    gas = cs.IdealGas(gamma=1.4)
    scene = cs.Scene(dim=1, scheme=scheme)
    m = 0.5 / n_left  # rho_left * dx
    scene.add_block(gas, lo=(-0.5,), hi=(0.0,), rho=1.0, p=1.0, dx=0.5 / n_left)
    scene.add_block(gas, lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, mass=m)
    return scene


def shuffled_lattice_scene(seed=1):
    """A 2D periodic box of particles given in random order, so that the
    library's spatial sort at init reorders them."""
    x, spacing = cs.lattice.cell_centres((0.0, 0.0), (1.0, 1.0), 1 / 16)
    x = x[np.random.default_rng(seed).permutation(len(x))]
    # Euler: its neighbour rebuilds re-sort the particles (RK2 rebuilds mostly in the
    # predictor stage, which does not sort)
    scene = cs.Scene(dim=2, scheme=cs.Scheme(integrator="euler"))
    scene.set_boundary(0, "periodic", "periodic", bounds=(0.0, 1.0))
    scene.set_boundary(1, "periodic", "periodic", bounds=(0.0, 1.0))
    # a smooth velocity field, so that particles move and lists are rebuilt
    v = np.stack([np.sin(2 * np.pi * x[:, 1]), np.cos(2 * np.pi * x[:, 0])], axis=1)
    scene.add_particles(cs.IdealGas(), x=x, m=np.prod(spacing), rho=1.0, p=1.0, v=v)
    return scene, x, v


# ---------------------------------------------------------------- lattice and scene
def test_block_equal_spacing_counts_and_masses():
    scene = cs.Scene(dim=2)
    ids = scene.add_block(cs.IdealGas(), lo=(0.0, 0.0), hi=(1.0, 0.5), rho=2.0, p=1.0, dx=0.1)
    data = scene.particles()
    assert ids == slice(0, 50)
    assert data["x"].shape == (50, 2)
    np.testing.assert_allclose(data["m"], 2.0 * 0.1 * 0.1, rtol=1e-14)
    np.testing.assert_allclose(data["m"].sum(), 2.0 * 0.5, rtol=1e-13)  # rho * area
    # cell centres: first particle half a spacing from the corner
    np.testing.assert_allclose(data["x"].min(axis=0), (0.05, 0.05), rtol=1e-14)
    np.testing.assert_allclose(data["x"].max(axis=0), (0.95, 0.45), rtol=1e-14)


def test_block_spacing_adjusted_to_fill_the_box():
    x, spacing = cs.lattice.cell_centres((0.0,), (1.0,), 0.3)  # 1/0.3 = 3.33 -> 3 cells
    np.testing.assert_allclose(spacing, [1 / 3])
    np.testing.assert_allclose(x[:, 0], [1 / 6, 0.5, 5 / 6])


def test_block_equal_mass():
    scene = sod_scene(n_left=100)
    data = scene.particles()
    # left: dx = 1/200 -> 100 particles; right: dx = m / 0.125 = 0.04 -> 12.5 -> 12 cells
    assert len(data["m"]) == 100 + 12
    np.testing.assert_allclose(data["m"][:100], 0.005, rtol=1e-14)
    # the right block fills [0, 0.5] exactly, so its masses are rho * L / 12
    np.testing.assert_allclose(data["m"][100:], 0.125 * 0.5 / 12, rtol=1e-14)
    np.testing.assert_allclose(data["m"].sum(), 0.5 * 1.0 + 0.5 * 0.125, rtol=1e-13)


def test_block_equal_mass_exact_when_lengths_divide():
    scene = cs.Scene(dim=1)
    scene.add_block(cs.IdealGas(), lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, mass=0.0025)
    m = scene.particles()["m"]
    assert len(m) == 25
    np.testing.assert_allclose(m, 0.0025, rtol=1e-14)


def test_block_shape_mask_and_callable_fields():
    def disc(x):
        return np.sum((x - 0.5) ** 2, axis=1) < 0.3**2

    scene = cs.Scene(dim=2)
    scene.add_block(cs.IdealGas(), lo=(0, 0), hi=(1, 1), dx=0.05, shape=disc,
                    rho=lambda x: 1.0 + x[:, 0], p=1.0, v=lambda x: np.stack([x[:, 1], -x[:, 0]], 1))
    with pytest.warns(UserWarning, match=r"differs by -0.98% from that of the shape"):
        data = scene.particles()  # the cells kept have 0.280 of the disc's 0.283 m^2
    centres = (np.arange(20) + 0.5) * 0.05
    gx, gy = np.meshgrid(centres, centres, indexing="ij")
    inside = (gx - 0.5) ** 2 + (gy - 0.5) ** 2 < 0.09
    assert len(data["m"]) == inside.sum()
    np.testing.assert_allclose(data["rho"], 1.0 + data["x"][:, 0])
    np.testing.assert_allclose(data["m"], data["rho"] * 0.05**2)
    np.testing.assert_allclose(data["v"][:, 0], data["x"][:, 1])


def test_materials_registered_in_order_of_first_use():
    air, water = cs.IdealGas(name="air"), cs.StiffenedGas(gamma=4.4, p_inf=6e8, name="water")
    scene = cs.Scene(dim=1)
    scene.add_block(water, lo=(0,), hi=(1,), rho=1000.0, p=1e5, dx=0.1)
    scene.add_block(air, lo=(1,), hi=(2,), rho=1.0, p=1e5, dx=0.1)
    scene.add_block(cs.IdealGas(name="air"), lo=(2,), hi=(3,), rho=1.0, p=1e5, dx=0.1)  # equal
    scene.add_block("water", lo=(3,), hi=(4,), rho=1000.0, p=1e5, dx=0.1)  # by name
    assert scene.materials == (water, air)
    mat = scene.particles()["mat"]
    np.testing.assert_array_equal(mat, np.repeat([0, 1, 1, 0], 10))
    sim = cs.Simulation(scene, threads=1, progress=False)
    assert sim.materials == (water, air)
    assert sim.core.material(0)["p_inf"] == 6e8
    assert sim.core.material(1)["eos"] == "ideal"


def test_material_eos_helpers():
    gas = cs.IdealGas(gamma=1.4)
    assert gas.pressure(2.0, 3.0) == pytest.approx(0.4 * 2.0 * 3.0, rel=1e-15)
    np.testing.assert_allclose(gas.energy(np.array([1.0, 2.0]), 1.0), [2.5, 1.25], rtol=1e-15)
    water = cs.StiffenedGas(gamma=4.4, p_inf=6e8)
    e = water.energy(1000.0, 1e5)
    assert water.pressure(1000.0, e) == pytest.approx(1e5, rel=1e-6)  # 6e8 cancels: ~1e-16 * 2.6e9
    assert water.sound_speed(1000.0, e) == pytest.approx(np.sqrt(4.4 * (1e5 + 6e8) / 1000.0), rel=1e-14)


def test_solid_materials_and_stress_fields():
    """A Mie-Grueneisen solid with strength: parameters reach the library, the stress
    fields exist, and a 1D impact yields at the von Mises limit |S_xx| = 2/3 Y."""
    al = cs.MieGruneisen(rho0=2785.0, c0=5328.0, s=1.338, gamma0=2.0, shear_modulus=27.6e9,
                         yield_stress=0.3e9, name="Al")
    scene = cs.Scene(dim=1)
    scene.add_block(al, lo=(-0.005,), hi=(0.0,), rho=2785.0, p=0.0, v=(200.0,), dx=1e-4)
    scene.add_block("Al", lo=(0.0,), hi=(0.01,), rho=2785.0, p=0.0, dx=1e-4)
    sim = cs.Simulation(scene, threads=1, progress=False)
    params = sim.core.material(0)
    assert {k: params[k] for k in al.params()} == al.params() | {"cs_floor": params["cs_floor"]}
    assert params["cs_floor"] > 0  # resolved from the automatic 0
    assert sim.field("S").shape == (6, sim.n) and sim.field_info("S")["shape"] == "tensor"
    sim.run(5e-7)
    s_xx = np.abs(sim.field("S")[0])
    assert s_xx.max() == pytest.approx(2.0 / 3.0 * 0.3e9, rel=1e-9)  # radial return is exact
    assert sim.field("eps_p").max() > 0
    assert sim.drift()["momentum"] < 1e-12 and abs(sim.drift()["energy"]) < 1e-12


def test_linear_elastic_material_pressure_depends_on_density_only():
    mat = cs.LinearElastic(rho0=1000.0, c0=1500.0)
    assert mat.pressure(1001.0, 123.0) == pytest.approx(1000.0 * 1500.0**2 * 1e-3, rel=1e-12)
    assert mat.energy(1001.0, 5.0) == 0.0
    assert mat.label == "LinearElastic(rho0=1000)"


def test_scheme_settings_reach_the_library():
    scheme = cs.Scheme(integrator="euler", reconstruction="muscl", limiter="minmod",
                       correction="tkc", kernel="wendland", k_h=1.5, cfl=0.2, h_mode="constant",
                       interfaces="bonded", skin=0.5, dt_growth=1.2, dt_min=1e-12)
    scene = sod_scene(20, scheme)
    scene.set_boundary(0, "wall", "wall", bounds=(-0.5, 0.5))
    scene.gravity = (-1.0,)
    cfg = cs.Simulation(scene, threads=1, progress=False).core.config()
    expected = dict(integrator="euler", reconstruction="muscl", limiter="minmod", correction="tkc",
                    kernel="wendland", k_h=1.5, cfl=0.2, h_mode="constant", interfaces="bonded",
                    skin=0.5,
                    dt_growth=1.2, dt_min=1e-12, bc_lo=("symmetry",), bc_hi=("symmetry",),
                    box_lo=(-0.5,), box_hi=(0.5,), gravity=(-1.0,))
    assert {k: cfg[k] for k in expected} == expected


def test_none_selects_the_library_defaults():
    sim = cs.Simulation(sod_scene(20, cs.Scheme(k_h=None, cfl=None)), threads=1, progress=False)
    cfg = sim.core.config()
    assert cfg["cfl"] == 0.5  # RK2 (csph.h)
    assert 0.8 <= cfg["k_h"] <= 3.0
    np.testing.assert_allclose(sim.h, cfg["k_h"] * sim.m / sim.rho, rtol=1e-14)


# ---------------------------------------------------------------- fields
@pytest.mark.parametrize("dim", [1, 2, 3])
def test_field_shapes_and_dtypes(dim):
    scheme = cs.Scheme(reconstruction="muscl", correction="tkc")
    scene = cs.Scene(dim=dim, scheme=scheme)
    scene.add_block(cs.IdealGas(), lo=(0,) * dim, hi=(1,) * dim, rho=1.0, p=1.0, dx=0.25)
    sim = cs.Simulation(scene, threads=1, progress=False)
    n = 4**dim
    assert sim.n == n
    for name in ("x", "v"):
        assert getattr(sim, name).shape == (dim, n)
    for name in ("rho", "p", "e", "m", "h", "cs", "id", "mat"):
        assert getattr(sim, name).shape == (n,)
    assert sim.field("kgc").shape == (dim * dim, n)
    assert sim.field("grad_v").shape == (dim * dim, n)
    assert sim.field("grad_p").shape == (dim, n)
    assert sim.x.dtype == np.float64 and sim.id.dtype == np.int64 and sim.mat.dtype == np.int32
    info = sim.field_info("grad_v")
    assert (info["shape"], info["ncomp"], info["access"]) == ("matrix", dim * dim, "derived")
    assert "grad_v" in sim.field_names()


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_field_shapes_come_from_the_registry(dim):
    """In 1D a vector has one component like a scalar: the shape is the registry's, not a guess
    from the component count."""
    steel = cs.LinearElastic(rho0=7800.0, c0=4500.0, shear_modulus=80e9)
    scene = cs.Scene(dim=dim, scheme=cs.Scheme(reconstruction="muscl"))
    scene.add_block(steel, lo=(0.0,) * dim, hi=(4e-3,) * dim, rho=7800.0, p=0.0, dx=1e-3)
    sim = cs.Simulation(scene, threads=1, progress=False)
    kinds = {name: (sim.field_info(name)["shape"], sim.field_info(name)["ncomp"])
             for name in ("x", "m", "grad_u", "S", "grad_S")}
    assert kinds == {"x": ("vector", dim), "m": ("scalar", 1), "grad_u": ("matrix", dim * dim),
                     "S": ("tensor", 6), "grad_S": ("tensor_gradient", 6 * dim)}
    assert sim.x.shape == (dim, sim.n) and sim.m.shape == (sim.n,)
    assert sim.field("grad_S").shape == (6 * dim, sim.n)


def test_fields_not_used_by_the_scheme_are_absent():
    first_order = cs.Scheme(integrator="euler", reconstruction="none", correction="none")
    sim = cs.Simulation(sod_scene(20, first_order), threads=1, progress=False)
    names = sim.field_names()
    assert "x0" not in names and "grad_v" not in names and "x" in names
    with pytest.raises(cs.StateError, match="grad_v"):
        sim.field("grad_v")


def test_initial_state_follows_from_the_input():
    sim = cs.Simulation(sod_scene(50), threads=1, progress=False)
    left = sim.x[0] < 0
    np.testing.assert_allclose(sim.p[left], 1.0, rtol=1e-14)
    np.testing.assert_allclose(sim.e[left], 1.0 / (0.4 * 1.0), rtol=1e-14)
    np.testing.assert_allclose(sim.e[~left], 0.1 / (0.4 * 0.125), rtol=1e-14)
    np.testing.assert_allclose(sim.cs[left], np.sqrt(1.4), rtol=1e-14)
    np.testing.assert_allclose(sim.h, 1.45 * sim.m / sim.rho, rtol=1e-14)  # 1D default k_h (m/rho)^(1/d)


def test_views_follow_the_library_reordering():
    scene, x_in, v_in = shuffled_lattice_scene()
    sim = cs.Simulation(scene, threads=1, progress=False)
    ids = sim.id
    # init sorts the particles along cells: the stored order is not the input order ...
    assert not np.array_equal(ids, np.arange(sim.n))
    assert np.array_equal(np.sort(ids), np.arange(sim.n))
    # ... and every field view is in the stored order
    np.testing.assert_array_equal(sim.x.T, x_in[ids])
    np.testing.assert_array_equal(sim.v.T, v_in[ids])
    gen = sim.core.generation
    stats = sim.run(0.05)
    assert stats["rebuilds"] > 1 and sim.core.generation != gen
    ids = sim.id
    # particles moved at most |v| t <= 0.05 from their input positions (periodic box of size 1)
    d = sim.x.T - x_in[ids]
    d -= np.round(d)
    assert np.abs(d).max() < 0.05 * 1.5 + 1e-12
    assert np.abs(d).max() > 0.01  # and they did move


def test_views_are_fresh_and_keep_the_simulation_alive():
    sim = cs.Simulation(sod_scene(20), threads=1, progress=False)
    a, b = sim.rho, sim.rho
    assert a is not b and np.shares_memory(a, b)
    sim.e[0] = 0.75  # writable views of the library's storage
    assert sim.field("e")[0] == 0.75
    for name in ("cs", "rho", "p", "id"):  # derived and identity fields are read-only
        with pytest.raises(ValueError, match="read-only"):
            sim.field(name)[0] = 1
    core = sim.core
    view = sim.x
    del sim, core
    gc.collect()
    base = view
    while not isinstance(base, _core.Simulation):
        base = base.base
    assert base.n == view.shape[1]
    assert np.all(np.isfinite(view))


# ---------------------------------------------------------------- runs, stats, progress
def test_sod_smoke_run():
    """1D Sod with 100 particles to t = 0.2: finishes, conserves mass and energy."""
    gas = cs.IdealGas(gamma=1.4)
    scene = cs.Scene(dim=1)
    scene.add_block(gas, lo=(-0.5,), hi=(0.0,), rho=1.0, p=1.0, dx=0.01)
    scene.add_block(gas, lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, dx=0.01)
    sim = cs.Simulation(scene, threads=1, progress=False)
    before = sim.stats()
    stats = sim.run(0.2)
    print(f"Sod, {sim.n} particles: {stats['step']} steps, mass {stats['mass']:.15g}, "
          f"energy {stats['energy']:.15g}, drift {sim.drift()}")
    assert sim.n == 100
    assert stats["t"] == 0.2 and sim.t == 0.2
    assert stats["step"] > 10
    assert stats["dt_limit"] in ("cfl", "accel", "growth", "end")
    assert stats["mass"] == pytest.approx(before["mass"], rel=1e-14)
    # the pair fluxes are antisymmetric: momentum and energy are conserved to round-off,
    # which after ~100 steps of ~100 particles stays far below 1e-12
    assert abs(sim.drift()["energy"]) < 1e-12
    assert sim.drift()["momentum"] < 1e-12
    # a shock moved into the right state: some particles there are compressed
    assert sim.rho[sim.x[0] > 0.2].max() > 0.2


def test_stats_keys_and_initial_values():
    sim = cs.Simulation(sod_scene(20), threads=1, progress=False)
    s = sim.stats()
    assert set(s) == {"t", "step", "dt", "dt_limit", "dt_particle", "rebuilds", "pairs", "ghosts",
                      "mass", "momentum", "energy", "kinetic", "potential", "work"}
    assert (s["t"], s["step"], s["dt"], s["dt_limit"]) == (0.0, 0, 0.0, "none")
    assert s["momentum"] == (0.0,) and s["kinetic"] == 0.0 and s["pairs"] > 0 and s["work"] == 0.0
    assert s["energy"] == pytest.approx(0.5 * 1.0 / 0.4 + 0.5 * 0.1 / 0.4, rel=1e-13)
    assert sim.drift() == {"momentum": 0.0, "energy": 0.0}


def test_max_steps_and_dt_max():
    sim = cs.Simulation(sod_scene(20), threads=1, progress=False)
    s = sim.run(1.0, max_steps=7, dt_max=1e-4)
    assert s["step"] == 7 and s["dt_limit"] == "user"
    assert s["t"] == pytest.approx(7e-4, rel=1e-12)


def test_chunked_run_matches_a_single_library_call(monkeypatch):
    """run() calls the library in chunks; the result must be bit-for-bit that of one call."""
    monkeypatch.setattr(cs.simulation, "_CHUNK_SECONDS", 0.0)  # one step per call
    a = cs.Simulation(sod_scene(40), threads=1, progress=False)
    b = cs.Simulation(sod_scene(40), threads=1, progress=False)
    a.core.advance(0.1)
    calls = []
    monkeypatch.setattr(b, "core", _Spy(b.core, calls))
    b.run(0.1)
    assert a.step == b.step == len(calls) > 10
    for name in ("x", "v", "rho", "e", "h"):
        fa, fb = a.field(name), b.field(name)
        np.testing.assert_array_equal(fa[..., np.argsort(a.id)], fb[..., np.argsort(b.id)])


class _Spy:
    """Forwards to a core simulation and records the calls of advance."""

    def __init__(self, core, calls):
        self._core, self._calls = core, calls

    def advance(self, *args):
        self._calls.append(args)
        return self._core.advance(*args)

    def __getattr__(self, name):
        return getattr(self._core, name)


def test_progress_off_when_stderr_is_not_a_terminal(capsys):
    sim = cs.Simulation(sod_scene(20), threads=1)  # progress="auto"
    sim.run(0.01)
    assert capsys.readouterr().err == ""


def test_progress_line_when_forced(capsys):
    sim = cs.Simulation(sod_scene(20), threads=1, progress=True)
    sim.run(0.01)
    err = capsys.readouterr().err
    assert err.startswith("\r") and err.endswith("\n") and err.count("\n") == 1
    last = err.rstrip("\n").split("\r")[-1]
    for word in ("step", "t 1.0000e-02/1.0000e-02", "dt", "particle-steps/s", "ETA", "drift p"):
        assert word in last


def test_progress_line_text_and_throttling():
    out = io.StringIO()
    line = ProgressLine(out, n=100, t_start=0.0, t_end=1.0, step_start=0, interval=3600.0)
    stats = dict(step=10, t=0.25, dt=0.025, dt_limit="cfl")
    text = line.text(stats, dict(momentum=1e-16, energy=-2e-15), wall=2.0)
    assert text == ("step 10  t 2.5000e-01/1.0000e+00  dt 2.500e-02 (cfl)  500 particle-steps/s  "
                    "ETA 0:06  drift p 1.0e-16 E -2.0e-15")
    line.update(stats, dict(momentum=0.0, energy=0.0))
    line.update(stats, dict(momentum=0.0, energy=0.0))  # within the interval: skipped
    assert out.getvalue().count("\r") == 1
    assert format_duration(3725) == "1:02:05" and format_duration(float("nan")) == "--"


def test_build_info_and_threads():
    info = cs.build_info()
    assert info["version"] == cs.__version__ and info["precision"] == "double"
    sim = cs.Simulation(sod_scene(20), threads=None, progress=False)
    assert sim.core.context.threads >= 1
    if info["openmp"] == "1":
        assert cs.Simulation(sod_scene(20), threads=2, progress=False).core.context.threads == 2
