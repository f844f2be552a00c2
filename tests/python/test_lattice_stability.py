"""A uniform gas at rest on a 2D lattice: why it grows from round-off at the default k_h
(pycsph.analytic.lattice; docs/theory/smoothing-length.md, 'A gas lattice at rest').

- The model: the uniform pressure's lattice stiffness K of the cubic spline has a positive
  eigenvalue at the default k_h = 1.55 (a diagonal shear wave) and none at k_h = 1.2; a 2 % strain
  of the lattice makes k_h = 1.2 unstable too.
- The code against the model: a seeded diagonal shear wave of a periodic 2D box grows at the
  default k_h at the model's rate (first order and TKC) and decays at 1.2.
- 1000 steps at rest in 2D Cartesian: the gas on the stable lattice (k_h = 1.2) and an elastic
  solid at the default k_h (its shear stiffness holds the lattice) stay at rest to round-off; the
  same in r-z is in test_rz.py and test_rz_strength.py.
- The background pressure (Scheme.background_pressure = p): the model has no growing wave, and the
  gas at rest at the default k_h stays at rest to round-off over 1000 steps (test_rz.py, 2D and r-z).
"""

import numpy as np
import pytest

import pycsph as cs
from pycsph import cases
from pycsph.analytic import lattice

C = np.sqrt(1.4)  # sound speed of the gas at rho = p = 1
N = 16
M = 3  # the seeded wave: k = 2 pi M (1, 1) on the unit box, 0.375 pi (1, 1) per lattice spacing
K_WAVE = 2 * np.pi * M / N * np.ones(2)
SHEAR = np.array([1.0, -1.0]) / np.sqrt(2)


def test_the_default_k_h_has_an_unstable_shear_wave_and_1_2_has_none():
    quarter = np.linspace(0.0, np.pi, 17)
    largest = max(np.linalg.eigvalsh(lattice.pressure_stiffness((kx, ky), 1.2)).max()
                  for kx in quarter for ky in quarter)
    assert largest < 1e-12
    K = lattice.pressure_stiffness(K_WAVE, 1.55)
    values, vectors = np.linalg.eigh(K)
    assert values[-1] > 0.05  # 0.0745 at 0.34 pi (1, 1); here 0.0736
    assert abs(vectors[:, -1] @ SHEAR) > 1 - 1e-12  # the unstable direction is the shear one
    rate, k = lattice.largest_growth(1.55, m=32)
    assert rate > 0.2 and abs(k[0] - k[1]) < 1e-12  # 0.218 (c = 1.18, dx = 1) at 0.34 pi (1, 1)
    assert lattice.largest_growth(1.2, m=32)[0] < 1e-12


def test_the_background_pressure_removes_the_growth_of_the_uniform_pressure_and_a_larger_one_is_tensile():
    """The model with the scheme's background_pressure p_ref: the pair force's uniform part carries
    p - p_ref, so at p_ref = p no wave grows (first order and TKC), at p_ref = 0.9 p the largest
    rate is 0.15 of p_ref = 0's (0.033 against 0.218, m = 24), and above p the force is tensile and
    the lattice unstable (0.12 at p_ref = 1.1 p)."""
    base = lattice.largest_growth(1.55, m=24)[0]
    for correction in ("none", "tkc"):
        assert lattice.largest_growth(1.55, m=24, correction=correction, background=1.0)[0] < 1e-12
    assert lattice.largest_growth(1.55, m=24, background=0.9)[0] < 0.2 * base
    assert lattice.largest_growth(1.55, m=24, background=1.1)[0] > 0.1


def test_a_strained_lattice_is_unstable_at_k_h_1_2():
    """The stable band of the square lattice (1.20 <= k_h <= 1.22) moves with the lattice: stretched
    by 2 % in x and compressed by 2 % in y it is unstable at k_h = 1.2 (rate 0.043 for c = 1.18,
    dx = 1; by 1 %: 0.018)."""
    rate = lattice.largest_growth(1.2, m=24, stretch=1.02)[0]
    assert rate > 0.02


