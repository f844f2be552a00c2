"""The physical viscosity (METHOD 1.5, 6.1; docs/theory/viscosity.md): the decay of a shear wave
against the physical and the estimated numerical viscosity (METHOD 6.2, 6.4), with and without
the control of METHOD 6.3, conservation of momentum and total energy in a closed periodic box to
round-off (METHOD 3.7) with and without the control, its switches (a viscous shock tube it
leaves alone, the free-surface test; the pair-level switches in tests/c/test_viscosity.c), the
viscous time-step limit, what is refused, and that an inviscid scene has no velocity-gradient
array."""

import math

import numpy as np
import pytest

import pycsph as cs
from pycsph import _core, cases
from pycsph.viscosity import estimates, lattice_coefficient

RHO, ETA, LY, K_H = 1e3, 1e-3, 1e-3, 1.55


def shear_wave(ratio, scheme, ny=32, amp=1e-6, control="off", dim=2):
    """u_x = amp sin(k y) in a periodic box (8 x ny, or 8 x ny x 8 in 3D), the sound speed set
    so that the first-order estimate eta_num is ratio * eta, run to nu k^2 t = 0.3; returns
    (nu_eff / nu, simulation)."""
    dx, k = LY / ny, 2.0 * math.pi / LY
    c = ratio * ETA / (lattice_coefficient(dim, K_H) * RHO * K_H * dx)
    fluid = cs.LinearElastic(rho0=RHO, c0=c, viscosity=ETA)  # no background pressure (METHOD 6.4)
    sc = cs.Scene(dim=dim, scheme=cases.scheme(scheme, k_h=K_H, viscosity_control=control))
    hi = (8 * dx, LY) if dim == 2 else (8 * dx, LY, 8 * dx)
    for axis in range(dim):
        sc.set_boundary(axis, "periodic", "periodic", bounds=(0.0, hi[axis]))
    sc.add_block(fluid, (0.0,) * dim, hi, rho=RHO, e=0.0, dx=dx,
                 v=lambda x: np.c_[amp * np.sin(k * x[:, 1]), np.zeros((len(x), dim - 1))])
    sim = cs.Simulation(sc, threads=1, progress=False)
    nu = ETA / RHO
    sim.run(0.3 / (nu * k * k))
    a = 2.0 * np.mean(sim.v[0] * np.sin(k * sim.x[1]))
    return -math.log(a / amp) / (k * k * sim.t) / nu, sim


# nu_eff / nu measured (docs/theory/viscosity.md): csph-rk2 1.004 (eta_num/eta = 0.01), 1.988 (1);
# tkc-muscl 0.995, 1.008. The physical term reads within 0.6 % at 32 particles a wavelength,
# first-order CSPH adds the estimate eta_num to within 1.2 %, MUSCL removes all but about 1.5 %.
# (the 3D TKC-MUSCL runs are marked slow: 5 s in the release build, one to two minutes under the
# sanitizers, whose 3D viscous TKC-MUSCL loop test_conservation_and_heating drives as well)
@pytest.mark.parametrize("dim, scheme, ratio, expected", [
    pytest.param(dim, scheme, ratio, expected, marks=[pytest.mark.slow] if (dim, scheme) == (3, "tkc-muscl") else [])
    for dim in (2, 3)
    for scheme, ratio, expected in [("csph-rk2", 0.1, 1.1), ("csph-rk2", 1.0, 2.0), ("tkc-muscl", 0.1, 1.0), ("tkc-muscl", 1.0, 1.0)]])
def test_shear_wave_decay(scheme, ratio, expected, dim):
    # 3D (8 x 32 x 8): csph-rk2 1.0975 / 1.9924, tkc-muscl 0.9957 / 1.0078 (the 3D estimate of
    # METHOD 6.2 read as well as in 2D)
    nu_eff, sim = shear_wave(ratio, scheme, dim=dim)
    assert nu_eff == pytest.approx(expected, rel=0.02)
    assert sim.stats()["step"] > 10
    assert estimates(sim)[0]["ratio"] == pytest.approx(ratio, rel=1e-6)


