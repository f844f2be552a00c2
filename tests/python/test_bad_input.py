"""Bad input raises the right exception, and its message names the field and the particle."""

import math

import numpy as np
import pytest

import pycsph as cs
from pycsph import _core

N = 6
DX = 0.1


def row(**change):
    """Arrays of a valid 1D row of N particles, with the given entries replaced:
    change = {"rho": (index, value), ...}."""
    data = dict(x=np.arange(N) * DX + 0.05, m=np.full(N, DX), rho=np.ones(N), p=np.ones(N))
    data.update({k: v for k, v in change.items() if not isinstance(v, tuple)})
    for name, spec in change.items():
        if isinstance(spec, tuple):
            index, value = spec
            arr = np.array(data.get(name, np.ones(N) if name != "v" else np.zeros(N)), dtype=float)
            arr[index] = value
            data[name] = arr
    return data


def start(scene):
    return cs.Simulation(scene, threads=1, progress=False)


def scene_1d(bc=None, **change):
    scene = cs.Scene(dim=1)
    if bc:
        scene.set_boundary(0, *bc)
    scene.add_particles(cs.IdealGas(name="air"), **row(**change))
    return scene


# ---------------------------------------------------------------- particle data (library checks)
@pytest.mark.parametrize("field, value, index, words", [
    ("x", math.nan, 2, ["'x'[0]", "not finite"]),
    ("x", math.inf, 4, ["'x'[0]", "not finite"]),
    ("v", math.nan, 1, ["'v'[0]", "not finite"]),
    ("rho", math.nan, 3, ["'rho'", "positive and finite"]),
    ("rho", 0.0, 3, ["'rho'", "positive"]),
    ("rho", -1.0, 0, ["'rho'", "positive"]),
    ("m", -1.0, 5, ["'m'", "positive"]),
    ("m", 0.0, 2, ["'m'", "positive"]),
    ("m", math.nan, 2, ["'m'", "positive and finite"]),
    ("p", math.nan, 1, ["'p'", "not finite"]),
    ("p", -1.0, 1, ["'p'", "below the range"]),
])
def test_bad_particle_value(field, value, index, words):
    scene = scene_1d(**{field: (index, value)})
    with pytest.raises(cs.InputError) as err:
        start(scene)
    msg = str(err.value)
    assert msg.startswith(f"particle {index}: field ")
    for word in words:
        assert word in msg
    assert f"add_particles #0 (air), its particle {index}" in msg


@pytest.mark.parametrize("value", [0.0, -0.1, math.nan])
def test_bad_smoothing_length(value):
    scene = scene_1d(h=(4, value))  # h given for all: 1.0 except particle 4
    with pytest.raises(cs.InputError, match=r"^particle 4: field 'h' = .* must be positive"):
        start(scene)


def test_bad_energy_names_e():
    data = row()
    del data["p"]
    data["e"] = np.ones(N)
    data["e"][3] = math.nan
    scene = cs.Scene(dim=1)
    scene.add_particles(cs.IdealGas(), **data)
    with pytest.raises(cs.InputError, match=r"^particle 3: field 'e' = nan is not finite"):
        start(scene)


def test_bad_particle_in_a_later_group_is_named_by_global_id_and_group():
    scene = cs.Scene(dim=2)
    scene.add_block(cs.IdealGas(), lo=(0, 0), hi=(1, 1), rho=1.0, p=1.0, dx=0.25)  # ids 0..15
    x = np.array([[2.1, 0.1], [2.3, 0.1], [2.5, 0.1]])
    x[1, 1] = math.nan
    scene.add_particles(cs.IdealGas(gamma=1.67, name="helium"), x=x, m=0.04, rho=1.0, p=1.0)
    with pytest.raises(cs.InputError) as err:
        start(scene)
    msg = str(err.value)
    assert msg.startswith("particle 17: field 'x'[1] = nan is not finite")
    assert "add_particles #1 (helium), its particle 1" in msg


def test_overlapping_particles():
    x = np.arange(N) * DX + 0.05
    x[4] = x[2]
    scene = scene_1d(x=x)
    with pytest.raises(cs.InputError, match=r"particles 2 and 4 overlap"):
        start(scene)


