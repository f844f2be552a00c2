"""Positivity of a gas's internal energy where MUSCL reconstructs a cold particle's face pressure
toward a hot neighbour (csph_bound_face, libcsph/src/pair/reconstruct.h;
docs/theory/strong-shocks.md, "Positivity of e")."""

import numpy as np
import pytest

import pycsph as cs


def free_sod():
    """Sod with free ends: both ends expand into vacuum."""
    gas = cs.IdealGas(gamma=1.4)
    scene = cs.Scene(dim=1)
    scene.add_block(gas, lo=(-0.5,), hi=(0.0,), rho=1.0, p=1.0, dx=0.01)
    scene.add_block(gas, lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, dx=0.01)
    return cs.Simulation(scene, threads=1, progress=False, log=None)


@pytest.mark.parametrize("end", [0, -1])
def test_free_gas_end_follows_its_isentrope(end):
    # The end particle expands into vacuum: its e should follow e0 (rho / rho0)^(gamma - 1).
    # Its only pairs are toward the hot interior, whose reconstructed face pressure (100 times
    # its own at step 35) drained the left end's e below 0 at step 36 (p clamped at 0); at
    # t = 0.2 e was -8.05 (left end) and -6.32 (right end). With the bound both ends keep
    # 0.79-0.80 of their isentrope at t = 0.2 (measured).
    sim = free_sod()
    sim.run(0.2)
    by_id = np.argsort(sim.id)
    e, rho = sim.e[by_id][end], sim.rho[by_id][end]
    e0, rho0 = (2.5, 1.0) if end == 0 else (0.1 / (0.4 * 0.125), 0.125)
    isentrope = e0 * (rho / rho0) ** 0.4
    assert rho < 0.3 * rho0  # it did expand
    assert 0.5 * isentrope < e < 1.5 * isentrope
    assert sim.e.min() > 0.0