def random_box(dim, scheme, viscosity, seed=7, side={1: 64, 2: 16, 3: 7}, control="off"):
    """Jittered lattice in the periodic unit box, random density, pressure and velocity."""
    rng = np.random.default_rng(seed)
    n = side[dim]
    cells = np.stack(np.meshgrid(*[np.arange(n)] * dim, indexing="ij"), axis=-1).reshape(-1, dim)
    x = (cells + 0.5 + 0.4 * (rng.random(cells.shape) - 0.5)) / n
    rho = 0.8 + 0.4 * rng.random(len(x))
    scene = cs.Scene(dim=dim, scheme=cases.scheme(scheme, viscosity_control=control))
    scene.add_particles(cs.IdealGas(viscosity=viscosity), x=x, m=rho / n**dim, rho=rho,
                        p=0.5 + rng.random(len(x)), v=0.6 * (rng.random(x.shape) - 0.5))
    for axis in range(dim):
        scene.set_boundary(axis, "periodic", "periodic", bounds=(0.0, 1.0))
    return cs.Simulation(scene, threads=1, progress=False)


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("scheme", ["csph", "csph-rk2", "muscl", "tkc", "tkc-muscl", "tkc-muscl-shock"])
def test_conservation_and_heating(dim, scheme):
    """eta = 0.05 is about three times the scheme's own viscosity here: the kinetic energy falls
    clearly faster than without it, and momentum and total energy stay to round-off."""
    steps = 60
    sim = random_box(dim, scheme, 0.05)
    ref = random_box(dim, scheme, 0.0)
    end = sim.run(1e30, max_steps=steps)
    drift = sim.drift(end)
    assert abs(drift["momentum"]) < 1e-12
    assert abs(drift["energy"]) < 1e-12
    ref_end = ref.run(end["t"])  # the inviscid box over the same time
    assert end["kinetic"] < 0.98 * ref_end["kinetic"]


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("scheme", ["csph-rk2", "tkc-muscl"])
def test_conservation_with_the_control(dim, scheme):
    """The control (METHOD 6.3) changes the pair's viscosity by the same number from both sides:
    momentum and total energy stay to round-off, and the control did act (the run differs)."""
    sim = random_box(dim, scheme, 0.05, control="on")
    off = random_box(dim, scheme, 0.05)
    end = sim.run(1e30, max_steps=60)
    drift = sim.drift(end)
    assert abs(drift["momentum"]) < 1e-12
    assert abs(drift["energy"]) < 1e-12
    off.run(end["t"])
    assert np.max(np.abs(sim.v - off.v)) > 1e-6


@pytest.mark.parametrize("scheme, ratio, expected, tol", [("csph-rk2", 1.0, 1.014, 0.01),
                                                          ("tkc-muscl", 10.0, 0.997, 0.01),
                                                          ("tkc-muscl", 1.0, 0.995, 0.01)])
def test_shear_wave_with_the_control(scheme, ratio, expected, tol):
    """With the control (METHOD 6.3, kappa_c = 1: each pair loses the shear part of its own
    dissipation, from the smooth gradients) the wave decays at the physical viscosity: measured
    1.014 nu (first order at eta_num / eta = 1, against 1.99 without), 0.997 and 0.995 nu
    (TKC-MUSCL at 10 and 1, against 1.139 and 1.008), the physical term alone reading 0.995 nu
    (test_shear_wave_decay at 0.1). The tolerance, 1 %, is 7 % of TKC-MUSCL's residual at 10 and
    1 % of first order's excess at 1."""
    nu_eff, _ = shear_wave(ratio, scheme, control="on")
    assert nu_eff == pytest.approx(expected, abs=tol)


def viscous_tube(control, n=200, eta=1e-3):
    """Sod's tube (1D, n spacings over [-0.5, 0.5]) of a gas with eta = 1e-3 Pa s, about the
    first-order estimate c_d rho c h = 1.3e-3 of its left state, at t = 0.2: x, rho sorted."""
    gas = cs.IdealGas(gamma=1.4, viscosity=eta)
    sc = cs.Scene(dim=1, scheme=cases.scheme("tkc-muscl", viscosity_control=control))
    sc.add_block(gas, (-0.5,), (0.0,), rho=1.0, p=1.0, dx=1.0 / n)
    sc.add_block(gas, (0.0,), (0.5,), rho=0.125, p=0.1, dx=1.0 / n)
    sim = cs.Simulation(sc, threads=1, progress=False)
    sim.run(0.2)
    order = np.argsort(sim.x[0])
    return sim.x[0][order], sim.rho[order]