@pytest.mark.parametrize("where, index, value, words", [
    ("upper", 5, 0.75, ["'x'[0] = 0.75", "upper wall"]),
    ("lower", 0, -0.01, ["'x'[0] = -0.01", "lower wall"]),
])
def test_particle_outside_a_wall(where, index, value, words):
    scene = scene_1d(bc=("wall", "wall", (0.0, 0.6)), x=(index, value))
    with pytest.raises(cs.InputError) as err:
        start(scene)
    assert str(err.value).startswith(f"particle {index}: ")
    for word in words:
        assert word in str(err.value)


def test_particle_on_a_wall():
    scene = scene_1d(bc=("wall", "wall", (0.0, 0.6)), x=(5, 0.6 - 1e-17))  # rounds to 0.6
    with pytest.raises(cs.InputError, match="upper wall"):
        start(scene)


def test_particle_outside_a_periodic_box():
    scene = cs.Scene(dim=1)
    scene.set_boundary(0, "periodic", "periodic", bounds=(0.0, 1.0))
    x = np.arange(10) * 0.1 + 0.05
    x[7] = 1.0  # the box is [0, 1): its upper end is outside
    scene.add_particles(cs.IdealGas(), x=x, m=0.1, rho=1.0, p=1.0)
    with pytest.raises(cs.InputError, match=r"^particle 7: field 'x'\[0\] = 1 lies outside the periodic box"):
        start(scene)


def test_h_given_for_some_groups_only():
    scene = cs.Scene(dim=1)
    scene.add_particles(cs.IdealGas(), **row(h=np.full(N, 0.13)))
    scene.add_block(cs.IdealGas(), lo=(1.0,), hi=(2.0,), rho=1.0, p=1.0, dx=DX)
    with pytest.raises(cs.InputError, match="'h' is given for add_particles #0 .* not for add_block #1"):
        start(scene)


def test_empty_scene():
    with pytest.raises(cs.InputError, match="no particles"):
        start(cs.Scene(dim=2))


# ---------------------------------------------------------------- shapes and types (Python checks)
@pytest.mark.parametrize("change, words", [
    (dict(x=np.zeros((N, 2))), ["'x'", "(n, 1)", f"({N}, 2)"]),
    (dict(x=np.zeros((0,))), ["'x'", "n >= 1"]),
    (dict(rho=np.ones(N - 1)), ["'rho'", f"({N},)", f"({N - 1},)"]),
    (dict(m=np.ones((N, 1))), ["'m'", f"({N},)"]),
    (dict(p=np.ones(N + 1)), ["'p'", f"({N},)"]),
    (dict(v=np.ones((N, 2))), ["'v'", f"({N}, 1)"]),
    (dict(h=np.ones(3)), ["'h'", f"({N},)"]),
])
def test_wrong_shape(change, words):
    scene = cs.Scene(dim=1)
    with pytest.raises(cs.InputError) as err:
        scene.add_particles(cs.IdealGas(), **row(**change))
    for word in words:
        assert word in str(err.value)
    assert scene.n == 0 and scene.materials == ()  # nothing was added


def test_wrong_shape_2d():
    scene = cs.Scene(dim=2)
    x = np.random.default_rng(0).random((5, 2))
    with pytest.raises(cs.InputError, match=r"'x' must have shape \(n, 2\).*\(2, 5\)"):
        scene.add_particles(cs.IdealGas(), x=x.T, m=1.0, rho=1.0, p=1.0)
    with pytest.raises(cs.InputError, match=r"'v' must have shape \(2,\) or \(5, 2\), got shape \(3,\)"):
        scene.add_particles(cs.IdealGas(), x=x, m=1.0, rho=1.0, p=1.0, v=(1.0, 2.0, 3.0))
    with pytest.raises(cs.InputError, match="hi must have 2 values"):
        scene.add_block(cs.IdealGas(), lo=(0, 0), hi=(1,), rho=1.0, p=1.0, dx=0.1)
    with pytest.raises(cs.InputError, match=r"shape\(x\) must return a bool array of shape \(100,\)"):
        scene.add_block(cs.IdealGas(), lo=(0, 0), hi=(1, 1), rho=1.0, p=1.0, dx=0.1,
                        shape=lambda x: x[:, 0] < 0.5 * np.ones((2, 1)))
    with pytest.raises(cs.InputError, match="no particle of the lattice lies inside shape"):
        scene.add_block(cs.IdealGas(), lo=(0, 0), hi=(1, 1), rho=1.0, p=1.0, dx=0.1,
                        shape=lambda x: x[:, 0] > 2.0)
    with pytest.raises(cs.InputError, match=r"'rho' must be a number or an array of shape \(100,\)"):
        scene.add_block(cs.IdealGas(), lo=(0, 0), hi=(1, 1), dx=0.1, p=1.0, rho=lambda x: x)


