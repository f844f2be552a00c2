"""Settings and materials by name through the library's tables (pycsph._core.SETTINGS,
MATERIAL_PARAMS, check_settings, check_material, material_eval): Python holds no copy of a name,
rule or default, its checks are the library's, and its EOS helpers are the library's EOS."""

import importlib.metadata
import math
import re

import numpy as np
import pytest

import pycsph as cs
from pycsph import _core
from pycsph.scheme import Scheme


def test_tables_are_the_structs():
    config = _core.Simulation(_core.Context(), 2).config()
    assert list(config) == ["dim", *_core.SETTINGS]
    assert config["skin"] == 0.25 and config["bc_lo"] == ("free", "free")
    gas = _core.Simulation(_core.Context(), 1)
    assert list(gas.material(gas.add_material({}))) == list(_core.MATERIAL_PARAMS)
    assert _core.BOUNDARIES == ("free", "symmetry", "periodic", "rigid")
    assert _core.EOS_KINDS == ("ideal", "stiffened", "mie_gruneisen", "linear")
    assert _core.SETTINGS["limiter"]["choices"] == ("minmod", "vanleer", "vanleer-shock")
    k_h = _core.SETTINGS["k_h"]
    assert (k_h["kind"], k_h["rule"], k_h["automatic"], k_h["lo"], k_h["hi"]) == \
        ("real", "must be in [0.8, 3]", True, 0.8, 3.0)
    assert _core.SETTINGS["gravity"]["ncomp"] == 3 and _core.SETTINGS["cfl"]["rule"] == "must be in (0, 1]"
    assert _core.MATERIAL_PARAMS["gamma"]["rule"] == "must be in (1, 100]"
    assert all(row["doc"] for row in [*_core.SETTINGS.values(), *_core.MATERIAL_PARAMS.values()])


def test_every_scheme_field_is_a_library_setting():
    fields = set(Scheme.__dataclass_fields__)
    assert fields <= set(_core.SETTINGS)
    for name in fields:  # a Scheme documents the choices the library has
        for choice in _core.SETTINGS[name]["choices"]:
            assert f'"{choice}"' in Scheme.__doc__, (name, choice)


@pytest.mark.parametrize("settings, name, words", [
    ({"k_h": 10.0}, "k_h", "k_h = 10 must be in [0.8, 3]"),
    ({"kernel": "gauss"}, "kernel", "kernel = 'gauss' must be one of 'cubic', 'wendland'"),
    ({"gravity": (0.0, math.inf)}, "gravity", "gravity[1] = inf must be finite"),
    ({"bc_lo": ("wall",)}, None, "axis 0: box [0, 0] must be finite with lo < hi"),
    ({"bc_lo": ("free",) * 4}, "bc_lo", "'bc_lo[3]': the axes are 0 .. 2"),
    ({"dt": 1.0}, "dt", "unknown setting 'dt'; known: kernel, integrator"),
])
def test_check_settings_names_the_setting(settings, name, words):
    got, message = _core.check_settings(settings)
    assert got == name and words in message
    assert _core.check_settings({"k_h": 0.0, "cfl": 0.5, "gravity": (1.0,)}) is None  # 0: automatic


def test_simulation_settings_by_name():
    ctx = _core.Context()
    core = _core.Simulation(ctx, 2, {"bc_lo": ("wall", "periodic"), "bc_hi": ("wall", "periodic"),
                                     "box_hi": (1.0, 2.0), "gravity": (0.0, -9.81), "k_h": 1.4,
                                     "limiter": "minmod"})
    config = core.config()
    assert config["bc_hi"] == ("symmetry", "periodic") and config["box_hi"] == (1.0, 2.0)
    assert config["gravity"] == (0.0, -9.81) and config["k_h"] == 1.4 and config["limiter"] == "minmod"
    assert config["cfl"] == 0.5  # resolved by the library: the RK2 default
    with pytest.raises(cs.UnknownNameError, match="unknown setting 'skn'"):
        _core.Simulation(ctx, 1, {"skn": 0.5})
    with pytest.raises(ValueError, match="interfaces = 'glued' must be one of 'bonded', 'open'"):
        _core.Simulation(ctx, 1, {"interfaces": "glued"})
    with pytest.raises(TypeError):
        _core.Simulation(ctx, 1, {"k_h": "large"})
    with pytest.raises(cs.UnknownNameError, match="unknown material parameter 'gama'; known: eos, motion, gamma"):
        core.add_material({"gama": 1.3})


def test_scheme_messages_add_what_is_python_s():
    with pytest.raises(ValueError, match=re.escape("Scheme: k_h = 5 must be in [0.8, 3] (or None for the "
                                                   "default)")):
        Scheme(k_h=5.0)
    with pytest.raises(ValueError, match=re.escape("Scheme: cfl = 0.0 must be in (0, 1] (or None")):
        Scheme(cfl=0.0)  # 0 is the library's "default": None asks for it
    with pytest.raises(ValueError, match=re.escape("Scheme: dt_growth = 0.5 must be finite and >= 1")) as err:
        Scheme(dt_growth=0.5)
    assert "None" not in str(err.value)  # dt_growth cannot be None
    with pytest.raises(TypeError, match="Scheme: conduction must be a number"):
        Scheme(conduction=None)
    assert "k_h" not in Scheme().settings() and Scheme(k_h=1.2).settings()["k_h"] == 1.2