def gas_box(k_h, amplitude, scheme="csph-rk2", cfl=0.1, material=None, **block):
    sch = cases.scheme(scheme, k_h=k_h, cfl=cfl)
    scene = cs.Scene(2, scheme=sch)
    v = (lambda x: amplitude * C * np.sin(x @ (K_WAVE * N))[:, None] * SHEAR) if amplitude else None
    scene.add_block(cs.IdealGas() if material is None else material, lo=(0, 0), hi=(1, 1), dx=1 / N,
                    **({"rho": 1.0, "p": 1.0, "v": v} if material is None else block))
    for axis in (0, 1):
        scene.set_boundary(axis, "periodic", "periodic", bounds=(0.0, 1.0))
    return cs.Simulation(scene, threads=1, progress=False)


def shear_amplitude(sim):
    v = np.asarray(sim.v).T @ SHEAR
    phase = np.asarray(sim.x).T @ (K_WAVE * N)
    return 2 * np.hypot(np.mean(v * np.sin(phase)), np.mean(v * np.cos(phase)))


@pytest.mark.parametrize("scheme, correction", [("csph-rk2", "none"), ("tkc", "tkc")])
def test_a_seeded_shear_wave_grows_at_the_rate_of_the_model_at_the_default_k_h(scheme, correction):
    """Measured 3.481 per unit time (steps 60 to 240, first order: the amplitude from 1.6e-8 to
    2.7e-6) against the model's 3.483, with TKC 3.122 against 3.125: the growth is the linear
    instability of the model, not round-off noise."""
    sim = gas_box(1.55, 1e-8, scheme=scheme)
    sim.run(1e9, max_steps=60)
    a0, t0 = shear_amplitude(sim), sim.t
    sim.run(1e9, max_steps=180)
    rate = np.log(shear_amplitude(sim) / a0) / (sim.t - t0)
    model = lattice.growth_rate(K_WAVE, 1.55, correction=correction) * N  # per unit time, spacing 1 / N
    print(rate, model)
    assert rate == pytest.approx(model, rel=0.02)


def test_the_seeded_shear_wave_decays_at_k_h_1_2():
    """The model's wave is a damped oscillation there (rate -3.70 per unit time): the amplitude
    swings and falls, 2.3e-11 after 240 steps (t = 1.52) from 1.3e-9 at step 30."""
    assert lattice.growth_rate(K_WAVE, 1.2) < 0.0
    sim = gas_box(1.2, 1e-8)
    sim.run(1e9, max_steps=240)
    assert shear_amplitude(sim) < 1e-10


def test_a_gas_at_rest_on_the_stable_lattice_stays_at_rest_over_1000_steps():
    sim = gas_box(1.2, 0.0, scheme="tkc-muscl", cfl=None)
    sim.run(1e9, max_steps=1000)
    assert sim.step == 1000
    assert np.abs(sim.v).max() < 1e-12 * C
    assert np.abs(sim.rho - 1.0).max() < 1e-12


@pytest.mark.parametrize("scheme", ["csph", "tkc-muscl"])
def test_an_elastic_solid_at_rest_stays_at_rest_over_1000_steps_at_the_default_k_h(scheme):
    """p = 0.2 (rho = 1.2 of rho0 = 1, c0 = 1) and G = 0.3: the shear stiffness of the solid outweighs
    the negative one of the pressure on the lattice's shear waves (2 p K / |k|^2, about 0.05 p)."""
    solid = cs.LinearElastic(rho0=1.0, c0=1.0, shear_modulus=0.3)
    sim = gas_box(None, 0.0, scheme=scheme, cfl=None, material=solid, rho=1.2, e=0.0)
    cl = sim.field("cl").max()
    sim.run(1e9, max_steps=1000)
    assert sim.step == 1000
    assert np.abs(sim.v).max() < 1e-12 * cl
    assert np.abs(sim.rho - 1.2).max() < 1e-12