@pytest.mark.parametrize("change, field", [
    (dict(rho="dense"), "rho"),
    (dict(x=None), "x"),
    (dict(m=[1.0, "a", 1.0, 1.0, 1.0, 1.0]), "m"),
    (dict(p=1j), "p"),
    (dict(v={"u": 1.0}), "v"),
])
def test_non_numeric_input(change, field):
    scene = cs.Scene(dim=1)
    with pytest.raises(TypeError, match=f"field '{field}' must be numbers"):
        scene.add_particles(cs.IdealGas(), **row(**change))


def test_pressure_and_energy_exactly_one():
    scene = cs.Scene(dim=1)
    data = row()
    with pytest.raises(ValueError, match="exactly one of p= .* and e= .*not both"):
        scene.add_particles(cs.IdealGas(), e=1.0, **data)
    del data["p"]
    with pytest.raises(ValueError, match="give one of p="):
        scene.add_particles(cs.IdealGas(), **data)
    with pytest.raises(ValueError, match="exactly one of p="):
        scene.add_block(cs.IdealGas(), lo=(0,), hi=(1,), rho=1.0, p=1.0, e=2.5, dx=0.1)


def test_spacing_and_mass_exactly_one():
    scene = cs.Scene(dim=1)
    with pytest.raises(ValueError, match="exactly one of dx= .* and mass="):
        scene.add_block(cs.IdealGas(), lo=(0,), hi=(1,), rho=1.0, p=1.0)
    with pytest.raises(ValueError, match="exactly one of dx= .* and mass="):
        scene.add_block(cs.IdealGas(), lo=(0,), hi=(1,), rho=1.0, p=1.0, dx=0.1, mass=0.1)
    with pytest.raises(ValueError, match="mass= needs a constant rho"):
        scene.add_block(cs.IdealGas(), lo=(0,), hi=(1,), rho=lambda x: x[:, 0], p=1.0, mass=0.1)
    with pytest.raises(cs.InputError, match=r"dx = \(-0.1,\) must be > 0"):
        scene.add_block(cs.IdealGas(), lo=(0,), hi=(1,), rho=1.0, p=1.0, dx=-0.1)
    with pytest.raises(cs.InputError, match="need lo < hi"):
        scene.add_block(cs.IdealGas(), lo=(1,), hi=(0,), rho=1.0, p=1.0, dx=0.1)


def test_mixed_pressure_and_energy_groups_check_the_pressure():
    scene = cs.Scene(dim=1)
    scene.add_block(cs.IdealGas(), lo=(0,), hi=(1,), rho=1.0, e=2.5, dx=0.1)
    scene.add_particles(cs.IdealGas(), **row(x=np.arange(N) * DX + 1.05, p=(2, math.nan)))
    with pytest.raises(cs.InputError, match=r"^particle 12: field 'p' = nan is not finite"):
        start(scene)


# ---------------------------------------------------------------- names
def test_unknown_field():
    sim = start(scene_1d())
    with pytest.raises(cs.UnknownNameError) as err:
        sim.field("pressure")
    assert isinstance(err.value, KeyError)
    msg = str(err.value)
    assert msg.startswith("unknown field 'pressure'; fields of this simulation: x, v, m, rho")
    with pytest.raises(TypeError, match="field name must be a str"):
        sim.field(3)


def test_unknown_material():
    scene = cs.Scene(dim=1)
    scene.add_block(cs.StiffenedGas(gamma=4.4, p_inf=6e8, name="water"), lo=(0,), hi=(1,),
                    rho=1000.0, p=1e5, dx=0.1)
    with pytest.raises(cs.UnknownNameError, match="unknown material 'oil'.* 'water'"):
        scene.add_block("oil", lo=(1,), hi=(2,), rho=900.0, p=1e5, dx=0.1)
    with pytest.raises(TypeError, match="material must be a pycsph material"):
        scene.add_block({"gamma": 1.4}, lo=(1,), hi=(2,), rho=1.0, p=1e5, dx=0.1)
    with pytest.raises(ValueError, match="name 'water' is already used"):
        scene.add_block(cs.IdealGas(name="water"), lo=(1,), hi=(2,), rho=1.0, p=1e5, dx=0.1)
    sim = start(scene)
    with pytest.raises(cs.UnknownNameError, match="material 3 does not exist"):
        sim.core.material(3)