def test_the_solids_default_limiters():
    """With strength and the default limiter: minmod, superbee on the tangential components of
    yielded pairs (docs/theory/bending.md, "The limiter of yielded pairs"); an explicit limiter, or
    a fluid scene, takes the library's "same" everywhere; an explicit plastic_limiter is kept."""
    def limiters(scheme, strength):
        got = scheme.settings(has_strength=strength)
        return got["limiter"], got.get("plastic_limiter", "same"), got.get("plastic_limiter_parts", "all")
    assert limiters(Scheme(), True) == ("minmod", "superbee", "tangential")
    assert limiters(Scheme(), False) == ("vanleer", "same", "all")
    assert limiters(Scheme(limiter="minmod"), True) == ("minmod", "same", "all")
    assert limiters(Scheme(plastic_limiter="vanleer", plastic_limiter_parts="all"), True) == ("minmod", "vanleer", "all")
    assert _core.SETTINGS["plastic_limiter"]["choices"] == ("same", "minmod", "vanleer", "mc", "superbee")
    with pytest.raises(ValueError, match=re.escape("Scheme: plastic_limiter = 'koren' must be one of 'same', "
                                                   "'minmod', 'vanleer', 'mc', 'superbee' (or None for the default)")):
        Scheme(plastic_limiter="koren")


@pytest.mark.parametrize("make, message", [
    (lambda: cs.IdealGas(gamma=1.0), "IdealGas: gamma = 1.0 must be in (1, 100]"),
    (lambda: cs.LinearElastic(rho0=1000.0, c0=1500.0, yield_stress=-2.5),
     "LinearElastic: yield_stress = -2.5 must be >= 0"),
    (lambda: cs.MieGruneisen(rho0=2785.0, c0=5328.0, s=1.3, gamma0=2.0, p_min=math.inf),
     "MieGruneisen: p_min = inf must be a number below +inf"),
])
def test_material_checks_are_the_library_s(make, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        make()


def test_check_material():
    assert _core.check_material({"eos": "stiffened", "gamma": 4.4, "p_inf": 6e8}) is None
    assert _core.check_material({"eos": "ideal", "p_inf": 1.0}) == \
        (None, "an ideal gas has p_inf = 0 (got 1); use the stiffened-gas eos")
    # a parameter the eos does not use is not checked
    assert _core.check_material({"eos": "linear", "rho0": 1.0, "c0": 1.0, "gamma": -3.0}) is None
    assert _core.check_material({"eos": "linear", "rho0": 1.0})[0] == "c0"


def test_eos_helpers_broadcast_in_one_call():
    water = cs.StiffenedGas(gamma=4.4, p_inf=6e8)
    rho = np.linspace(990.0, 1010.0, 7)
    p = np.array([[1e5], [2e5]])
    e = water.energy(rho, p)
    assert e.shape == (2, 7) and e.dtype == np.float64
    np.testing.assert_allclose(water.pressure(rho, e), np.broadcast_to(p, (2, 7)), rtol=1e-6)
    assert isinstance(water.sound_speed(1000.0, e[0, 3]), float)
    assert water.energy(np.array([]), 1e5).shape == (0,)


def test_eos_helpers_check_states_as_init_does():
    gas = cs.IdealGas()
    with pytest.raises(cs.InputError, match=re.escape(
            "IdealGas(gamma=1.4): energy of state 2: field 'p' = -1 is below the range of its "
            "material's EOS (p >= max(-p_inf, p_min))")):
        gas.energy([1.0, 1.0, 1.0], [1.0, 2.0, -1.0])
    with pytest.raises(cs.InputError, match="pressure of state 1: field 'rho' = 0 must be positive"):
        gas.pressure([1.0, 0.0], 1.0)
    with pytest.raises(cs.InputError, match="field 'e' = nan is not finite"):
        gas.sound_speed(1.0, math.nan)
    with pytest.raises(cs.InputError) as err:
        _core.material_eval({}, "energy", np.ones((2, 3)), [[1.0, 1.0, 1.0], [1.0, math.inf, 1.0]])
    assert err.value.index == 4  # in the flattened broadcast arrays


def test_eos_helpers_are_the_simulation_s_eos():
    """e from p, then p and c_s, equal bit for bit what the library's initialisation derives."""
    steel = cs.MieGruneisen(rho0=7850.0, c0=4578.0, s=1.33, gamma0=1.67, cs_floor=1.0)
    rng = np.random.default_rng(3)
    rho = 7850.0 * (0.9 + 0.2 * rng.random(40))
    p = 1e9 * rng.random(40)
    scene = cs.Scene(dim=1)
    scene.add_particles(steel, x=np.arange(40) * 1e-3, m=rho * 1e-3, rho=rho, p=p)
    sim = cs.Simulation(scene, threads=1, progress=False, log=None)
    order = np.argsort(sim.id)
    e = steel.energy(rho, p)
    assert np.array_equal(sim.e[order], e)
    assert np.array_equal(sim.p[order], steel.pressure(rho, e))
    assert np.array_equal(sim.cs[order], steel.sound_speed(rho, e))


def test_mixed_scene_names_the_particle_and_group():
    scene = cs.Scene(dim=1)
    scene.add_block(cs.IdealGas(), lo=(0.0,), hi=(1.0,), rho=1.0, e=2.5, dx=0.1)  # ids 0..9
    p = np.ones(5)
    p[3] = -0.5
    scene.add_particles(cs.IdealGas(name="light"), x=1.05 + 0.1 * np.arange(5), m=0.1, rho=1.0, p=p)
    with pytest.raises(cs.InputError) as err:
        cs.Simulation(scene, progress=False, log=None)
    msg = str(err.value)
    assert msg.startswith("particle 13: field 'p' = -0.5 is below the range of its material's EOS")
    assert msg.endswith("[add_particles #1 (light), its particle 3]")


def test_version_has_one_source():
    assert cs.__version__ == cs.build_info()["version"] == importlib.metadata.version("pycsph")
