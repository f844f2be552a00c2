"""The run-time guard on the internal energy of solids (issue 17; docs/materials.md, "Admissible
states"): a solid whose e falls below the lowest its EOS admits stops with a PhysicsError naming
the particle, its material, e and the bound, while valid states with e < 0 (a compressed
Mie-Grueneisen solid at p = 0, a linear-elastic body at e = -1) run.

Found by a first-use walk-through: the bent elastic plate (cases/beam_2d, n = 6) with the van Leer
limiter gained 11x its kinetic energy within three periods with negative internal energy and no
warning; the guard stopped it at about 1.1 periods. With the bending default of the elastic
contact (docs/theory/bending.md, "The default") the same plate swings on without gaining energy,
which is checked here; the guard's run-time path is the gas guard's (test_positivity.py)."""

import pathlib
import re

import numpy as np
import pytest

import pycsph as cs
from pycsph import cases
from pycsph.material_library import copper_ofhc

ROOT = pathlib.Path(__file__).resolve().parents[2] / "cases"
BEAM = cases.load("beam_2d", ROOT)


@pytest.mark.slow  # 5 s in the release build, 35 s under the sanitizers
def test_bent_plate_with_van_leer_swings_without_gaining_energy():
    sim = cs.Simulation(BEAM.scene(6, limiter="vanleer"), threads=1, progress=False)
    kinetic0 = sim.stats()["kinetic"]
    period = BEAM.reference().period
    peaks = []
    for k in range(1, 21):  # quarter periods, five periods
        sim.run(0.25 * k * period)
        peaks.append(sim.stats()["kinetic"] / kinetic0)
    # it swings (after three periods the kinetic energy comes back above half its start; 0.75 was
    # measured at four) and never exceeds its start (the old contact: 2x by 1.3 periods, 11x by 1.5)
    assert max(peaks) < 1.0 and max(peaks[12:]) > 0.5


@pytest.mark.slow
@pytest.mark.parametrize("limiter, artificial_stress", [(None, 0.0), (None, 1.0), ("vanleer", 1.0)])
def test_bent_plate_with_stable_schemes_runs_three_periods(limiter, artificial_stress):
    # the guard does not stop them, and their mechanical energy does not grow: its largest value in
    # the third period stays below the first period's. With the artificial stress the mechanical
    # energy leaves out the energy of the artificial repulsion, so it swings with the phase (van
    # Leer with eps = 1: 1.32 at one period, 1.03 at three, 0.73 at ten, sampled every half
    # period); without it, it is the whole stored energy, and after three periods it is below its
    # start (0.91 measured)
    run = BEAM.run(6, threads=1, periods=3.0, limiter=limiter, artificial_stress=artificial_stress)
    t, energy = run.history[:, 0], run.history[:, 2]
    assert energy[t >= 2.0].max() < energy[t <= 1.0].max()
    if not artificial_stress:
        assert run.metrics["energy end"] < 1.0


def test_compressed_mie_gruneisen_solid_at_zero_pressure_runs():
    copper = copper_ofhc()
    scene = cs.Scene(dim=1)
    scene.set_boundary(0, "wall", "wall", bounds=(0.0, 1e-2))
    scene.add_block(copper, lo=(0.0,), hi=(1e-2,), dx=5e-4, rho=1.01 * copper.rho0, p=0.0)
    sim = cs.Simulation(scene, threads=1, progress=False)
    assert np.all(sim.e < 0.0)
    sim.run(2e-6)
    assert np.all(np.isfinite(sim.e))


def copper_bar(rho_ratio):
    copper = copper_ofhc()
    scene = cs.Scene(dim=1)
    scene.set_boundary(0, "wall", "wall", bounds=(0.0, 1e-2))
    scene.add_block(copper, lo=(0.0,), hi=(1e-2,), dx=5e-4, rho=rho_ratio * copper.rho0, p=0.0)
    return copper, cs.Simulation(scene, threads=1, progress=False)


def test_mie_gruneisen_bound_is_where_the_sound_speed_vanishes():
    # in expansion the reference curve is P = rho0 c0^2 eta with e_H = 0, so c^2 >= 0 holds for
    # P >= -rho0 c0^2/Gamma0, i.e. e >= (-rho0 c0^2/Gamma0 - rho0 c0^2 eta)/(Gamma0 rho0)
    copper, sim = copper_bar(0.99)
    sim.e[5] = -1e8  # P = -2e12 Pa: far beyond the tensile end of the EOS
    with pytest.raises(cs.InputError, match=r"field 'e' = -100000000 is below the lowest") as err:
        sim.run(1e-7)
    eta = 1.0 - 1.0 / 0.99
    k0 = copper.rho0 * copper.c0 ** 2
    expected = (-k0 / copper.gamma0 - k0 * eta) / (copper.gamma0 * copper.rho0)
    lowest = float(re.search(r"admits there, (\S+) ", str(err.value)).group(1))
    assert lowest == pytest.approx(expected, rel=1e-8)
    assert re.search(r"particle 5 \(material 0\)", str(err.value))


def test_written_stress_beyond_the_energy_is_named():
    # S:S/(4 G rho) of a linear-elastic particle must be covered by its thermal energy
    solid = cs.LinearElastic(rho0=1000.0, c0=1000.0, shear_modulus=1e6)
    scene = cs.Scene(dim=1)
    scene.set_boundary(0, "wall", "wall", bounds=(0.0, 1.0))
    scene.add_particles(solid, x=(np.arange(16) + 0.5) / 16, m=1000.0 / 16, rho=1000.0, e=-1.0)
    sim = cs.Simulation(scene, threads=1, progress=False)
    sim.field("S")[3, 7] = 1e6  # e_el = 2 S_xy^2/(4 G rho) = 500 J/kg against a tolerance of 4 cs_floor^2 = 4
    with pytest.raises(cs.InputError, match=r"particle 7 \(material 0\): field 'e' = -1 is below the lowest") as err:
        sim.run(1e-4)
    lowest = float(re.search(r"admits there, (\S+) ", str(err.value)).group(1))
    assert lowest == pytest.approx(-1.0 - 4.0 * 1.0 + 500.0, rel=1e-12)


def test_gas_scenes_have_no_floor_field():
    scene = cs.Scene(dim=1)
    scene.set_boundary(0, "wall", "wall", bounds=(0.0, 1.0))
    scene.add_block(cs.IdealGas(), lo=(0.0,), hi=(1.0,), dx=1 / 16, rho=1.0, p=1.0)
    sim = cs.Simulation(scene, threads=1, progress=False)
    assert not sim.core.field_info("e_floor")["allocated"]