@pytest.mark.parametrize("make, words", [
    (lambda: cs.IdealGas(gamma=1.0), ["gamma = 1.0", "(1, 100]"]),
    (lambda: cs.IdealGas(gamma=0.5), ["gamma"]),
    (lambda: cs.IdealGas(gamma=1e300), ["gamma = 1e+300", "(1, 100]"]),  # accepted, then a run hung
    (lambda: cs.StiffenedGas(gamma=101.0, p_inf=1.0), ["gamma = 101.0"]),
    (lambda: cs.MieGruneisen(rho0=8930.0, c0=3940.0, s=1.49, gamma0=1e300), ["gamma0 = 1e+300", "(0, 100]"]),
    (lambda: cs.MieGruneisen(rho0=8930.0, c0=3940.0, s=1e300, gamma0=2.0), ["s = 1e+300", "[0, 100]"]),
    (lambda: cs.IdealGas(gamma=math.nan), ["gamma"]),
    (lambda: cs.IdealGas(cs_floor=-1.0), ["cs_floor"]),
    (lambda: cs.StiffenedGas(gamma=1.0, p_inf=6e8), ["StiffenedGas: gamma"]),
    (lambda: cs.StiffenedGas(gamma=4.4, p_inf=-1.0), ["p_inf"]),
    (lambda: cs.StiffenedGas(gamma=4.4, p_inf=6e8, p_min=math.nan), ["p_min"]),
    (lambda: cs.MieGruneisen(rho0=0.0, c0=5328.0, s=1.3, gamma0=2.0), ["MieGruneisen: rho0"]),
    (lambda: cs.MieGruneisen(rho0=2785.0, c0=-1.0, s=1.3, gamma0=2.0), ["c0 = -1.0"]),
    (lambda: cs.MieGruneisen(rho0=2785.0, c0=5328.0, s=-1.0, gamma0=2.0), ["s = -1.0"]),
    (lambda: cs.MieGruneisen(rho0=2785.0, c0=5328.0, s=1.3, gamma0=0.0), ["gamma0"]),
    (lambda: cs.MieGruneisen(rho0=2785.0, c0=5328.0, s=1.3, gamma0=2.0, shear_modulus=-1.0),
     ["shear_modulus"]),
    (lambda: cs.LinearElastic(rho0=1000.0, c0=1500.0, yield_stress=-1.0), ["yield_stress"]),
    (lambda: cs.LinearElastic(rho0=1000.0, c0=1500.0, hardening=math.inf), ["hardening"]),
])
def test_bad_material_parameters(make, words):
    with pytest.raises(ValueError) as err:
        make()
    for word in words:
        assert word in str(err.value)


def test_non_numeric_material_parameter():
    with pytest.raises(TypeError, match="IdealGas: gamma must be a number"):
        cs.IdealGas(gamma="1.4x")


@pytest.mark.parametrize("kwargs, words", [
    (dict(integrator="rk4"), ["integrator = 'rk4'", "'rk2'", "'euler'"]),
    (dict(kernel="gauss"), ["kernel", "'cubic'", "'wendland'"]),
    (dict(reconstruction="weno"), ["reconstruction", "'muscl'"]),
    (dict(limiter="superbee"), ["limiter", "'minmod'"]),
    (dict(correction="kgc"), ["correction", "'tkc'"]),
    (dict(h_mode="adaptive"), ["h_mode", "'evolve'"]),
    (dict(interfaces="glued"), ["interfaces", "'open'", "'bonded'"]),
    (dict(k_h=5.0), ["k_h", "[0.8, 3]"]),
    (dict(cfl=0.0), ["cfl", "(0, 1]"]),
    (dict(cfl=1.5), ["cfl"]),
    (dict(skin=0.0), ["skin"]),
    (dict(dt_growth=0.9), ["dt_growth"]),
    (dict(dt_min=-1.0), ["dt_min"]),
    (dict(artificial_stress=-0.1), ["artificial_stress", "[0, 5]"]),
    (dict(artificial_stress=float("nan")), ["artificial_stress"]),
    (dict(artificial_stress=6.0), ["artificial_stress"]),
])
def test_bad_scheme(kwargs, words):
    with pytest.raises(ValueError) as err:
        cs.Scheme(**kwargs)
    for word in words:
        assert word in str(err.value)