def test_shock_tube_unchanged_by_the_control():
    """The control acts in the rarefaction and at the contact (MUSCL's kinks keep most of the
    first-order dissipation there, so the control removes most of its shear part) and not in the
    shock's pairs (3 du > c): measured max |d rho| 8.3e-4 at the rarefaction's head and 4.9e-4
    around the shock (x in [0.3, 0.4], from the pairs at its foot that approach slower than c / 3),
    0.1 % and 0.06 % of the jump 0.875 (docs/theory/viscosity.md). The bounds are about twice
    those."""
    x, off = viscous_tube("off")
    _, on = viscous_tube("on")
    change = np.abs(on - off)
    assert change.max() < 2e-3
    assert change[(x > 0.3) & (x < 0.4)].max() < 1e-3
    assert change.max() > 0.0  # the control acted


def test_free_surface_support():
    """The control's free-surface test: the Shepard sum is below 0.98 on the two outer rows of a
    free slab (0.72, 0.97 at k_h = 1.55) and above it inside and next to a plate of prescribed
    particles (1.003)."""
    fluid = cs.LinearElastic(rho0=RHO, c0=1.0, viscosity=ETA)
    sc = cs.Scene(dim=2, scheme=cases.scheme("tkc-muscl", k_h=K_H, viscosity_control="on"))
    dx = 1e-5
    sc.set_boundary(0, "periodic", "periodic", bounds=(0.0, 8 * dx))
    sc.add_block(fluid, (0.0, 0.0), (8 * dx, 12 * dx), rho=RHO, e=0.0, dx=dx)
    sc.add_block(cs.Prescribed(fluid), (0.0, -4 * dx), (8 * dx, 0.0), rho=RHO, e=0.0, dx=dx)
    sim = cs.Simulation(sc, threads=1, progress=False)
    sim.run(1e30, max_steps=1)
    support, row = sim.field("support"), np.rint(sim.x[1] / dx - 0.5).astype(int)
    fluid_rows = sim.mat == 0
    assert np.all(support[fluid_rows & (row >= 10)] < 0.98)
    assert np.all(support[fluid_rows & (row < 10)] > 0.98)
    assert "support" not in random_box(2, "csph-rk2", 0.05).field_names()


@pytest.mark.parametrize("dim, k_h, kernel, expected", [
    (2, 1.2, "cubic-spline", 0.1208), (2, 1.5, "cubic-spline", 0.1339), (3, 1.2, "cubic-spline", 0.1101),
    (3, 1.5, "cubic-spline", 0.1178), (2, 1.2, "wendland-c2", 0.1122), (3, 1.5, "wendland-c2", 0.1090),
    (1, 1.45, "cubic-spline", 0.1556)])
def test_lattice_coefficient(dim, k_h, kernel, expected):
    """METHOD 6.2's table: the square / cubic lattice columns (4 digits) and the 1D continuum c_d."""
    assert lattice_coefficient(dim, k_h, kernel) == pytest.approx(expected, abs=1e-4)


def test_wall_n_only_with_prescribed_particles():
    """The wall of the viscous gradient (wall_n) exists in a viscous scene with prescribed
    particles only."""
    assert "wall_n" not in random_box(2, "tkc-muscl", 0.05, control="on").field_names()
    fluid = cs.LinearElastic(rho0=RHO, c0=1.0, viscosity=ETA)
    sc = cs.Scene(dim=2, scheme=cases.scheme("tkc-muscl", k_h=K_H))
    sc.set_boundary(0, "periodic", "periodic", bounds=(0.0, 8e-5))
    sc.add_block(fluid, (0.0, 0.0), (8e-5, 8e-5), rho=RHO, e=0.0, dx=1e-5)
    sc.add_block(cs.Prescribed(fluid), (0.0, -4e-5), (8e-5, 0.0), rho=RHO, e=0.0, dx=1e-5)
    assert "wall_n" in cs.Simulation(sc, threads=1, progress=False).field_names()