# ---------------------------------------------------------------- boundaries, gravity, arguments
def test_bad_boundaries():
    scene = cs.Scene(dim=2)
    with pytest.raises(ValueError, match="hi = 'slip' is not a boundary kind; choose one of 'free', 'symmetry', 'periodic', 'rigid'"):
        scene.set_boundary(0, "wall", "slip", bounds=(0, 1))
    with pytest.raises(ValueError, match="periodic at one end only"):
        scene.set_boundary(0, "periodic", "wall", bounds=(0, 1))
    with pytest.raises(ValueError, match="bounds=.* are needed"):
        scene.set_boundary(1, "wall", "wall")
    with pytest.raises(ValueError, match="axis = 2 must be an integer in"):
        scene.set_boundary(2, "wall", "wall", bounds=(0, 1))
    with pytest.raises(ValueError, match="lo < hi"):
        scene.set_boundary(0, "wall", "wall", bounds=(1, 0))
    with pytest.raises(ValueError, match="gravity = .* must be 2 finite numbers"):
        scene.gravity = (0.0, -9.81, 0.0)
    with pytest.raises(ValueError, match="gravity"):
        scene.gravity = (0.0, math.inf)


def test_bad_simulation_and_run_arguments():
    with pytest.raises(ValueError, match="progress"):
        cs.Simulation(scene_1d(), progress="yes")
    with pytest.raises(ValueError, match="threads"):
        cs.Simulation(scene_1d(), threads=0)
    with pytest.raises(TypeError, match="pycsph.Scene"):
        cs.Simulation("scene")
    with pytest.raises(ValueError, match="dim = 4"):
        cs.Scene(dim=4)
    sim = start(scene_1d())
    with pytest.raises(ValueError, match="t_end"):
        sim.run(math.nan)
    with pytest.raises(ValueError, match="max_steps"):
        sim.run(1.0, max_steps=0)
    with pytest.raises(ValueError, match="dt_max"):
        sim.run(1.0, dt_max=-1.0)


def test_run_backwards_and_strings_are_errors():
    """run(-1) and run(t) with t before the current time were silent no-ops; strings were
    accepted for cfl, t_end and dt_max."""
    sim = start(scene_1d())
    sim.run(0.01)
    for t in (-1.0, 0.005):
        with pytest.raises(ValueError, match=r"t_end = .* is before the current time t = 0.01"):
            sim.run(t)
    sim.run(0.01)  # the current time itself: nothing to do
    assert sim.t == 0.01
    with pytest.raises(TypeError, match="run: t_end must be a number, got '0.02'"):
        sim.run("0.02")
    with pytest.raises(TypeError, match="run: dt_max must be a number, got '1e-3'"):
        sim.run(0.02, dt_max="1e-3")
    for name in ("cfl", "dt_min", "k_h"):
        with pytest.raises(TypeError, match=f"Scheme: {name} must be a number, got '0.3'"):
            cs.Scheme(**{name: "0.3"})
    assert sim.t == 0.01


# ---------------------------------------------------------------- library status codes
def test_physics_guard_raises_physics_error():
    scene = cs.Scene(dim=1, scheme=cs.Scheme(dt_min=1.0))
    scene.add_particles(cs.IdealGas(), **row())
    sim = start(scene)
    with pytest.raises(cs.PhysicsError, match=r"below the floor dt_min.*particle \d+\) \[add_particles #0"):
        sim.run(10.0)
    assert sim.step == 0  # left at the last good state


def test_library_argument_and_state_errors():
    ctx = _core.Context()
    with pytest.raises(ValueError, match=r"k_h = 10 must be in \[0\.8, 3\]"):
        _core.Simulation(ctx, 1, {"k_h": 10.0})
    with pytest.raises(ValueError, match="dimension must be 1, 2 or 3"):
        _core.Simulation(ctx, 0)
    assert _core.Simulation(ctx, _core.GEOMETRY_RZ).dim == 2  # the axisymmetric geometry: (r, z)
    with pytest.raises(ValueError, match=r"axis 0 \(r\) of the axisymmetric geometry starts at the axis"):
        _core.Simulation(ctx, _core.GEOMETRY_RZ, {"bc_lo": ("free", "free")})
    core = _core.Simulation(ctx, 1)
    with pytest.raises(cs.StateError, match="no particles"):
        core.init(True)
    sim = start(scene_1d())
    with pytest.raises(cs.StateError, match="already initialised"):
        sim.core.init(True)
    with pytest.raises(ValueError, match="threads: -1 is negative"):
        ctx.threads = -1