def sliding_fluids(same, control):
    """Two layers of a fluid in a periodic box (16 x 16 particles), the upper one sliding at
    1e-6 m/s (far below a third of the sound speed: no shock switch) on the lower one, of a second
    material of the same properties unless same; one Euler step of TKC-MUSCL (the rates of the
    initial state). Returns the velocities."""
    dx = 1e-5
    lower = cs.LinearElastic(rho0=RHO, c0=1.0, viscosity=ETA, name="lower")
    upper = lower if same else cs.LinearElastic(rho0=RHO, c0=1.0, viscosity=ETA, name="upper")
    sc = cs.Scene(dim=2, scheme=cases.scheme("tkc-muscl", integrator="euler", k_h=K_H, viscosity_control=control))
    for axis in (0, 1):
        sc.set_boundary(axis, "periodic", "periodic", bounds=(0.0, 16 * dx))
    sc.add_block(lower, (0.0, 0.0), (16 * dx, 8 * dx), rho=RHO, e=0.0, dx=dx)
    sc.add_block(upper, (0.0, 8 * dx), (16 * dx, 16 * dx), rho=RHO, e=0.0, dx=dx, v=(1e-6, 0.0))
    sim = cs.Simulation(sc, threads=1, progress=False)
    sim.run(1e30, max_steps=1)
    return sim.v


def test_control_off_at_a_material_interface(monkeypatch):
    """The control acts in pairs of one fluid only (METHOD 6.3). Each layer moves uniformly, so
    with MUSCL the only pairs with a velocity jump are those across the two interfaces (y = 8 dx
    and the periodic 0 / 16 dx). Of two materials, the control leaves them alone: the run is the
    one without it, bit for bit in the clone without FMA (generic: in the FMA clones the two
    compiled variants may contract the shared arithmetic differently, docs/architecture.md), and
    else within 1e-14 m/s, a millionth of the control's effect; of one material it takes the shear
    part of their dissipation off (reconstructed pairs with a jump): measured 1.3e-8 m/s of the
    step's 6.8e-8 m/s change."""
    exact = "generic" in _core.isa_clones()
    if exact:
        monkeypatch.setenv("CSPH_ISA", "generic")
    apart = sliding_fluids(False, "on") - sliding_fluids(False, "off")
    assert (np.max(np.abs(apart)) == 0.0) if exact else (np.max(np.abs(apart)) < 1e-14)
    assert np.max(np.abs(sliding_fluids(True, "on") - sliding_fluids(True, "off"))) > 1e-9


def test_viscous_time_step():
    sim = random_box(2, "csph-rk2", 5.0)
    sim.run(1e30, max_steps=3)
    stats = sim.stats()
    assert stats["dt_limit"] == "visc"
    h, rho = sim.h, sim.rho
    assert stats["dt"] == pytest.approx(0.125 * np.min(rho * h * h) / 5.0, rel=1e-12)


def test_no_array_without_viscosity():
    assert "grad_v" not in random_box(2, "csph-rk2", 0.0).field_names()
    assert "grad_v" in random_box(2, "csph-rk2", 0.05).field_names()
    assert random_box(2, "csph-rk2", 0.05).core.pair_loop()["compiled"]


def test_refused():
    with pytest.raises(ValueError, match="viscosity"):
        cs.IdealGas(viscosity=-1.0)
    solid = cs.LinearElastic(rho0=1e3, c0=1e3, shear_modulus=1e9, viscosity=1.0)
    sc = cs.Scene(dim=2)
    sc.add_block(solid, (0.0, 0.0), (1.0, 1.0), rho=1e3, p=0.0, dx=0.1)
    with pytest.raises(NotImplementedError, match=r"physical viscosity \(a material with viscosity > 0\) cannot be combined with strength"):
        cs.Simulation(sc, progress=False)


def test_estimate_in_the_run_log(tmp_path):
    """One line per free fluid material with its estimate; for an inviscid one, "inviscid"."""
    _, sim = shear_wave(1.0, "csph-rk2", ny=16)
    sim.log = tmp_path / "run.log"
    sim.run(sim.t + 1e-4)
    line = [s for s in sim.log.read_text().splitlines() if "numerical viscosity estimate" in s]
    assert len(line) == 1 and "eta_num / eta = 1" in line[0] and "c_d 0.1341" in line[0]
    box = random_box(2, "csph", 0.0)
    box.log = tmp_path / "inviscid.log"
    box.run(1e30, max_steps=1)
    assert "MUSCL lowers it); inviscid" in box.log.read_text()
